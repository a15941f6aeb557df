// Curve walker (paper §2): mathematics as the oracle — analytic curvature and torsion of the
// helix, turning numbers of planar closed curves, orthonormality over 10^6 vertices, and the
// defining condition of every mode at every vertex.
#include <spacewalk/walk/curve.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr double kPi = std::numbers::pi;

/// Polyline through f(s) for s_k = s0 + k (s1 - s0)/n; closed curves reuse vertex 0.
SimplicialComplex make_curve(int N, int n, double s0, double s1, bool closed,
                             const std::function<Vec(double)>& f) {
  MeshData d;
  d.N = N;
  d.K = 1;
  const int nv = closed ? n : n + 1;
  for (int k = 0; k < nv; ++k) {
    Vec p = f(s0 + (s1 - s0) * k / n);
    for (int i = 0; i < N; ++i) d.positions.push_back(p(i));
  }
  for (int k = 0; k < n; ++k) {
    d.simplices.push_back(k);
    d.simplices.push_back(closed ? (k + 1) % n : k + 1);
  }
  d.name = "test-curve";
  return SimplicialComplex::build(std::move(d));
}

double total_length(const SimplicialComplex& c) {
  double L = 0;
  for (Index s = 0; s < c.num_simplices(); ++s)
    L += (c.position(c.simplex(s)[1]) - c.position(c.simplex(s)[0])).norm();
  return L;
}

Vec helix(double s, double r, double c) {
  return Vec3(r * std::cos(s), r * std::sin(s), c * s);
}

Vec torus_knot3(double t) {  // (2,3) torus knot in R^3
  const double r = 2 + std::cos(3 * t);
  return Vec3(r * std::cos(2 * t), r * std::sin(2 * t), std::sin(3 * t));
}

Vec s3_curve(double t) {  // (3,5) torus knot on the Clifford torus of S^3 ⊂ R^4
  Vec v(4);
  v << std::cos(3 * t), std::sin(3 * t), std::cos(5 * t), std::sin(5 * t);
  return v / std::sqrt(2.0);
}

Vec curve5(double t) {  // a closed curve in R^5 with all curvatures non-zero
  Vec v(5);
  v << std::cos(t), std::sin(t), 0.5 * std::cos(2 * t), 0.5 * std::sin(3 * t),
      0.3 * std::cos(5 * t + 0.2);
  return v;
}

/// Curvature and torsion of the Screen2D frames recorded on a helix of n segments per turn.
void helix_kappa_tau(int n, double* kappa_err, double* tau_err) {
  const double r = 1.0, c = 0.5;
  const double kappa = r / (r * r + c * c), tau = c / (r * r + c * c);
  auto curve =
      make_curve(3, 3 * n, 0, 3 * 2 * kPi, false, [&](double s) { return helix(s, r, c); });
  const double h = (curve.position(1) - curve.position(0)).norm();
  CurveWalkOptions o;
  o.mode = CurveMode::kScreen2D;
  o.record_frames = true;
  auto res = walk_curve(curve, {2, 0.5}, 2 * n * h, o);
  ASSERT_EQ(res.stopped, StopReason::kLength);
  ASSERT_GE(res.frames.size(), size_t(10));
  double ke = 0, te = 0;
  for (size_t i = 1; i + 1 < res.frames.size(); ++i) {
    const Mat& f0 = res.frames[i];
    const Mat& f1 = res.frames[i + 1];
    const double k = std::acos(std::clamp(f0.row(0).dot(f1.row(0)), -1.0, 1.0)) / h;
    const double t = std::atan2(-f1.row(2).dot(f0.row(1)), f1.row(2).dot(f0.row(2))) / h;
    ke = std::max(ke, std::abs(k - kappa));
    te = std::max(te, std::abs(t - tau));
  }
  *kappa_err = ke;
  *tau_err = te;
}

}  // namespace

