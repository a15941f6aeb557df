// `spacewalk trace` on a 3-manifold (K = 3): parses the tetrahedron start, runs
// walk::VolumeWalker and prints the trace (JSON keys as the surface trace, see
// docs/curves-and-volumes.md).
#include "trace_dispatch.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/volume.hpp>

namespace sw::cli {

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
    const Vec x = Eigen::Map<const Vec>(args.start_point.data(), n);
    walk::SimplexPoint p;
    try {
      p = walk::locate(mesh, x);
    } catch (const ArgumentError&) {
      throw ArgumentError("--start-point lies in no tetrahedron of the mesh");
    }
    st.tet = p.simplex;
    st.barycentric = Vec4(p.bary[0], p.bary[1], p.bary[2], p.bary[3]);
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
  write_trace_output(args, r);
  return 0;
}

}  // namespace sw::cli
