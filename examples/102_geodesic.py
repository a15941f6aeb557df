"""102: trace one straightest geodesic on a surface and draw it (headless, EGL).

    python3 102_geodesic.py [MESH] [--out DIR] [--force]    writes DIR/102_geodesic.png (default torus)
"""
import math

import numpy as np

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__, "torus", draws=True)
mesh = sw.load(args.mesh)
# Start in triangle 0, heading 30° from its first edge.
t = mesh.trace(start=(0, (0.3, 0.3, 0.4)), angle=30, length=40)
print(f"walked {t.length:.3f}, {t.crossings} edges crossed, stopped: {t.stopped}")
print(f"path: {t.path.shape[0]} points in R^{t.path.shape[1]}")

# Seen from the centre of the bounding box, tilted 55° about the screen's x axis; without a
# distance= the camera distance is fitted so the whole surface is in the picture.
info = mesh.info()
centre = (np.array(info["bbox_min"]) + np.array(info["bbox_max"])) / 2
rotation = np.eye(mesh.dimension)
c, s = math.cos(0.96), math.sin(0.96)
rotation[1:3, 1:3] = [[c, -s], [s, c]]
image = sw.render(mesh, frame=sw.Frame(rotation, centre), paths=t, size=(800, 600), tubes=True,
                  marker=False)
png = args.out / "102_geodesic.png"
sw.write_png(png, image, force=args.force)
print(f"wrote {png}")
