// Frame machinery (walk/rotation.hpp): Eq. (1), hinge rotation, minimal rotation between
// k-planes, geodesic frame interpolation. Oracles: orthonormality, exact images of vectors,
// principal angles of known planes, the SO(N) geodesic's constant speed.
#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/rotation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sw;
using namespace sw::walk;

namespace {

Mat random_rotation(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Mat m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = g(rng);
  orthonormalize_rows(m);
  if (m.determinant() < 0) m.row(0) *= -1;
  return m;
}

Vec random_unit(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = g(rng);
  return v.normalized();
}

}  // namespace

TEST(WalkRotation, Eq1TakesBOntoA) {
  std::mt19937 rng(1);
  for (int n : {3, 4, 6}) {
    Vec a = random_unit(n, rng);
    Vec c = random_unit(n, rng);
    c = (c - c.dot(a) * a).normalized();
    const double th = 0.7;
    const Vec b = std::cos(th) * a + std::sin(th) * c;
    Mat g = Mat::Identity(n, n);
    plane_rotation(g, a, c, th);
    EXPECT_LT((g * b - a).norm(), 1e-15 * 10);
    EXPECT_LT(orthonormality_error(g), 1e-15);
    // Eq. (1) verbatim on a random vector.
    const Vec x = random_unit(n, rng);
    const double xa = a.dot(x), xc = c.dot(x);
    const Vec eq1 = x - a * xa - c * xc + a * (std::cos(th) * xa + std::sin(th) * xc) +
                    c * (-std::sin(th) * xa + std::cos(th) * xc);
    EXPECT_LT((g * x - eq1).norm(), 1e-15 * 10);
  }
}

TEST(WalkRotation, HingeTakesFromOntoToAndFixesHinge) {
  std::mt19937 rng(2);
  for (int n : {3, 4, 5}) {
    for (int trial = 0; trial < 20; ++trial) {
      Vec e = random_unit(n, rng);  // hinge (edge) direction
      Vec a = random_unit(n, rng), b = random_unit(n, rng);
      a = (a - a.dot(e) * e).normalized();
      b = (b - b.dot(e) * e).normalized();
      const Rotation r = hinge_rotation(b, a);
      ASSERT_EQ(r.planes.size(), 1u);
      EXPECT_LT((r.apply(b) - a).norm(), 1e-14);
      EXPECT_LT((r.apply(e) - e).norm(), 1e-14);
      EXPECT_NEAR(r.planes[0].angle, std::acos(std::clamp(a.dot(b), -1.0, 1.0)), 1e-7);
      // Half-way: angle halves.
      EXPECT_NEAR(r.apply(b, 0.5).dot(b), std::cos(r.planes[0].angle / 2), 1e-14);
      Mat f = random_rotation(n, rng);
      Mat f2 = f;
      r.apply_left(f2);
      EXPECT_LT((f2 - r.matrix(n) * f).norm(), 1e-13);
      Mat f3 = f;
      r.apply_right(f3);
      EXPECT_LT((f3 - f * r.matrix(n)).norm(), 1e-13);
    }
  }
}

TEST(WalkRotation, HingeParallelIsIdentityAntiParallelIsPi) {
  Vec a = Vec::Unit(4, 0);
  EXPECT_TRUE(hinge_rotation(a, a).is_identity());
  const Vec fb = Vec::Unit(4, 2);
  const Rotation r = hinge_rotation(-a, a, fb);
  ASSERT_EQ(r.planes.size(), 1u);
  EXPECT_LT((r.apply(-a) - a).norm(), 1e-15);
  EXPECT_LT((r.apply(Vec::Unit(4, 1)) - Vec::Unit(4, 1)).norm(), 1e-15);  // hinge ⟂ fallback
  EXPECT_THROW(hinge_rotation(Vec::Zero(3), Vec::Unit(3, 0)), ArgumentError);
  EXPECT_THROW(hinge_rotation(Vec::Unit(3, 0), Vec::Unit(4, 0)), ArgumentError);
}

