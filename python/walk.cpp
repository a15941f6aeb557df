// Mesh.trace / Mesh.family / Trace / Family / Walker: straightest geodesics on surfaces.
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/walker.hpp>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

namespace sw::py_bind {

namespace {

using TracePtr = std::shared_ptr<walk::TraceResult>;
using FamilyPtr = std::shared_ptr<walk::FamilyResult>;

// ---- arguments shared by trace, family and Walker (the CLI's --start / --direction rules) ----

walk::SurfacePoint resolve_point(const walk::WalkMesh& wm, const py::object& start,
                                 const py::object& point) {
  walk::SurfacePoint at;
  if (!start.is_none() && !point.is_none())
    throw py::value_error("give either start=(face, barycentrics) or point=, not both");
  if (!start.is_none()) {
    if (!py::isinstance<py::sequence>(start) || py::len(start) != 2)
      throw py::value_error("start: expected (face, (b0, b1, b2))");
    const auto seq = start.cast<py::sequence>();
    const long long f = arg_as<long long>(seq[0], "start", "an integer face first");
    if (f < 0 || f >= wm.num_faces())
      throw py::value_error(
          fmt::format("start: triangle {} out of range 0..{}", f, wm.num_faces() - 1));
    const Vec b = to_vec(seq[1], "start barycentrics");
    if (b.size() != 3)
      throw py::value_error(
          fmt::format("start: a triangle needs 3 barycentrics, got {}", b.size()));
    if ((b.array() < 0).any()) throw py::value_error("start: barycentrics must be >= 0");
    at.face = Index(f);
    at.bary = walk::normalized_bary(Vec3(b[0], b[1], b[2]));
  } else if (!point.is_none()) {
    const Vec x = to_vec(point, "point");
    if (x.size() != wm.dimension())
      throw py::value_error(fmt::format("point has {} coordinates, the mesh lives in R^{}",
                                        x.size(), wm.dimension()));
    at = walk::surface_point(walk::locate(wm.mesh(), x));
  } else {
    throw py::value_error("give a start: start=(face, (b0, b1, b2)) or point=(x1, ..., xN)");
  }
  if (wm.degenerate(at.face))
    throw py::value_error(fmt::format("start: triangle {} is degenerate (zero area)", at.face));
  return at;
}

// Unit direction in the layout of at.face from an ambient direction= or an angle= in degrees.
Vec2 resolve_direction(const walk::WalkMesh& wm, const walk::SurfacePoint& at,
                       const py::object& direction, const py::object& angle, bool required) {
  if (!direction.is_none() && !angle.is_none())
    throw py::value_error("give either direction= or angle=, not both");
  if (!direction.is_none()) {
    const Vec v = to_vec(direction, "direction");
    if (v.size() != wm.dimension())
      throw py::value_error(fmt::format("direction has {} components, the mesh lives in R^{}",
                                        v.size(), wm.dimension()));
    if (v.norm() == 0) throw py::value_error("direction must be a finite nonzero vector");
    Vec2 d = wm.project(at.face, v);
    if (d.norm() <= 1e-12 * v.norm())
      throw py::value_error(fmt::format(
          "direction is perpendicular to start triangle {}: no component in its plane", at.face));
    return d.normalized();
  }
  if (!angle.is_none()) {
    const double deg = arg_as<double>(angle, "angle", "a number of degrees");
    if (!std::isfinite(deg)) throw py::value_error("angle must be finite");
    return walk::WalkMesh::direction_at_angle(deg * std::numbers::pi / 180.0);
  }
  if (required) throw py::value_error("give a direction: direction=(v1, ..., vN) or angle=DEGREES");
  return Vec2(1, 0);
}

walk::FrameMode parse_mode(const std::string& s) {
  if (s == "facet") return walk::FrameMode::kFacet;
  if (s == "smooth") return walk::FrameMode::kSmooth;
  if (s == "frames") return walk::FrameMode::kFrames;
  throw py::value_error(fmt::format("mode: '{}' is not 'facet', 'smooth' or 'frames'", s));
}
const char* mode_name(walk::FrameMode m) {
  return m == walk::FrameMode::kSmooth   ? "smooth"
         : m == walk::FrameMode::kFrames ? "frames"
                                         : "facet";
}
walk::NdStrategy parse_strategy(int s) {
  if (s < 1 || s > 3) throw py::value_error(fmt::format("strategy: {} is not 1, 2 or 3", s));
  return static_cast<walk::NdStrategy>(s);
}
walk::BoundaryPolicy parse_boundary(const std::string& s) {
  if (s == "stop") return walk::BoundaryPolicy::kStop;
  if (s == "reflect") return walk::BoundaryPolicy::kReflect;
  throw py::value_error(fmt::format("boundary: '{}' is not 'stop' or 'reflect'", s));
}
const char* boundary_name(walk::BoundaryPolicy b) {
  return b == walk::BoundaryPolicy::kReflect ? "reflect" : "stop";
}
walk::Control parse_control(const std::string& s) {
  if (s == "walk") return walk::Control::kWalk;
  if (s == "push") return walk::Control::kPush;
  throw py::value_error(fmt::format("control: '{}' is not 'walk' or 'push'", s));
}
walk::NonManifoldPolicy parse_non_manifold(const std::string& s) {
  if (s == "least-bend") return walk::NonManifoldPolicy::kLeastBend;
  if (s == "stop") return walk::NonManifoldPolicy::kStop;
  throw py::value_error(fmt::format("non_manifold: '{}' is not 'least-bend' or 'stop'", s));
}

walk::TraceOptions trace_options(double length, const std::string& mode, int strategy,
                                 const std::string& boundary, bool frames, bool frame) {
  if (!std::isfinite(length) || length < 0)
    throw py::value_error("length must be finite and >= 0 on a surface");
  walk::TraceOptions o;
  o.length = length;
  o.mode = parse_mode(mode);
  o.strategy = parse_strategy(strategy);
  o.walk.boundary = parse_boundary(boundary);
  o.record_frames = frames;
  o.compute_frame = frame || frames;
  return o;
}

py::dict point_dict(const walk::SimplexPoint& p, const Vec& point, const Vec& direction) {
  py::dict d;
  d["face"] = p.simplex;
  d["barycentric"] = vec_array(p.bary);
  d["point"] = vec_array(point);
  d["direction"] = vec_array(direction);
  return d;
}

// ---- Mesh.trace / Mesh.family --------------------------------------------------------------

TracePtr trace(Mesh& m, const py::object& start, const py::object& point,
               const py::object& direction, const py::object& angle, double length,
               const std::string& mode, int strategy, const std::string& boundary, bool frames) {
  const walk::WalkMesh& wm = m.walk_mesh();
  const walk::SurfacePoint at = resolve_point(wm, start, point);
  const Vec2 dir = resolve_direction(wm, at, direction, angle, true);
  // The view frame is always tracked, as in the CLI's JSON (the result's .frame).
  const walk::TraceOptions opt = trace_options(length, mode, strategy, boundary, frames, true);
  const walk::TangentField* tf = m.tangents_for(opt.mode);
  const walk::VertexFrames* vf = m.frames_for(opt.mode);
  py::gil_scoped_release nogil;
  return std::make_shared<walk::TraceResult>(walk::trace_geodesic(wm, at, dir, opt, tf, vf));
}

// The fan / parallel / threads arguments of family() and family_arrays().
walk::FamilyOptions family_options(std::optional<int> fan, std::optional<int> parallel,
                                   double spread, std::optional<double> spacing, int threads) {
  walk::FamilyOptions fo;
  if (fan.has_value() == parallel.has_value())
    throw py::value_error("family: give exactly one of fan=COUNT or parallel=COUNT");
  if (fan) {
    if (*fan < 1 || *fan > 1000000) throw py::value_error("fan: COUNT must be in 1..1000000");
    if (!std::isfinite(spread)) throw py::value_error("spread must be finite");
    fo.kind = walk::FamilyOptions::Kind::kFan;
    fo.count = *fan;
    fo.spread_deg = spread;
  } else {
    if (*parallel < 1 || *parallel > 1000000)
      throw py::value_error("parallel: COUNT must be in 1..1000000");
    if (!spacing || !(*spacing > 0) || !std::isfinite(*spacing))
      throw py::value_error("parallel= needs spacing= D > 0");
    fo.kind = walk::FamilyOptions::Kind::kParallel;
    fo.count = *parallel;
    fo.spacing = *spacing;
  }
  if (threads < 0 || threads > 1024) throw py::value_error("threads must be in 0..1024");
  fo.threads = threads;
  return fo;
}

FamilyPtr family(Mesh& m, const py::object& start, const py::object& point,
                 const py::object& direction, const py::object& angle, double length,
                 std::optional<int> fan, std::optional<int> parallel, double spread,
                 std::optional<double> spacing, int threads, const std::string& mode, int strategy,
                 const std::string& boundary, bool frame, bool frames, bool path) {
  walk::FamilyOptions fo = family_options(fan, parallel, spread, spacing, threads);
  const walk::WalkMesh& wm = m.walk_mesh();
  const walk::SurfacePoint at = resolve_point(wm, start, point);
  const Vec2 dir = resolve_direction(wm, at, direction, angle, true);
  fo.trace = trace_options(length, mode, strategy, boundary, frames, frame);
  fo.trace.record_path = path;
  const walk::TangentField* tf = m.tangents_for(fo.trace.mode);
  const walk::VertexFrames* vf = m.frames_for(fo.trace.mode);
  // The tracing runs on worker threads without the GIL: other Python threads keep running.
  py::gil_scoped_release nogil;
  return std::make_shared<walk::FamilyResult>(walk::trace_family(wm, at, dir, fo, tf, vf));
}

// A read-only 1-D NumPy view of n values at `data`, kept alive by `owner`.
template <typename T>
py::array readonly_vector(const T* data, py::ssize_t n, py::handle owner) {
  py::array_t<T> a({n}, {py::ssize_t(sizeof(T))}, const_cast<T*>(data), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// Mesh.family_arrays: the paths in bulk (walk::trace_family_paths), handed to NumPy without a
// copy: every array views the one WalkPaths, which a capsule frees with the last of them.
py::dict family_arrays(Mesh& m, const py::object& start, const py::object& point,
                       const py::object& direction, const py::object& angle, double length,
                       std::optional<int> fan, std::optional<int> parallel, double spread,
                       std::optional<double> spacing, int threads, const std::string& boundary) {
  walk::FamilyOptions fo = family_options(fan, parallel, spread, spacing, threads);
  const walk::WalkMesh& wm = m.walk_mesh();
  const walk::SurfacePoint at = resolve_point(wm, start, point);
  const Vec2 dir = resolve_direction(wm, at, direction, angle, true);
  fo.trace = trace_options(length, "facet", 1, boundary, false, false);
  auto paths = std::make_unique<walk::WalkPaths>();
  walk::FamilyResult fr;
  {
    py::gil_scoped_release nogil;
    fr = walk::trace_family_paths(wm, at, dir, fo, *paths);
  }
  const walk::WalkPaths* p = paths.get();
  const py::capsule owner(paths.release(),
                          [](void* q) { delete static_cast<walk::WalkPaths*>(q); });
  const PathArrays& a = p->arrays;
  const auto points = py::ssize_t(a.num_points()), paths_n = py::ssize_t(p->size());
  py::dict d;
  d["points"] = readonly_view(a.points.data(), points, a.dimension, owner);
  d["index"] = readonly_vector(a.offsets.data(), py::ssize_t(a.offsets.size()), owner);
  d["faces"] = readonly_vector(a.faces.data(), points, owner);
  d["lengths"] = readonly_vector(p->lengths.data(), paths_n, owner);
  d["crossings"] = readonly_vector(p->crossings.data(), paths_n, owner);
  py::list stopped;
  for (walk::StopReason r : p->stopped) stopped.append(walk::to_string(r));
  d["stopped"] = stopped;
  d["seconds"] = fr.seconds;
  d["cpu_seconds"] = fr.cpu_seconds;
  d["threads"] = fr.threads;
  return d;
}

std::string family_json(const walk::FamilyResult& fr) {
  return walk::family_to_json(fr).dump(2);
}

// ---- Walker ----------------------------------------------------------------------------------

// The library walker and the mesh it walks (kept alive with it).
struct PyWalker {
  MeshPtr mesh;
  std::optional<walk::Walker> w;
};

void set_option(PyWalker& pw, const std::function<void(walk::WalkerOptions&)>& change) {
  walk::WalkerOptions o = pw.w->options();
  change(o);
  pw.w->set_options(o);
}

py::object stats_dict(const walk::WalkStats& s) {
  py::dict d;
  d["walked"] = s.walked;
  d["crossings"] = s.crossings;
  d["vertex_hits"] = s.vertex_hits;
  d["reflections"] = s.reflections;
  d["non_manifold_crossings"] = s.non_manifold_crossings;
  d["stopped"] = walk::to_string(s.stopped);
  return d;
}

}  // namespace

void bind_walk(py::module_& m) {
  py::class_<walk::TraceResult, TracePtr>(m, "Trace", R"doc(
One straightest geodesic (the keys of `spacewalk trace --format json`). Arrays are read-only
views of the result's own storage: .path (n, N), .path_faces (n-1,).)doc")
      .def_property_readonly(
          "path",
          [](py::object self) {
            const auto& r = self.cast<const walk::TraceResult&>();
            return readonly_view(r.path.points.data(), py::ssize_t(r.path.size()), r.dimension,
                                 self);
          },
          "(n, N) float64 view: start, every crossing / vertex / reflection point, end")
      .def_property_readonly(
          "path_faces",
          [](py::object self) {
            const auto& r = self.cast<const walk::TraceResult&>();
            auto a = readonly_view(r.path.simplices.data(), py::ssize_t(r.path.simplices.size()), 1,
                                   self);
            return a.attr("reshape")(-1);
          },
          "(n-1,) int32 view: face of segment k (path[k] → path[k+1])")
      .def_property_readonly("dimension", [](const walk::TraceResult& r) { return r.dimension; })
      .def_property_readonly("start",
                             [](const walk::TraceResult& r) {
                               return point_dict(r.start, r.start_point, r.start_direction);
                             })
      .def_property_readonly(
          "end",
          [](const walk::TraceResult& r) {
            return point_dict(r.end, r.end_point, r.end_direction);
          },
          "{'face', 'barycentric', 'point', 'direction'} where the walk ended")
      .def_readonly("length", &walk::TraceResult::length, "arc length walked")
      .def_readonly("requested_length", &walk::TraceResult::requested_length)
      .def_readonly("crossings", &walk::TraceResult::crossings,
                    "edges crossed (a vertex fan counts each of its edges)")
      .def_readonly("vertex_hits", &walk::TraceResult::vertex_hits)
      .def_readonly("reflections", &walk::TraceResult::reflections)
      .def_readonly("non_manifold_crossings", &walk::TraceResult::non_manifold_crossings)
      .def_property_readonly(
          "stopped", [](const walk::TraceResult& r) { return walk::to_string(r.stopped); },
          "'length', 'boundary', 'non-manifold' or 'degenerate'")
      .def_readonly("holonomy_angle", &walk::TraceResult::holonomy_angle,
                    "radians, or None unless the walk ends in its start face (for a closed "
                    "loop: the enclosed angle deficit, mod 2π)")
      .def_property_readonly(
          "frame",
          [](const walk::TraceResult& r) -> py::object {
            return r.has_frame ? frame_object(r.frame) : py::none();
          },
          "the final view Frame (None when not tracked)")
      .def_property_readonly(
          "frames",
          [](const walk::TraceResult& r) -> py::object {
            if (r.frames.empty()) return py::none();
            const py::ssize_t n = r.dimension;
            py::array_t<double> a({py::ssize_t(r.frames.size()), n, n});
            auto v = a.mutable_unchecked<3>();
            for (size_t k = 0; k < r.frames.size(); ++k)
              for (py::ssize_t i = 0; i < n; ++i)
                for (py::ssize_t j = 0; j < n; ++j) v(k, i, j) = r.frames[k](i, j);
            return a;
          },
          "(crossings, N, N) rotations after every crossing (trace(frames=True)), else None")
      .def(
          "to_json",
          [](const walk::TraceResult& r) {
            py::gil_scoped_release nogil;
            return walk::trace_to_json(r).dump(2);
          },
          "The JSON text `spacewalk trace --format json` writes for the same walk.")
      .def("__repr__", [](const walk::TraceResult& r) {
        return fmt::format("<spacewalk.Trace length {:.6g}, {} points, stopped: {}>", r.length,
                           r.path.size(), walk::to_string(r.stopped));
      });

  py::class_<walk::FamilyResult, FamilyPtr>(m, "Family", R"doc(
A family of geodesics (Mesh.family): .traces (Trace objects), .paths (their (n_i, N) path
views, no per-point Python objects), .crossings, .seconds, .cpu_seconds, .threads.)doc")
      .def_property_readonly("traces",
                             [](const FamilyPtr& f) {
                               py::list l;
                               for (auto& p : f->paths) l.append(TracePtr(f, &p));
                               return l;
                             })
      .def_property_readonly(
          "paths",
          [](const FamilyPtr& f) {
            py::list l;
            for (auto& p : f->paths) {
              py::object t = py::cast(TracePtr(f, &p));
              l.append(
                  readonly_view(p.path.points.data(), py::ssize_t(p.path.size()), p.dimension, t));
            }
            return l;
          })
      .def("__len__", [](const walk::FamilyResult& f) { return f.paths.size(); })
      .def_readonly("crossings", &walk::FamilyResult::crossings, "total over all paths")
      .def_readonly("seconds", &walk::FamilyResult::seconds,
                    "wall-clock time of the tracing itself")
      .def_readonly("cpu_seconds", &walk::FamilyResult::cpu_seconds,
                    "CPU time of the tracing summed over the worker threads")
      .def_readonly("threads", &walk::FamilyResult::threads)
      .def(
          "to_json",
          [](const walk::FamilyResult& f) {
            py::gil_scoped_release nogil;
            return family_json(f);
          },
          "The JSON text `spacewalk family --format json` writes: {paths: [...], stats: {...}}.");

  auto mesh = py::reinterpret_borrow<py::class_<Mesh, MeshPtr>>(m.attr("Mesh"));
  mesh.def("trace", &trace, py::kw_only(), py::arg("start") = py::none(),
           py::arg("point") = py::none(), py::arg("direction") = py::none(),
           py::arg("angle") = py::none(), py::arg("length") = 1.0, py::arg("mode") = "facet",
           py::arg("strategy") = 1, py::arg("boundary") = "stop", py::arg("frames") = false,
           R"doc(
Trace one straightest geodesic on a surface (`spacewalk trace`).

start=(face, (b0, b1, b2)) (barycentrics, renormalised) or point=(x1..xN) (the nearest mesh
point); direction=(v1..vN) (ambient, projected onto the start triangle) or angle=DEG (from the
triangle's first edge towards its third vertex); length: arc length. mode 'facet' | 'smooth' | 'frames' (§3, §4),
strategy 1 | 2 | 3 (N-D frame alternative, paper §3), boundary 'stop' | 'reflect',
frames=True records the view frame after every crossing. Raises ValueError on bad
arguments.)doc");
  mesh.def("family", &family, py::kw_only(), py::arg("start") = py::none(),
           py::arg("point") = py::none(), py::arg("direction") = py::none(),
           py::arg("angle") = py::none(), py::arg("length") = 1.0, py::arg("fan") = py::none(),
           py::arg("parallel") = py::none(), py::arg("spread") = 360.0,
           py::arg("spacing") = py::none(), py::arg("threads") = 0, py::arg("mode") = "facet",
           py::arg("strategy") = 1, py::arg("boundary") = "stop", py::arg("frame") = false,
           py::arg("frames") = false, py::arg("path") = true, R"doc(
Trace a family of geodesics from one start (`spacewalk family`; paper Figures 8–10), in
parallel on `threads` threads (0 = all cores) with the GIL released.

fan=COUNT: directions spread·(k/(COUNT−1) − ½) around the start direction (spread=360:
evenly all round); parallel=COUNT with spacing=D: starts at geodesic distance
(k − (COUNT−1)/2)·D along the perpendicular. Start and direction as in trace().
frame=True also tracks each path's final view frame (slower per crossing, as the CLI's JSON
output). Returns a Family.)doc");
  mesh.def("family_arrays", &family_arrays, py::kw_only(), py::arg("start") = py::none(),
           py::arg("point") = py::none(), py::arg("direction") = py::none(),
           py::arg("angle") = py::none(), py::arg("length") = 1.0, py::arg("fan") = py::none(),
           py::arg("parallel") = py::none(), py::arg("spread") = 360.0,
           py::arg("spacing") = py::none(), py::arg("threads") = 0, py::arg("boundary") = "stop",
           R"doc(
The paths of family() (the same arguments, without view frames) as flat NumPy arrays, traced
in bulk and handed over without a copy: the dict numpy.load gives for `spacewalk family ...
-o F.npz` — 'points' (M, N) float64, 'index' (P+1,) int64 (path k is
points[index[k]:index[k+1]]), 'faces' (M,) int32 (the face of the segment starting at each
point; a path's last point: the face it ends in) — plus 'lengths' (P,), 'crossings' (P,),
'stopped' (P strings), 'seconds', 'cpu_seconds', 'threads'. The arrays are read-only views of
one buffer the library owns, freed with the last array that views it.)doc");

  py::class_<walk::Walker::State>(m, "WalkerState",
                                  "An undo point of a Walker (Walker.state() / restore()).")
      .def_property_readonly("face", [](const walk::Walker::State& s) { return s.walk.at.face; })
      .def_property_readonly("barycentric",
                             [](const walk::Walker::State& s) { return vec_array(s.walk.at.bary); })
      .def_property_readonly("frame", [](const walk::Walker::State& s) { return s.frame; });

  py::class_<PyWalker>(m, "Walker", R"doc(
The interactive surface walker the viewer drives (paper §3–§5): an interest point P, a
heading, and the view frame that keeps P's face maximally projected (in the x–y plane,
P at the origin). step(dx) walks |dx| of arc length in screen direction dx.

Walker(mesh, start=(face, bary), heading=(hx, hy)) — or point=(x1..xN) instead of start, and
direction=(v1..vN) (ambient) or angle=DEG instead of the layout heading — and the settings
mode='facet', strategy=1, boundary='stop', non_manifold='least-bend', control='walk'.)doc")
      .def(
          py::init([](const MeshPtr& mesh, const py::object& start, const py::object& heading,
                      const py::object& point, const py::object& direction, const py::object& angle,
                      const std::string& mode, int strategy, const std::string& boundary,
                      const std::string& non_manifold, const std::string& control) {
            const walk::WalkMesh& wm = mesh->walk_mesh();
            const walk::SurfacePoint at = resolve_point(wm, start, point);
            Vec2 h;
            if (!heading.is_none()) {
              if (!direction.is_none() || !angle.is_none())
                throw py::value_error("give one of heading=, direction= or angle=");
              const Vec v = to_vec(heading, "heading");
              if (v.size() != 2 || v.norm() == 0)
                throw py::value_error("heading: a nonzero 2-vector in the start face's layout");
              h = Vec2(v[0], v[1]).normalized();
            } else {
              h = resolve_direction(wm, at, direction, angle, false);
            }
            walk::WalkerOptions o;
            o.mode = parse_mode(mode);
            o.strategy = parse_strategy(strategy);
            o.boundary = parse_boundary(boundary);
            o.non_manifold = parse_non_manifold(non_manifold);
            o.control = parse_control(control);
            auto pw = std::make_unique<PyWalker>();
            pw->mesh = mesh;
            pw->w.emplace(wm, at, h, o, mesh->tangents_for(o.mode), mesh->frames_for(o.mode));
            return pw;
          }),
          py::arg("mesh"), py::arg("start") = py::none(), py::arg("heading") = py::none(),
          py::kw_only(), py::arg("point") = py::none(), py::arg("direction") = py::none(),
          py::arg("angle") = py::none(), py::arg("mode") = "facet", py::arg("strategy") = 1,
          py::arg("boundary") = "stop", py::arg("non_manifold") = "least-bend",
          py::arg("control") = "walk")
      .def(
          "step",
          [](PyWalker& pw, const py::object& dx) {
            const Vec d = to_vec(dx, "dx");
            if (d.size() != 2) throw py::value_error("dx: a screen displacement (dx, dy)");
            return walk::to_string(pw.w->step(Vec2(d[0], d[1])));
          },
          py::arg("dx"),
          "Walk by the screen displacement dx = (dx, dy) (arc length |dx|); returns why it "
          "stopped: 'length' (walked all of it), 'boundary', 'non-manifold', 'degenerate'.")
      .def(
          "set_direction",
          [](PyWalker& pw, const py::object& d) {
            const Vec v = to_vec(d, "screen_dir");
            if (v.size() != 2 || v.norm() == 0)
              throw py::value_error("screen_dir: a nonzero screen direction (x, y)");
            pw.w->set_direction(Vec2(v[0], v[1]));
          },
          py::arg("screen_dir"), "Turn the heading to a screen direction.")
      .def_property_readonly(
          "frame", [](const PyWalker& pw) { return pw.w->frame(); },
          "the view Frame: P's face in the x–y plane, P at the origin")
      .def_property_readonly(
          "position",
          [](const PyWalker& pw) {
            return py::make_tuple(pw.w->position().face, vec_array(pw.w->position().bary));
          },
          "(face, barycentrics) of P")
      .def_property_readonly(
          "point", [](const PyWalker& pw) { return vec_array(pw.w->point()); }, "P in R^N")
      .def_property_readonly(
          "direction", [](const PyWalker& pw) { return vec_array(pw.w->direction()); },
          "the heading as an ambient unit vector")
      .def_property_readonly(
          "screen_direction",
          [](const PyWalker& pw) {
            const Vec2 d = pw.w->screen_direction();
            return vec_array(Vec(d));
          },
          "the heading on screen (x, y of the view frame), unit")
      .def_property_readonly("stats", [](const PyWalker& pw) { return stats_dict(pw.w->stats()); })
      .def_property_readonly(
          "holonomy_angle",
          [](const PyWalker& pw) -> py::object {
            const double a = pw.w->holonomy_angle();
            return std::isnan(a) ? py::object(py::none()) : py::object(py::float_(a));
          },
          "radians the transported reference turned since reset_holonomy(), or None unless "
          "P is back in that face")
      .def("reset_holonomy", [](PyWalker& pw) { pw.w->reset_holonomy(); })
      .def(
          "state", [](const PyWalker& pw) { return pw.w->state(); }, "an undo point")
      .def(
          "restore", [](PyWalker& pw, const walk::Walker::State& s) { pw.w->restore(s); },
          py::arg("state"))
      .def_property(
          "mode", [](const PyWalker& pw) { return mode_name(pw.w->options().mode); },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_mode(s);
            // Smooth and frames modes need their fields, built on first use (the mesh keeps them).
            if (const walk::TangentField* tf = pw.mesh->tangents_for(v)) pw.w->set_tangents(tf);
            if (const walk::VertexFrames* vf = pw.mesh->frames_for(v)) pw.w->set_vertex_frames(vf);
            set_option(pw, [&](walk::WalkerOptions& o) { o.mode = v; });
          })
      .def_property(
          "strategy", [](const PyWalker& pw) { return int(pw.w->options().strategy); },
          [](PyWalker& pw, int s) {
            const auto v = parse_strategy(s);
            set_option(pw, [&](walk::WalkerOptions& o) { o.strategy = v; });
          })
      .def_property(
          "boundary", [](const PyWalker& pw) { return boundary_name(pw.w->options().boundary); },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_boundary(s);
            set_option(pw, [&](walk::WalkerOptions& o) { o.boundary = v; });
          })
      .def_property(
          "control",
          [](const PyWalker& pw) {
            return pw.w->options().control == walk::Control::kPush ? "push" : "walk";
          },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_control(s);
            set_option(pw, [&](walk::WalkerOptions& o) { o.control = v; });
          });
}

}  // namespace sw::py_bind
