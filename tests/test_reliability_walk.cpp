// Walker robustness: degenerate triangles on the path (documented stop reason),
// exact vertex hits and directions exactly along edges on a regular grid (a flat plane, where
// the straightest geodesic is the straight line: the analytic oracle), starts on vertices and
// edges, and very long walks in facet and smooth modes without drift (frame orthonormal to
// 1e-12, end point on the mesh, no NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/trace.hpp>

namespace {

using sw::Index;
using sw::Vec;
using sw::Vec2;
using sw::Vec3;
namespace walk = sw::walk;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SW_REL_SLOW 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
#define SW_REL_SLOW 1
#endif
/// Edge crossings of the long walks: the robustness target is 10^7; sanitizer and debug builds run
/// 2·10^5 (the same code path; 10^6 was checked too: 94 s under ASan) to keep CI short.
#ifdef SW_REL_SLOW
constexpr long long kLongCrossings = 200'000;
#else
constexpr long long kLongCrossings = 10'000'000;
#endif

/// Unit grid of n×n squares in the z = 0 plane of R^N, each square (i,j) split along its
/// diagonal into (v00, v10, v11) and (v00, v11, v01), so the first edge of every lower
/// triangle points along +x.
sw::MeshData grid(int n, int N = 3) {
  sw::MeshData m;
  m.N = N;
  m.K = 2;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.push_back(i);
      m.positions.push_back(j);
      for (int k = 2; k < N; ++k) m.positions.push_back(0);
    }
  auto v = [n](int i, int j) { return Index(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      for (Index x : {v(i, j), v(i + 1, j), v(i + 1, j + 1)}) m.simplices.push_back(x);
      for (Index x : {v(i, j), v(i + 1, j + 1), v(i, j + 1)}) m.simplices.push_back(x);
    }
  return m;
}

Index lower_face(int n, int i, int j) {
  return Index(2 * (j * n + i));
}

void expect_on_mesh(const walk::WalkMesh& wm, const walk::TraceResult& r) {
  ASSERT_GE(r.end.simplex, 0);
  ASSERT_LT(r.end.simplex, wm.num_faces());
  EXPECT_NEAR(r.end.bary.sum(), 1.0, 1e-12);
  EXPECT_GE(r.end.bary.minCoeff(), -1e-12);
  EXPECT_TRUE(r.end_point.allFinite());
  EXPECT_TRUE(r.end_direction.allFinite());
  EXPECT_LT((r.end_point - wm.point(surface_point(r.end))).norm(), 1e-9);
  for (const auto& p : r.path) ASSERT_TRUE(p.allFinite());
}

/// On a flat plane the straightest geodesic is the straight segment start + s·direction.
void expect_straight(const walk::TraceResult& r, double len) {
  EXPECT_EQ(r.stopped, walk::StopReason::kLength) << walk::to_string(r.stopped);
  EXPECT_NEAR(r.length, len, 1e-9);
  EXPECT_LT((r.end_point - (r.start_point + len * r.start_direction)).norm(), 1e-9)
      << "end " << r.end_point.transpose() << " start " << r.start_point.transpose();
  EXPECT_LT((r.end_direction - r.start_direction).norm(), 1e-9);
}

class GridWalk : public ::testing::Test {
 protected:
  static constexpr int kN = 20;
  sw::SimplicialComplex c = sw::SimplicialComplex::build(grid(kN));
  walk::WalkMesh wm{c};
};

TEST_F(GridWalk, DiagonalThroughExactVertexHits) {
  // From the vertex (2,2) along the diagonal: every step lands exactly on a vertex.
  walk::SurfacePoint start{lower_face(kN, 2, 2), Vec3(1, 0, 0)};
  walk::TraceOptions opt;
  opt.length = 10 * std::sqrt(2.0);
  auto r = walk::trace_geodesic(wm, start, walk::WalkMesh::direction_at_angle(std::numbers::pi / 4),
                                opt);
  expect_on_mesh(wm, r);
  expect_straight(r, opt.length);
  EXPECT_GE(r.vertex_hits, 9);
  EXPECT_LT((r.end_point - Vec(Eigen::Vector3d(12, 12, 0))).norm(), 1e-9);
}

TEST_F(GridWalk, AlongAnEdgeExactly) {
  // From the vertex (1,3) along +x: the path runs on the grid lines (edges) the whole way.
  walk::SurfacePoint start{lower_face(kN, 1, 3), Vec3(1, 0, 0)};
  walk::TraceOptions opt;
  opt.length = 15;
  auto r = walk::trace_geodesic(wm, start, walk::WalkMesh::direction_at_angle(0), opt);
  expect_on_mesh(wm, r);
  expect_straight(r, opt.length);
  EXPECT_LT((r.end_point - Vec(Eigen::Vector3d(16, 3, 0))).norm(), 1e-9);
}

TEST_F(GridWalk, FromEdgeMidpointsInManyDirections) {
  // Start on the diagonal edge of square (9,9); every direction gives a straight segment.
  walk::SurfacePoint start{lower_face(kN, 9, 9), Vec3(0.5, 0, 0.5)};
  walk::TraceOptions opt;
  opt.length = 7.5;
  for (int k = 0; k < 36; ++k) {
    SCOPED_TRACE(k);
    auto r = walk::trace_geodesic(
        wm, start, walk::WalkMesh::direction_at_angle(k * std::numbers::pi / 18), opt);
    expect_on_mesh(wm, r);
    expect_straight(r, opt.length);
  }
}

TEST_F(GridWalk, ReachesTheBoundaryAndStops) {
  walk::SurfacePoint start{lower_face(kN, 5, 5), Vec3(0.2, 0.3, 0.5)};
  walk::TraceOptions opt;
  opt.length = 100;
  auto r = walk::trace_geodesic(wm, start, walk::WalkMesh::direction_at_angle(0.3), opt);
  expect_on_mesh(wm, r);
  EXPECT_EQ(r.stopped, walk::StopReason::kBoundary);
  EXPECT_LT(r.length, opt.length);
  EXPECT_NEAR(r.end_point[0], kN, 1e-9);  // leaves through the x = n side
}

TEST_F(GridWalk, FlatGridInR5IsStillStraight) {
  // The same grid embedded in R^5 (extra coordinates 0) under a rotation mixing all axes.
  sw::MeshData m = grid(kN, 5);
  Eigen::MatrixXd q = Eigen::MatrixXd::Random(5, 5).householderQr().householderQ();
  for (Index v = 0; v < m.num_vertices(); ++v) {
    Eigen::Map<Eigen::VectorXd> p(&m.positions[size_t(v) * 5], 5);
    p = q * Eigen::VectorXd(p);
  }
  auto c5 = sw::SimplicialComplex::build(std::move(m));
  walk::WalkMesh wm5(c5);
  walk::SurfacePoint start{lower_face(kN, 4, 4), Vec3(0.25, 0.25, 0.5)};
  walk::TraceOptions opt;
  opt.length = 9;
  opt.compute_frame = true;
  auto r = walk::trace_geodesic(wm5, start, walk::WalkMesh::direction_at_angle(0.7), opt);
  expect_on_mesh(wm5, r);
  expect_straight(r, opt.length);
  ASSERT_TRUE(r.has_frame);
  EXPECT_LT(sw::orthonormality_error(r.frame.rotation), 1e-12);
}

// A zero-area triangle on the path: the walk stops before it with reason `degenerate`, on
// the mesh and with finite numbers (policy documented in surface.hpp and RELIABILITY.md).
TEST(DegenerateOnPath, ZeroAreaTriangleStopsTheWalk) {
  sw::MeshData m;
  m.N = 3;
  m.K = 2;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 0};  // v3 = midpoint of edge v1 v2
  m.simplices = {0, 1, 2, 1, 3, 2};                        // face 1 has zero area
  auto c = sw::SimplicialComplex::build(std::move(m));
  walk::WalkMesh wm(c);
  ASSERT_TRUE(wm.degenerate(1));
  walk::SurfacePoint start{0, Vec3(0.6, 0.2, 0.2)};
  walk::TraceOptions opt;
  opt.length = 5;
  Vec2 d = wm.project(0, Vec(Eigen::Vector3d(1, 1, 0))).normalized();  // towards edge v1 v2
  auto r = walk::trace_geodesic(wm, start, d, opt);
  expect_on_mesh(wm, r);
  EXPECT_EQ(r.stopped, walk::StopReason::kDegenerate) << walk::to_string(r.stopped);
  EXPECT_LT(r.length, 1.0);
  EXPECT_NEAR(r.end_point[0] + r.end_point[1], 1.0, 1e-9);  // stopped on the shared edge
}

