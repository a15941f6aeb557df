// Mesh.trace / Mesh.family / Trace / Family / Walker: walks of curves, surfaces and
// 3-manifolds. Every rule, the crossing budget and the walking are the library's
// (walk::Walkable); this file turns keywords into its requests and its results into Python.
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <optional>

namespace sw::py_bind {

namespace {

using TracePtr = std::shared_ptr<walk::TraceResult>;
using FamilyPtr = std::shared_ptr<walk::FamilyResult>;

// ---- keywords into requests -----------------------------------------------------------------

/// start=(simplex, barycentrics) (a curve also (segment, t)) or point=(x1, ..., xN).
walk::StartRequest start_request(const py::object& start, const py::object& point) {
  walk::StartRequest r;
  if (!start.is_none()) {
    if (!py::isinstance<py::sequence>(start) || py::isinstance<py::str>(start) ||
        py::len(start) != 2)
      throw py::value_error("start: expected (simplex, barycentrics) (a curve: (segment, t))");
    const auto seq = start.cast<py::sequence>();
    r.simplex = Index(arg_as<long long>(seq[0], "start", "an integer simplex number first"));
    const py::object b = seq[1];
    if (py::isinstance<py::float_>(b) || py::isinstance<py::int_>(b)) {
      r.barycentric = {b.cast<double>()};
    } else {
      const Vec v = to_vec(b, "start barycentrics");
      r.barycentric.assign(v.data(), v.data() + v.size());
    }
  }
  if (!point.is_none()) {
    const Vec x = to_vec(point, "point");
    r.point.assign(x.data(), x.data() + x.size());
  }
  return r;
}

walk::DirectionRequest direction_request(const py::object& direction, const py::object& angle) {
  walk::DirectionRequest d;
  if (!direction.is_none()) {
    const Vec v = to_vec(direction, "direction");
    d.direction.assign(v.data(), v.data() + v.size());
  }
  if (!angle.is_none()) d.angle_deg = arg_as<double>(angle, "angle", "a number of degrees");
  return d;
}

/// A word of table t, or None for "not given".
template <class E, size_t M>
std::optional<E> word_or_none(const NameTable<E, M>& t, const py::object& o, const char* what) {
  if (o.is_none()) return std::nullopt;
  return parse_word(t, arg_as<std::string>(o, what, "a string"), what);
}

/// The settings keywords shared by trace, family and Walker (None: not given).
struct SettingsArgs {
  py::object mode, strategy, boundary, non_manifold, curve_mode, frenet, nd_choice;

