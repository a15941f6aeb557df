#!/usr/bin/env python3
"""The layer rules of docs/codingstyle.md, checked on the #include lines of the sources.

    scripts/check-layers.py [ROOT]     check the tree at ROOT (default: this repository)
    scripts/check-layers.py --self-test

Layers run one way: core <- mesh <- {io, shapes, walk} <- (open.hpp, spacewalk.hpp) <-
{haptics, render} <- app. A layer's file may include its own layer and the layers below it, and
detail/ headers of its own layer only; a public header (one outside detail/, installed) no
detail/ header at all; nothing below render an OpenGL, EGL, GLFW or ImGui header. The command
line (src/cli, except src/cli/gui which runs the viewer), the Python module (python/) and the
examples use the library through its public headers, never app. spacewalk.hpp includes every
public header of the geometry layers. Linking already refuses a call upwards between the
layers' CMake targets; this also catches header-only uses. The geometry layers (and the
session the page shares, app/session*.cpp and app/script*.cpp) take their elementary functions
from sw::math (core/math.hpp), not std::, so the command line and the page compute the same
bits. Prints one line per violation (file:line: problem) and exits 1 when there is any.
"""
import os
import re
import sys
import tempfile

GEOMETRY = ["core", "mesh", "io", "shapes", "walk"]
# What each layer may include ("top" = open.hpp and spacewalk.hpp, above io and shapes).
ALLOWED = {
    "core": {"core"},
    "mesh": {"core", "mesh"},
    "io": {"core", "mesh", "io"},
    "shapes": {"core", "mesh", "shapes"},
    "walk": {"core", "mesh", "walk"},
    "top": set(GEOMETRY) | {"top"},
    "haptics": set(GEOMETRY) | {"top", "haptics"},
    "render": set(GEOMETRY) | {"top", "render"},
    "app": set(GEOMETRY) | {"top", "haptics", "render", "app"},
    # Front ends: the library, not the viewer (src/cli/gui is the viewer's command).
    "cli": set(GEOMETRY) | {"top", "haptics"},
    "cli/gui": set(GEOMETRY) | {"top", "haptics", "render", "app"},
    "python": set(GEOMETRY) | {"top", "haptics", "render"},
    "examples": set(GEOMETRY) | {"top", "haptics", "render"},
}
NO_GL = {"core", "mesh", "io", "shapes", "walk", "top", "haptics"}
GL_HEADER = re.compile(r"^(epoxy/|GL/|GLES\d*/|EGL/|GLFW/|imgui|KHR/)")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
TOP_HEADERS = {"open.hpp", "spacewalk.hpp"}
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")
# Elementary functions whose last bit differs between C libraries (sqrt, fabs, floor and fmod
# are exact everywhere), and std::complex's own functions.
PLATFORM_MATH = re.compile(
    r"\bstd::(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|"
    r"log1p|pow|hypot|cbrt|polar|arg|norm)\s*\(")
SAME_BITS = re.compile(r"^src/spacewalk/((core|mesh|io|shapes|walk)/|open\.cpp$|"
                       r"app/(session|script)[^/]*\.cpp$)")


def layer_of_file(rel):
    """The layer a source file belongs to, or None when it is not checked (tests, bench)."""
    parts = rel.split("/")
    if parts[:2] == ["src", "spacewalk"]:
        if len(parts) == 3:
            return "top"
        return parts[2] if parts[2] in ALLOWED else None
    if parts[:2] == ["src", "cli"]:
        return "cli/gui" if len(parts) > 3 and parts[2] == "gui" else "cli"
    if parts[0] in ("python", "examples"):
        return parts[0]
    return None


def target_of_include(path):
    """(layer, is_detail) of an included spacewalk header, or None for another library's."""
    parts = path.split("/")
    if parts[0] != "spacewalk" or len(parts) < 2:
        return None
    if len(parts) == 2:
        # version.hpp is the generated version constant: vocabulary, like core.
        return ("core", False) if parts[1] == "version.hpp" else ("top", False)
    return (parts[1], "detail" in parts[2:-1])


def resolve_quoted(root, rel, inc):
    """A quoted include as a <spacewalk/...> path when it lands in src/spacewalk."""
    full = os.path.normpath(os.path.join(os.path.dirname(os.path.join(root, rel)), inc))
    base = os.path.join(root, "src") + os.sep
    if full.startswith(base + "spacewalk" + os.sep):
        return full[len(base):].replace(os.sep, "/")
    return None


