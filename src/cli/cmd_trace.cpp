// `spacewalk trace MESH ...`: one straightest geodesic. Parses the flags once and dispatches
// on the mesh's simplex dimension: surfaces here (walk/trace.hpp), curves and 3-manifolds in
// cmd_trace_curve.cpp / cmd_trace_volume.cpp.
#include "command.hpp"
#include "trace_surface.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>  // isatty

namespace sw::cli {

void add_trace_flags(CLI::App& sub, const std::shared_ptr<TraceArgs>& a, bool curves) {
  sub.add_option("MESH", a->mesh, "mesh file or built-in shape spec (e.g. torus:R=1,r=0.4)")
      ->required();
  sub.add_option("--start", a->start,
                 curves ? "start: F:b0,b1,b2 (surface: triangle F, barycentrics, renormalised), "
                          "SEG:t (curve), T:b0,b1,b2,b3 (3-manifold)"
                        : "start: F:b0,b1,b2 (triangle F, barycentrics, renormalised)");
  sub.add_option("--start-point", a->start_point, "start at the mesh point nearest to x1,...,xN")
      ->delimiter(',');
  sub.add_option("--direction", a->direction,
                 fmt::format("ambient direction v1,...,vN, projected onto the start simplex "
                             "(a warning beyond {:g}°, refused beyond {:g}° out of a triangle's "
                             "plane)",
                             kWarnDirectionTiltDeg, kMaxDirectionTiltDeg))
      ->delimiter(',');
  sub.add_option(
      "--angle", a->angle_deg,
      "direction in degrees, in the start triangle from its first towards its second vertex, "
      "turning towards the third");
  sub.add_option("--length", a->length, "arc length to walk")->required();
  sub.add_option("--max-crossings", a->max_crossings,
                 "refuse a walk that crosses more edges than this (per path)")
      ->check(CLI::Range(1LL, 2'000'000'000LL))
      ->capture_default_str();
  sub.add_option("--mode", a->mode,
                 "facet | smooth | frames (view frame follows the facet, the interpolated "
                 "tangent plane, or the slerp-interpolated vertex frames of the paper's Section 4)")
      ->check(CLI::IsMember({"facet", "smooth", "frames"}));
  sub.add_option("--strategy", a->strategy,
                 "N-D frame alternative of the paper's Section 3: 1, 2 or 3")
      ->check(CLI::Range(1, 3));
  sub.add_option("--boundary", a->boundary, "stop | reflect at boundary edges (surfaces)")
      ->check(CLI::IsMember({"stop", "reflect"}));
  sub.add_flag("--frames", a->frames, "also output the view frame after every crossing (JSON)");
  sub.add_option(
         "--format", a->format,
         "json | csv | obj | vect | vtk | npz (default: from the extension of -o, else json)")
      ->check(CLI::IsMember({"json", "csv", "obj", "vect", "vtk", "npz"}));
  sub.add_option("-o,--output", a->output, "output file (default: standard output)");
  add_force_flag(sub, a->force);
  sub.add_flag("--homogeneous", a->homogeneous, "read 4OFF coordinates as homogeneous");
  add_weld_option(sub, a->weld);
  if (!curves) return;
  sub.add_option("--curve-mode", a->curve_mode, "curves: 2d-tangent | 3d-2d | 3d-3d | screen-2d")
      ->check(CLI::IsMember({"2d-tangent", "3d-2d", "3d-3d", "screen-2d"}));
  sub.add_option("--nd-choice", a->nd_choice, "curves: N-D alternative 1, 2 or 3")
      ->check(CLI::Range(1, 3));
  sub.add_flag("--frenet", a->frenet, "curves: orient by the Frenet frame");
}

void record_given_flags(const CLI::App& sub, TraceArgs& args) {
  args.given.clear();
  for (const CLI::Option* o : sub.get_options())
    if (o->count() > 0 && !o->get_lnames().empty()) args.given.insert("--" + o->get_lnames()[0]);
}

void resolve_output_format(TraceArgs& args) {
  static const char* kKnown[] = {"json", "csv", "obj", "vect", "vtk", "npz"};
  std::string ext;
  if (!args.output.empty() && args.output != "-") {
    ext = std::filesystem::path(args.output).extension().string();
    if (!ext.empty()) ext = ext.substr(1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
  }
  const bool known = std::find(std::begin(kKnown), std::end(kKnown), ext) != std::end(kKnown);
  if (args.format.empty()) {
    if (known)
      args.format = ext;
    else if (ext.empty())
      args.format = "json";
    else
      throw ArgumentError(fmt::format(
          "-o {}: cannot tell the format from the extension '.{}' (use .json .csv .obj .vect "
          ".vtk .npz, or --format)",
          args.output, ext));
  } else if (known && ext != args.format) {
    throw ArgumentError(
        fmt::format("--format {} does not match the extension of -o {}", args.format, args.output));
  }
  if (args.format == "npz" && (args.output.empty() || args.output == "-") && isatty(STDOUT_FILENO))
    throw ArgumentError(
        "--format npz is binary (a NumPy archive): give -o FILE.npz, or redirect standard output");
}

void check_trace_flags(const TraceArgs& args, int k) {
  auto given = [&](const char* flag) { return args.given.count(flag) > 0; };
  auto refuse = [&](const char* flag, const char* why) {
    throw ArgumentError(fmt::format("{} does not apply here: {}", flag, why));
  };
  static const char* kind[] = {"", "a curve", "a surface", "a 3-manifold"};
  if (k != 1)
    for (const char* f : {"--curve-mode", "--nd-choice", "--frenet"})
      if (given(f))
        throw ArgumentError(
            fmt::format("{} does not apply here: {} is {}, and it is a curve-only "
                        "option",
                        f, args.mesh, kind[k]));
  if (k != 2) {
    if (given("--boundary") && args.boundary == "reflect")
      throw ArgumentError(fmt::format(
          "--boundary reflect does not apply here: {} is {}; only surface walks reflect", args.mesh,
          kind[k]));
    // Curves take --mode facet | frames (vertex frames, §4); smooth follows a tangent plane.
    if (given("--mode") && (k != 1 || args.mode == "smooth"))
      throw ArgumentError(fmt::format(
          "--mode {} does not apply here: {} is {}; {}", args.mode, args.mesh, kind[k],
          k == 1 ? "a curve walks in facet or frames mode" : "it sets the frame of surface walks"));
    if (given("--strategy"))
      throw ArgumentError(fmt::format(
          "--strategy does not apply here: {} is {}; it sets the frame of surface walks", args.mesh,
          kind[k]));
  }
  if (args.frames && args.format != "json")
    refuse("--frames",
           "the view frames are written only in JSON; csv, obj, vect and vtk hold the "
           "path alone");
}

ArgumentError max_crossings_error(const TraceArgs& args, long long crossings, double walked) {
  return ArgumentError(
      fmt::format("the walk reached --max-crossings {} after length {:.6g} of {:.6g}; at that "
                  "rate the whole walk crosses about {:.3g} edges (raise --max-crossings, or "
                  "shorten --length)",
                  args.max_crossings, walked, args.length,
                  walked > 0 ? double(crossings) * std::abs(args.length) / std::abs(walked)
                             : double(crossings)));
}

void warn_large_output(const TraceArgs& args, long long points, int n) {
  // Bytes per coordinate as written: JSON ~ 24 (indented, full precision), text ~ 20, npz 8
  // (and 4 per point for its face).
  const double per = args.format == "json" ? 24.0 : args.format == "npz" ? 8.0 + 4.0 / n : 20.0;
  const double bytes =
      double(points) * n * per * (args.frames && args.format == "json" ? 1.0 + n : 1.0);
  if (bytes > kLargeOutputBytes)
    std::fprintf(
        stderr, "spacewalk: warning: writing about %.0f MB (%lld path points) to %s\n", bytes / 1e6,
        points,
        args.output.empty() || args.output == "-" ? "standard output" : args.output.c_str());
}

SimplicialComplex open_trace_mesh(const TraceArgs& args) {
  OpenOptions oo;
  oo.read.homogeneous_4off = args.homogeneous;
  oo.build = build_options(args.weld);
  return open_mesh(args.mesh, oo);
}

void resolve_surface_start(const TraceArgs& args, const walk::WalkMesh& wm, walk::SurfacePoint& at,
                           Vec2& direction) {
  const int n = wm.dimension();
  if (!args.start.empty() && !args.start_point.empty())
    throw ArgumentError("give either --start or --start-point, not both");
  if (!args.start.empty()) {
    std::vector<double> b;
    const Index f =
        parse_start_spec(args.start, wm.num_faces(), "F:b0,b1,b2 (triangle number, barycentrics)",
                         "triangle", "barycentric", b);
    if (b.size() != 3)
      throw ArgumentError(
          fmt::format("--start: a triangle needs 3 barycentrics, got {}", b.size()));
    for (double x : b)
      if (x < 0) throw ArgumentError("--start: barycentrics must be >= 0");
    at.face = f;
    at.bary = walk::normalized_bary(Vec3(b[0], b[1], b[2]));
  } else if (!args.start_point.empty()) {
    if (int(args.start_point.size()) != n)
      throw ArgumentError(fmt::format("--start-point has {} coordinates, the mesh lives in R^{}",
                                      args.start_point.size(), n));
    at = walk::surface_point(
        walk::locate(wm.mesh(), Eigen::Map<const Vec>(args.start_point.data(), n)));
  } else {
    throw ArgumentError("give a start: --start F:b0,b1,b2 or --start-point x1,...,xN");
  }
  if (wm.degenerate(at.face))
    throw ArgumentError(fmt::format("--start: triangle {} is degenerate (zero area)", at.face));
  if (!args.direction.empty() && args.angle_deg)
    throw ArgumentError("give either --direction or --angle, not both");
  if (!args.direction.empty()) {
    if (int(args.direction.size()) != n)
      throw ArgumentError(fmt::format("--direction has {} components, the mesh lives in R^{}",
                                      args.direction.size(), n));
    const Vec v = Eigen::Map<const Vec>(args.direction.data(), n);
    if (!v.allFinite() || v.norm() == 0)
      throw ArgumentError("--direction must be a finite nonzero vector");
    direction = wm.project(at.face, v);
    if (direction.norm() <= 1e-12 * v.norm())
      throw ArgumentError(fmt::format(
          "--direction is perpendicular to start triangle {}: no component in its plane", at.face));
    // The projected length of a unit vector is the cosine of its angle to the plane; a
    // direction far out of the plane is a mistake, not a heading.
    const double tilt = std::acos(std::clamp(direction.norm() / v.norm(), 0.0, 1.0)) * 180 / M_PI;
    if (tilt > kMaxDirectionTiltDeg)
      throw ArgumentError(fmt::format(
          "--direction is {:.1f}° out of the plane of start triangle {} (at most {:g}° is "
          "accepted): give a direction along the surface, or --angle DEG",
          tilt, at.face, kMaxDirectionTiltDeg));
    if (tilt > kWarnDirectionTiltDeg)
      std::fprintf(stderr,
                   "spacewalk: warning: --direction is %.1f° out of the plane of start triangle "
                   "%lld; walking its projection\n",
                   tilt, (long long)at.face);
    direction.normalize();
  } else if (args.angle_deg) {
    if (!std::isfinite(*args.angle_deg)) throw ArgumentError("--angle must be finite");
    direction = walk::WalkMesh::direction_at_angle(*args.angle_deg * M_PI / 180.0);
  } else {
    throw ArgumentError("give a direction: --direction v1,...,vN or --angle DEG");
  }
}

walk::TraceOptions surface_trace_options(const TraceArgs& args) {
  walk::TraceOptions o;
  if (!std::isfinite(args.length) || args.length < 0)
    throw ArgumentError("--length must be finite and >= 0 on a surface");
  o.length = args.length;
  o.mode = args.mode == "smooth"   ? walk::FrameMode::kSmooth
           : args.mode == "frames" ? walk::FrameMode::kFrames
                                   : walk::FrameMode::kFacet;
  o.strategy = static_cast<walk::NdStrategy>(args.strategy);
  o.walk.boundary =
      args.boundary == "reflect" ? walk::BoundaryPolicy::kReflect : walk::BoundaryPolicy::kStop;
  o.record_frames = args.frames;
  o.walk.max_crossings = args.max_crossings;
  // Only JSON holds the view frame; without it a recorded path keeps the engine's fast loop
  // (the frame tracker needs every crossing: about 0.5 µs each on the 1M torus).
  o.compute_frame = args.format == "json" || args.frames;
  return o;
}

std::vector<io::PathView> path_views(const std::vector<const walk::WalkResult*>& rs) {
  std::vector<io::PathView> v;
  v.reserve(rs.size());
  for (const walk::WalkResult* r : rs)
    v.push_back({r->dimension, &r->path.points, &r->path.simplices, r->end.simplex});
  return v;
}

void write_trace_output(const TraceArgs& args, const walk::WalkResult& r) {
  if (args.format == "json")
    io::write_json_output(args.output, walk::trace_to_json(r), args.force);
  else
    io::write_paths_output(args.output, args.format, path_views({&r}), args.force);
}

namespace {

int trace_surface(const TraceArgs& args, const SimplicialComplex& mesh) {
  const walk::WalkMesh wm(mesh);
  walk::SurfacePoint at;
  Vec2 dir;
  resolve_surface_start(args, wm, at, dir);
  const walk::TraceOptions opt = surface_trace_options(args);
  std::unique_ptr<walk::TangentField> tf;
  std::unique_ptr<walk::VertexFrames> vf;
  if (opt.mode != walk::FrameMode::kFacet) tf = std::make_unique<walk::TangentField>(wm);
  if (opt.mode == walk::FrameMode::kFrames) vf = std::make_unique<walk::VertexFrames>(wm, *tf);
  const walk::TraceResult r = walk::trace_geodesic(wm, at, dir, opt, tf.get(), vf.get());
  if (r.crossings >= args.max_crossings) throw max_crossings_error(args, r.crossings, r.length);
  warn_large_output(args, (long long)r.path.size(), r.dimension);
  write_trace_output(args, r);
  return 0;
}

}  // namespace

}  // namespace sw::cli

SW_COMMAND("trace", "Walk one straightest geodesic on a curve, surface or 3-manifold", 30,
           [](CLI::App& sub) {
             auto args = std::make_shared<sw::cli::TraceArgs>();
             sw::cli::add_trace_flags(sub, args, true);
             return [args, &sub]() -> int {
               sw::cli::record_given_flags(sub, *args);
               sw::cli::resolve_output_format(*args);
               if (!args->output.empty() && args->output != "-" && !args->force &&
                   std::filesystem::exists(args->output))
                 throw sw::FileExistsError(args->output);
               const sw::SimplicialComplex mesh = sw::cli::open_trace_mesh(*args);
               sw::cli::check_trace_flags(*args, mesh.simplex_dimension());
               switch (mesh.simplex_dimension()) {
                 case 1:
                   return sw::cli::trace_curve_command(*args, mesh);
                 case 2:
                   return sw::cli::trace_surface(*args, mesh);
                 case 3:
                   return sw::cli::trace_volume_command(*args, mesh);
                 default:
                   throw sw::ArgumentError("trace: unsupported simplex dimension");
               }
             };
           });
