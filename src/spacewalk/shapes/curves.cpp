// Built-in curves (K = 1): knots in R^3, curves on S³ ⊂ R^4, planar self-intersecting curves.
#include <spacewalk/core/math.hpp>
#include <spacewalk/shapes/detail/catalog.hpp>
#include <spacewalk/shapes/grid.hpp>

#include <cmath>
#include <numbers>
#include <numeric>

namespace sw::shapes::gen {
namespace {

constexpr double kPi = std::numbers::pi;

int curve_res(const Params& p, int min_n) {
  const int n = p.res(1, {min_n})[0];
  p.check_budget(n);
  return n;
}

// Closed curves sample s = (i + 1/2)/n so self-intersection points of planar curves (which
// sit at "round" parameters) are never two coincident vertices.
double closed_param(double s, int n) {
  return s + 0.5 / n;
}

}  // namespace

MeshData trefoil(const Params& p) {
  const int n = curve_res(p, 3);
  return grid_curve(n, true, 3, [&](double s, double* o) {
    const double t = 2 * kPi * closed_param(s, n);
    o[0] = sw::math::sin(t) + 2 * sw::math::sin(2 * t),
    o[1] = sw::math::cos(t) - 2 * sw::math::cos(2 * t), o[2] = -sw::math::sin(3 * t);
  });
}

MeshData torus_knot(const Params& p) {
  const long long P = p.integer("p", 1, 1000), Q = p.integer("q", 1, 1000);
  p.require(std::gcd(P, Q) == 1, "q", "p and q must be coprime (else the curve retraces itself)");
  const double R = p.num("R"), r = p.num("r");
  p.require(r > 0, "r", "must be > 0");
  p.require(R > r, "R", "must be > r");
  const int n = curve_res(p, 3);
  return grid_curve(n, true, 3, [&](double s, double* o) {
    const double t = 2 * kPi * closed_param(s, n), rho = R + r * sw::math::cos(Q * t);
    o[0] = rho * sw::math::cos(P * t), o[1] = rho * sw::math::sin(P * t),
    o[2] = r * sw::math::sin(Q * t);
  });
}

MeshData helix(const Params& p) {
  const double r = p.num("radius"), pitch = p.num("pitch"), turns = p.num("turns");
  p.require(r > 0, "radius", "must be > 0");
  p.require(turns > 0 && turns <= 1e6, "turns", "must be in (0, 1e6]");
  const int n = curve_res(p, 1);
  return grid_curve(n, false, 3, [&](double s, double* o) {
    const double t = 2 * kPi * turns * s;
    o[0] = r * sw::math::cos(t), o[1] = r * sw::math::sin(t), o[2] = pitch * turns * s;
  });
}

MeshData s3_curve(const Params& p) {
  const long long P = p.integer("p", 0, 1000), Q = p.integer("q", 0, 1000);
  p.require(std::gcd(P, Q) == 1, "q", "p and q must be coprime (else the curve retraces itself)");
  const int n = curve_res(p, 3);
  const double k = 1 / std::sqrt(2.0);
  return grid_curve(n, true, 4, [&](double s, double* o) {
    const double t = 2 * kPi * closed_param(s, n);
    o[0] = k * sw::math::cos(P * t), o[1] = k * sw::math::sin(P * t),
    o[2] = k * sw::math::cos(Q * t), o[3] = k * sw::math::sin(Q * t);
  });
}

MeshData hopf_fiber(const Params& p) {
  const double theta = p.num("theta"), phi = p.num("phi");
  p.require(theta >= 0 && theta <= kPi, "theta", "must be in [0, π]");
  const int m = int(p.integer("fibers", 1, 1000));
  p.require(m == 1 || (theta > 0 && theta < kPi), "fibers",
            "several fibres need 0 < theta < π (else their base points coincide)");
  const int n = curve_res(p, 3);
  p.check_budget(double(n) * m);
  MeshData d;
  d.N = 4, d.K = 1;
  for (int f = 0; f < m; ++f) {
    const double ph = phi + 2 * kPi * f / m;
    MeshData c = grid_curve(n, true, 4, [&](double s, double* o) {
      // (z1, z2) = (e^{it} cos(θ/2), e^{i(t-φ)} sin(θ/2)): Hopf map 2 z1 z̄2, |z1|²-|z2|²
      // gives the base point (sin θ cos φ, sin θ sin φ, cos θ).
      const double t = 2 * kPi * s;
      o[0] = sw::math::cos(theta / 2) * sw::math::cos(t),
      o[1] = sw::math::cos(theta / 2) * sw::math::sin(t);
      o[2] = sw::math::sin(theta / 2) * sw::math::cos(t - ph),
      o[3] = sw::math::sin(theta / 2) * sw::math::sin(t - ph);
    });
    const Index off = d.num_vertices();
    d.positions.insert(d.positions.end(), c.positions.begin(), c.positions.end());
    for (Index v : c.simplices) d.simplices.push_back(v + off);
  }
  return d;
}

MeshData figure8_curve(const Params& p) {
  const double a = p.num("a");
  p.require(a > 0, "a", "must be > 0");
  const int n = curve_res(p, 3);
  return grid_curve(n, true, 2, [&](double s, double* o) {
    const double t = 2 * kPi * closed_param(s, n);
    o[0] = a * sw::math::sin(t), o[1] = a * sw::math::sin(t) * sw::math::cos(t);
  });
}

MeshData trochoid(const Params& p) {
  const long long R = p.integer("R", 1, 1000), r = p.integer("r", 1, 1000);
  const double dd = p.num("d");
  p.require(r < R, "r", "must be < R");
  p.require(dd > 0, "d", "must be > 0");
  const int n = curve_res(p, 3);
  // Closes after r / gcd(R, r) turns of the rolling circle's centre.
  const double turns = double(r / std::gcd(R, r));
  return grid_curve(n, true, 2, [&](double s, double* o) {
    const double t = 2 * kPi * turns * closed_param(s, n);
    const double k = double(R - r) / double(r);
    o[0] = (R - r) * sw::math::cos(t) + dd * sw::math::cos(k * t);
    o[1] = (R - r) * sw::math::sin(t) - dd * sw::math::sin(k * t);
  });
}

}  // namespace sw::shapes::gen
