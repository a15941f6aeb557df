"""The installed Python module, imported from the install prefix: PREFIX (argv[1]) must be
where it comes from, its version argv[2], and it traces the torus."""
import math
import pathlib
import sys

import spacewalk

prefix, version = pathlib.Path(sys.argv[1]).resolve(), sys.argv[2]
where = pathlib.Path(spacewalk.__file__).resolve()
if prefix not in where.parents:
    sys.exit(f"spacewalk imported from {where}, not from {prefix}")
if spacewalk.__version__ != version:
    sys.exit(f"spacewalk.__version__ is {spacewalk.__version__}, the package is {version}")
torus = spacewalk.load("torus")
t = torus.trace(start=(0, (0.3, 0.3, 0.4)), angle=math.degrees(0.5), length=3)
print(f"spacewalk {spacewalk.__version__} from {where}: genus {torus.info()['genus']}, "
      f"walked {t.length:.6f} ({t.stopped})")
sys.exit(0 if torus.info()["genus"] == 1 and abs(t.length - 3) < 1e-9 else 1)
