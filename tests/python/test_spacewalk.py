"""The Python module against the CLI and against geometry (run by ctest as python_pytest)."""
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import spacewalk as sw

BIN = os.environ.get("SPACEWALK_BIN", "spacewalk")
GUI = os.environ.get("SPACEWALK_GUI", "1") == "1"

TORUS_START = (0, (0.3, 0.3, 0.4))


def cli_text(*args):
    return subprocess.run([BIN, *args], check=True, capture_output=True, text=True).stdout


def cli_json(*args):
    return json.loads(cli_text(*args))


def corner_angle_sum(mesh, v):
    """Sum of the triangle angles at vertex v, from the vertex coordinates alone."""
    V, S = mesh.vertices, mesh.simplices
    total = 0.0
    for tri in S[(S == v).any(axis=1)]:
        others = [V[u] - V[v] for u in tri if u != v]
        c = np.dot(others[0], others[1]) / np.linalg.norm(others[0]) / np.linalg.norm(others[1])
        total += math.acos(max(-1.0, min(1.0, c)))
    return total


# ---- meshes ---------------------------------------------------------------------------------


def test_torus_genus_is_one():
    assert sw.load("torus").info()["genus"] == 1


@pytest.mark.parametrize("spec", ["torus", "icosphere:subdiv=0", "klein-bottle", "plane"])
def test_info_equals_cli(spec):
    assert sw.load(spec).info() == cli_json("info", spec, "--json")


def test_shapes_equal_cli():
    assert sw.shapes() == cli_json("shapes", "--json")


def tetrahedron():
    v = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    f = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return v, f


def test_mesh_from_arrays_topology():
    v, f = tetrahedron()
    info = sw.Mesh(v, f, name="tet").info()
    assert info["euler_characteristic"] == 2
    assert info["genus"] == 0
    assert info["orientable"] and info["manifold"]
    # Gauss–Bonnet: the four corners each miss 2π − 3·60° = π.
    assert info["total_angle_deficit"] == pytest.approx(4 * math.pi, abs=1e-12)


def test_arrays_are_readonly_views():
    v, f = tetrahedron()
    m = sw.Mesh(v, f)
    a, b = m.vertices, m.vertices
    assert a.shape == (4, 3) and a.dtype == np.float64
    assert np.array_equal(a, v)
    assert np.shares_memory(a, b)  # the mesh's own storage, not a copy per access
    assert a.base is m
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 5.0
    s = m.simplices
    assert s.dtype == np.int32 and np.array_equal(s, f)
    assert np.shares_memory(s, m.simplices) and not s.flags.writeable


def test_save_roundtrip_and_force(tmp_path):
    m = sw.load("icosphere:subdiv=1")
    p = tmp_path / "ico.off"
    m.save(p)
    back = sw.load(p)
    assert np.array_equal(back.vertices, m.vertices)
    assert np.array_equal(back.simplices, m.simplices)
    with pytest.raises(FileExistsError):
        m.save(p)
    m.save(str(p), force=True)


def test_bad_inputs_raise(tmp_path):
    v, f = tetrahedron()
    with pytest.raises(ValueError, match="simplices"):
        sw.Mesh(v, f + 1)  # index 4 does not exist
    with pytest.raises(ValueError, match="integers"):
        sw.Mesh(v, f.astype(float))
    bad = v.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match="finite"):
        sw.Mesh(bad, f)
    with pytest.raises(ValueError, match="shape"):
        sw.load("no-such-shape")
    with pytest.raises(ValueError):
        sw.load("torus:res=0x0")
    with pytest.raises(FileNotFoundError):
        sw.load(str(tmp_path / "missing.off"))


def test_parse_error_names_file_and_line(tmp_path):
    p = tmp_path / "broken.off"
    p.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(sw.ParseError) as e:
        sw.load(p)
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(p)
    assert str(e.value).startswith(f"{p}:")
    assert e.value.line > 0 and str(e.value).startswith(f"{p}:{e.value.line}: ")


# ---- traces ---------------------------------------------------------------------------------


