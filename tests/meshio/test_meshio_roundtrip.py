"""Round trips of spacewalk's mesh formats against meshio (Debian's python3-meshio).

meshio -> spacewalk: a tetrahedral cube made here, the octopus (MEDIT) and gmsh's spherical
shell, written by meshio as VTK (4.2 and 5.1, ASCII and binary), VTU (ASCII, base64, zlib),
gmsh MSH (2.2 and 4.1, ASCII and binary), TetGen and MEDIT, are read by `spacewalk` with the
same vertices and tetrahedra, the same Euler characteristic and boundary as from MEDIT, and a
`trace` walks on each.

spacewalk -> meshio: `spacewalk convert` to STL (binary, ASCII), VTK (ASCII, binary), OFF,
OBJ, PLY and MEDIT is read by meshio with the same vertices and cells as spacewalk's lossless
.swc of the same mesh (float32 for binary STL; all N coordinates through the
spacewalk:coordinates point data of a mesh in R^4).
"""
import json
import os
import pathlib
import subprocess
import warnings

import meshio
import numpy as np
import pytest

BIN = os.environ.get("SPACEWALK_BIN", "spacewalk")
DATA = pathlib.Path(__file__).resolve().parent.parent / "data" / "formats"
OCTOPUS = DATA.parent / "libigl-tutorial-data" / "octopus-low.mesh"


def run(*args):
    r = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, f"spacewalk {' '.join(map(str, args))}: {r.stderr}"
    return r


def info(path):
    return json.loads(run("info", "--json", path).stdout)


def read_swc(path):
    """spacewalk's .swc: N K, V S, coordinates, 0-based simplices."""
    tokens = []
    for line in pathlib.Path(path).read_text().splitlines():
        tokens += line.split("#", 1)[0].split()
    assert tokens[:2] == ["SPACEWALK-COMPLEX", "1"]
    n, k, v, s = (int(t) for t in tokens[2:6])
    at = 6
    pts = np.array(tokens[at : at + n * v], dtype=float).reshape(v, n)
    at += n * v
    cells = np.array(tokens[at : at + (k + 1) * s], dtype=int).reshape(s, k + 1)
    return pts, cells


def kuhn_cube(n=3):
    """The unit cube cut into n^3 small cubes of 6 Kuhn tetrahedra each (a 3-ball)."""
    g = np.linspace(0, 1, n + 1)
    pts = np.array([(x, y, z) for z in g for y in g for x in g])
    idx = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    perms = [(0, 1, 2), (1, 2, 0), (2, 0, 1), (0, 2, 1), (2, 1, 0), (1, 0, 2)]
    tets = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                for p, perm in enumerate(perms):
                    c = [i, j, k]
                    t = [idx(*c)]
                    for axis in perm:
                        c[axis] += 1
                        t.append(idx(*c))
                    if p >= 3:
                        t[2], t[3] = t[3], t[2]
                    tets.append(t)
    return meshio.Mesh(pts, [("tetra", np.array(tets))])


def tetra_only(mesh):
    tets = np.concatenate([c.data for c in mesh.cells if c.type == "tetra"])
    return meshio.Mesh(mesh.points, [("tetra", tets)])


SOURCES = {
    "cube": lambda: kuhn_cube(),
    "octopus": lambda: tetra_only(meshio.read(OCTOPUS)),
    "shell": lambda: tetra_only(meshio.read(DATA / "shell.msh")),
}