TEST(WalkRotation, MinimalRotationBetweenPlanesKnownAngles) {
  // Planes in R^5 with principal angles 0.3 and 1.1: U = span(e0, e1),
  // V = span(cos .3 e0 + sin .3 e2, cos 1.1 e1 + sin 1.1 e3).
  Mat u = Mat::Zero(5, 2), v = Mat::Zero(5, 2);
  u(0, 0) = 1;
  u(1, 1) = 1;
  v(0, 0) = std::cos(0.3);
  v(2, 0) = std::sin(0.3);
  v(1, 1) = std::cos(1.1);
  v(3, 1) = std::sin(1.1);
  Vec ang;
  const Rotation r = minimal_rotation(u, v, &ang);
  EXPECT_NEAR(ang(0), 0.3, 1e-14);
  EXPECT_NEAR(ang(1), 1.1, 1e-14);
  const Mat g = r.matrix(5);
  EXPECT_LT(orthonormality_error(g), 1e-14);
  // Image of U is V (projector equality), e4 fixed.
  const Mat gu = g * u;
  EXPECT_LT((gu * gu.transpose() - v * v.transpose()).norm(), 1e-14);
  EXPECT_LT((g * Vec::Unit(5, 4) - Vec::Unit(5, 4)).norm(), 1e-15);
  // Minimal: total angle equals the sum of principal angles.
  EXPECT_NEAR(r.total_angle(), 1.4, 1e-14);
}

TEST(WalkRotation, MinimalRotationRandomPlanes) {
  std::mt19937 rng(3);
  for (int n : {3, 4, 7}) {
    for (int k : {1, 2, 3}) {
      if (k >= n) continue;
      Mat u = random_rotation(n, rng).topRows(k).transpose();
      Mat v = random_rotation(n, rng).topRows(k).transpose();
      const Mat g = minimal_rotation(u, v).matrix(n);
      const Mat gu = g * u;
      EXPECT_LT((gu * gu.transpose() - v * v.transpose()).norm(), 1e-13) << n << " " << k;
      EXPECT_LT(orthonormality_error(g), 1e-14);
      EXPECT_GT(g.determinant(), 0);
    }
  }
}

TEST(WalkRotation, GeodesicInterpolationEndpointsAndConstantSpeed) {
  std::mt19937 rng(4);
  for (int n : {3, 4, 5, 8}) {
    const Mat a = random_rotation(n, rng), b = random_rotation(n, rng);
    const FrameGeodesic geo(a, b);
    EXPECT_EQ(geo.frame_at(0), a);
    EXPECT_EQ(geo.frame_at(1), b);
    // Applying the full rotation reproduces the end frame.
    Mat f = a;
    geo.rotation().apply_left(f);
    EXPECT_LT((f - b).norm(), 1e-12) << n;
    // Constant speed: distance(a, frame_at(t)) = t · angle.
    for (double t : {0.25, 0.5, 0.9}) {
      const Mat ft = geo.frame_at(t);
      EXPECT_LT(orthonormality_error(ft), 1e-13);
      EXPECT_NEAR(FrameGeodesic(a, ft).angle(), t * geo.angle(), 1e-10) << n << " " << t;
    }
  }
}

TEST(WalkRotation, GeodesicHalfTurnAndOrientation) {
  // Rotation by π in the x–y plane: Schur gives two −1 eigenvalues, paired into one plane.
  Mat b = Mat::Identity(4, 4);
  b(0, 0) = -1;
  b(1, 1) = -1;
  const FrameGeodesic geo(Mat::Identity(4, 4), b);
  EXPECT_NEAR(geo.angle(), M_PI, 1e-14);
  const Mat mid = geo.frame_at(0.5);
  EXPECT_NEAR(std::abs(mid(0, 1)), 1.0, 1e-14);
  Mat refl = Mat::Identity(3, 3);
  refl(2, 2) = -1;
  EXPECT_THROW(FrameGeodesic(Mat::Identity(3, 3), refl), ArgumentError);
}

TEST(WalkRotation, KeepOrthonormalBoundsDrift) {
  std::mt19937 rng(5);
  const int n = 5;
  Mat f = Mat::Identity(n, n);
  int since = 0;
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    Vec a = random_unit(n, rng), c = random_unit(n, rng);
    c = (c - c.dot(a) * a).normalized();
    plane_rotation(f, a, c, 0.1 + 1e-3 * (i % 100));
    keep_orthonormal(f, since);
    worst = std::max(worst, orthonormality_error(f));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_TRUE(f.allFinite());
}
