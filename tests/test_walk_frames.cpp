// View frames of surface walks (walk/frames.hpp, walk/walker.hpp): maximal projection after
// every crossing, the three N-D alternatives of §3 (same end state, different paths), the
// flat Clifford torus in R^4, smooth vs facet control (§4), animation, walk vs push.
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/walker.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace sw;
using namespace sw::walk;

namespace {

/// Largest |component k >= first| of the view coordinates of face f's vertices.
double off_plane(const WalkMesh& wm, const ViewFrame& fr, Index f, int first) {
  double worst = 0;
  for (Index v : wm.mesh().simplex(f)) {
    const Vec x = fr.to_view(wm.mesh().position(v));
    for (int k = first; k < x.size(); ++k) worst = std::max(worst, std::abs(x(k)));
  }
  return worst;
}

/// Wraps a FrameTracker and checks the §3 invariants after every crossing.
struct InvariantChecker : WalkObserver {
  FrameTracker tracker;
  const WalkMesh* wm;
  double worst_xy = 0, worst_xyz = 0, worst_orth = 0;
  long long checked = 0;
  InvariantChecker(const WalkMesh& m, ViewFrame f, NdStrategy s)
      : tracker(m, std::move(f), FrameMode::kFacet, s), wm(&m) {}
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    tracker.crossed(f, i, g, j, at);
    const ViewFrame& fr = tracker.frame();
    worst_xy = std::max(worst_xy, off_plane(*wm, fr, g, 2));
    worst_xyz = std::max(worst_xyz, std::max(off_plane(*wm, fr, g, 3), off_plane(*wm, fr, f, 3)));
    worst_orth = std::max(worst_orth, orthonormality_error(fr.rotation));
    ++checked;
  }
  void reached(const SurfacePoint& p) override { tracker.reached(p); }
};

}  // namespace