def test_trace_equals_cli():
    t = sw.load("torus").trace(start=TORUS_START, angle=30, length=40)
    text = cli_text("trace", "torus", "--start", "0:0.3,0.3,0.4", "--angle", "30", "--length", "40")
    assert t.to_json() + "\n" == text  # the CLI's output, byte for byte
    cli = json.loads(text)
    assert t.stopped == "length" and t.length == pytest.approx(40, abs=1e-9)
    assert t.path.shape == (len(cli["path"]), 3)
    assert np.array_equal(t.path, np.array(cli["path"]))
    assert np.array_equal(t.path_faces, cli["path_faces"])
    assert t.crossings == cli["crossings"]
    assert np.array_equal(t.frame.rotation, np.array(cli["frame"]))
    assert np.shares_memory(t.path, t.path) and not t.path.flags.writeable


def test_trace_by_point_and_direction_equals_cli():
    t = sw.load("klein-bottle").trace(point=(0.5, 0.5, 0.5, 0.5), direction=(1, 0, 1, 0),
                                      length=3, strategy=2)
    cli = cli_json("trace", "klein-bottle", "--start-point", "0.5,0.5,0.5,0.5", "--direction",
                   "1,0,1,0", "--length", "3", "--strategy", "2")
    assert json.loads(t.to_json()) == cli
    assert t.path.shape[1] == 4


def test_geodesic_on_a_plane_is_a_straight_segment():
    t = sw.load("plane").trace(start=(10, (0.2, 0.3, 0.5)), angle=17, length=0.3)
    p = t.path - t.path[0]
    # All points on one line: the second singular value vanishes; the length is the distance.
    sv = np.linalg.svd(p, compute_uv=False)
    assert sv[1] < 1e-12 * sv[0]
    assert np.linalg.norm(p[-1]) == pytest.approx(t.length, abs=1e-12)
    assert t.crossings > 0


def test_trace_bad_arguments():
    m = sw.load("torus")
    with pytest.raises(ValueError, match="start"):
        m.trace(angle=0, length=1)
    with pytest.raises(ValueError, match="not both"):
        m.trace(start=TORUS_START, angle=0, direction=(1, 0, 0), length=1)
    with pytest.raises(ValueError, match="out of range"):
        m.trace(start=(10**8, (1, 1, 1)), angle=0, length=1)
    with pytest.raises(ValueError, match="length"):
        m.trace(start=TORUS_START, angle=0, length=float("nan"))
    with pytest.raises(ValueError, match="mode"):
        m.trace(start=TORUS_START, angle=0, length=1, mode="wobbly")
    with pytest.raises(ValueError, match="angle"):
        m.trace(start=TORUS_START, angle="north", length=1)
    with pytest.raises(ValueError, match="angle is for surfaces"):
        sw.load("s3").trace(start=(0, (1, 1, 1, 1)), angle=0, length=1)
    with pytest.raises(ValueError, match="4 barycentrics"):
        sw.load("s3").trace(start=TORUS_START, direction=(1, 0, 0, 0), length=1)


def test_family_equals_cli():
    fam = sw.load("torus").family(start=TORUS_START, angle=10, length=6, fan=8, frame=True)
    cli = cli_json("family", "torus", "--start", "0:0.3,0.3,0.4", "--angle", "10", "--length", "6",
                   "--fan", "8")
    assert json.loads(fam.to_json())["paths"] == cli["paths"]
    assert len(fam) == 8 and len(fam.paths) == 8
    for arr, tr, c in zip(fam.paths, fam.traces, cli["paths"]):
        assert np.array_equal(arr, np.array(c["path"]))
        assert np.shares_memory(arr, tr.path)
    assert fam.crossings == sum(c["crossings"] for c in cli["paths"])


