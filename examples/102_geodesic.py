"""102: trace one straightest geodesic on the torus and draw it (headless, EGL).

    python3 102_geodesic.py [OUT_DIR] [--force]    writes OUT_DIR/102_geodesic.png
"""
import numpy as np

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__)
torus = sw.load("torus")
# Start in triangle 0, heading 30° from its first edge.
t = torus.trace(start=(0, (0.3, 0.3, 0.4)), angle=30, length=40)
print(f"walked {t.length:.3f}, {t.crossings} edges crossed, stopped: {t.stopped}")
print(f"path: {t.path.shape[0]} points in R^{t.path.shape[1]}")
c, s = np.cos(0.96), np.sin(0.96)  # the torus tilted 55° about the screen's x axis
frame = sw.Frame([[1, 0, 0], [0, c, -s], [0, s, c]], origin=(0, 0, 0))
image = sw.render(torus, frame=frame, paths=t, size=(800, 600), tubes=True, marker=False)
png = args.out / "102_geodesic.png"
sw.write_png(png, image, force=args.force)
print(f"wrote {png}")
