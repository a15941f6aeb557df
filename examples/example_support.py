"""The command line every numbered example takes (example_support.hpp is the C++ twin):

    NNN_name.py [MESH] [--out DIR] [--force]

MESH is a file or a built-in shape, defaulting to the example's own; examples that draw write
into --out (created; default: the current folder) and replace a picture they wrote before
only with --force."""
import argparse
import pathlib


def parse_args(doc, default_mesh, draws):
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("mesh", nargs="?", default=default_mesh,
                   help=f"a mesh file or a built-in shape (default {default_mesh})")
    if draws:
        p.add_argument("--out", default=".", type=pathlib.Path,
                       help="folder for the pictures (created; default: the current one)")
        p.add_argument("--force", action="store_true", help="replace pictures written before")
    a = p.parse_args()
    if draws:
        a.out.mkdir(parents=True, exist_ok=True)
    return a