# (name, suffix, writer): every format meshio writes and spacewalk reads.
MESHIO_WRITERS = [
    ("vtk51-binary", ".vtk", lambda p, m: meshio.vtk.write(p, m, binary=True)),
    ("vtk51-ascii", ".vtk", lambda p, m: meshio.vtk.write(p, m, binary=False)),
    ("vtk42-binary", ".vtk", lambda p, m: meshio.vtk.write(p, m, fmt_version="4.2", binary=True)),
    ("vtk42-ascii", ".vtk", lambda p, m: meshio.vtk.write(p, m, fmt_version="4.2", binary=False)),
    ("vtu-zlib", ".vtu", lambda p, m: meshio.vtu.write(p, m, binary=True, compression="zlib")),
    ("vtu-base64", ".vtu", lambda p, m: meshio.vtu.write(p, m, binary=True, compression=None)),
    ("vtu-ascii", ".vtu", lambda p, m: meshio.vtu.write(p, m, binary=False)),
    ("msh41-binary", ".msh", lambda p, m: meshio.gmsh.write(p, m, "4.1", binary=True)),
    ("msh41-ascii", ".msh", lambda p, m: meshio.gmsh.write(p, m, "4.1", binary=False)),
    ("msh22-binary", ".msh", lambda p, m: meshio.gmsh.write(p, m, "2.2", binary=True)),
    ("msh22-ascii", ".msh", lambda p, m: meshio.gmsh.write(p, m, "2.2", binary=False)),
    ("tetgen", ".node", lambda p, m: meshio.tetgen.write(p, m)),
]

TOPOLOGY = ["vertices", "simplices", "euler_characteristic", "boundary_facets",
            "boundary_components", "components", "manifold", "orientable"]


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    """Each source written by meshio as MEDIT, the reference, with spacewalk's topology."""
    out = {}
    d = tmp_path_factory.mktemp("sources")
    for name, make in SOURCES.items():
        mesh = make()
        ref = d / f"{name}.mesh"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            meshio.medit.write(ref, mesh)
        out[name] = (mesh, ref, info(ref))
    return out


def test_reference_topology(sources):
    # The mathematics, not earlier output: a cube and the octopus are 3-balls (chi = 1, one
    # boundary sphere); the shell is S^2 x I (chi = 2, two boundary spheres).
    expect = {"cube": (1, 1), "octopus": (1, 1), "shell": (2, 2)}
    for name, (mesh, _, t) in sources.items():
        assert (t["euler_characteristic"], t["boundary_components"]) == expect[name], name
        assert t["simplex_dimension"] == 3 and t["manifold"], name
        assert t["simplices"] == len(mesh.cells[0].data), name


@pytest.mark.parametrize("writer", MESHIO_WRITERS, ids=[w[0] for w in MESHIO_WRITERS])
@pytest.mark.parametrize("source", list(SOURCES))
def test_meshio_written_files_read_with_the_same_topology(sources, tmp_path, source, writer):
    mesh, _, ref = sources[source]
    name, suffix, write = writer
    path = tmp_path / f"{source}-{name}{suffix}"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        write(path, mesh)
    got = info(path)
    for key in TOPOLOGY:
        assert got[key] == ref[key], f"{key}: {got[key]} != {ref[key]}"
    # Same vertices (in order, exactly) and the same tetrahedra.
    swc = tmp_path / "back.swc"
    run("convert", path, swc, "-q")
    pts, cells = read_swc(swc)
    if name == "vtu-ascii":  # meshio writes 12 significant digits there
        np.testing.assert_allclose(pts, mesh.points, rtol=1e-11, atol=1e-12)
    else:
        np.testing.assert_array_equal(pts, mesh.points)
    np.testing.assert_array_equal(cells, mesh.cells[0].data)
    # A walk crosses tetrahedra: start in tetrahedron 0, head along its first edge.
    e = mesh.points[mesh.cells[0].data[0][1]] - mesh.points[mesh.cells[0].data[0][0]]
    out = tmp_path / "walk.json"
    run("trace", path, "--start", "0:0.25,0.25,0.25,0.25", "--direction",
        ",".join(f"{x:.17g}" for x in e), "--length", "0.3", "-o", out)
    walk = json.loads(out.read_text())
    assert walk["crossings"] >= 1, walk.get("stop_reason")
    assert walk["length"] > 0


def convert_and_read(src, tmp_path, suffix, fmt=None):
    out = tmp_path / f"out{suffix}"
    args = ["convert", src, out, "-q"] + (["--format", fmt] if fmt else [])
    run(*args)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return meshio.read(out, file_format={".node": "tetgen"}.get(suffix))