def test_family_npz_is_what_numpy_load_reads(tmp_path):
    """`family -o F.npz`: numpy.load gives points, index and faces, the CSV's rows exactly."""
    args = ["family", "torus:res=60x30", "--start", "0:1,1,1", "--angle", "10", "--fan", "40",
            "--length", "2"]
    cli_text(*args, "-o", str(tmp_path / "f.npz"))
    cli_text(*args, "-o", str(tmp_path / "f.csv"))
    f = np.load(tmp_path / "f.npz")
    assert sorted(f.files) == ["faces", "index", "points"]
    rows = np.loadtxt(tmp_path / "f.csv", delimiter=",", skiprows=1)
    pts, idx, faces = f["points"], f["index"], f["faces"]
    assert pts.dtype == np.float64 and idx.dtype == np.int64 and faces.dtype == np.int32
    assert pts.shape == (len(rows), 3) and idx.shape == (41,)
    assert np.array_equal(pts, rows[:, 3:])
    assert np.array_equal(faces, rows[:, 2].astype(np.int32))
    assert np.array_equal(np.diff(idx), np.bincount(rows[:, 0].astype(int)))
    paths = np.split(pts, idx[1:-1])
    assert len(paths) == 40 and all(len(p) >= 2 for p in paths)


def test_family_arrays_view_library_memory_without_a_copy(tmp_path):
    m = sw.load("torus:res=60x30")
    kw = dict(start=(0, (1, 1, 1)), angle=10, fan=40, length=2, threads=2)
    a = m.family_arrays(**kw)
    pts = a["points"]
    # One buffer the library owns, kept alive by a capsule: read-only views, no NumPy copy.
    assert type(pts.base).__name__ == "PyCapsule"
    assert all(a[k].base is pts.base for k in ("index", "faces", "lengths", "crossings"))
    assert not pts.flags.writeable and not pts.flags.owndata
    with pytest.raises(ValueError):
        pts[0, 0] = 1.0
    # The same arrays as the CLI's archive, and as Mesh.family's paths.
    cli_text("family", "torus:res=60x30", "--start", "0:1,1,1", "--angle", "10", "--fan", "40",
             "--length", "2", "-o", str(tmp_path / "f.npz"))
    f = np.load(tmp_path / "f.npz")
    for k in ("points", "index", "faces"):
        assert np.array_equal(a[k], f[k])
    fam = m.family(**kw)
    for p, q in zip(np.split(pts, a["index"][1:-1]), fam.paths):
        assert np.array_equal(p, q)
    assert list(a["crossings"]) == [t.crossings for t in fam.traces]
    assert a["stopped"] == [t.stopped for t in fam.traces]
    # The views outlive the dict (and the mesh) that handed them out.
    keep = a["points"]
    del a, m, pts
    import gc
    gc.collect()
    assert np.array_equal(keep, f["points"])


def test_family_arrays_of_a_three_manifold_and_its_budget():
    # A 3-manifold's family through the same object: the arrays hold family()'s paths.
    m = sw.load("s3")
    kw = dict(start=(5, (1, 2, 3, 4)), direction=(1, 0.5, 0.2, 0.1), fan=6, length=0.8)
    a = m.family_arrays(**kw)
    fam = m.family(**kw)
    assert a["points"].shape[1] == 4 and len(a["index"]) == 7
    for p, q in zip(np.split(a["points"], a["index"][1:-1]), fam.paths):
        assert np.array_equal(p, q)
    assert list(a["crossings"]) == [t.crossings for t in fam.traces]
    # The budget and the rules of family(): over it, refused before walking; a setting that
    # does not apply, refused with its name.
    with pytest.raises(sw.BudgetError, match="600 paths"):
        sw.load("torus").family_arrays(start=TORUS_START, angle=0, length=2, fan=600,
                                       max_crossings=5000)
    with pytest.raises(ValueError, match="boundary reflect does not apply here"):
        m.family_arrays(boundary="reflect", **kw)


def test_parallel_family_needs_spacing():
    m = sw.load("torus")
    with pytest.raises(ValueError, match="spacing"):
        m.family(start=TORUS_START, angle=0, length=1, parallel=4)
    with pytest.raises(ValueError, match="exactly one"):
        m.family(start=TORUS_START, angle=0, length=1, parallel=4, fan=3, spacing=0.1)
    fam = m.family(start=TORUS_START, angle=0, length=1, parallel=4, spacing=0.05)
    assert len(fam) == 4


