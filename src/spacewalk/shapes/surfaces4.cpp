// Built-in surfaces in R^4: the paper's §6 examples (spun trefoil, projective plane) and the
// flat Clifford torus, Klein bottle and Hanson's Fermat surfaces.
#include <spacewalk/core/math.hpp>
#include <spacewalk/shapes/detail/catalog.hpp>
#include <spacewalk/shapes/grid.hpp>
#include <spacewalk/shapes/projective.hpp>
#include <spacewalk/shapes/subdivide.hpp>

#include <cmath>
#include <complex>
#include <numbers>

namespace sw::shapes::gen {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<int> grid_res(const Params& p, int min_u, int min_v, const std::vector<int>& def = {}) {
  auto r = p.res(2, {min_u, min_v}, def);
  p.check_budget(2.0 * r[0] * r[1]);
  return r;
}

// The knotted arc of the spun trefoil (Artin spinning, paper §6 Figure 9).
void trefoil_arc(double t, double* o) {
  const double t2 = t * t;
  o[0] = t2 * t - 3 * t;
  o[1] = (t2 * t2 * t - 10 * t) / 5;
  o[2] = 4.0656 - (t2 * t2 - 4 * t2);
}

constexpr double kArcEnd = 2.2;  // c(±2.2) = 4.0656 - (23.4256 - 19.36) = 0: the ends are poles

}  // namespace

MeshData clifford_torus(const Params& p) {
  auto res = grid_res(p, 3, 3);
  const double k = 1 / std::sqrt(2.0);
  return grid_surface({res[0], res[1], Seam::kPeriodic, true, false, false}, 4,
                      [&](double s, double t, double* o) {
                        const double u = 2 * kPi * s, v = 2 * kPi * t;
                        o[0] = k * sw::math::cos(u), o[1] = k * sw::math::sin(u),
                        o[2] = k * sw::math::cos(v), o[3] = k * sw::math::sin(v);
                      });
}

MeshData klein_bottle(const Params& p) {
  const double a = p.num("a"), b = p.num("b");
  p.require(b > 0, "b", "must be > 0");
  p.require(a > b, "a", "must be > b (else the tube crosses the axis)");
  auto res = grid_res(p, 3, 3);
  // u = 2π identified with u = 0 and v -> -v: the twisted seam of the grid.
  return grid_surface(
      {res[0], res[1], Seam::kTwisted, true, false, false}, 4, [&](double s, double t, double* o) {
        const double u = 2 * kPi * s, v = 2 * kPi * t, rho = a + b * sw::math::cos(v);
        o[0] = rho * sw::math::cos(u), o[1] = rho * sw::math::sin(u);
        o[2] = b * sw::math::sin(v) * sw::math::cos(u / 2),
        o[3] = b * sw::math::sin(v) * sw::math::sin(u / 2);
      });
}

MeshData projective_plane(const Params& p) {
  return antipodal_sphere_image(p, 4, [](const Vec3& x, double* o) {
    const Vec4 q = projective_plane_point(x);
    for (int i = 0; i < 4; ++i) o[i] = q[i];
  });
}

MeshData spun_trefoil(const Params& p) {
  auto res = grid_res(p, 3, 2);
  // Rows equally spaced in arc length of the knotted arc (its speed varies by a factor ~10).
  const std::vector<double> ts = arclength_parameters(-kArcEnd, kArcEnd, res[1], 3, trefoil_arc);
  return grid_surface({res[0], res[1], Seam::kPeriodic, false, true, true}, 4,
                      [&](double s, double tt, double* o) {
                        const int j = int(std::lround(tt * res[1]));
                        double abc[3];
                        trefoil_arc(ts[j], abc);
                        if (j == 0 || j == res[1]) abc[2] = 0.0;  // the poles lie on the spin plane
                        const double theta = 2 * kPi * s;
                        o[0] = abc[0], o[1] = abc[1];
                        o[2] = abc[2] * sw::math::cos(theta), o[3] = abc[2] * sw::math::sin(theta);
                      });
}

