"""104: drive the interactive walker step by step (what the viewer does with the mouse) and
render what it sees: the face under the walker stays maximally projected at the centre.

    python3 104_walker_frames.py [MESH] [--out DIR] [--force]    writes DIR/104_walker_0.png ... _3.png
"""
import numpy as np

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__, "torus", draws=True)
mesh = sw.load(args.mesh)
walker = sw.Walker(mesh, start=(0, (0.3, 0.3, 0.4)), heading=(1, 0))
trail = [walker.point]  # where the walker has been
drag = np.array([0.05, 0.02])  # one mouse move: right and a little up on screen
for frame in range(4):
    for _ in range(25):
        walker.step(drag)
        trail.append(walker.point)
    face, bary = walker.position
    # render() looks at a surface in R^3 from outside and, without distance=, fits the camera
    # distance to the whole surface around the walker.
    image = sw.render(mesh, frame=walker.frame, face=face, paths=np.array(trail), size=(640, 480))
    png = args.out / f"104_walker_{frame}.png"
    sw.write_png(png, image, force=args.force)
    print(f"step {25 * (frame + 1):3}: face {face}, walked {walker.stats['walked']:.2f} -> {png}")