TEST(DegenerateOnPath, StartingInsideADegenerateFaceIsReported) {
  sw::MeshData m;
  m.N = 3;
  m.K = 2;
  m.positions = {0, 0, 0, 1, 0, 0, 2, 0, 0};  // collinear
  m.simplices = {0, 1, 2};
  auto c = sw::SimplicialComplex::build(std::move(m));
  walk::WalkMesh wm(c);
  walk::TraceOptions opt;
  opt.length = 1;
  walk::TraceResult r;
  try {
    r = walk::trace_geodesic(wm, {0, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0), opt);
  } catch (const sw::ArgumentError&) {
    return;  // refusing the start is an acceptable policy too
  }
  EXPECT_EQ(r.stopped, walk::StopReason::kDegenerate);
  EXPECT_EQ(r.length, 0.0);
  EXPECT_TRUE(r.end_point.allFinite());
}

// A needle (height 1e-13 of its length) is not degenerate: a walk crosses it without NaN
// and stays on the mesh; on this flat strip it stays straight.
TEST(DegenerateOnPath, NeedleTriangleIsCrossedCleanly) {
  sw::MeshData m;
  m.N = 3;
  m.K = 2;
  // Two unit right triangles with a needle glued between them along the x axis.
  m.positions = {0, 0, 0, 1, 0, 0, 0, -1, 0, 0.5, 1e-13, 0, 0, 1, 0};
  m.simplices = {0, 2, 1, 0, 1, 3, 0, 3, 4};
  auto c = sw::SimplicialComplex::build(std::move(m));
  walk::WalkMesh wm(c);
  walk::SurfacePoint start{0, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)};
  walk::TraceOptions opt;
  opt.length = 0.5;
  Vec2 d = wm.project(0, Vec(Eigen::Vector3d(0.05, 1, 0))).normalized();
  auto r = walk::trace_geodesic(wm, start, d, opt);
  expect_on_mesh(wm, r);
  if (r.stopped == walk::StopReason::kLength) expect_straight(r, opt.length);
}

