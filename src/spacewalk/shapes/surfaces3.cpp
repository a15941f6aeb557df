// Built-in surfaces in R^3. Parametrisations are documented in the shape table (shapes.cpp).
#include <spacewalk/core/math.hpp>
#include <spacewalk/shapes/detail/catalog.hpp>
#include <spacewalk/shapes/grid.hpp>
#include <spacewalk/shapes/projective.hpp>
#include <spacewalk/shapes/subdivide.hpp>

#include <cmath>
#include <numbers>

namespace sw::shapes::gen {
namespace {

constexpr double kPi = std::numbers::pi;

// Two-axis grid resolution with the budget check (two triangles per cell).
std::vector<int> grid_res(const Params& p, int min_u, int min_v) {
  auto r = p.res(2, {min_u, min_v});
  p.check_budget(2.0 * r[0] * r[1]);
  return r;
}

}  // namespace

Vec3 sphere_point(const std::vector<Vec3>& ico, Barycentric b) {
  Vec3 q = Vec3::Zero();
  for (auto [v, w] : b) q += w * ico[v];
  return q.normalized();
}

std::vector<Index> antipodal_half(const std::vector<Index>& faces, const std::vector<Index>& anti) {
  std::vector<Index> out;
  const size_t nf = faces.size() / 3;
  for (size_t f = 0; f < nf; ++f) {
    const Index a = anti[faces[3 * f]], b = anti[faces[3 * f + 1]], c = anti[faces[3 * f + 2]];
    for (size_t g = f + 1; g < nf; ++g) {
      bool same = true;
      for (int i = 0; i < 3; ++i) {
        const Index v = faces[3 * g + i];
        same = same && (v == a || v == b || v == c);
      }
      if (same) out.insert(out.end(), &faces[3 * f], &faces[3 * f] + 3);
    }
  }
  return out;
}

void icosahedron(std::vector<Vec3>& V, std::vector<Index>& F, std::vector<Index>& antipode) {
  const double phi = std::numbers::phi;
  V.clear();
  for (double a : {-1.0, 1.0})
    for (double b : {-phi, phi}) {
      V.emplace_back(0, a, b);
      V.emplace_back(a, b, 0);
      V.emplace_back(b, 0, a);
    }
  const int n = int(V.size());
  // Faces are the triangles of mutually adjacent vertices (edge length 2).
  auto adjacent = [&](int i, int j) { return std::abs((V[i] - V[j]).squaredNorm() - 4.0) < 1e-9; };
  F.clear();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k)) {
          const bool outward = (V[j] - V[i]).cross(V[k] - V[i]).dot(V[i]) > 0;
          F.insert(F.end(), {i, outward ? j : k, outward ? k : j});
        }
  antipode.assign(n, -1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((V[i] + V[j]).squaredNorm() < 1e-9) antipode[i] = j;
}

MeshData torus(const Params& p) {
  const double R = p.num("R"), r = p.num("r");
  p.require(r > 0, "r", "must be > 0");
  p.require(R > r, "R", "must be > r (a ring torus; R <= r would pinch at the axis)");
  auto res = grid_res(p, 3, 3);
  return grid_surface(
      {res[0], res[1], Seam::kPeriodic, true, false, false}, 3, [&](double s, double t, double* o) {
        const double u = 2 * kPi * s, v = 2 * kPi * t, rho = R + r * sw::math::cos(v);
        o[0] = rho * sw::math::cos(u), o[1] = rho * sw::math::sin(u), o[2] = r * sw::math::sin(v);
      });
}

MeshData sphere(const Params& p) {
  const double r = p.num("r");
  p.require(r > 0, "r", "must be > 0");
  auto res = grid_res(p, 3, 2);
  return grid_surface({res[0], res[1], Seam::kPeriodic, false, true, true, /*flip=*/true}, 3,
                      [&](double s, double t, double* o) {
                        const double phi = 2 * kPi * s, theta = kPi * t;
                        o[0] = r * sw::math::sin(theta) * sw::math::cos(phi);
                        o[1] = r * sw::math::sin(theta) * sw::math::sin(phi);
                        o[2] = r * sw::math::cos(theta);
                        if (t == 0.0 || t == 1.0) o[0] = o[1] = 0.0;  // exact poles
                      });
}

MeshData icosphere(const Params& p) {
  const double r = p.num("r");
  p.require(r > 0, "r", "must be > 0");
  int k = 0;
  if (p.given("subdiv")) {
    const long long L = p.integer("subdiv", 0, 12);
    k = 1 << L;
    if (p.given("res"))
      p.require(p.res(1, {1})[0] == k, "res", "disagrees with subdiv (res = 2^subdiv)");
  } else {
    k = p.res(1, {1})[0];
  }
  p.check_budget(20.0 * k * k);
  std::vector<Vec3> ico;
  SubdivisionInput in;
  std::vector<Index> anti;
  icosahedron(ico, in.simplices, anti);
  in.K = 2, in.N = 3, in.level = k;
  in.position = [&](Barycentric b, double* o) {
    const Vec3 q = r * sphere_point(ico, b);
    o[0] = q.x(), o[1] = q.y(), o[2] = q.z();
  };
  return edgewise_subdivide(in);
}

