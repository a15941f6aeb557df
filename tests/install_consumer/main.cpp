// Uses the installed library: a built-in torus, its topology, one geodesic.
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/version.hpp>
#include <spacewalk/walk/trace.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const sw::SimplicialComplex torus = sw::open_mesh("torus");
  const sw::TopologyInfo t = sw::compute_topology(torus);
  const sw::walk::WalkMesh wm(torus);
  sw::walk::TraceOptions opt;
  opt.length = 3;
  const auto r = sw::walk::trace_geodesic(wm, {0, sw::Vec3(0.3, 0.3, 0.4)},
                                          sw::walk::WalkMesh::direction_at_angle(0.5), opt);
  std::printf("spacewalk %s: torus genus %lld, walked %.6f\n", sw::kVersion, t.genus.value_or(-1),
              r.length);
  return t.genus == 1 && std::abs(r.length - 3) < 1e-9 ? 0 : 1;
}