  walk::WalkSettings settings() const {
    walk::WalkSettings s;
    s.mode = word_or_none(walk::kModeNames, mode, "mode");
    if (!strategy.is_none()) {
      const int v = arg_as<int>(strategy, "strategy", "1, 2 or 3");
      if (v < 1 || v > 3) throw py::value_error(fmt::format("strategy: {} is not 1, 2 or 3", v));
      s.strategy = static_cast<walk::NdStrategy>(v);
    }
    s.boundary = word_or_none(walk::kBoundaryNames, boundary, "boundary");
    s.non_manifold = word_or_none(walk::kNonManifoldNames, non_manifold, "non_manifold");
    s.curve_mode = word_or_none(walk::kCurveModeNames, curve_mode, "curve_mode");
    if (!frenet.is_none()) s.frenet = arg_as<bool>(frenet, "frenet", "a bool");
    if (!nd_choice.is_none()) s.nd_choice = arg_as<int>(nd_choice, "nd_choice", "1, 2 or 3");
    return s;
  }
};

#define SW_SETTINGS_ARGS                                                  \
  py::arg("mode") = py::none(), py::arg("strategy") = py::none(),         \
  py::arg("boundary") = py::none(), py::arg("non_manifold") = py::none(), \
  py::arg("curve_mode") = py::none(), py::arg("frenet") = py::none(),     \
  py::arg("nd_choice") = py::none()

/// The library's warnings as Python warnings (UserWarning), with the GIL held.
void warn_all(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
}

/// Ctrl-C for a walk without the GIL: the library looks at the Cancel every
/// walk::kCancelEvery crossings, and on this (the calling) thread the look takes the GIL and
/// asks the interpreter for pending signals; a KeyboardInterrupt then ends the walk.
struct PythonCancel {
  walk::Cancel cancel{[] {
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  }};
};

/// Run `walk` without the GIL; a cancelled walk raises the interpreter's pending exception
/// (KeyboardInterrupt).
template <class F>
auto without_gil(const walk::Cancel& cancel, F&& walk) {
  try {
    py::gil_scoped_release nogil;
    return walk();
  } catch (const walk::Cancelled&) {
    if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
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

TracePtr trace(const Mesh& m, const py::object& start, const py::object& point,
               const py::object& direction, const py::object& angle, double length,
               const SettingsArgs& s, bool frames, long long max_crossings) {
  walk::TraceRequest t;
  t.start = start_request(start, point);
  t.direction = direction_request(direction, angle);
  t.length = length;
  t.settings = s.settings();
  t.frame = true;  // the result's .frame, as in the CLI's JSON
  t.frames = frames;
  t.max_crossings = max_crossings;
  PythonCancel pc;
  t.cancel = &pc.cancel;
  std::vector<std::string> warnings;
  auto r = without_gil(pc.cancel, [&] {
    return std::make_shared<walk::TraceResult>(m.walkable->trace(t, &warnings));
  });
  warn_all(warnings);
  return r;
}

/// The request of family() and family_arrays().
walk::FamilyRequest family_request(const py::object& start, const py::object& point,
                                   const py::object& direction, const py::object& angle,
                                   double length, std::optional<int> fan,
                                   std::optional<int> parallel, double spread,
                                   std::optional<double> spacing, int threads,
                                   const SettingsArgs& s, long long max_crossings) {
  if (fan.has_value() == parallel.has_value())
    throw py::value_error("family: give exactly one of fan=COUNT or parallel=COUNT");
  walk::FamilyRequest f;
  f.trace.start = start_request(start, point);
  f.trace.direction = direction_request(direction, angle);
  f.trace.length = length;
  f.trace.settings = s.settings();
  f.trace.max_crossings = max_crossings;
  f.kind = fan ? walk::FamilyOptions::Kind::kFan : walk::FamilyOptions::Kind::kParallel;
  f.count = fan ? *fan : *parallel;
  f.spread_deg = spread;
  f.spacing = spacing.value_or(0.0);
  f.threads = threads;
  return f;
}

FamilyPtr family(const Mesh& m, const py::object& start, const py::object& point,
                 const py::object& direction, const py::object& angle, double length,
                 std::optional<int> fan, std::optional<int> parallel, double spread,
                 std::optional<double> spacing, int threads, const SettingsArgs& s, bool frame,
                 bool frames, bool path, long long max_crossings) {
  walk::FamilyRequest f = family_request(start, point, direction, angle, length, fan, parallel,
                                         spread, spacing, threads, s, max_crossings);
  f.trace.frame = frame;
  f.trace.frames = frames;
  f.trace.path = path;
  PythonCancel pc;
  f.trace.cancel = &pc.cancel;
  std::vector<std::string> warnings;
  // The tracing runs on worker threads without the GIL: other Python threads keep running.
  auto r = without_gil(pc.cancel, [&] {
    return std::make_shared<walk::FamilyResult>(m.walkable->family(f, &warnings));
  });
  warn_all(warnings);
  return r;
}

// A read-only 1-D NumPy view of n values at `data`, kept alive by `owner`.
template <typename T>
py::array readonly_vector(const T* data, py::ssize_t n, py::handle owner) {
  py::array_t<T> a({n}, {py::ssize_t(sizeof(T))}, const_cast<T*>(data), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// Mesh.family_arrays: the paths alone (Walkable::family_paths), handed to NumPy without a
// copy: every array views the one WalkPaths, which a capsule frees with the last of them.
py::dict family_arrays(const Mesh& m, const py::object& start, const py::object& point,
                       const py::object& direction, const py::object& angle, double length,
                       std::optional<int> fan, std::optional<int> parallel, double spread,
                       std::optional<double> spacing, int threads, const SettingsArgs& s,
                       long long max_crossings) {
  walk::FamilyRequest f = family_request(start, point, direction, angle, length, fan, parallel,
                                         spread, spacing, threads, s, max_crossings);
  PythonCancel pc;
  f.trace.cancel = &pc.cancel;
  std::vector<std::string> warnings;
  auto paths = std::make_unique<walk::WalkPaths>();
  const walk::FamilyResult fr =
      without_gil(pc.cancel, [&] { return m.walkable->family_paths(f, *paths, &warnings); });
  warn_all(warnings);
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

std::unique_ptr<PyWalker> make_walker(const MeshPtr& mesh, const py::object& start,
                                      const py::object& heading, const py::object& point,
                                      const py::object& direction, const py::object& angle,
                                      const SettingsArgs& s, const std::string& control,
                                      long long max_crossings) {
  const walk::Walkable& w = *mesh->walkable;
  walk::StartRequest sr = start_request(start, point);
  if (!sr.given()) {  // the centre of the first simplex
    const walk::Origin c = w.default_origin();
    sr.simplex = c.at.simplex;
    sr.barycentric.assign(c.at.bary.data(), c.at.bary.data() + c.at.bary.size());
  }
  walk::Origin o = w.origin(sr, direction_request(direction, angle), false);
  if (!heading.is_none()) {
    if (!direction.is_none() || !angle.is_none())
      throw py::value_error("give one of heading=, direction= or angle=");
    if (w.simplex_dimension() != 2)
      throw py::value_error(
          "heading: a direction in the start triangle's layout (surfaces); a "
          "curve has one direction, a 3-manifold takes direction=");
    const Vec v = to_vec(heading, "heading");
    if (v.size() != 2 || v.norm() == 0)
      throw py::value_error("heading: a nonzero 2-vector in the start face's layout");
    o.layout = Vec2(v[0], v[1]).normalized();
  }
  warn_all(o.warnings);
  walk::WalkerOptions opt = w.walker_options(s.settings());
  opt.control = parse_word(walk::kControlNames, control, "control");
  walk::check_budget_value(max_crossings, "max_crossings");
  opt.max_crossings = max_crossings;
  auto pw = std::make_unique<PyWalker>();
  pw->mesh = mesh;
  pw->w.emplace(w.walker(o, opt));
  return pw;
}

}  // namespace

void bind_walk(py::module_& m) {
  py::class_<walk::TraceResult, TracePtr>(m, "Trace", R"doc(
One walk (the keys of `spacewalk trace --format json`) on a curve, surface or 3-manifold.
Arrays are read-only views of the result's own storage: .path (n, N), .path_faces (n-1,).)doc")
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
          "(n-1,) int32 view: simplex of segment k (path[k] → path[k+1])")
      .def_property_readonly("dimension", [](const walk::TraceResult& r) { return r.dimension; })
      .def_property_readonly(
          "simplex_dimension", [](const walk::TraceResult& r) { return r.simplex_dimension; },
          "K: 1 curve, 2 surface, 3 3-manifold")
      .def_property_readonly("start",
                             [](const walk::TraceResult& r) {
                               return point_dict(r.start, r.start_point, r.start_direction);
                             })
      .def_property_readonly(
          "end",
          [](const walk::TraceResult& r) {
            return point_dict(r.end, r.end_point, r.end_direction);
          },
          "{'face', 'barycentric', 'point', 'direction'} where the walk ended (face: the "
          "simplex)")
      .def_readonly("length", &walk::TraceResult::length,
                    "arc length walked (signed on a curve: negative = backwards)")
      .def_readonly("requested_length", &walk::TraceResult::requested_length)
      .def_readonly("crossings", &walk::TraceResult::crossings,
                    "facets crossed (surfaces: edges, a vertex fan counting each; curves: "
                    "vertices; 3-manifolds: triangles)")
      .def_readonly("vertex_hits", &walk::TraceResult::vertex_hits)
      .def_readonly("edge_hits", &walk::TraceResult::edge_hits, "3-manifolds")
      .def_readonly("reflections", &walk::TraceResult::reflections)
      .def_readonly("non_manifold_crossings", &walk::TraceResult::non_manifold_crossings)
      .def_readonly("turning_angle", &walk::TraceResult::turning_angle, "curves")
      .def_property_readonly(
          "stopped", [](const walk::TraceResult& r) { return walk::to_string(r.stopped); },
          "'length', 'end' (curves), 'boundary', 'non-manifold' or 'degenerate'")
      .def_readonly("holonomy_angle", &walk::TraceResult::holonomy_angle,
                    "radians, or None unless a surface walk ends in its start face (for a closed "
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
A family of walks (Mesh.family): .traces (Trace objects), .paths (their (n_i, N) path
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
            return walk::family_to_json(f).dump(2);
          },
          "The JSON text `spacewalk family --format json` writes: {mesh, paths: [...], "
          "stats: {...}}.");

  auto mesh = py::reinterpret_borrow<py::class_<Mesh, MeshPtr>>(m.attr("Mesh"));
  mesh.def(
      "trace",
      [](const Mesh& me, const py::object& start, const py::object& point,
         const py::object& direction, const py::object& angle, double length,
         const py::object& mode, const py::object& strategy, const py::object& boundary,
         const py::object& non_manifold, const py::object& curve_mode, const py::object& frenet,
         const py::object& nd_choice, bool frames, long long max_crossings) {
        return trace(me, start, point, direction, angle, length,
                     {mode, strategy, boundary, non_manifold, curve_mode, frenet, nd_choice},
                     frames, max_crossings);
      },
      py::kw_only(), py::arg("start") = py::none(), py::arg("point") = py::none(),
      py::arg("direction") = py::none(), py::arg("angle") = py::none(), py::arg("length") = 1.0,
      SW_SETTINGS_ARGS, py::arg("frames") = false,
      py::arg("max_crossings") = walk::kDefaultMaxCrossings,
      R"doc(
Walk one straightest geodesic (`spacewalk trace`) on a curve, surface or 3-manifold.

start=(simplex, barycentrics) — a triangle and 3, a tetrahedron and 4, a segment and its
parameter t (or 2) — renormalised; or point=(x1..xN) (the nearest point of a curve or
surface, the tetrahedron containing it). direction=(v1..vN): surfaces project it onto the
start triangle (a warning beyond 5°, refused beyond 45° out of its plane), 3-manifolds onto
the start tetrahedron, curves take it as the projection plane's up; or angle=DEG (surfaces:
from the triangle's first edge towards its third vertex). length: arc length (negative walks
a curve backwards). Settings (None: the default for the mesh): mode 'facet' | 'smooth' |
'frames' (§3, §4; curves: facet or frames), strategy 1 | 2 | 3 (surfaces, §3), boundary
'stop' | 'reflect' and non_manifold 'least-bend' | 'stop' (surfaces), curve_mode
'2d-tangent' | '3d-2d' | '3d-3d' (default) | 'screen-2d', frenet, nd_choice 1 | 2 | 3
(curves, §2); a setting that does not apply to the mesh raises ValueError. frames=True
records the view frame after every crossing. max_crossings: the crossing budget — a walk
estimated to cross more raises BudgetError before walking. Ctrl-C stops a long walk
(KeyboardInterrupt). Raises ValueError on bad arguments.)doc");
  mesh.def(
      "family",
      [](const Mesh& me, const py::object& start, const py::object& point,
         const py::object& direction, const py::object& angle, double length,
         std::optional<int> fan, std::optional<int> parallel, double spread,
         std::optional<double> spacing, int threads, const py::object& mode,
         const py::object& strategy, const py::object& boundary, const py::object& non_manifold,
         bool frame, bool frames, bool path, long long max_crossings) {
        return family(me, start, point, direction, angle, length, fan, parallel, spread, spacing,
                      threads,
                      {mode, strategy, boundary, non_manifold, py::none(), py::none(), py::none()},
                      frame, frames, path, max_crossings);
      },
      py::kw_only(), py::arg("start") = py::none(), py::arg("point") = py::none(),
      py::arg("direction") = py::none(), py::arg("angle") = py::none(), py::arg("length") = 1.0,
      py::arg("fan") = py::none(), py::arg("parallel") = py::none(), py::arg("spread") = 360.0,
      py::arg("spacing") = py::none(), py::arg("threads") = 0, py::arg("mode") = py::none(),
      py::arg("strategy") = py::none(), py::arg("boundary") = py::none(),
      py::arg("non_manifold") = py::none(), py::arg("frame") = false, py::arg("frames") = false,
      py::arg("path") = true, py::arg("max_crossings") = walk::kDefaultMaxCrossings, R"doc(
Trace a family of geodesics from one start (`spacewalk family`; paper Figures 8–10) on a
surface or a 3-manifold, in parallel on `threads` threads (0 = all cores) with the GIL
released.

fan=COUNT: directions turned from the start direction towards the start frame's y axis
(surfaces: in the tangent plane), spread·(k/(COUNT−1) − ½) (spread=360: evenly all round);
parallel=COUNT with spacing=D: starts at geodesic distance (k − (COUNT−1)/2)·D along that
axis, each heading the parallel-transported start direction. Start, direction and settings
as in trace(). frame=True also tracks each path's final view frame (slower per crossing, as
the CLI's JSON output). max_crossings is the budget of the whole family (BudgetError
before walking). Returns a Family.)doc");
  mesh.def(
      "family_arrays",
      [](const Mesh& me, const py::object& start, const py::object& point,
         const py::object& direction, const py::object& angle, double length,
         std::optional<int> fan, std::optional<int> parallel, double spread,
         std::optional<double> spacing, int threads, const py::object& mode,
         const py::object& strategy, const py::object& boundary, const py::object& non_manifold,
         long long max_crossings) {
        return family_arrays(
            me, start, point, direction, angle, length, fan, parallel, spread, spacing, threads,
            {mode, strategy, boundary, non_manifold, py::none(), py::none(), py::none()},
            max_crossings);
      },
      py::kw_only(), py::arg("start") = py::none(), py::arg("point") = py::none(),
      py::arg("direction") = py::none(), py::arg("angle") = py::none(), py::arg("length") = 1.0,
      py::arg("fan") = py::none(), py::arg("parallel") = py::none(), py::arg("spread") = 360.0,
      py::arg("spacing") = py::none(), py::arg("threads") = 0, py::arg("mode") = py::none(),
      py::arg("strategy") = py::none(), py::arg("boundary") = py::none(),
      py::arg("non_manifold") = py::none(), py::arg("max_crossings") = walk::kDefaultMaxCrossings,
      R"doc(
The paths of family() (the same arguments, the same rules and budget, without view frames)
as flat NumPy arrays, traced in bulk and handed over without a copy: the dict numpy.load
gives for `spacewalk family ... -o F.npz` — 'points' (M, N) float64, 'index' (P+1,) int64
(path k is points[index[k]:index[k+1]]), 'faces' (M,) int32 (the simplex of the segment
starting at each point; a path's last point: the simplex it ends in) — plus 'lengths' (P,),
'crossings' (P,), 'stopped' (P strings), 'seconds', 'cpu_seconds', 'threads'. The arrays are
read-only views of one buffer the library owns, freed with the last array that views it.
Ctrl-C stops it (KeyboardInterrupt).)doc");

  py::class_<walk::Walker::State>(m, "WalkerState",
                                  "An undo point of a Walker (Walker.state() / restore()).")
      .def_property_readonly("face", [](const walk::Walker::State& s) { return s.walk.at.face; })
      .def_property_readonly("barycentric",
                             [](const walk::Walker::State& s) { return vec_array(s.walk.at.bary); })
      .def_property_readonly("frame", [](const walk::Walker::State& s) { return s.frame; });

  py::class_<PyWalker>(m, "Walker", R"doc(
The interactive walker the viewer drives (paper §2–§5) on a curve, surface or 3-manifold: an
interest point P, a heading, and the view frame that keeps P's simplex maximally projected
(P at the origin). step(dx) walks |dx| of arc length in screen direction dx (a curve: along
its tangent by dx[0]; a 3-manifold also takes dx[2], along the gaze).

Walker(mesh, start=(simplex, bary), heading=(hx, hy)) — or point=(x1..xN) instead of start,
and direction=(v1..vN) (ambient) or angle=DEG instead of the layout heading of a surface —
and the settings of trace() (curves: curve_mode default 'screen-2d'), control='walk' |
'push', max_crossings (the budget of each step: BudgetError before walking). Without a start,
the centre of the first simplex.)doc")
      .def(py::init([](const MeshPtr& mesh, const py::object& start, const py::object& heading,
                       const py::object& point, const py::object& direction,
                       const py::object& angle, const py::object& mode, const py::object& strategy,
                       const py::object& boundary, const py::object& non_manifold,
                       const py::object& curve_mode, const py::object& frenet,
                       const py::object& nd_choice, const std::string& control,
                       long long max_crossings) {
             return make_walker(
                 mesh, start, heading, point, direction, angle,
                 {mode, strategy, boundary, non_manifold, curve_mode, frenet, nd_choice}, control,
                 max_crossings);
           }),
           py::arg("mesh"), py::arg("start") = py::none(), py::arg("heading") = py::none(),
           py::kw_only(), py::arg("point") = py::none(), py::arg("direction") = py::none(),
           py::arg("angle") = py::none(), SW_SETTINGS_ARGS, py::arg("control") = "walk",
           py::arg("max_crossings") = walk::kDefaultMaxCrossings)
      .def(
          "step",
          [](PyWalker& pw, const py::object& dx) {
            const Vec d = to_vec(dx, "dx");
            const int k = pw.w->simplex_dimension();
            if (d.size() != 2 && !(k == 3 && d.size() == 3))
              throw py::value_error(k == 3 ? "dx: a screen displacement (dx, dy) or (dx, dy, dz)"
                                           : "dx: a screen displacement (dx, dy)");
            const walk::StopReason r =
                d.size() == 3 ? pw.w->step3(Vec3(d[0], d[1], d[2])) : pw.w->step(Vec2(d[0], d[1]));
            return walk::to_string(r);
          },
          py::arg("dx"),
          "Walk by the screen displacement dx (arc length |dx|); returns why it stopped: "
          "'length' (walked all of it), 'end' (a curve's end), 'boundary', 'non-manifold', "
          "'degenerate', 'max-crossings'. A step estimated over max_crossings raises "
          "BudgetError and moves nothing.")
      .def(
          "set_direction",
          [](PyWalker& pw, const py::object& d) {
            const Vec v = to_vec(d, "screen_dir");
            if (v.size() != 2 || v.norm() == 0)
              throw py::value_error("screen_dir: a nonzero screen direction (x, y)");
            pw.w->set_direction(Vec2(v[0], v[1]));
          },
          py::arg("screen_dir"), "Turn the heading to a screen direction (surfaces).")
      .def(
          "turn", [](PyWalker& pw, double degrees) { pw.w->turn_heading(degrees * M_PI / 180); },
          py::arg("degrees"),
          "Turn the frame about the gaze (the heading on screen; not for curves).")
      .def_property_readonly("simplex_dimension",
                             [](const PyWalker& pw) { return pw.w->simplex_dimension(); })
      .def_property_readonly(
          "frame", [](const PyWalker& pw) { return pw.w->frame(); },
          "the view Frame: P's simplex maximally projected, P at the origin")
      .def_property_readonly(
          "position",
          [](const PyWalker& pw) {
            const walk::SimplexPoint p = pw.w->where();
            return py::make_tuple(p.simplex, vec_array(p.bary));
          },
          "(simplex, barycentrics) of P")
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
          "P is back in that face (surfaces)")
      .def("reset_holonomy", [](PyWalker& pw) { pw.w->reset_holonomy(); })
      .def(
          "state", [](const PyWalker& pw) { return pw.w->state(); }, "an undo point")
      .def(
          "restore", [](PyWalker& pw, const walk::Walker::State& s) { pw.w->restore(s); },
          py::arg("state"))
      .def_property(
          "mode",
          [](const PyWalker& pw) {
            return std::string(name_of(walk::kModeNames, pw.w->options().mode));
          },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_word(walk::kModeNames, s, "mode");
            set_option(pw, [&](walk::WalkerOptions& o) { o.mode = v; });
          })
      .def_property(
          "strategy", [](const PyWalker& pw) { return int(pw.w->options().strategy); },
          [](PyWalker& pw, int s) {
            if (s < 1 || s > 3)
              throw py::value_error(fmt::format("strategy: {} is not 1, 2 or 3", s));
            set_option(pw, [&](walk::WalkerOptions& o) { o.strategy = walk::NdStrategy(s); });
          })
      .def_property(
          "boundary",
          [](const PyWalker& pw) {
            return std::string(name_of(walk::kBoundaryNames, pw.w->options().boundary));
          },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_word(walk::kBoundaryNames, s, "boundary");
            set_option(pw, [&](walk::WalkerOptions& o) { o.boundary = v; });
          })
      .def_property(
          "control",
          [](const PyWalker& pw) {
            return std::string(name_of(walk::kControlNames, pw.w->options().control));
          },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_word(walk::kControlNames, s, "control");
            set_option(pw, [&](walk::WalkerOptions& o) { o.control = v; });
          })
      .def_property(
          "curve_mode",
          [](const PyWalker& pw) {
            return std::string(name_of(walk::kCurveModeNames, pw.w->options().curve_mode));
          },
          [](PyWalker& pw, const std::string& s) {
            const auto v = parse_word(walk::kCurveModeNames, s, "curve_mode");
            set_option(pw, [&](walk::WalkerOptions& o) { o.curve_mode = v; });
          },
          "curves: how the tangent comes back onto the screen line (§2)")
      .def_property(
          "frenet", [](const PyWalker& pw) { return pw.w->options().frenet; },
          [](PyWalker& pw, bool on) {
            set_option(pw, [&](walk::WalkerOptions& o) { o.frenet = on; });
          },
          "curves: the Frenet orientation (§2)")
      .def_property(
          "nd_choice", [](const PyWalker& pw) { return pw.w->options().nd_choice; },
          [](PyWalker& pw, int c) {
            set_option(pw, [&](walk::WalkerOptions& o) { o.nd_choice = c; });
          },
          "curves with the Frenet orientation: the N-D choice 1, 2 or 3 of §2")
      .def_property(
          "max_crossings", [](const PyWalker& pw) { return pw.w->options().max_crossings; },
          [](PyWalker& pw, long long b) {
            walk::check_budget_value(b, "max_crossings");
            set_option(pw, [&](walk::WalkerOptions& o) { o.max_crossings = b; });
          },
          "the crossing budget of one step");
}

}  // namespace sw::py_bind