def sources(root):
    for top in ("src", "python", "examples"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if f.endswith(SOURCE_EXT):
                    yield os.path.relpath(os.path.join(dirpath, f), root).replace(os.sep, "/")


def check(root):
    problems = []
    for rel in sorted(sources(root)):
        layer = layer_of_file(rel)
        if layer is None:
            continue
        in_detail = "/detail/" in rel
        public_header = rel.startswith("src/spacewalk/") and rel.endswith(".hpp") and not in_detail
        same_bits = SAME_BITS.match(rel) and not rel.endswith("core/math.cpp")
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as fh:
            for n, line in enumerate(fh, 1):
                code = line.split("//")[0]
                if same_bits and PLATFORM_MATH.search(code):
                    f = PLATFORM_MATH.search(code).group(1)
                    problems.append(f"{rel}:{n}: std::{f} differs between C libraries in the last "
                                    f"bit; use sw::math (core/math.hpp)")
                m = INCLUDE.match(line)
                if not m:
                    continue
                inc = m.group(2)
                if m.group(1) == '"':
                    inc = resolve_quoted(root, rel, inc) or inc
                if layer in NO_GL and GL_HEADER.match(inc):
                    problems.append(f"{rel}:{n}: {layer} includes <{inc}> (no OpenGL below render)")
                    continue
                t = target_of_include(inc)
                if t is None:
                    continue
                target, detail = t
                if target not in ALLOWED:
                    problems.append(f"{rel}:{n}: includes <{inc}>, which is in no layer")
                elif target not in ALLOWED[layer]:
                    problems.append(f"{rel}:{n}: {layer} includes <{inc}> from {target}, "
                                    f"a layer it may not use")
                elif detail and public_header:
                    problems.append(f"{rel}:{n}: public header includes <{inc}> "
                                    f"(detail/ headers are not installed)")
                elif detail and target != layer:
                    problems.append(f"{rel}:{n}: {layer} includes <{inc}>, "
                                    f"another layer's detail/ header")
    problems += check_umbrella(root)
    return problems


def check_umbrella(root):
    """spacewalk.hpp includes every public header of the geometry layers and open.hpp."""
    umbrella = "src/spacewalk/spacewalk.hpp"
    path = os.path.join(root, umbrella)
    if not os.path.exists(path):
        return [f"{umbrella}:0: missing (the one header of the geometry library)"]
    with open(path, encoding="utf-8") as fh:
        included = {m.group(2) for m in map(INCLUDE.match, fh) if m}
    want = {"spacewalk/open.hpp", "spacewalk/version.hpp"}
    for layer in GEOMETRY:
        d = os.path.join(root, "src", "spacewalk", layer)
        for f in sorted(os.listdir(d)) if os.path.isdir(d) else []:
            if f.endswith(".hpp"):
                want.add(f"spacewalk/{layer}/{f}")
    return [f"{umbrella}:0: does not include <{w}>" for w in sorted(want - included)]


def self_test():
    """Each rule reports a tree that breaks it, and passes one that keeps them."""
    clean = {
        "src/spacewalk/core/a.hpp": "#include <vector>\n",
        "src/spacewalk/mesh/m.hpp": "#include <spacewalk/core/a.hpp>\n",
        "src/spacewalk/io/detail/scan.hpp": "#include <spacewalk/mesh/m.hpp>\n",
        "src/spacewalk/io/r.cpp": "#include <spacewalk/io/detail/scan.hpp>\n",
        "src/spacewalk/io/r.hpp": "#include <spacewalk/mesh/m.hpp>\n",
        "src/spacewalk/open.hpp": "#include <spacewalk/io/r.hpp>\n",
        "src/spacewalk/spacewalk.hpp": "".join(
            f"#include <spacewalk/{h}>\n" for h in
            ["core/a.hpp", "mesh/m.hpp", "io/r.hpp", "open.hpp", "version.hpp"]),
        "src/spacewalk/render/g.cpp": "#include <epoxy/gl.h>\n#include <spacewalk/open.hpp>\n",
        "src/cli/main.cpp": "#include <spacewalk/spacewalk.hpp>\n",
        "src/cli/gui/view.cpp": "#include <spacewalk/app/v.hpp>\n",
        "python/m.cpp": "#include <spacewalk/render/g.hpp>\n",
    }
    broken = {
        "upward": ("src/spacewalk/mesh/x.cpp", '#include "../walk/w.hpp"\n'),
        "sideways": ("src/spacewalk/io/x.cpp", "#include <spacewalk/shapes/s.hpp>\n"),
        "detail of another layer": ("src/spacewalk/walk/x.cpp",
                                    "#include <spacewalk/io/detail/scan.hpp>\n"),
        "detail in a public header": ("src/spacewalk/io/x.hpp",
                                      "#include <spacewalk/io/detail/scan.hpp>\n"),
        "OpenGL below render": ("src/spacewalk/haptics/x.cpp", "#include <GL/gl.h>\n"),
        "cli uses app": ("src/cli/x.cpp", "#include <spacewalk/app/v.hpp>\n"),
        "python uses app": ("python/x.cpp", "#include <spacewalk/app/v.hpp>\n"),
        "example uses a detail header": ("examples/x.cpp",
                                         "#include <spacewalk/io/detail/scan.hpp>\n"),
        "umbrella incomplete": ("src/spacewalk/walk/new.hpp", "#include <vector>\n"),
        "platform libm in a geometry layer": ("src/spacewalk/shapes/x.cpp",
                                              "double f(double a) { return std::sin(a); }\n"),
    }
    # What the report must say for each (the broken file, or the umbrella that misses it).
    expect = {what: rel + ":" for what, (rel, _) in broken.items()}
    expect["umbrella incomplete"] = "does not include <spacewalk/walk/new.hpp>"

    def run(extra):
        with tempfile.TemporaryDirectory() as d:
            for rel, text in {**clean, **extra}.items():
                os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
                with open(os.path.join(d, rel), "w") as fh:
                    fh.write(text)
            return check(d)

    failures = []
    if run({}):
        failures.append(f"a tree that keeps the rules is reported: {run({})}")
    for what, (rel, text) in broken.items():
        got = run({rel: text})
        if not any(p.startswith(expect[what]) or expect[what] in p for p in got):
            failures.append(f"{what} ({rel}) is not reported")
    for f in failures:
        print(f"check-layers self-test: {f}")
    if not failures:
        print(f"check-layers self-test: {len(broken)} broken trees reported, the clean one passes")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"check-layers: {len(problems)} line(s) break the layer rules "
              f"(docs/codingstyle.md)", file=sys.stderr)
        return 1
    print(f"check-layers: the includes of {sum(1 for r in sources(root) if layer_of_file(r))} "
          f"files keep the layer rules")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