def test_family_releases_the_gil():
    """While one thread traces a family, another Python thread keeps running: its progress
    marks leave no gap as long as half the call (holding the GIL would stop it for all of it)."""
    m = sw.load("torus:res=100x50")
    marks, stop = [], []

    def ticker():
        n = 0
        while not stop:
            n += 1
            if n % 1000 == 0:
                marks.append(time.perf_counter())

    t = threading.Thread(target=ticker)
    t.start()
    begin = time.perf_counter()
    fam = m.family(start=TORUS_START, angle=0, length=4000, fan=256, threads=1, path=False,
                   max_crossings=10**8)
    end = time.perf_counter()
    stop.append(True)
    t.join()
    assert len(fam) == 256 and fam.crossings > 5_000_000
    assert fam.traces[0].path.shape == (0, 3)  # path=False: ends and counters only
    inside = [begin] + [x for x in marks if begin < x < end] + [end]
    assert max(b - a for a, b in zip(inside, inside[1:])) < 0.5 * (end - begin)


# ---- walker ---------------------------------------------------------------------------------


def test_straight_drag_equals_trace():
    m = sw.load("torus")
    w = sw.Walker(m, start=TORUS_START, angle=30)
    screen = w.screen_direction
    for _ in range(50):
        assert w.step(0.1 * screen) == "length"
    t = m.trace(start=TORUS_START, angle=30, length=5)
    assert np.allclose(w.point, t.end["point"], atol=1e-9, rtol=0)
    assert w.position[0] == t.end["face"]
    # Facet mode: P at the frame's origin, its face in the x–y plane.
    f = w.frame
    assert np.allclose(f.origin, w.point, atol=1e-12)
    tri = m.vertices[m.simplices[w.position[0]]]
    assert np.allclose((f.rotation @ (tri - w.point).T)[2], 0, atol=1e-9)


def test_frames_mode_on_a_flat_mesh_is_facet_mode():
    # Vertex frames of a plane are the plane's own frame: the view equals facet mode (§4).
    m = sw.load("plane")
    facet = m.trace(start=(10, (0.2, 0.3, 0.5)), angle=17, length=0.3)
    frames = m.trace(start=(10, (0.2, 0.3, 0.5)), angle=17, length=0.3, mode="frames")
    assert np.array_equal(frames.path, facet.path)
    assert np.allclose(frames.frame.rotation, facet.frame.rotation, atol=1e-12, rtol=0)
    w = sw.Walker(m, start=(10, (0.2, 0.3, 0.5)), angle=17)
    w.mode = "frames"
    assert w.mode == "frames"
    w.step(np.array([0.05, 0.0]))
    r = w.frame.rotation
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-12)
    assert abs(r[2] @ np.array([0.0, 0.0, 1.0])) == pytest.approx(1.0, abs=1e-12)


def test_frames_mode_gaze_follows_the_sphere_normal():
    m = sw.load("sphere")
    t = m.trace(start=(0, (0.3, 0.3, 0.4)), angle=10, length=2.0, mode="frames")
    p = t.end["point"] / np.linalg.norm(t.end["point"])
    assert abs(t.frame.rotation[2] @ p) > 0.999  # the gaze row is (nearly) the normal


def test_walker_state_restore():
    w = sw.Walker(sw.load("torus"), TORUS_START, (1, 0))  # start and layout heading
    s = w.state()
    p0 = w.point.copy()
    w.step((0.5, 0.2))
    assert not np.allclose(w.point, p0)
    w.restore(s)
    assert np.array_equal(w.point, p0)


def loop_around_vertex(mesh, face, vertex_local, turn):
    """Walk once round vertex S[face][vertex_local], steering by its screen position; returns
    the walker's holonomy when it is back in the start face."""
    v = mesh.simplices[face][vertex_local]
    bary = [0.1, 0.1, 0.1]
    bary[vertex_local] = 0.8
    w = sw.Walker(mesh, start=(face, bary), angle=0)
    w.reset_holonomy()
    swept, prev = 0.0, None
    for _ in range(5000):
        u = (w.frame.rotation @ (mesh.vertices[v] - w.point))[:2]
        a = math.atan2(u[1], u[0])
        if prev is not None:
            swept += (a - prev + math.pi) % (2 * math.pi) - math.pi
        prev = a
        if abs(swept) > math.pi and w.position[0] == face:
            return w.holonomy_angle
        assert w.step(0.004 * turn * np.array([-u[1], u[0]]) / np.linalg.norm(u)) == "length"
    raise AssertionError("the loop did not close")


