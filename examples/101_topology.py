"""101: load a mesh (a file or a built-in shape) and print its topology.

    python3 101_topology.py [MESH]        e.g. torus, klein-bottle, bunny.off
"""
import json

import spacewalk as sw
from example_support import parse_args

args = parse_args(__doc__, "torus", draws=False)
mesh = sw.load(args.mesh)
info = mesh.info()  # the same dict as `spacewalk info --json`
print(f"{mesh.name}: {mesh.simplex_dimension}-simplices in R^{mesh.dimension}")
for key in ("vertices", "edges", "faces", "euler_characteristic", "components",
            "boundary_components", "orientable", "manifold", "genus", "surface_type"):
    print(f"  {key:22} {json.dumps(info[key], ensure_ascii=False, separators=(',', ':'))}")