TEST(CurveWalk, HelixFrenetCurvatureAndTorsionConverge) {
  double k1, t1, k2, t2, k3, t3;
  helix_kappa_tau(32, &k1, &t1);
  helix_kappa_tau(64, &k2, &t2);
  helix_kappa_tau(128, &k3, &t3);
  // Second-order discretisation: about 4x per halving of the segment length.
  EXPECT_LT(k2, k1 / 3);
  EXPECT_LT(k3, k2 / 3);
  EXPECT_LT(t2, t1 / 3);
  EXPECT_LT(t3, t2 / 3);
  EXPECT_LT(k3, 2e-3);
  EXPECT_LT(t3, 2e-3);
}

TEST(CurveWalk, PlanarClosedCurveTurningNumber) {
  struct Case {
    std::function<Vec(double)> f;
    int turning;
  };
  const std::vector<Case> cases = {
      {[](double t) { return Vec2(std::cos(t), std::sin(t)); }, 1},
      // limaçon with an inner loop r = 1/2 + cos t: turning number 2
      {[](double t) {
         const double r = 0.5 + std::cos(t);
         return Vec2(r * std::cos(t), r * std::sin(t));
       },
       2},
      // figure eight (lemniscate of Gerono): turning number 0, self-intersecting
      {[](double t) { return Vec2(std::sin(t), std::sin(t) * std::cos(t)); }, 0},
  };
  for (const auto& cs : cases) {
    for (CurveMode m : {CurveMode::kTangent3DAdjust3D, CurveMode::kTangent2D}) {
      auto curve = make_curve(2, 301, 0.1, 0.1 + 2 * kPi, true, cs.f);
      CurveWalkOptions o;
      o.mode = m;
      auto res = walk_curve(curve, {0, 0.5}, total_length(curve), o);
      EXPECT_EQ(res.crossings, 301);
      EXPECT_NEAR(res.turning_angle, 2 * kPi * cs.turning, 1e-9) << to_string(m);
      EXPECT_LT((res.frame.rotation - res.start_frame.rotation).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((res.end_point - res.start_point).norm(), 1e-9);
    }
  }
}

namespace {

/// Point at arc length `s` (≥ 0 forwards, < 0 backwards) from parameter t of segment `seg`
/// along a closed polyline whose segments chain in index order (segment k ends where k+1
/// starts): the arc-length parametrisation, independent of the walker.
Vec point_at_arc_length(const SimplicialComplex& c, Index seg, double t, double s) {
  const Index n = c.num_simplices();
  auto len = [&](Index k) {
    return (c.position(c.simplex(k)[1]) - c.position(c.simplex(k)[0])).norm();
  };
  double u = t * len(seg);  // arc length from vertex 0 of seg
  u += s;
  while (u < 0) seg = (seg + n - 1) % n, u += len(seg);
  while (u > len(seg)) u -= len(seg), seg = (seg + 1) % n;
  const double f = u / len(seg);
  return (1 - f) * c.position(c.simplex(seg)[0]) + f * c.position(c.simplex(seg)[1]);
}

/// Σ of the signed exterior angles (counter-clockwise positive) of a closed planar polyline
/// chained in index order: 2π × its turning number.
double total_exterior_angle(const SimplicialComplex& c) {
  double sum = 0;
  const Index n = c.num_simplices();
  for (Index k = 0; k < n; ++k) {
    const Index k1 = (k + 1) % n;
    const Vec a = c.position(c.simplex(k)[1]) - c.position(c.simplex(k)[0]);
    const Vec b = c.position(c.simplex(k1)[1]) - c.position(c.simplex(k1)[0]);
    sum += std::atan2(a(0) * b(1) - a(1) * b(0), a.dot(b));
  }
  return sum;
}

}  // namespace

TEST(CurveWalk, PlanarFramesAreRightHandedForEveryStartAndDirection) {
  // A clockwise circle and the right-turning starts of the built-in planar curves: a Frenet
  // start frame there is a mirror image unless row 1 is J·T.
  std::vector<SimplicialComplex> curves;
  curves.push_back(make_curve(2, 97, 0, 2 * kPi, true,
                              [](double t) { return Vec2(std::cos(-t), std::sin(-t)); }));
  curves.push_back(SimplicialComplex::build(shapes::make_shape("figure8-curve")));
  curves.push_back(SimplicialComplex::build(shapes::make_shape("trochoid")));
  for (const auto& c : curves) {
    const Index n = c.num_simplices();
    for (Index k = 0; k < n; ++k)  // the oracles below assume index-ordered chaining
      ASSERT_EQ(c.simplex(k)[1], c.simplex((k + 1) % n)[0]) << c.name();
    double L = 0;
    for (Index k = 0; k < n; ++k)
      L += (c.position(c.simplex(k)[1]) - c.position(c.simplex(k)[0])).norm();
    const double turning = total_exterior_angle(c);
    for (CurveMode m : {CurveMode::kTangent2D, CurveMode::kTangent3DAdjust2D,
                        CurveMode::kTangent3DAdjust3D, CurveMode::kScreen2D})
      for (Index start : {Index(0), n / 3, n / 2, (2 * n) / 3})
        for (double sign : {1.0, -1.0}) {
          CurveWalkOptions o;
          o.mode = m;
          o.record_frames = true;
          CurveStart st;
          st.segment = start;
          st.t = 0.25;
          auto r = walk_curve(c, st, sign * 1.3 * L, o);
          const std::string what = c.name() + " " + to_string(m) + " start " +
                                   std::to_string(start) + (sign > 0 ? " forwards" : " backwards");
          ASSERT_EQ(r.stopped, StopReason::kLength) << what;
          EXPECT_NEAR(r.start_frame.rotation.determinant(), 1.0, 1e-12) << what;
          EXPECT_NEAR(r.frame.rotation.determinant(), 1.0, 1e-12) << what;
          ASSERT_FALSE(r.frames.empty());
          for (const Mat& f : r.frames) ASSERT_NEAR(f.determinant(), 1.0, 1e-12) << what;
          // Row 1 is the left normal of the forward tangent.
          const Vec t = r.frame.rotation.row(0).transpose();
          EXPECT_NEAR(r.frame.rotation(1, 0), -t(1), 1e-12) << what;
          EXPECT_NEAR(r.frame.rotation(1, 1), t(0), 1e-12) << what;
          // The walk itself does not depend on the frame: arc-length parametrisation.
          const Vec expect = point_at_arc_length(c, start, 0.25, sign * 1.3 * L);
          EXPECT_LT((r.end_point - expect).norm(), 1e-9 * L) << what;
          // One full loop forwards turns T by +2π × turning number, backwards by −; the
          // extra 0.3 L is checked by walking exactly L from the same start.
          auto loop = walk_curve(c, st, sign * L, o);
          EXPECT_NEAR(loop.turning_angle, sign * turning, 1e-9) << what;
        }
  }
}

TEST(CurveWalk, TwoDTangentWalksTheDiagramOfASpaceCurve) {
  // The (2,3) torus knot's x–y diagram winds twice around the axis with monotone angle:
  // turning number 2. 2d-tangent walks the projection only (arc length of the diagram).
  auto curve = make_curve(3, 400, 0, 2 * kPi, true, torus_knot3);
  CurveWalkOptions o;
  o.mode = CurveMode::kTangent2D;
  o.record_frames = true;
  CurveStart st{0, 0.0};
  st.plane = Mat::Zero(3, 2);
  st.plane(0, 0) = st.plane(1, 1) = 1;
  CurveWalker w(curve, o);
  st.t = 0.5;
  w.reset(st);
  double diagram = 0;
  for (Index s = 0; s < curve.num_simplices(); ++s) diagram += w.metric_length(s);
  auto res = w.walk(diagram);
  EXPECT_EQ(res.crossings, 400);
  EXPECT_NEAR(res.turning_angle, 4 * kPi, 1e-9);
  for (const Mat& f : res.frames) {
    EXPECT_NEAR(std::abs(f(2, 2)), 1.0, 1e-12);  // gaze row stays the z axis
    EXPECT_NEAR(f(0, 2), 0.0, 1e-12);            // screen line inside the x–y plane
  }
}

TEST(CurveWalk, EveryModeSatisfiesItsConditionAtEveryVertex) {
  struct Curve {
    int N;
    std::function<Vec(double)> f;
  };
  const std::vector<Curve> curves = {{3, torus_knot3}, {4, s3_curve}, {5, curve5}};
  struct Mode {
    CurveMode mode;
    bool frenet;
    int choice;
  };
  const std::vector<Mode> modes = {
      {CurveMode::kTangent3DAdjust3D, false, 1}, {CurveMode::kTangent3DAdjust2D, false, 1},
      {CurveMode::kTangent3DAdjust3D, true, 1},  {CurveMode::kTangent3DAdjust3D, true, 2},
      {CurveMode::kTangent3DAdjust3D, true, 3},  {CurveMode::kTangent3DAdjust2D, true, 1},
      {CurveMode::kScreen2D, true, 1},           {CurveMode::kScreen2D, true, 3}};
  for (const auto& cv : curves) {
    auto curve = make_curve(cv.N, 157, 0, 2 * kPi, true, cv.f);
    const int N = cv.N;
    for (const auto& md : modes) {
      CurveWalkOptions o;
      o.mode = md.mode;
      o.frenet = md.frenet;
      o.nd_choice = md.choice;
      o.record_frames = true;
      o.record_transitions = true;
      const std::string tag = to_string(md.mode) + (md.frenet ? " frenet" : "") + " choice " +
                              std::to_string(md.choice) + " N=" + std::to_string(N);
      CurveWalker walker(curve, o);
      walker.reset({3, 0.25});
      auto res = walker.walk(2.5 * total_length(curve));
      const std::vector<CurveTransition>& transitions = walker.last_transitions();
      ASSERT_EQ(res.stopped, StopReason::kLength) << tag;
      ASSERT_EQ(res.frames.size(), transitions.size());
      ASSERT_GT(res.frames.size(), size_t(300));
      for (size_t k = 0; k + 2 < res.path.size() - 1; ++k) {
        const Vec a = (res.path[k + 1] - res.path[k]).normalized();
        const Vec b = (res.path[k + 2] - res.path[k + 1]).normalized();
        const Mat& F = res.frames[k];
        const Mat& F0 = transitions[k].before;
        ASSERT_LT(orthonormality_error(F), 1e-12) << tag;
        // Maximal projection: the tangent lies along the screen line.
        ASSERT_LT((Vec(F.row(0).transpose()) - b).norm(), 1e-12) << tag << " vertex " << k;
        const Mat diff = F - F0;
        if (!md.frenet && md.mode == CurveMode::kTangent3DAdjust3D) {
          // Rotation in the plane of (P, P_edge, P'): vectors orthogonal to a, b are fixed.
          Mat Q(N, 2);
          Q.col(0) = a;
          Q.col(1) = (b - b.dot(a) * a).normalized();
          const Mat proj = Mat::Identity(N, N) - Q * Q.transpose();
          ASSERT_LT((diff * proj).cwiseAbs().maxCoeff(), 1e-12) << tag;
        }
        if (!md.frenet && md.mode == CurveMode::kTangent3DAdjust2D) {
          // Rock about the old tangent, then rotate in the projection plane: everything
          // orthogonal to span(a, old row 1, b) is fixed.
          Mat Q(N, 3);
          Q.col(0) = a;
          Q.col(1) = F0.row(1).transpose();
          Q.col(2) = b;
          Eigen::HouseholderQR<Mat> qr(Q);
          const Mat U = qr.householderQ() * Mat::Identity(N, 3);
          const Mat proj = Mat::Identity(N, N) - U * U.transpose();
          ASSERT_LT((diff * proj).cwiseAbs().maxCoeff(), 1e-12) << tag;
        }
        if (md.frenet) {
          // The discrete Frenet normal lies in the projection plane (on screen y).
          Vec n = (b - a) - (b - a).dot(b) * b;
          ASSERT_GT(n.norm(), 1e-6);
          n.normalize();
          const double y = F.row(1).dot(n);
          ASSERT_NEAR(std::abs(y), 1.0, 1e-12) << tag;
          if (md.mode == CurveMode::kScreen2D) {
            ASSERT_NEAR(y, 1.0, 1e-12) << tag;
            if (N == 3) {
              const Vec3 B = Vec3(b.head<3>()).cross(Vec3(n.head<3>()));
              ASSERT_LT((Vec3(F.row(2).transpose()) - B).norm(), 1e-12) << tag;
            } else if (k >= 1) {
              Vec a0 = (res.path[k] - res.path[k - 1]).normalized();
              a0 -= a0.dot(b) * b;
              a0 -= a0.dot(n) * n;
              ASSERT_NEAR(F.row(2).dot(a0.normalized()), 1.0, 1e-10) << tag;
            }
          }
          // All N-D choices rotate inside the 3-simplex subspace S = span(old x, old y, b).
          Mat Q(N, 3);
          Q.col(0) = F0.row(0).transpose();
          Q.col(1) = F0.row(1).transpose();
          Q.col(2) = b;
          Eigen::HouseholderQR<Mat> qr(Q);
          const Mat U = qr.householderQ() * Mat::Identity(N, 3);
          const Mat proj = Mat::Identity(N, N) - U * U.transpose();
          if (md.mode != CurveMode::kScreen2D || N == 3) {
            ASSERT_LT((diff * proj).cwiseAbs().maxCoeff(), 1e-12) << tag;
          }
        }
        // Animation: the path starts and ends at the right frames and stays orthonormal.
        const auto& tr = transitions[k];
        ASSERT_LT((tr.frame_at(0) - F0).cwiseAbs().maxCoeff(), 1e-12);
        ASSERT_LT((tr.frame_at(1) - F).cwiseAbs().maxCoeff(), 1e-12);
        ASSERT_LT(orthonormality_error(tr.frame_at(0.37)), 1e-12);
        if (md.choice == 3 && md.frenet) {
          // Geodesic: the rotation from t=0 to 1/2 equals the rotation from 1/2 to 1.
          const Mat m = tr.frame_at(0.5);
          ASSERT_LT((m * F0.transpose() - F * m.transpose()).cwiseAbs().maxCoeff(), 1e-10);
        }
      }
    }
  }
}

TEST(CurveWalk, EasedRotationIsLinearInTheAngle) {
  auto curve = make_curve(3, 40, 0, 2 * kPi, true, torus_knot3);
  CurveWalkOptions o;
  o.record_transitions = true;
  CurveWalker walker(curve, o);
  walker.reset({0, 0.5});
  walker.walk(5.0);
  ASSERT_GT(walker.last_transitions().size(), size_t(3));
  const auto& tr = walker.last_transitions()[1];
  const Vec a = tr.before.row(0).transpose(), b = tr.after.row(0).transpose();
  const double theta = std::acos(a.dot(b));
  for (double t : {0.25, 0.5, 0.75}) {
    const Vec x = tr.frame_at(t).row(0).transpose();
    EXPECT_NEAR(std::acos(std::clamp(x.dot(a), -1.0, 1.0)), t * theta, 1e-12);
  }
}

TEST(CurveWalk, FramesOrthonormalAfterAMillionVertices) {
  struct Case {
    int N;
    std::function<Vec(double)> f;
    CurveMode mode;
    bool frenet;
    int choice;
  };
  const std::vector<Case> cases = {
      {3, torus_knot3, CurveMode::kTangent3DAdjust3D, true, 1},
      {3, torus_knot3, CurveMode::kScreen2D, true, 1},
      {4, s3_curve, CurveMode::kTangent3DAdjust3D, true, 3},
      {4, s3_curve, CurveMode::kTangent3DAdjust2D, false, 1},
  };
  for (const auto& cs : cases) {
    auto curve = make_curve(cs.N, 100, 0, 2 * kPi, true, cs.f);
    CurveWalkOptions o;
    o.mode = cs.mode;
    o.frenet = cs.frenet;
    o.nd_choice = cs.choice;
    o.record_path = false;
    const double L = total_length(curve);
    auto res = walk_curve(curve, {0, 0.5}, L * 10000.0 + 1e-3 * L / 100, o);
    EXPECT_EQ(res.stopped, StopReason::kLength);
    EXPECT_GE(res.crossings, 1000000);
    EXPECT_TRUE(res.frame.rotation.allFinite());
    EXPECT_LT(orthonormality_error(res.frame.rotation), 1e-12);
    const Index s = res.end.simplex;
    const Vec e = (curve.position(curve.simplex(s)[1]) - curve.position(curve.simplex(s)[0]));
    EXPECT_NEAR(std::abs(res.frame.rotation.row(0).dot(e.normalized())), 1.0, 1e-12);
    EXPECT_EQ(res.end.simplex, 0);
    EXPECT_NEAR(res.end.bary[1], 0.5, 0.01);
  }
}

TEST(CurveWalk, OpenCurveStopsAtItsEndsAndNegativeLengthWalksBack) {
  auto curve = make_curve(3, 50, 0, 2 * kPi, false, [](double s) { return helix(s, 1, 0.5); });
  const double h = (curve.position(1) - curve.position(0)).norm();
  auto fwd = walk_curve(curve, {10, 0.5}, 100.0);
  EXPECT_EQ(fwd.stopped, StopReason::kEndOfCurve);
  EXPECT_NEAR(fwd.length, 39.5 * h, 1e-9);
  EXPECT_LT((fwd.end_point - curve.position(50)).norm(), 1e-12);
  auto back = walk_curve(curve, {10, 0.5}, -100.0);
  EXPECT_EQ(back.stopped, StopReason::kEndOfCurve);
  EXPECT_NEAR(back.length, -10.5 * h, 1e-9);
  EXPECT_LT((back.end_point - curve.position(0)).norm(), 1e-12);
  // Backwards by 2.25 segments: 0.5 to vertex 10, 1 through segment 9, 0.75 into segment 8.
  auto b2 = walk_curve(curve, {10, 0.5}, -2.25 * h);
  EXPECT_EQ(b2.stopped, StopReason::kLength);
  EXPECT_EQ(b2.end.simplex, 8);
  EXPECT_NEAR(b2.end.bary[1], 0.25, 1e-9);
  // Row 0 stays the forward tangent; the travel direction is its negative.
  const Vec e8 = (curve.position(9) - curve.position(8)).normalized();
  EXPECT_LT((Vec(b2.frame.rotation.row(0).transpose()) - e8).norm(), 1e-12);
  EXPECT_LT((b2.end_direction + e8).norm(), 1e-12);
  // Forward then the same distance back returns to the start exactly.
  CurveWalker w(curve);
  w.reset({10, 0.5});
  w.walk(7.3 * h);
  auto r = w.walk(-7.3 * h);
  EXPECT_EQ(w.segment(), 10);
  EXPECT_NEAR(w.parameter(), 0.5, 1e-9);
  EXPECT_LT((r.end_point - (curve.position(10) + curve.position(11)) / 2).norm(), 1e-9);
}

TEST(CurveWalk, SelfIntersectingProjectionIsWalkedByContinuity) {
  // Trefoil in R^3: its x–y diagram crosses itself, the walker never changes branch.
  auto curve = make_curve(3, 120, 0, 2 * kPi, true, torus_knot3);
  auto res = walk_curve(curve, {0, 0.5}, total_length(curve), {});
  ASSERT_EQ(res.path.simplices.size(), size_t(121));
  for (size_t i = 0; i + 1 < res.path.simplices.size(); ++i) {
    const Index s0 = res.path.simplices[i], s1 = res.path.simplices[i + 1];
    EXPECT_EQ((s0 + 1) % 120, s1);
  }
  // A figure eight in R^2 whose crossing IS a shared vertex (4 segments meet): tangent
  // continuity carries the walk straight through on the same branch.
  const int n = 200;
  MeshData d;
  d.N = 2;
  d.K = 1;
  for (int k = 0; k < n; ++k) {
    if (k == n / 2) continue;  // reuse vertex 0 (both at the origin)
    const double t = 2 * kPi * k / n;
    d.positions.push_back(std::sin(t));
    d.positions.push_back(std::sin(t) * std::cos(t));
  }
  auto idx = [&](int k) {
    k %= n;
    return k == n / 2 ? 0 : (k < n / 2 ? k : k - 1);
  };
  for (int k = 0; k < n; ++k) {
    d.simplices.push_back(idx(k));
    d.simplices.push_back(idx(k + 1));
  }
  auto eight = SimplicialComplex::build(std::move(d));
  ASSERT_EQ(eight.num_nonmanifold_facets(), 1);
  auto r8 = walk_curve(eight, {5, 0.5}, total_length(eight), {});
  EXPECT_EQ(r8.branch_choices, 2);
  EXPECT_EQ(r8.crossings, n);
  for (size_t i = 0; i + 1 < r8.path.simplices.size(); ++i)
    EXPECT_EQ((r8.path.simplices[i] + 1) % n, r8.path.simplices[i + 1]) << i;
  EXPECT_NEAR(r8.turning_angle, 0.0, 1e-9);
  EXPECT_LT((r8.end_point - r8.start_point).norm(), 1e-9);
}

TEST(CurveWalk, RejectsBadInput) {
  auto curve = make_curve(3, 10, 0, 1, false, [](double s) { return helix(s, 1, 0.5); });
  EXPECT_THROW(walk_curve(curve, {10, 0.5}, 1.0), ArgumentError);
  EXPECT_THROW(walk_curve(curve, {0, 1.5}, 1.0), ArgumentError);
  CurveWalkOptions o;
  o.mode = CurveMode::kTangent2D;
  o.frenet = true;
  EXPECT_THROW(CurveWalker(curve, o), ArgumentError);
  o = {};
  o.nd_choice = 4;
  EXPECT_THROW(CurveWalker(curve, o), ArgumentError);
  EXPECT_THROW(parse_curve_mode("3d"), ArgumentError);
}

TEST(CurveWalk, BuiltInCurvesInEveryMode) {
  for (const char* spec :
       {"trefoil", "torus-knot", "helix", "s3-curve", "hopf-fiber", "figure8-curve", "trochoid"}) {
    auto c = SimplicialComplex::build(shapes::make_shape(spec));
    for (CurveMode m : {CurveMode::kTangent2D, CurveMode::kTangent3DAdjust2D,
                        CurveMode::kTangent3DAdjust3D, CurveMode::kScreen2D})
      for (int choice : {1, 2, 3}) {
        CurveWalkOptions o;
        o.mode = m;
        o.frenet = m != CurveMode::kTangent2D;
        o.nd_choice = choice;
        o.record_path = false;
        auto r = walk_curve(c, {1, 0.5}, 3 * total_length(c), o);
        const bool open = c.num_boundary_facets() > 0;
        EXPECT_EQ(r.stopped, open ? StopReason::kEndOfCurve : StopReason::kLength) << spec;
        EXPECT_TRUE(r.frame.rotation.allFinite()) << spec;
        EXPECT_LT(orthonormality_error(r.frame.rotation), 1e-12) << spec;
      }
  }
}