SW_OUTPUTS_SURFACE = [(".stl", "stl-binary"), (".stl", "stl-ascii"), (".vtk", "vtk"),
                      (".vtk", "vtk-binary"), (".off", None), (".obj", None), (".ply", None),
                      (".ply", "ply-ascii"), (".mesh", None)]
SW_OUTPUTS_SOLID = [(".vtk", "vtk"), (".vtk", "vtk-binary"), (".mesh", None)]
MESHIO_TYPE = {2: "triangle", 3: "tetra", 1: "line"}


@pytest.mark.parametrize("target", SW_OUTPUTS_SURFACE, ids=[t[1] or t[0][1:] for t in SW_OUTPUTS_SURFACE])
@pytest.mark.parametrize("source", ["torus", "sphere", "octopus-boundary"])
def test_spacewalk_surfaces_read_by_meshio(tmp_path, source, target):
    src = source
    if source == "octopus-boundary":
        # The octopus's 898 boundary triangles: MEDIT without its tetrahedra.
        m = meshio.read(OCTOPUS)
        tris = np.concatenate([c.data for c in m.cells if c.type == "triangle"])
        src = tmp_path / "boundary.mesh"
        meshio.medit.write(src, meshio.Mesh(m.points, [("triangle", tris)]))
    ref = tmp_path / "ref.swc"
    run("convert", src, ref, "-q")
    pts, cells = read_swc(ref)
    suffix, fmt = target
    got = convert_and_read(src, tmp_path, suffix, fmt)
    got_cells = np.concatenate([c.data for c in got.cells if c.type == "triangle"])
    if suffix == ".stl":
        # meshio merges equal corners and renumbers them: compare the corners of each facet.
        expect = pts[cells]
        if fmt == "stl-binary":
            expect = expect.astype(np.float32).astype(float)
        np.testing.assert_array_equal(got.points[got_cells], expect)
        return
    np.testing.assert_array_equal(got.points, pts)
    np.testing.assert_array_equal(got_cells, cells)


@pytest.mark.parametrize("target", SW_OUTPUTS_SOLID, ids=[t[1] or t[0][1:] for t in SW_OUTPUTS_SOLID])
@pytest.mark.parametrize("source", ["octopus", "shell22-bin", "cube-tetgen"])
def test_spacewalk_solids_read_by_meshio(tmp_path, source, target):
    src = {"octopus": OCTOPUS, "shell22-bin": DATA / "shell22-bin.msh",
           "cube-tetgen": DATA / "cube-tetgen.ele"}[source]
    ref = tmp_path / "ref.swc"
    run("convert", src, ref, "-q")
    pts, cells = read_swc(ref)
    got = convert_and_read(src, tmp_path, *target)
    np.testing.assert_array_equal(got.points, pts)
    np.testing.assert_array_equal(np.concatenate([c.data for c in got.cells]), cells)
    assert {c.type for c in got.cells} == {"tetra"}


@pytest.mark.parametrize("fmt", ["vtk", "vtk-binary"])
@pytest.mark.parametrize("src", ["clifford-torus", "16-cell", "flat-3-torus", "figure8-curve"])
def test_spacewalk_nd_mesh_keeps_all_coordinates_for_meshio(tmp_path, src, fmt):
    ref = tmp_path / "ref.swc"
    run("convert", src, ref, "-q")
    pts, cells = read_swc(ref)
    n = pts.shape[1]
    assert n != 3
    got = convert_and_read(src, tmp_path, ".vtk", fmt)
    padded = np.zeros((len(pts), 3))
    padded[:, : min(n, 3)] = pts[:, :3]
    np.testing.assert_array_equal(got.points, padded)
    np.testing.assert_array_equal(got.point_data["spacewalk:coordinates"], pts)
    np.testing.assert_array_equal(np.concatenate([c.data for c in got.cells]), cells)
    # ... and spacewalk reads the R^4 mesh back from it.
    back = tmp_path / "back.swc"
    run("convert", tmp_path / "out.vtk", back, "-q")
    pts2, cells2 = read_swc(back)
    np.testing.assert_array_equal(pts2, pts)
    np.testing.assert_array_equal(cells2, cells)