MeshData cylinder(const Params& p) {
  const double r = p.num("r"), h = p.num("h");
  p.require(r > 0, "r", "must be > 0");
  p.require(h > 0, "h", "must be > 0");
  auto res = grid_res(p, 3, 1);
  return grid_surface({res[0], res[1], Seam::kPeriodic, false, false, false}, 3,
                      [&](double s, double t, double* o) {
                        const double u = 2 * kPi * s;
                        o[0] = r * sw::math::cos(u), o[1] = r * sw::math::sin(u),
                        o[2] = h * (t - 0.5);
                      });
}

MeshData cone(const Params& p) {
  const double r = p.num("r"), h = p.num("h");
  p.require(r > 0, "r", "must be > 0");
  p.require(h > 0, "h", "must be > 0");
  auto res = grid_res(p, 3, 1);
  return grid_surface({res[0], res[1], Seam::kPeriodic, false, true, false, /*flip=*/true}, 3,
                      [&](double s, double t, double* o) {
                        const double u = 2 * kPi * s;
                        o[0] = r * t * sw::math::cos(u), o[1] = r * t * sw::math::sin(u),
                        o[2] = h * (1 - t);
                      });
}

MeshData plane(const Params& p) {
  const double a = p.num("size");
  p.require(a > 0, "size", "must be > 0");
  auto res = grid_res(p, 1, 1);
  return grid_surface({res[0], res[1]}, 3, [&](double s, double t, double* o) {
    o[0] = a * (s - 0.5), o[1] = a * (t - 0.5), o[2] = 0.0;
  });
}

MeshData saddle(const Params& p) {
  const double a = p.num("size");
  p.require(a > 0, "size", "must be > 0");
  auto res = grid_res(p, 1, 1);
  return grid_surface({res[0], res[1]}, 3, [&](double s, double t, double* o) {
    const double x = a * (s - 0.5), y = a * (t - 0.5);
    o[0] = x, o[1] = y, o[2] = x * x - y * y;
  });
}

MeshData klein_figure8(const Params& p) {
  const double r = p.num("r");
  // |cos(u/2) sin v - sin(u/2) sin 2v| <= 5/4, so r > 5/4 keeps the tube off the axis.
  p.require(r > 1.25, "r", "must be > 1.25 (the figure-8 tube would cross the axis)");
  auto res = grid_res(p, 3, 3);
  return grid_surface({res[0], res[1], Seam::kTwisted, true, false, false}, 3,
                      [&](double s, double t, double* o) {
                        const double u = 2 * kPi * s, v = 2 * kPi * t;
                        const double c = sw::math::cos(u / 2), sn = sw::math::sin(u / 2);
                        const double rho = r + c * sw::math::sin(v) - sn * sw::math::sin(2 * v);
                        o[0] = rho * sw::math::cos(u), o[1] = rho * sw::math::sin(u);
                        o[2] = sn * sw::math::sin(v) + c * sw::math::sin(2 * v);
                      });
}

MeshData antipodal_sphere_image(const Params& p, int N,
                                const std::function<void(const Vec3&, double*)>& map) {
  const int k = p.res(1, {1})[0];
  p.check_budget(10.0 * k * k);
  std::vector<Vec3> ico;
  std::vector<Index> faces, anti;
  icosahedron(ico, faces, anti);
  SubdivisionInput in;
  in.K = 2, in.N = N, in.level = k;
  in.simplices = antipodal_half(faces, anti);
  in.identify = [&](Index v) { return anti[v]; };
  in.position = [&](Barycentric b, double* o) { map(sphere_point(ico, b), o); };
  return edgewise_subdivide(in);
}

MeshData boy(const Params& p) {
  return antipodal_sphere_image(p, 3, [](const Vec3& x, double* o) {
    const Vec3 q = boy_point(x);
    o[0] = q.x(), o[1] = q.y(), o[2] = q.z();
  });
}

MeshData mobius(const Params& p) {
  const double R = p.num("R"), w = p.num("w");
  p.require(R > 0, "R", "must be > 0");
  p.require(w > 0 && w < R, "w", "must be in (0, R)");
  auto res = grid_res(p, 3, 1);
  return grid_surface({res[0], res[1], Seam::kTwisted, false, false, false}, 3,
                      [&](double s, double t, double* o) {
                        const double u = 2 * kPi * s, v = w * (2 * t - 1);
                        const double rho = R + v * sw::math::cos(u / 2);
                        o[0] = rho * sw::math::cos(u), o[1] = rho * sw::math::sin(u),
                        o[2] = v * sw::math::sin(u / 2);
                      });
}

}  // namespace sw::shapes::gen
