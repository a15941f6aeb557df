// 10^7 edge crossings with the view frame accumulated: the frame stays orthonormal
// to 1e-12, nothing becomes NaN, barycentrics stay in [0,1]. Also in R^4 with strategy 3.
#include "walk_meshes.hpp"

#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace sw;
using namespace sw::walk;

namespace {

/// Checks barycentrics at every segment end and forwards to the frame tracker.
struct Checker : WalkObserver {
  FrameTracker tracker;
  double worst_bary = 0;
  bool finite = true;
  long long events = 0;
  explicit Checker(FrameTracker t) : tracker(std::move(t)) {}
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    tracker.crossed(f, i, g, j, at);
    check(at);
  }
  void reached(const SurfacePoint& p) override {
    tracker.reached(p);
    check(p.bary);
  }
  void check(const Vec3& b) {
    ++events;
    worst_bary = std::max({worst_bary, -b.minCoeff(), b.maxCoeff() - 1.0, std::abs(b.sum() - 1.0)});
    if (!b.allFinite()) finite = false;
  }
};

void run(const SimplicialComplex& mesh, NdStrategy s, long long target) {
  const WalkMesh wm(mesh);
  const SurfacePoint start{3, Vec3(0.2, 0.3, 0.5)};
  Checker chk(FrameTracker(wm, ViewFrame{face_frame(wm, start.face), wm.point(start)},
                           FrameMode::kFacet, s));
  WalkState st;
  st.at = start;
  st.direction = WalkMesh::direction_at_angle(0.737);
  WalkStats stats;
  double worst_orth = 0;
  long long calls = 0;
  while (stats.crossings < target) {
    sw::walk::walk(wm, st, 50.0, WalkOptions{}, &chk, stats);
    ++calls;
    ASSERT_EQ(stats.stopped, StopReason::kLength);
    worst_orth = std::max(worst_orth, orthonormality_error(chk.tracker.frame().rotation));
    ASSERT_TRUE(chk.tracker.frame().rotation.allFinite());
  }
  // Every call walked its whole length: no length is lost or gained across 10^7 crossings.
  EXPECT_NEAR(stats.walked, 50.0 * double(calls), 1e-9 * 50.0 * double(calls));
  EXPECT_LT(worst_orth, 1e-12);
  EXPECT_LT(chk.worst_bary, 1e-14);
  EXPECT_TRUE(chk.finite);
  EXPECT_TRUE(st.direction.allFinite());
  EXPECT_NEAR(st.direction.norm(), 1.0, 1e-14);
  std::printf("%lld crossings, %lld vertex hits, max |RR^T-I| = %.2e\n", stats.crossings,
              stats.vertex_hits, worst_orth);
}

}  // namespace

TEST(WalkStress, TenMillionCrossingsTorusR3) {
  run(walktest::torus(2.0, 0.7, 64, 32), NdStrategy::kZWFirst, 10'000'000);
}

// Strategy 3 does a real Schur decomposition per crossing (O(N^3)); 3·10^5 keeps the file fast.
TEST(WalkStress, ManyCrossingsKleinR4Geodesic) {
  run(walktest::klein(2.0, 1.0, 48, 24), NdStrategy::kGeodesic, 300'000);
}
