"""105: walk once round a vertex of the icosahedron; the parallel-transported reference vector
comes back turned by the angle the loop encloses, the vertex's angle deficit 2π − Σθ
(Gauss–Bonnet; docs/walk.md, "holonomy").

    python3 105_holonomy.py [MESH]    (default icosphere:subdiv=0; exit 1 when they disagree)
"""
import math
import sys

import numpy as np

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__, "icosphere:subdiv=0", draws=False)
mesh = sw.load(args.mesh)
V, S = mesh.vertices, mesh.simplices
v = S[0][0]

# The deficit from the vertex coordinates alone: 2π minus the corner angles at v.
angles = 0.0
for tri in S[(S == v).any(axis=1)]:
    a, b = (V[u] - V[v] for u in tri if u != v)
    angles += math.acos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1))
deficit = 2 * math.pi - angles

# Start near v in triangle 0 and keep stepping across the screen direction to v, so the walker
# circles v, until it is back in triangle 0 after more than half a turn.
w = sw.Walker(mesh, start=(0, (0.8, 0.1, 0.1)), heading=(1, 0))
w.reset_holonomy()
swept, prev = 0.0, None
for _ in range(5000):
    u = (w.frame.rotation @ (V[v] - w.point))[:2]
    a = math.atan2(u[1], u[0])
    if prev is not None:
        swept += math.remainder(a - prev, 2 * math.pi)
    prev = a
    if abs(swept) > math.pi and w.position[0] == 0:
        break
    w.step(0.004 * np.array([-u[1], u[0]]) / np.linalg.norm(u))
h = w.holonomy_angle
same = h is not None and abs(abs(h) - deficit) < 1e-9
print(f"vertex {v}: angle deficit {deficit:.12f}, holonomy of the loop {h if h is not None else math.nan:.12f} "
      f"({'equal' if same else 'DIFFERENT'})")
sys.exit(0 if same else 1)
