"""What the numbered Python examples share: `example.py [OUT_DIR] [--force]`."""
import argparse
import pathlib


def parse_args(doc):
    p = argparse.ArgumentParser(description=doc)
    p.add_argument("out", nargs="?", default=".", type=pathlib.Path,
                   help="folder to write into (created; default: the current folder)")
    p.add_argument("--force", action="store_true", help="replace files written before")
    a = p.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    return a