def test_holonomy_around_a_vertex_equals_its_angle_deficit():
    m = sw.load("icosphere:subdiv=0")
    v = m.simplices[0][0]
    deficit = 2 * math.pi - corner_angle_sum(m, v)
    assert deficit == pytest.approx(math.pi / 3, abs=1e-9)  # icosahedron: 2π − 5·60°
    h1 = loop_around_vertex(m, 0, 0, +1)
    h2 = loop_around_vertex(m, 0, 0, -1)
    assert abs(h1) == pytest.approx(deficit, abs=1e-9)
    assert h2 == pytest.approx(-h1, abs=1e-9)


def test_walker_bad_arguments():
    m = sw.load("torus")
    with pytest.raises(ValueError):
        sw.Walker(m, start=TORUS_START, heading=(0, 0))
    w = sw.Walker(m, start=TORUS_START)
    with pytest.raises(ValueError):
        w.step((1, 2, 3))
    with pytest.raises(ValueError):
        w.strategy = 7


# ---- every K, the rules and the budget: the library's, the same as the CLI's -----------------

FIELD = os.path.join(os.path.dirname(__file__), "..", "data", "fields", "two-blobs.nrrd")
FIELD_SPEC = "field:" + os.path.normpath(FIELD)


def cli_run(*args):
    return subprocess.run([BIN, *args], capture_output=True, text=True)


@pytest.mark.parametrize("spec,start,flags,kw", [
    ("torus-knot", (3, 0.25), [], {}),
    ("torus-knot", (3, 0.25), ["--curve-mode", "2d-tangent"], {"curve_mode": "2d-tangent"}),
    ("torus-knot", (3, 0.25), ["--curve-mode", "3d-2d"], {"curve_mode": "3d-2d"}),
    ("torus-knot", (3, 0.25), ["--curve-mode", "screen-2d", "--nd-choice", "3"],
     {"curve_mode": "screen-2d", "nd_choice": 3}),
    ("torus-knot", (3, 0.25), ["--frenet", "--nd-choice", "2"], {"frenet": True, "nd_choice": 2}),
    ("torus-knot", (3, 0.25), ["--mode", "frames", "--frames"], {"mode": "frames", "frames": True}),
    ("s3", (5, (1, 2, 3, 4)), ["--direction", "1,0.5,0.2,0.1", "--frames"],
     {"direction": (1, 0.5, 0.2, 0.1), "frames": True}),
    (FIELD_SPEC, (4902, (1, 1, 1, 1)), ["--direction", "1,0.5,0.2,0"],
     {"direction": (1, 0.5, 0.2, 0)}),
])
def test_trace_of_every_k_equals_cli(spec, start, flags, kw):
    s, b = start
    bary = ",".join(str(x) for x in (b if isinstance(b, tuple) else (b,)))
    length = 2.5 if spec == "torus-knot" else 0.8
    t = sw.load(spec).trace(start=start, length=length, **kw)
    text = cli_text("trace", spec, "--start", f"{s}:{bary}", "--length", str(length), *flags)
    assert t.to_json() + "\n" == text  # byte for byte
    cli = json.loads(text)
    assert cli["mesh"]["source"] == spec
    assert t.simplex_dimension == (1 if spec == "torus-knot" else 3)


