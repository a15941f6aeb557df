// Hanson's rolling ball, 3D and N-D (see rolling_ball.hpp).
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/rolling_ball.hpp>

#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <cmath>

namespace sw::walk {

namespace {

/// M = I + (c − 1)(u uᵀ + h hᵀ) + s (u hᵀ − h uᵀ) for orthonormal u, h (Graphics Gems form).
Mat plane_roll(const Vec& u, const Vec& h, double c, double s) {
  const int n = static_cast<int>(u.size());
  Mat m = Mat::Identity(n, n);
  m += (c - 1.0) * (u * u.transpose() + h * h.transpose());
  m += s * (u * h.transpose() - h * u.transpose());
  return m;
}

}  // namespace

Mat3 rolling_ball(double dx, double dy, double radius, bool z_towards_viewer) {
  Vec d(2);
  d << dx, dy;
  Mat3 m = rolling_ball_nd(3, d, radius, 2);
  if (!z_towards_viewer) {  // S M S with S = diag(1, 1, −1)
    m.row(2) *= -1.0;
    m.col(2) *= -1.0;
  }
  return m;
}

Mat rolling_ball_nd(int n, const Vec& drag, double radius, int hidden) {
  if (n < 2) throw ArgumentError("rolling ball: dimension must be >= 2");
  const int k = static_cast<int>(drag.size());
  if (k < 1 || hidden < k || hidden >= n)
    throw ArgumentError("rolling ball: hidden axis " + std::to_string(hidden) +
                        " must lie outside the drag axes 0.." + std::to_string(k - 1) +
                        " and below the dimension " + std::to_string(n));
  if (!(radius > 0) || !std::isfinite(radius))
    throw ArgumentError("rolling ball: radius must be positive and finite");
  if (!drag.allFinite()) throw ArgumentError("rolling ball: drag must be finite");
  const double r = drag.norm();
  if (r == 0) return Mat::Identity(n, n);
  const double big_d = sw::math::hypot(radius, r);
  Vec u = Vec::Zero(n);
  u.head(k) = drag / r;
  const Vec h = Vec::Unit(n, hidden);
  return plane_roll(u, h, radius / big_d, r / big_d);
}

Mat axis_plane_rotation(int n, int a, int b, double radians) {
  if (a < 0 || b < 0 || a >= n || b >= n || a == b)
    throw ArgumentError("rotation plane " + axis_name(a) + axis_name(b) +
                        ": needs two different axes below " + std::to_string(n));
  // Rows r_a ← c r_a + s r_b: the plane roll that turns e_b towards e_a on columns.
  return plane_roll(Vec::Unit(n, a), Vec::Unit(n, b), sw::math::cos(radians),
                    sw::math::sin(radians));
}

}  // namespace sw::walk