TEST(WalkFrames, CliffordTorusStraightLinesAllStrategies) {
  const int n = 40, m = 30;
  const auto mesh = walktest::clifford(n, m);
  const WalkMesh wm(mesh);
  const double cu = std::sqrt(2.0) * std::sin(M_PI / n), cv = std::sqrt(2.0) * std::sin(M_PI / m);
  // Development: vertex (i, j) -> (i cu, j cv); the (u, v) parameters are affine in it.
  auto dev = [&](Index f, int local) {
    const auto s = mesh.simplex(f);
    int is[3], js[3];
    for (int k = 0; k < 3; ++k) {
      is[k] = s[k] % n;
      js[k] = s[k] / n;
    }
    int i = is[local], j = js[local];
    if (std::max({is[0], is[1], is[2]}) == n - 1 && i == 0) i = n;
    if (std::max({js[0], js[1], js[2]}) == m - 1 && j == 0) j = m;
    return Vec2(i * cu, j * cv);
  };
  auto dev_point = [&](const SurfacePoint& p) {
    Vec2 x = Vec2::Zero();
    for (int k = 0; k < 3; ++k) x += p.bary[k] * dev(p.face, k);
    return x;
  };
  auto wrap = [](double x, double period) {
    x = std::fmod(x, period);
    if (x > period / 2) x -= period;
    if (x < -period / 2) x += period;
    return x;
  };
  const SurfacePoint start{Index(2 * (5 * n + 7)), Vec3(0.2, 0.5, 0.3)};
  Eigen::Matrix2d P, D;
  P << wm.layout(start.face, 1) - wm.layout(start.face, 0),
      wm.layout(start.face, 2) - wm.layout(start.face, 0);
  D << dev(start.face, 1) - dev(start.face, 0), dev(start.face, 2) - dev(start.face, 0);
  const Eigen::Matrix2d to_dev = D * P.inverse();
  const Vec2 dd = Vec2(std::cos(0.61), std::sin(0.61));
  const Vec2 dl = to_dev.inverse() * dd;
  const double L = 75;
  std::vector<Mat> ends;
  for (NdStrategy s : {NdStrategy::kZWFirst, NdStrategy::kHingeFirst, NdStrategy::kGeodesic}) {
    InvariantChecker chk(wm, ViewFrame{face_frame(wm, start.face), wm.point(start)}, s);
    WalkState st;
    st.at = start;
    st.direction = dl.normalized();
    WalkStats stats;
    sw::walk::walk(wm, st, L, WalkOptions{}, &chk, stats);
    ASSERT_EQ(stats.stopped, StopReason::kLength);
    EXPECT_GE(stats.crossings, 1000);
    const Vec2 expect = dev_point(start) + L * dd, got = dev_point(st.at);
    // Straight line in (u, v): u = 2π x/(n cu), v = 2π y/(m cv).
    EXPECT_NEAR(wrap(got.x() - expect.x(), n * cu) * 2 * M_PI / (n * cu), 0.0, 1e-12) << int(s);
    EXPECT_NEAR(wrap(got.y() - expect.y(), m * cv) * 2 * M_PI / (m * cv), 0.0, 1e-12) << int(s);
    EXPECT_LT(chk.worst_xy, 1e-9) << int(s);
    EXPECT_LT(chk.worst_xyz, 1e-9) << int(s);
    EXPECT_LT(chk.worst_orth, 1e-12) << int(s);
    EXPECT_EQ(chk.checked, stats.crossings);
    ends.push_back(chk.tracker.frame().rotation);
  }
  // Same end state, different paths (frames.hpp).
  EXPECT_LT((ends[0] - ends[1]).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((ends[0] - ends[2]).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(WalkFrames, StrategiesOnCurvedSurfacesInR4) {
  // Klein bottle in R^4: curved and one-sided; every strategy keeps the invariants.
  const auto mesh = walktest::klein(2.0, 1.0, 48, 24);
  const WalkMesh wm(mesh);
  for (NdStrategy s : {NdStrategy::kZWFirst, NdStrategy::kHingeFirst, NdStrategy::kGeodesic}) {
    const SurfacePoint start{17, Vec3(0.3, 0.3, 0.4)};
    InvariantChecker chk(wm, ViewFrame{face_frame(wm, start.face), wm.point(start)}, s);
    WalkState st;
    st.at = start;
    st.direction = WalkMesh::direction_at_angle(0.9);
    WalkStats stats;
    sw::walk::walk(wm, st, 80, WalkOptions{}, &chk, stats);
    EXPECT_EQ(stats.stopped, StopReason::kLength);
    EXPECT_GT(stats.crossings, 300);
    EXPECT_LT(chk.worst_xy, 1e-9) << int(s);
    EXPECT_LT(chk.worst_xyz, 1e-9) << int(s);
    EXPECT_LT(chk.worst_orth, 1e-12);
  }
}

TEST(WalkFrames, TransitionsAnimateBetweenStates) {
  const auto mesh = walktest::klein(2.0, 1.0, 32, 16);
  const WalkMesh wm(mesh);
  const Index f = 40;
  const Index g = mesh.neighbor(f, 0);
  ASSERT_GE(g, 0);
  const Mat r0 = face_frame(wm, f);
  for (NdStrategy s : {NdStrategy::kZWFirst, NdStrategy::kHingeFirst, NdStrategy::kGeodesic}) {
    const FrameTransition t = facet_transition(wm, r0, f, 0, g, mesh.neighbor_facet(f, 0), s);
    EXPECT_EQ(t.frame_at(0), t.before);
    EXPECT_EQ(t.frame_at(1), t.after);
    Mat full = t.before;
    t.path.apply_left(full);
    EXPECT_LT((full - t.after).cwiseAbs().maxCoeff(), 1e-12);
    double prev = 0;
    for (double u = 0.1; u < 1.0; u += 0.1) {
      const Mat fu = t.frame_at(u);
      EXPECT_LT(orthonormality_error(fu), 1e-13);
      // Moves monotonically away from the start frame.
      const double dist = (fu - t.before).norm();
      EXPECT_GT(dist, prev);
      prev = dist;
    }
    if (s == NdStrategy::kGeodesic) {
      // Constant speed along the SO(N) geodesic.
      const FrameGeodesic whole(t.before, t.after), half(t.before, t.frame_at(0.5));
      EXPECT_NEAR(half.angle(), whole.angle() / 2, 1e-10);
    }
  }
}

TEST(WalkFrames, WalkerKeepsMaximalProjectionAndScreenDirection) {
  const auto mesh = walktest::torus(2.0, 0.7, 60, 30);
  const WalkMesh wm(mesh);
  Walker w(wm, SurfacePoint{100, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0));
  double worst_plane = 0, worst_dir = 0, worst_origin = 0;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(w.step(Vec2(0.02, 0.01)), StopReason::kLength);
    worst_plane = std::max(worst_plane, off_plane(wm, w.frame(), w.position().face, 2));
    worst_dir = std::max(worst_dir, (w.screen_direction() - Vec2(2, 1).normalized()).norm());
    worst_origin = std::max(worst_origin, w.frame().to_view(w.point()).norm());
  }
  EXPECT_GT(w.stats().crossings, 50);
  EXPECT_LT(worst_plane, 1e-12);
  EXPECT_LT(worst_dir, 1e-12);  // a straight drag stays straight on screen across edges
  EXPECT_LT(worst_origin, 1e-12);
  // Undo: restoring a copy of the state restores the frame exactly.
  const Walker::State saved = w.state();
  w.step(Vec2(0.3, 0));
  w.restore(saved);
  EXPECT_EQ(w.frame().rotation, saved.frame.rotation);
}

TEST(WalkFrames, WalkVersusPush) {
  const auto mesh = walktest::plane(10, 10, 0.1);
  const WalkMesh wm(mesh);
  const SurfacePoint s{110, Vec3(0.3, 0.3, 0.4)};
  Walker a(wm, s, Vec2(1, 0)), b(wm, s, Vec2(1, 0), WalkerOptions{.control = Control::kPush});
  const Vec p0 = a.point();
  a.step(Vec2(0.1, 0.05));
  b.step(Vec2(0.1, 0.05));
  EXPECT_LT(((a.point() - p0) + (b.point() - p0)).norm(), 1e-14);
  EXPECT_NEAR((a.point() - p0).norm(), std::hypot(0.1, 0.05), 1e-14);
}

TEST(WalkFrames, SmoothFrameChangeShrinksWithStepFacetDoesNot) {
  const auto mesh = walktest::icosphere(3);
  const WalkMesh wm(mesh);
  const TangentField tf(wm);
  auto max_change = [&](FrameMode mode, double h) {
    WalkerOptions o;
    o.mode = mode;
    Walker w(wm, SurfacePoint{5, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0), o, &tf);
    double worst = 0;
    const int steps = int(std::lround(1.5 / h));
    for (int k = 0; k < steps; ++k) {
      const Mat before = w.frame().rotation;
      w.step(Vec2(h, 0));
      worst = std::max(worst, (w.frame().rotation - before).norm());
    }
    return worst;
  };
  const double s1 = max_change(FrameMode::kSmooth, 0.02), s2 = max_change(FrameMode::kSmooth, 0.01),
               s3 = max_change(FrameMode::kSmooth, 0.005);
  const double f1 = max_change(FrameMode::kFacet, 0.02), f2 = max_change(FrameMode::kFacet, 0.01),
               f3 = max_change(FrameMode::kFacet, 0.005);
  std::printf("smooth: %.3e %.3e %.3e   facet: %.3e %.3e %.3e\n", s1, s2, s3, f1, f2, f3);
  EXPECT_NEAR(s1 / s2, 2.0, 0.4);
  EXPECT_NEAR(s2 / s3, 2.0, 0.4);
  // Facet mode: the jump at an edge does not depend on the step (linear would give f1/4).
  EXPECT_LT(f2 / f3, 1.3);
  EXPECT_GT(f3, f1 / 2);
  EXPECT_GT(f3, 5 * s3);
}

TEST(WalkFrames, SmoothModeKeepsTangentPlaneOnScreenInR4) {
  const auto mesh = walktest::klein(2.0, 1.0, 48, 24);
  const WalkMesh wm(mesh);
  const TangentField tf(wm);
  WalkerOptions o;
  o.mode = FrameMode::kSmooth;
  Walker w(wm, SurfacePoint{30, Vec3(0.2, 0.3, 0.5)}, Vec2(1, 0), o, &tf);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    w.step(Vec2(0.03, 0.0));
    const Mat t = w.frame().rotation * tf.plane_at(w.position());
    worst = std::max(worst, t.bottomRows(2).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(orthonormality_error(w.frame().rotation), 1e-12);
}

TEST(WalkFrames, WalkerHolonomyAroundAVertex) {
  const auto mesh = walktest::icosphere(0);  // icosahedron: deficit π/3 at every vertex
  const WalkMesh wm(mesh);
  // Walk a small regular 40-gon around vertex 0 of face 0, turning on screen.
  const Index f = 0;
  int lv = 0;
  while (mesh.simplex(f)[lv] != 0) ++lv;
  Vec3 b = Vec3::Constant(0.05);
  b[lv] = 0.9;
  Walker w(wm, SurfacePoint{f, b}, Vec2(1, 0));
  const Vec2 to_v = wm.layout(f, lv) - wm.layout_point(f, b);
  const double r = to_v.norm();
  // Start heading perpendicular to the ray to the vertex, on screen.
  w.set_direction(Vec2(1, 0));
  const Vec sv = w.frame().to_view(mesh.position(0));
  Vec2 heading(sv(1), -sv(0));  // the vertex on our left
  heading.normalize();
  const int k = 300;
  // On the cone of angle 5π/3 the loop closes after turning 5π/3 in total.
  const double turn = (5 * M_PI / 3) / k, side = 2 * r * std::sin(turn / 2) / std::cos(0.0);
  for (int s = 0; s < k; ++s) {
    w.step(side * heading);
    const Vec2 sd = w.screen_direction();
    heading = Vec2(std::cos(turn) * sd.x() - std::sin(turn) * sd.y(),
                   std::sin(turn) * sd.x() + std::cos(turn) * sd.y());
  }
  ASSERT_EQ(w.position().face, f);
  EXPECT_NEAR(std::abs(w.holonomy_angle()), M_PI / 3, 1e-12);
}

// The R^3 facet transition without heap temporaries (frames.cpp facet_transition3, used when
// no transitions are kept: `trace`/`family` JSON, Walker steps) against the general
// facet_transition (transitions kept), fed the same walk: same frame to 1e-12 after every
// crossing, and the frame keeps the face under the walker in the x–y plane (§3).
TEST(WalkFrames, FacetFrameInR3WithoutTransitionsMatchesGeneralTransition) {
  struct Both : WalkObserver {
    FrameTracker fast, general;
    const WalkMesh* wm;
    double worst_diff = 0, worst_plane = 0;
    long long n = 0;
    Both(const WalkMesh& m, const ViewFrame& f)
        : fast(m, f, FrameMode::kFacet, NdStrategy::kZWFirst),
          general(m, f, FrameMode::kFacet, NdStrategy::kZWFirst),
          wm(&m) {
      general.record_transitions(true);
    }
    void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
      fast.crossed(f, i, g, j, at);
      general.crossed(f, i, g, j, at);
      worst_diff = std::max(
          worst_diff, (fast.frame().rotation - general.frame().rotation).cwiseAbs().maxCoeff());
      worst_plane = std::max(worst_plane, off_plane(*wm, fast.frame(), g, 2));
      ++n;
    }
    void reached(const SurfacePoint& p) override {
      fast.reached(p);
      general.reached(p);
    }
  };
  for (const SimplicialComplex& mesh :
       {walktest::torus(2.0, 0.7, 60, 30), walktest::icosphere(3)}) {
    const WalkMesh wm(mesh);
    for (int t = 0; t < 6; ++t) {
      WalkState st;
      st.at = SurfacePoint{Index(37 * t % wm.num_faces()), Vec3(0.2, 0.3, 0.5)};
      st.direction = WalkMesh::direction_at_angle(0.9 * t + 0.1);
      st.reference = st.direction;
      Both both(wm, ViewFrame{face_frame(wm, st.at.face), wm.point(st.at)});
      WalkStats ws;
      sw::walk::walk(wm, st, 40.0, WalkOptions{}, &both, ws);
      EXPECT_GT(both.n, 300);
      EXPECT_LT(both.worst_diff, 1e-12);
      EXPECT_LT(both.worst_plane, 1e-12);
      EXPECT_LT(orthonormality_error(both.fast.frame().rotation), 1e-13);
    }
  }
}