def parse_vtk_polydata(path):
    """The POINTS, LINES and CELL_DATA field arrays of an ASCII legacy POLYDATA file (meshio
    reads no POLYDATA; ParaView does)."""
    tok = path.read_text().split("\n", 3)[3].split()
    assert tok[:2] == ["DATASET", "POLYDATA"]
    out, at = {}, 2
    while at < len(tok):
        kw = tok[at]
        if kw == "POINTS":
            n = int(tok[at + 1])
            out["points"] = np.array(tok[at + 3 : at + 3 + 3 * n], float).reshape(n, 3)
            at += 3 + 3 * n
        elif kw == "LINES":
            n, size = int(tok[at + 1]), int(tok[at + 2])
            raw = np.array(tok[at + 3 : at + 3 + size], int).reshape(n, 3)
            assert (raw[:, 0] == 2).all()
            out["lines"] = raw[:, 1:]
            at += 3 + size
        elif kw in ("CELL_DATA", "POINT_DATA"):
            at += 2
        elif kw == "FIELD":
            arrays, at = int(tok[at + 2]), at + 3
            for _ in range(arrays):
                name, comps, tuples = tok[at], int(tok[at + 1]), int(tok[at + 2])
                out[name] = np.array(tok[at + 4 : at + 4 + comps * tuples], float)
                at += 4 + comps * tuples
        else:
            raise AssertionError(f"unexpected {kw}")
    return out


def test_trace_path_as_vtk_polyline_with_cell_data(tmp_path):
    walk_args = ["trace", "torus", "--start", "0:0.3,0.3,0.4", "--angle", "30", "--length", "5"]
    out = tmp_path / "path.vtk"
    run(*walk_args, "-o", out)
    js = tmp_path / "path.json"
    run(*walk_args, "-o", js)
    walk = json.loads(js.read_text())
    got = parse_vtk_polydata(out)
    lines = got["lines"]
    # One segment per simplex the path runs through, chained point to point.
    assert len(lines) == walk["crossings"] + 1
    np.testing.assert_array_equal(lines[1:, 0], lines[:-1, 1])
    np.testing.assert_array_equal(got["crossing"], np.arange(len(lines)))
    np.testing.assert_array_equal(got["path"], np.zeros(len(lines)))
    assert got["face"][0] == walk["start"]["face"] and got["face"][-1] == walk["end"]["face"]
    np.testing.assert_allclose(got["points"][lines[-1, 1]], walk["end"]["point"], atol=1e-12)
    np.testing.assert_allclose(got["points"][0], walk["start"]["point"], atol=1e-12)
    # spacewalk reads it back as a curve of the same points.
    back = tmp_path / "back.swc"
    run("convert", out, back, "-q")
    pts, cells = read_swc(back)
    np.testing.assert_array_equal(pts, got["points"])
    np.testing.assert_array_equal(cells, lines)


def test_convert_never_overwrites_without_force(tmp_path):
    out = tmp_path / "keep.stl"
    out.write_text("mine")
    for fmt in ("stl-binary", "stl-ascii"):
        r = subprocess.run([BIN, "convert", "torus", out, "--format", fmt], capture_output=True,
                           text=True)
        assert r.returncode != 0 and "exists" in r.stderr, r.stderr
        assert out.read_text() == "mine"
    run("convert", "torus", out, "-f", "-q")
    assert out.stat().st_size == 84 + 50 * 11520  # the default torus: 120 x 48 x 2 triangles
    # A mesh STL cannot hold is refused in one line, before the file is touched.
    r = subprocess.run([BIN, "convert", "16-cell", tmp_path / "x.stl"], capture_output=True,
                       text=True)
    assert r.returncode != 0 and r.stderr.count("\n") == 1 and "STL holds triangles" in r.stderr
    assert not (tmp_path / "x.stl").exists()
