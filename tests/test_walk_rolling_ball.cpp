// Hanson's rolling ball (3D and N-D): the formula's matrix is a rotation, rolls the point under
// the palm as the formula says, agrees with the |d|/R small-angle law to first order; the N-D
// ball turns exactly the plane of the drag direction and the hidden axis.
#include <spacewalk/core/axes.hpp>
#include <spacewalk/walk/rolling_ball.hpp>

#include <spacewalk/core/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sw;
using namespace sw::walk;

namespace {

void expect_rotation(const Mat& m, const std::string& what) {
  EXPECT_LT(orthonormality_error(m), 1e-14) << what;
  EXPECT_NEAR(m.determinant(), 1.0, 1e-13) << what;
}

}  // namespace

TEST(RollingBall, HansonMatrixIsARotationAboutThePerpendicularAxis) {
  const double R = 150;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-400, 400);
  for (int k = 0; k < 200; ++k) {
    const double dx = u(rng), dy = u(rng), r = std::hypot(dx, dy);
    const Mat3 m = rolling_ball(dx, dy, R);
    expect_rotation(m, "3D ball");
    // The axis (−dy, dx, 0) is fixed; cos θ = R / √(R² + r²) is the trace law (1 + 2 cos θ).
    const Vec3 axis(-dy / r, dx / r, 0);
    EXPECT_LT((m * axis - axis).norm(), 1e-14);
    EXPECT_NEAR((m.trace() - 1) / 2, R / std::hypot(R, r), 1e-14);
    // The point facing the viewer, (0, 0, R), rolls to the direction of (dx, dy, R).
    const Vec3 top = m * Vec3(0, 0, R);
    EXPECT_LT((top - R * Vec3(dx, dy, R) / std::hypot(R, r)).norm(), 1e-11);
    // Hanson's printed entries.
    const double c = R / std::hypot(R, r), s = r / std::hypot(R, r);
    EXPECT_NEAR(m(0, 0), c + (dy / r) * (dy / r) * (1 - c), 1e-14);
    EXPECT_NEAR(m(0, 1), -(dx / r) * (dy / r) * (1 - c), 1e-14);
    EXPECT_NEAR(m(0, 2), (dx / r) * s, 1e-14);
    EXPECT_NEAR(m(2, 1), -(dy / r) * s, 1e-14);
    EXPECT_NEAR(m(2, 2), c, 1e-14);
    // Gaze-into-the-screen coordinates: the front point (0, 0, −R) follows the drag.
    const Mat3 g = rolling_ball(dx, dy, R, false);
    expect_rotation(g, "gaze-in ball");
    EXPECT_LT((g * Vec3(0, 0, -R) - R * Vec3(dx, dy, -R) / std::hypot(R, r)).norm(), 1e-11);
  }
  EXPECT_EQ(rolling_ball(0, 0, R), Mat3::Identity());
  EXPECT_THROW(rolling_ball(1, 1, 0), ArgumentError);
  EXPECT_THROW(rolling_ball(NAN, 1, 10), ArgumentError);
}

TEST(RollingBall, SmallDragsAgreeWithTheLinearLawToFirstOrder) {
  // θ = atan(r/R) = r/R − (r/R)³/3 + …: the difference to the rotation by r/R is third order.
  const double R = 100, dx = 3, dy = -4;  // r = 5
  double prev = 0;
  for (int k = 0; k < 5; ++k) {
    const double e = std::ldexp(1.0, -k);
    const double r = 5 * e;
    const Vec3 axis(-dy / 5, dx / 5, 0);
    const Mat3 lin = Eigen::AngleAxisd(r / R, axis).toRotationMatrix();
    const double err = (rolling_ball(dx * e, dy * e, R) - lin).norm();
    EXPECT_NEAR(err, std::pow(r / R, 3) / 3 * std::sqrt(2.0), 0.05 * std::pow(r / R, 3));
    if (k > 0) {
      EXPECT_NEAR(prev / err, 8.0, 0.1);  // halving the drag: 2³
    }
    prev = err;
  }
}