@pytest.mark.parametrize("spec,start,direction,extra", [
    ("s3", "5:1,2,3,4", (1, 0.5, 0.2, 0.1), {"fan": 6}),
    ("s3", "5:1,2,3,4", (1, 0.5, 0.2, 0.1), {"parallel": 4, "spacing": 0.05}),
    (FIELD_SPEC, "4902:1,1,1,1", (1, 0.5, 0.2, 0), {"fan": 5, "spread": 90}),
])
def test_family_on_a_3_manifold_equals_cli(spec, start, direction, extra):
    s, b = start.split(":")
    bary = tuple(float(x) for x in b.split(","))
    fam = sw.load(spec).family(start=(int(s), bary), direction=direction, length=0.5, **extra)
    flags = []
    for k, v in extra.items():
        flags += ["--" + k, str(v)]
    cli = cli_json("family", spec, "--start", start, "--direction",
                   ",".join(str(x) for x in direction), "--length", "0.5", *flags)
    mine = json.loads(fam.to_json())
    assert mine["paths"] == cli["paths"] and mine["mesh"] == cli["mesh"]
    assert len(fam) == list(extra.values())[0]


def test_a_curve_has_no_family_in_either_front_end():
    with pytest.raises(ValueError) as e:
        sw.load("torus-knot").family(start=(0, 0.5), length=1, fan=3)
    r = cli_run("family", "torus-knot", "--start", "0:0.5", "--length", "1", "--fan", "3")
    assert r.returncode == 1 and str(e.value) in r.stderr


def test_walker_on_a_curve_and_a_3_manifold_walks_as_trace():
    knot = sw.load("torus-knot")
    w = sw.Walker(knot, start=(3, 0.25), curve_mode="3d-3d")
    assert w.simplex_dimension == 1 and w.curve_mode == "3d-3d"
    for _ in range(25):
        assert w.step((0.1, 0)) == "length"
    t = knot.trace(start=(3, 0.25), length=2.5)
    assert np.allclose(w.point, t.end["point"], atol=1e-12, rtol=0)
    assert np.allclose(w.frame.rotation, t.frame.rotation, atol=1e-9, rtol=0)
    w.frenet = True
    w.nd_choice = 3
    assert w.step((0.3, 0)) == "length" and w.nd_choice == 3
    s3 = sw.load("s3")
    v = sw.Walker(s3, start=(5, (1, 2, 3, 4)), direction=(1, 0.5, 0.2, 0.1))
    assert v.simplex_dimension == 3
    screen = v.frame.rotation @ v.direction
    assert abs(screen[2]) < 1e-12 and screen[1] > 0.99  # heading screen up
    for _ in range(8):
        v.step((0.0, 0.1, 0.0))
    t = s3.trace(start=(5, (1, 2, 3, 4)), direction=(1, 0.5, 0.2, 0.1), length=0.8)
    assert np.allclose(v.point, t.end["point"], atol=1e-9, rtol=0)
    field = sw.load(FIELD_SPEC)  # a field volume: a 3-manifold with boundary in R^4
    f = sw.Walker(field, start=(4902, (1, 1, 1, 1)), direction=(1, 0.5, 0.2, 0))
    stops = [f.step((0.0, 0.1)) for _ in range(4)]
    t = field.trace(start=(4902, (1, 1, 1, 1)), direction=(1, 0.5, 0.2, 0), length=0.4)
    assert stops[-1] == t.stopped
    assert np.allclose(f.point, t.end["point"], atol=1e-9, rtol=0)
    assert f.position[0] == t.end["face"]


def test_the_direction_rule_is_the_clis():
    m = sw.load("torus")
    with pytest.raises(ValueError, match="out of the plane") as e:
        m.trace(start=(0, (1, 1, 1)), direction=(1, 0, 0), length=1)
    r = cli_run("trace", "torus", "--start", "0:1,1,1", "--direction", "1,0,0", "--length", "1")
    assert r.returncode == 1
    assert str(e.value).replace("angle DEG", "--angle DEG") in r.stderr.replace("--direction",
                                                                                "direction")
    c = sw.load("clifford-torus:res=24x24")
    with pytest.warns(UserWarning, match="out of the plane"):
        c.trace(point=(0.7071, 0, 0.7071, 0), direction=(0, 1, 0, 0.5), length=1)


def test_settings_that_do_not_apply_are_refused():
    with pytest.raises(ValueError, match="frenet does not apply here"):
        sw.load("torus").trace(start=TORUS_START, angle=0, length=1, frenet=True)
    with pytest.raises(ValueError, match="boundary reflect does not apply here"):
        sw.load("s3").trace(start=(0, (1, 1, 1, 1)), direction=(1, 0, 0, 0), length=1,
                            boundary="reflect")
    with pytest.raises(ValueError, match="curve_mode: 'sideways' is not"):
        sw.load("torus-knot").trace(start=(0, 0.5), length=1, curve_mode="sideways")


