// The fast intrinsic engine (2D layouts and edge maps) against the plain reference
// implementation (ambient R^N, Eq. (1) applied to the direction): same faces, same end
// points to 1e-12.
#include "reference_walker.hpp"
#include "walk_meshes.hpp"

#include <spacewalk/walk/surface.hpp>

#include <gtest/gtest.h>

using namespace sw;
using namespace sw::walk;

namespace {
void compare(const SimplicialComplex& mesh, double length, int trials, double tol_pt,
             long long min_cross, const WalkOptions& opt = {}) {
  const WalkMesh wm(mesh);
  long long total = 0;
  for (int t = 0; t < trials; ++t) {
    WalkState s;
    s.at = SurfacePoint{Index((t * 37) % wm.num_faces()), Vec3(0.25, 0.35, 0.4)};
    s.direction = WalkMesh::direction_at_angle(0.3 + 1.1 * t);
    s.reference = s.direction;
    WalkState fast = s;
    WalkStats fs, rs;
    std::vector<Vec> rpath;
    sw::walk::walk(wm, fast, length, opt, nullptr, fs);
    const WalkState ref = walkref::walk_reference(wm, s, length, opt, rs, &rpath);
    ASSERT_EQ(fs.stopped, rs.stopped) << t;
    EXPECT_EQ(fs.crossings, rs.crossings) << t;
    EXPECT_EQ(fs.vertex_hits, rs.vertex_hits) << t;
    EXPECT_EQ(fast.at.face, ref.at.face) << t;
    EXPECT_LT((wm.point(fast.at) - wm.point(ref.at)).norm(), tol_pt) << t;
    EXPECT_LT((fast.direction - ref.direction).norm(), 1e-10) << t;
    EXPECT_NEAR(fs.walked, rs.walked, 1e-12);
    total += fs.crossings;
  }
  EXPECT_GE(total, min_cross);
}
}  // namespace

TEST(WalkReference, TorusR3) {
  compare(walktest::torus(2.0, 0.7, 60, 30), 6.0, 10, 1e-12, 500);
}
TEST(WalkReference, CliffordR4) {
  compare(walktest::clifford(40, 30), 20.0, 6, 1e-12, 1000);
}
TEST(WalkReference, KleinR4) {
  compare(walktest::klein(2.0, 1.0, 48, 24), 6.0, 8, 1e-12, 300);
}
TEST(WalkReference, BilliardAndVertexHits) {
  WalkOptions o;
  o.boundary = BoundaryPolicy::kReflect;
  compare(walktest::plane(10, 10, 0.1), 5.0, 8, 1e-12, 300, o);
  // Aimed at icosahedron vertices: vertex rule in both implementations.
  const auto ico = SimplicialComplex::build(walktest::icosahedron_data());
  const WalkMesh wm(ico);
  for (Index f = 0; f < 20; ++f) {
    WalkState s;
    s.at = SurfacePoint{f, Vec3(0.2, 0.3, 0.5)};
    s.direction = (wm.layout(f, f % 3) - wm.layout_point(f, s.at.bary)).normalized();
    WalkState fast = s;
    WalkStats fs, rs;
    sw::walk::walk(wm, fast, 3.0, {}, nullptr, fs);
    const WalkState ref = walkref::walk_reference(wm, s, 3.0, {}, rs);
    EXPECT_GE(fs.vertex_hits, 1);
    EXPECT_EQ(fs.vertex_hits, rs.vertex_hits);
    EXPECT_EQ(fast.at.face, ref.at.face) << f;
    EXPECT_LT((wm.point(fast.at) - wm.point(ref.at)).norm(), 1e-12) << f;
  }
}