MeshData fermat(const Params& p) {
  using C = std::complex<double>;
  const int n = int(p.integer("n", 2, 6));
  const double ymax = p.num("ymax");
  p.require(ymax > 0 && ymax <= 5, "ymax", "must be in (0, 5]");
  const int dnx = std::max(2, 72 / n);
  auto res = p.res(2, {2, 4}, {dnx, 2 * dnx});
  const int nx = res[0], ny = res[1];
  p.require(ny % 2 == 0, "res", "the y axis needs an even count (y = 0 must be a grid line)");
  p.check_budget(2.0 * n * n * nx * ny);
  const int J = ny / 2;  // row of y = 0
  // Grid point (k1, k2, i, j) of patch (k1, k2); canonical representative under the gluing
  // of the x = 0 and x = π/2 edges (derived from the branch of the 2/n-th powers):
  //   x = 0,   y > 0 of (k1, k2)  ~  x = 0,   -y of (k1, k2 + 1)      [z1 = ω^k1 cosh(y)^(2/n)]
  //   x = π/2, y > 0 of (k1, k2)  ~  x = π/2, -y of (k1 - 1, k2)      [z2 = ω^k2 cosh(y)^(2/n)]
  //   x = 0,   y = 0: z = (ω^k1, 0) shared by all k2; x = π/2, y = 0: (0, ω^k2) by all k1.
  struct G {
    int k1, k2, i, j;
  };
  auto canonical = [&](G g) -> G {
    if (g.i == 0) {
      if (g.j == J) return {g.k1, 0, 0, J};
      if (g.j > J) return {g.k1, (g.k2 + 1) % n, 0, ny - g.j};
    } else if (g.i == nx) {
      if (g.j == J) return {0, g.k2, nx, J};
      if (g.j > J) return {(g.k1 + n - 1) % n, g.k2, nx, ny - g.j};
    }
    return g;
  };
  const size_t per_patch = size_t(nx + 1) * (ny + 1);
  std::vector<Index> id(per_patch * n * n, -1);
  MeshData d;
  d.N = 4, d.K = 2;
  // ω^k · c^(2/n), principal branch (Re c >= 0 on the patch), in polar form through sw::math
  // so that every platform builds the same vertices.
  auto root = [&](C c, int k) {
    if (c == C(0)) return C(0);
    const double r = sw::math::pow(sw::math::hypot(c.real(), c.imag()), 2.0 / n);
    const double t = 2.0 / n * sw::math::atan2(c.imag(), c.real()) + 2 * kPi * k / n;
    return C(r * sw::math::cos(t), r * sw::math::sin(t));
  };
  // cos and sin of x + iy: (cos x cosh y, −sin x sinh y) and (sin x cosh y, cos x sinh y).
  auto ccos = [](C z) {
    return C(sw::math::cos(z.real()) * sw::math::cosh(z.imag()),
             -sw::math::sin(z.real()) * sw::math::sinh(z.imag()));
  };
  auto csin = [](C z) {
    return C(sw::math::sin(z.real()) * sw::math::cosh(z.imag()),
             sw::math::cos(z.real()) * sw::math::sinh(z.imag()));
  };
  auto vertex = [&](G g) -> Index {
    const G c = canonical(g);
    Index& slot = id[(size_t(c.k1) * n + c.k2) * per_patch + size_t(c.j) * (nx + 1) + c.i];
    if (slot < 0) {
      slot = d.num_vertices();
      const C xi(0.5 * kPi * c.i / nx, ymax * (2.0 * c.j / ny - 1.0));
      const C z1 = root(ccos(xi), c.k1), z2 = root(csin(xi), c.k2);
      d.positions.insert(d.positions.end(), {z1.real(), z1.imag(), z2.real(), z2.imag()});
    }
    return slot;
  };
  auto dist2 = [&](Index a, Index b) {
    double s = 0;
    for (int q = 0; q < 4; ++q) {
      const double e = d.positions[4 * size_t(a) + q] - d.positions[4 * size_t(b) + q];
      s += e * e;
    }
    return s;
  };
  d.simplices.reserve(size_t(n) * n * nx * ny * 6);
  for (int k1 = 0; k1 < n; ++k1)
    for (int k2 = 0; k2 < n; ++k2)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const Index a = vertex({k1, k2, i, j}), b = vertex({k1, k2, i + 1, j});
          const Index c = vertex({k1, k2, i + 1, j + 1}), e = vertex({k1, k2, i, j + 1});
          if (dist2(a, c) <= dist2(b, e))
            d.simplices.insert(d.simplices.end(), {a, b, c, a, c, e});
          else
            d.simplices.insert(d.simplices.end(), {a, b, e, b, c, e});
        }
  return d;
}

}  // namespace sw::shapes::gen