def test_over_the_budget_is_one_line_before_walking():
    m = sw.load("torus")
    with pytest.raises(sw.BudgetError) as e:
        m.trace(start=(0, (1, 1, 1)), angle=10, length=1e12)
    assert isinstance(e.value, ValueError) and e.value.max_crossings == 1_000_000
    assert e.value.estimate > 1e12
    r = cli_run("trace", "torus", "--start", "0:1,1,1", "--angle", "10", "--length", "1e12")
    assert r.returncode == 1
    assert r.stderr == "spacewalk: error: " + str(e.value).replace("max_crossings",
                                                                    "--max-crossings") + "\n"
    w = sw.Walker(m, start=TORUS_START)
    before = w.position
    with pytest.raises(sw.BudgetError, match="this step of length 1e\\+09"):
        w.step((1e9, 0))
    assert w.position[0] == before[0] and np.array_equal(w.position[1], before[1])
    with pytest.raises(sw.BudgetError, match="600 paths"):
        m.family(start=TORUS_START, angle=0, length=2, fan=600, max_crossings=5000)
    w.max_crossings = 10**10 // 10
    assert w.max_crossings == 10**9


LIMITED = """
import resource, spacewalk as sw
resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))   # 1 GiB of address space
m = sw.load("torus")
for call in (lambda: m.trace(start=(0, (1, 1, 1)), angle=10, length=1e12),
             lambda: sw.Walker(m, start=(0, (1, 1, 1)), heading=(1, 0)).step((1e9, 0))):
    try:
        call()
        raise SystemExit("not refused")
    except sw.BudgetError as e:
        print(e)
"""