// 10^7 (2·10^5 under sanitizers) edge crossings through trace_geodesic: the view frame stays
// orthonormal to 1e-12, the end is on the mesh, nothing is NaN. (test_walk_stress already
// runs 10^7 facet-mode crossings on a torus in R^3 through walk(); this adds smooth mode and
// facet mode in R^4 through the library entry point.)
void long_walk(walk::FrameMode mode, const std::string& spec, long long crossings) {
  auto c = sw::SimplicialComplex::build(sw::shapes::make_shape(spec));
  walk::WalkMesh wm(c);
  walk::TangentField tangents(wm);
  walk::TraceOptions opt;
  opt.mode = mode;
  opt.compute_frame = true;
  opt.record_path = false;
  // Estimate the length per crossing from a short walk, then walk long enough.
  opt.length = 50;
  const walk::SurfacePoint start{3, Vec3(0.2, 0.3, 0.5)};
  const Vec2 dir = walk::WalkMesh::direction_at_angle(0.4321);
  auto probe = walk::trace_geodesic(wm, start, dir, opt, &tangents);
  ASSERT_GT(probe.crossings, 10);
  opt.length = 50.0 * double(crossings) / double(probe.crossings) * 1.3;
  auto r = walk::trace_geodesic(wm, start, dir, opt, &tangents);
  EXPECT_EQ(r.stopped, walk::StopReason::kLength) << walk::to_string(r.stopped);
  EXPECT_GE(r.crossings, crossings);
  EXPECT_NEAR(r.length, opt.length, 1e-9 * opt.length);
  expect_on_mesh(wm, r);
  ASSERT_TRUE(r.has_frame);
  EXPECT_TRUE(r.frame.rotation.allFinite());
  EXPECT_LT(sw::orthonormality_error(r.frame.rotation), 1e-12);
  EXPECT_NEAR(r.end_direction.norm(), 1.0, 1e-12);
}

TEST(LongWalk, SmoothModeTorusR3) {
  long_walk(walk::FrameMode::kSmooth, "torus:res=24x12", kLongCrossings);
}
TEST(LongWalk, FacetModeCliffordTorusR4) {
  long_walk(walk::FrameMode::kFacet, "clifford-torus:res=16x16", kLongCrossings / 10);
}

}  // namespace
