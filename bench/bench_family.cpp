// Family throughput against thread count: walk::trace_family() on the 1M-face
// torus, a fan of 256 geodesics of 200 mean edge lengths each (paths recorded, frames off,
// like `spacewalk family ... --stats` would trace them), on 1, 2 and all hardware threads;
// BM_FamilySmall the same with 16 geodesics.
// Wall time (threads run in parallel); counter Mcrossings_per_s is the throughput, and the
// speedup is the ratio of two rows (docs/BENCHMARKS.md). Arg 0 = all hardware threads.
// worker_cpu_ms (CPU summed over the workers), trace_wall_ms (trace_family's own clock) and
// free_ms (destroying the result) split the wall time per call.
#include "bench_common.hpp"

#include <spacewalk/walk/trace.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

namespace {

void family(benchmark::State& state, int count) {
  const swbench::Surface& s = swbench::surface("torus:R=1,r=0.4,res=1000x500");
  const auto start = swbench::random_starts(*s.wm, 1, 5).front();
  sw::walk::FamilyOptions opt;
  opt.kind = sw::walk::FamilyOptions::Kind::kFan;
  opt.count = count;
  opt.spread_deg = 360;
  opt.threads = int(state.range(0));
  opt.trace.length = 200 * s.mean_edge;
  opt.trace.compute_frame = false;
  opt.trace.record_path = true;
  long long crossings = 0;
  int threads = 1;
  double cpu = 0, traced = 0, freed = 0;
  for (auto _ : state) {
    auto r = std::make_unique<sw::walk::FamilyResult>(
        sw::walk::trace_family(*s.wm, start.at, start.dir, opt));
    crossings += r->crossings;
    threads = r->threads;
    cpu += r->cpu_seconds;
    traced += r->seconds;
    benchmark::DoNotOptimize(r->paths.data());
    // Freeing the result (a few heap blocks per path since paths are flat) stays timed: it is
    // part of what a caller pays, and it runs on one thread.
    const auto f0 = std::chrono::steady_clock::now();
    r.reset();
    freed += std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
  }
  const double it = double(state.iterations());
  state.counters["threads"] = threads;
  // Sum of the workers' thread CPU time per call: flat across rows when the work divides
  // without overhead (independent of the machine's load, unlike the wall time).
  state.counters["worker_cpu_ms"] = 1e3 * cpu / it;
  state.counters["trace_wall_ms"] = 1e3 * traced / it;  // FamilyResult::seconds (as --stats)
  state.counters["free_ms"] = 1e3 * freed / it;
  state.counters["Mcrossings_per_s"] =
      benchmark::Counter(double(crossings) * 1e-6, benchmark::Counter::kIsRate);
  state.counters["hw_threads"] = std::thread::hardware_concurrency();
}
void BM_Family(benchmark::State& state) {
  family(state, 256);
}
// A fan of 16 (`spacewalk family --fan 16`, or a caller tracing a small family per frame):
// 0.5 ms of tracing, where the cost of starting and stopping threads shows.
void BM_FamilySmall(benchmark::State& state) {
  family(state, 16);
}
BENCHMARK(BM_Family)->Arg(1)->Arg(2)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK(BM_FamilySmall)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
