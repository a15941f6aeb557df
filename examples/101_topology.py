"""101: load a mesh (a file or a built-in shape) and print its topology.

    python3 101_topology.py [MESH]        e.g. torus, klein-bottle, bunny.off
"""
import sys

import spacewalk as sw

mesh = sw.load(sys.argv[1] if len(sys.argv) > 1 else "torus")
info = mesh.info()  # the same dict as `spacewalk info --json`
print(f"{mesh.name}: {mesh.simplex_dimension}-simplices in R^{mesh.dimension}")
for key in ("vertices", "edges", "faces", "euler_characteristic", "components",
            "boundary_components", "orientable", "manifold", "genus"):
    print(f"  {key:22} {info[key]}")
