"""103: a fan of geodesics on Artin's spun trefoil, a knotted 2-sphere in R^4 (paper Fig. 9),
surface and paths coloured by 4D depth w (blue near, red far).

    python3 103_trefoil_family.py [MESH] [--out DIR] [--force]    writes DIR/103_trefoil_family.png
"""
import numpy as np

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__, "spun-trefoil", draws=True)
knot = sw.load(args.mesh)
n = knot.dimension
info = knot.info()
lo, hi = np.array(info["bbox_min"]), np.array(info["bbox_max"])
centre, radius = (lo + hi) / 2, np.linalg.norm(hi - lo) / 2

# Five geodesics over 150° from the point nearest centre + radius·(0, 0, 0.5, 0.1), the middle
# one heading along the start triangle's first edge (angle 0).
offset = np.zeros(n)
offset[2] = 0.5
if n > 3:
    offset[3] = 0.1
fam = knot.family(point=centre + radius * offset, angle=0, fan=5, spread=150, length=3 * radius)
print(f"{len(fam)} geodesics from face {fam.traces[0].start['face']}, "
      f"{fam.crossings} edges crossed")

# Screen x = a, y = c cos θ, gaze = b; the hidden w = c sin θ is the depth colour. Without a
# distance= the camera distance is fitted: the whole knot, clear of the colour bar.
rotation = np.eye(n)
rotation[[1, 2]] = rotation[[2, 1]]
image = sw.render(knot, frame=sw.Frame(rotation, centre), paths=fam, size=(900, 700),
                  depth_color=True, paths_depth_color=True, tubes=True, marker=False,
                  opacity=0.7)
png = args.out / "103_trefoil_family.png"
sw.write_png(png, image, force=args.force)
print(f"wrote {png}")
