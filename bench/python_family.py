"""Mesh.family from Python against the C++ call it wraps, on the 1M-face torus.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_family.py [REPETITIONS]

Prints, per repetition, the Python wall and CPU time of mesh.family(...) (argument parsing,
the GIL release, the C++ trace_family call and the wrapping of its result) and the C++ call's
own clocks (Family.seconds, Family.cpu_seconds), then the medians and their ratios; the CPU
ratio is the one to trust on a loaded machine. The fan is the one of
docs/BENCHMARKS.md ("Families"): 2560 geodesics of length 1.3 (about 200 mean edge lengths)
from 0:1,1,1 at angle 0, one thread, paths recorded, no view frame.
"""
import statistics
import sys
import time

import spacewalk as sw

reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
mesh = sw.load("torus:R=1,r=0.4,res=1000x500")
# About 1.15 M crossings: over the default crossing budget of a whole family.
args = dict(start=(0, (1, 1, 1)), angle=0, fan=2560, length=1.3, threads=1,
            max_crossings=2_000_000)
mesh.family(**args)  # builds the walking structure once, as the CLI does before its clock
py, cpp, py_cpu, cpp_cpu = [], [], [], []
for _ in range(reps):
    t0, c0 = time.perf_counter(), time.process_time()
    fam = mesh.family(**args)
    py.append(time.perf_counter() - t0)
    py_cpu.append(time.process_time() - c0)
    cpp.append(fam.seconds)
    cpp_cpu.append(fam.cpu_seconds)
    print(f"python {py[-1] * 1e3:8.2f} ms (CPU {py_cpu[-1] * 1e3:8.2f})   C++ call "
          f"{cpp[-1] * 1e3:8.2f} ms (CPU {cpp_cpu[-1] * 1e3:8.2f})   crossings {fam.crossings}")
    del fam
mp, mc = statistics.median(py), statistics.median(cpp)
mpc, mcc = statistics.median(py_cpu), statistics.median(cpp_cpu)
print(f"median wall: python {mp * 1e3:.2f} ms, C++ call {mc * 1e3:.2f} ms, ratio {mp / mc:.3f}")
print(f"median CPU:  python {mpc * 1e3:.2f} ms, C++ call {mcc * 1e3:.2f} ms, "
      f"ratio {mpc / mcc:.3f}")