TEST(RollingBall, NdDragAlongXTurnsExactlyTheXHiddenPlane) {
  const double R = 250;
  for (int n : {4, 5, 7})
    for (int hidden = 3; hidden < n; ++hidden) {
      Vec d = Vec::Zero(2);
      d(0) = 80;
      const Mat m = rolling_ball_nd(n, d, R, hidden);
      expect_rotation(m, "x drag");
      const double th = std::atan(80 / R);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          double want = i == j ? 1.0 : 0.0;
          if ((i == 0 || i == hidden) && (j == 0 || j == hidden))
            want = i == j ? std::cos(th) : (i == 0 ? std::sin(th) : -std::sin(th));
          EXPECT_NEAR(m(i, j), want, 1e-15) << n << " " << hidden << " " << i << j;
        }
      // Same as the named plane rotation "x<hidden>".
      EXPECT_LT((m - axis_plane_rotation(n, 0, hidden, th)).norm(), 1e-15);
    }
}

TEST(RollingBall, NdDiagonalDragTurnsThePlaneOfTheDragAndTheHiddenAxis) {
  const double R = 250;
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int n : {4, 5, 6}) {
    for (int k = 0; k < 30; ++k) {
      Vec d(k % 2 ? 3 : 2);  // screen drags (x, y) and (x, y, z)
      for (int i = 0; i < d.size(); ++i) d(i) = 200 * g(rng);
      const int hidden = 3 + k % (n - 3);
      const Mat m = rolling_ball_nd(n, d, R, hidden);
      expect_rotation(m, "diagonal drag");
      Vec u = Vec::Zero(n);
      u.head(d.size()) = d.normalized();
      const Vec h = Vec::Unit(n, hidden);
      const double r = d.norm(), c = R / std::hypot(R, r), s = r / std::hypot(R, r);
      // The hidden axis rolls towards the drag direction by θ, and u away from it.
      EXPECT_LT((m * h - (c * h + s * u)).norm(), 1e-14);
      EXPECT_LT((m * u - (c * u - s * h)).norm(), 1e-14);
      // Everything orthogonal to span(u, h) stays put.
      for (int t = 0; t < 5; ++t) {
        Vec v(n);
        for (int i = 0; i < n; ++i) v(i) = g(rng);
        v -= v.dot(u) * u + v.dot(h) * h;
        EXPECT_LT((m * v - v).norm(), 1e-13 * v.norm());
      }
    }
  }
  // 3D ball = N-D ball with the gaze as the hidden axis.
  Vec d(2);
  d << 30, -70;
  EXPECT_LT((rolling_ball_nd(3, d, 90, 2) - Mat(rolling_ball(30, -70, 90))).norm(), 1e-15);
  EXPECT_THROW(rolling_ball_nd(4, d, 90, 1), ArgumentError);  // hidden inside the drag axes
  EXPECT_THROW(rolling_ball_nd(4, d, 90, 4), ArgumentError);  // beyond N
}

TEST(RollingBall, AxisPairsByName) {
  EXPECT_EQ(parse_axis_pair("xw"), std::make_pair(0, 3));
  EXPECT_EQ(parse_axis_pair("yw"), std::make_pair(1, 3));
  EXPECT_EQ(parse_axis_pair("zw"), std::make_pair(2, 3));
  EXPECT_EQ(parse_axis_pair("xv"), std::make_pair(0, 4));
  EXPECT_EQ(parse_axis_pair("zu"), std::make_pair(2, 5));
  EXPECT_EQ(parse_axis_pair("wv"), std::make_pair(3, 4));
  EXPECT_EQ(parse_axis_pair("e2,e17"), std::make_pair(2, 17));
  for (int k = 0; k < 20; ++k) {
    const auto p = parse_axis_pair(axis_name(k) + "," + axis_name(k + 1));
    EXPECT_EQ(p, std::make_pair(k, k + 1));
  }
  for (const char* bad : {"xx", "ab", "x", "xyz", "", "e,e1", "x,", "e1,e1"})
    EXPECT_THROW(parse_axis_pair(bad), ArgumentError) << bad;
  // Rows a, b of a frame become cos·r_a + sin·r_b and −sin·r_a + cos·r_b.
  const Mat g = axis_plane_rotation(5, 1, 4, 0.3);
  EXPECT_NEAR(g(1, 1), std::cos(0.3), 1e-15);
  EXPECT_NEAR(g(1, 4), std::sin(0.3), 1e-15);
  EXPECT_NEAR(g(4, 1), -std::sin(0.3), 1e-15);
  expect_rotation(g, "axis plane");
  EXPECT_THROW(axis_plane_rotation(4, 0, 4, 0.1), ArgumentError);
}