def test_budget_refusals_need_no_memory():
    r = subprocess.run([sys.executable, "-c", LIMITED], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("over the crossing budget") == 2


INTERRUPTED = """
import os, signal, threading, spacewalk as sw
m = sw.load("torus")
threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    m.family(start=(0, (1, 1, 1)), angle=10, length=2e7, fan=1, path=False,
             max_crossings=2_000_000_000)
    print("finished")
except KeyboardInterrupt:
    print("interrupted")
"""


def test_a_long_walk_stops_on_ctrl_c():
    r = subprocess.run([sys.executable, "-c", INTERRUPTED], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.stdout.strip() == "interrupted", (r.stdout, r.stderr)


def test_the_cli_stops_on_sigint_and_writes_nothing(tmp_path):
    out = tmp_path / "long.csv"
    p = subprocess.Popen([BIN, "family", "torus", "--start", "0:1,1,1", "--angle", "10",
                          "--length", "2e7", "--fan", "1", "--max-crossings", "2000000000",
                          "-o", str(out)], stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)  # loaded and walking: the walk needs minutes
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130 and err == "spacewalk: interrupted\n", (p.returncode, err)
    assert not out.exists() and not list(tmp_path.iterdir())  # no file, no temporary left


def test_a_directory_is_no_mesh_and_hides_no_shape(tmp_path, monkeypatch):
    (tmp_path / "torus").mkdir()
    (tmp_path / "folder").mkdir()
    monkeypatch.chdir(tmp_path)
    assert sw.load("torus").simplex_dimension == 2
    with pytest.raises(IsADirectoryError):
        sw.load(tmp_path / "folder")


# ---- render ---------------------------------------------------------------------------------


@pytest.mark.skipif(not GUI, reason="built without the renderer")
def test_render_array():
    m = sw.load("torus")
    img = sw.render(m, size=(96, 64))
    assert img.shape == (64, 96, 4) and img.dtype == np.uint8
    white = (img[..., :3] == 255).all(axis=2)
    assert 0.05 < 1 - white.mean() < 0.95  # the torus covers part of the picture
    t = m.trace(start=TORUS_START, angle=30, length=40)
    with_path = sw.render(m, paths=t, size=(96, 64))
    assert (with_path != img).any()
    at_end = sw.render(m, frame=t.frame, face=t.end["face"], size=(96, 64))
    assert at_end.shape == (64, 96, 4) and (at_end != img).any()
    with pytest.raises(ValueError, match="size"):
        sw.render(m, size=(8,))
    with pytest.raises(ValueError, match="frame"):
        sw.render(m, frame="identity", size=(8, 8))
    with pytest.raises(ValueError, match="unknown option"):
        sw.render(m, size=(8, 8), wirefram=True)
    with pytest.raises(ValueError, match="R\\^4"):
        sw.render(m, paths=np.zeros((2, 4)), size=(8, 8))


def max_level_difference(a, b):
    assert a.shape == b.shape
    return int(np.abs(a.astype(int) - b.astype(int)).max())


@pytest.mark.skipif(not GUI, reason="built without the renderer")
@pytest.mark.parametrize(
    "spec, cli_flags, options",
    [
        ("torus", [], {}),
        ("klein-bottle", [], {}),
        ("spun-trefoil", [], {}),
        ("klein-bottle", ["--no-depth-color"], {"depth_color": False}),
        (
            "torus",
            ["--turn", "x:-30,y:35", "--background", "black", "--wireframe"],
            {"turn": "x:-30,y:35", "background": "black", "wireframe": True},
        ),
        (
            "projective-plane",
            ["--alpha", "45", "--colormap", "viridis", "--fov", "30"],
            {"alpha": 45, "colormap": "viridis", "fov": 30.0},
        ),
    ],
)
def test_render_equals_cli(tmp_path, spec, cli_flags, options):
    """render(mesh) is the picture of `spacewalk render MESH`: same defaults, same options."""
    out = tmp_path / "cli.png"
    cli_text("render", spec, "-q", "--size", "320x240", *cli_flags, "-o", str(out))
    img = sw.render(sw.load(spec), size=(320, 240), **options)
    assert max_level_difference(img, sw.read_png(out)) <= 2


@pytest.mark.skipif(not GUI, reason="built without the renderer")
def test_render_shows_the_fourth_dimension_by_default():
    """In R^4 the first picture is coloured by depth w (blue near, red far); in R^3 it is not."""

    def blue_and_red(img):
        r, b = img[..., 0].astype(int), img[..., 2].astype(int)
        return int(((b - r) > 80).sum()), int(((r - b) > 80).sum())

    klein = sw.load("klein-bottle")
    blue, red = blue_and_red(sw.render(klein, size=(160, 120), color_bar=False))
    assert blue > 200 and red > 200
    assert blue_and_red(sw.render(klein, size=(160, 120), depth_color=False)) == (0, 0)
    assert blue_and_red(sw.render(sw.load("torus"), size=(160, 120))) == (0, 0)


@pytest.mark.skipif(not GUI, reason="built without the renderer")
def test_render_options_are_checked_as_the_cli_checks_them():
    m = sw.load("torus")
    with pytest.raises(ValueError, match="fov: 200 is outside 1..170"):
        sw.render(m, size=(8, 8), fov=200)
    with pytest.raises(ValueError, match="did you mean colormap"):
        sw.render(m, size=(8, 8), colourmap="viridis")
    with pytest.raises(ValueError, match="background"):
        sw.render(m, size=(8, 8), background="mauve")
    with pytest.raises(ValueError, match="tubes: expected True or False"):
        sw.render(m, size=(8, 8), tubes="yes")
    with pytest.raises(ValueError, match="alpha applies to the built-in projective-plane"):
        sw.render(m, size=(8, 8), alpha=30)
    with pytest.raises(ValueError, match="R\\^3"):
        sw.render(m, size=(8, 8), rotate4="xw:30")
    with pytest.raises(ValueError, match="face 5000000"):
        sw.render(m, size=(8, 8), face=5_000_000)
    fail = subprocess.run([BIN, "render", "torus", "--fov", "200", "-o", "x.png"],
                          capture_output=True, text=True)
    assert fail.returncode != 0 and "--fov: 200 is outside 1..170" in fail.stderr
