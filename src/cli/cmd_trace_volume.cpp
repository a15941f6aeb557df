// `spacewalk trace` on a 3-manifold (K = 3): parses the tetrahedron start, runs
// walk::VolumeWalker and prints the trace (JSON keys as the surface trace, see
// docs/curves-and-volumes.md).
#include "trace_dispatch.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace_io.hpp>
#include <spacewalk/walk/volume.hpp>

#include <nlohmann/json.hpp>

namespace sw::cli {

using walk::mat_json;
using walk::vec_json;

walk::VolumeStart volume_start(const TraceArgs& args, const walk::VolumeWalker& w) {
  const SimplicialComplex& mesh = w.complex();
  const int n = mesh.ambient_dimension();
  walk::VolumeStart st;
  if (!args.start.empty() && !args.start_point.empty())
    throw ArgumentError("give either --start or --start-point, not both");
  if (!args.start.empty()) {
    std::vector<double> b;
    st.tet = parse_start_spec(args.start, mesh.num_simplices(),
                              "T:b0,b1,b2,b3 (tetrahedron, barycentrics)", "tetrahedron",
                              "barycentric", b);
    if (b.size() != 4)
      throw ArgumentError("--start: a tetrahedron needs 4 barycentrics, got " +
                          std::to_string(b.size()));
    st.barycentric = Vec4(b[0], b[1], b[2], b[3]);
  } else if (!args.start_point.empty()) {
    if (int(args.start_point.size()) != n)
      throw ArgumentError("--start-point has " + std::to_string(args.start_point.size()) +
                          " coordinates, the mesh lives in R^" + std::to_string(n));
    // The tetrahedron containing the point (within round-off of its 3-space).
    const Vec x = Eigen::Map<const Vec>(args.start_point.data(), n);
    st.tet = -1;
    for (Index t = 0; t < mesh.num_simplices() && st.tet < 0; ++t) {
      if (w.degenerate(t)) continue;
      auto s = mesh.simplex(t);
      Mat m(n, 3);
      for (int j = 0; j < 3; ++j) m.col(j) = mesh.position(s[j + 1]) - mesh.position(s[0]);
      const Vec3 l = m.colPivHouseholderQr().solve(x - mesh.position(s[0]));
      const Vec4 b(1 - l.sum(), l(0), l(1), l(2));
      const double scale = m.colwise().norm().maxCoeff();
      if (b.minCoeff() >= -1e-9 && (w.point(t, b) - x).norm() <= 1e-9 * scale) {
        st.tet = t;
        st.barycentric = b.cwiseMax(0.0);
      }
    }
    if (st.tet < 0) throw ArgumentError("--start-point lies in no tetrahedron of the mesh");
  } else {
    throw ArgumentError("give a start: --start T:b0,b1,b2,b3 or --start-point x1,...,xN");
  }
  return st;
}

int trace_volume_command(const TraceArgs& args, const SimplicialComplex& mesh) {
  const int n = mesh.ambient_dimension();
  if (args.angle_deg) throw ArgumentError("--angle is for surfaces; give --direction v1,...,vN");
  if (!std::isfinite(args.length) || args.length < 0)
    throw ArgumentError(
        "--length must be finite and >= 0 on a 3-manifold (reverse --direction to go back)");
  const walk::VolumeWalker w(mesh);
  walk::VolumeStart st = volume_start(args, w);
  if (args.direction.empty()) throw ArgumentError("give a direction: --direction v1,...,vN");
  st.direction = Eigen::Map<const Vec>(args.direction.data(), Eigen::Index(args.direction.size()));
  walk::VolumeWalkOptions o;
  o.record_frames = args.frames;
  o.max_crossings = args.max_crossings;
  const walk::VolumeWalkResult r = w.walk(st, args.length, o);
  if (r.stopped == walk::StopReason::kMaxCrossings)
    throw max_crossings_error(args, r.crossings, r.length);
  warn_large_output(args, (long long)r.path.size(), n);
  if (args.format == "json") {
    nlohmann::json j;
    j["dimension"] = n;
    j["simplex_dimension"] = 3;
    j["start"] = {{"face", r.start_tet},
                  {"barycentric", vec_json(r.start_bary)},
                  {"point", vec_json(r.start_point)},
                  {"direction", vec_json(r.start_direction)}};
    j["end"] = {{"face", r.end_tet},
                {"barycentric", vec_json(r.end_bary)},
                {"point", vec_json(r.end_point)},
                {"direction", vec_json(r.end_direction)}};
    j["length"] = r.length;
    j["requested_length"] = r.requested_length;
    j["crossings"] = r.crossings;
    j["vertex_hits"] = r.vertex_hits;
    j["edge_hits"] = r.edge_hits;
    j["stopped"] = walk::to_string(r.stopped);
    std::string ev;
    for (auto e : r.events) ev.push_back(static_cast<char>(e));
    j["events"] = ev;
    j["holonomy_angle"] = nullptr;
    walk::put_path_and_frames(j, r.path, r.path_tets, &r.frame.rotation, r.frames);
    walk::write_json_output(args.output, j, args.force);
  } else {
    walk::write_paths_output(args.output, args.format, {{n, &r.path, &r.path_tets, r.end_tet}},
                             args.force);
  }
  return 0;
}

}  // namespace sw::cli
