// Uses the installed library through its one header: a built-in torus, its topology, one
// geodesic. Built by CMake (find_package) and by pkg-config, neither naming a C++ standard.
#include <spacewalk/spacewalk.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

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
#ifdef PACKAGE_VERSION
  if (std::strcmp(PACKAGE_VERSION, sw::kVersion) != 0) {
    std::printf("package version %s differs from the library's %s\n", PACKAGE_VERSION,
                sw::kVersion);
    return 1;
  }
#endif
  // On a flat torus mesh a geodesic of length 3 from inside a face is walked in full.
  return t.genus == 1 && std::abs(r.length - 3) < 1e-9 ? 0 : 1;
}
