// 105: walk once round a vertex of the icosahedron; the parallel-transported reference vector
// comes back turned by the angle the loop encloses, the vertex's angle deficit 2π − Σθ
// (Gauss–Bonnet; beyond the paper, docs/walk.md "holonomy").
//   105_holonomy [MESH]   (default icosphere:subdiv=0; exit 1 when the two disagree)
#include "example_support.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/walk/walker.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

int main(int argc, char** argv) try {
  const example::Args args =
      example::parse_args(argc, argv, "Holonomy of a loop round a vertex against its angle deficit",
                          "icosphere:subdiv=0", false);
  const sw::SimplicialComplex mesh = sw::open_mesh(args.mesh);
  const sw::walk::WalkMesh wm(mesh);
  const sw::Index v = mesh.simplex(0)[0];

  // The deficit from the vertex coordinates alone: 2π minus the corner angles at v.
  double angles = 0;
  for (sw::Index f = 0; f < mesh.num_simplices(); ++f) {
    const auto s = mesh.simplex(f);
    for (int i = 0; i < 3; ++i)
      if (s[i] == v) {
        const sw::Vec a = mesh.position(s[(i + 1) % 3]) - mesh.position(v);
        const sw::Vec b = mesh.position(s[(i + 2) % 3]) - mesh.position(v);
        angles += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
      }
  }
  const double deficit = 2 * std::numbers::pi - angles;

  // Start near v in triangle 0 and keep stepping across the screen direction to v, so the
  // walker circles v, until it is back in triangle 0 after more than half a turn.
  sw::walk::Walker w(wm, {0, sw::Vec3(0.8, 0.1, 0.1)}, sw::Vec2(1, 0));
  w.reset_holonomy();
  double swept = 0, prev = 0;
  for (int k = 0; k < 5000; ++k) {
    const sw::Vec u = w.frame().rotation * (mesh.position(v) - w.point());
    const double a = std::atan2(u[1], u[0]);
    if (k > 0) swept += std::remainder(a - prev, 2 * std::numbers::pi);
    prev = a;
    if (std::abs(swept) > std::numbers::pi && w.position().face == 0) break;
    w.step(0.004 * sw::Vec2(-u[1], u[0]).normalized());
  }
  const double h = w.holonomy_angle();
  std::printf("vertex %d: angle deficit %.12f, holonomy of the loop %.12f (%s)\n", v, deficit, h,
              std::abs(std::abs(h) - deficit) < 1e-9 ? "equal" : "DIFFERENT");
  return std::abs(std::abs(h) - deficit) < 1e-9 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "105_holonomy: %s\n", e.what());
  return 1;
}
