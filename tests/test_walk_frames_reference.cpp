// Smooth-mode frame speed work must change no result: the allocation-free paths of
// walk/frames.cpp and walk/rotation.cpp against the plain implementations they replaced, kept
// here as the oracles:
//  - TangentField::plane_at (3×3 / fixed-capacity N×N / 6×6 Gram eigenproblem) against the
//    N×N dynamic SelfAdjointEigenSolver of Σ b_i T_i T_iᵀ, compared as projectors U Uᵀ (the
//    eigenvectors' signs are arbitrary; only the span is used);
//  - rotate_plane_to_xy against minimal_rotation(plane, I_{N×2}).apply_left;
//  - rotate_plane_left against the explicit matrix G of Eq. (1);
//  - whole smooth-mode traces (FrameTracker) against a plain tracker built from the above.
// Meshes: torus in R^3, Clifford torus in R^4, the torus turned into R^6 (N×N path) and
// R^9 (Gram path) by random rotations, and a coarse torus in R^5 (where plane_at's subspace
// iteration gives up and the eigen-solve runs). Agreement 1e-12 throughout.
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "walk_meshes.hpp"

#include <numbers>
#include <random>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr double kAgree = 1e-12;

using walktest::rotated;

/// The plain plane_at this replaced: top two eigenvectors of the N×N matrix Σ b_i T_i T_iᵀ.
Mat plane_reference(const WalkMesh& wm, const TangentField& tf, const SurfacePoint& p) {
  const int n = wm.dimension();
  const auto s = wm.mesh().simplex(p.face);
  Mat acc = Mat::Zero(n, n);
  for (int i = 0; i < 3; ++i) {
    const Mat t = tf.vertex_plane(s[i]);
    acc += p.bary[i] * (t * t.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Mat> es(acc);
  Mat out(n, 2);
  out.col(0) = es.eigenvectors().col(n - 1);
  out.col(1) = es.eigenvectors().col(n - 2);
  return out;
}

/// The plain smooth-mode tracker this replaced (FrameTracker::reached before the allocation-free
/// rewrite).
struct PlainSmoothTracker : WalkObserver {
  const WalkMesh* wm;
  const TangentField* tf;
  Mat frame;
  int since = 0;
  void reached(const SurfacePoint& p) override {
    const Mat plane = frame * plane_reference(*wm, *tf, p);
    const Rotation r = minimal_rotation(plane, Mat::Identity(wm->dimension(), 2));
    if (r.is_identity()) return;
    r.apply_left(frame);
    keep_orthonormal(frame, since);
  }
};

struct Fixture {
  std::unique_ptr<SimplicialComplex> mesh;
  std::unique_ptr<WalkMesh> wm;
  std::unique_ptr<TangentField> tf;
  explicit Fixture(MeshData d) {
    mesh = std::make_unique<SimplicialComplex>(SimplicialComplex::build(std::move(d)));
    wm = std::make_unique<WalkMesh>(*mesh);
    tf = std::make_unique<TangentField>(*wm);
  }
};

MeshData case_mesh(int which) {
  switch (which) {
    case 0:
      return shapes::make_shape("torus:R=1,r=0.4,res=60x30");
    case 1:
      return shapes::make_shape("clifford-torus:res=40x40");
    case 2:
      return rotated(shapes::make_shape("torus:R=1,r=0.4,res=60x30"), 6, 5);
    case 3:
      return rotated(shapes::make_shape("torus:R=1,r=0.4,res=60x30"), 9, 6);
    // Coarse: neighbouring vertex planes ~40° apart, so subspace iteration often cannot certify
    // its plane in kPlaneIterationSweeps sweeps and plane_at falls back to the eigen-solve.
    default:
      return rotated(shapes::make_shape("torus:R=1,r=0.4,res=8x4"), 5, 7);
  }
}

SurfacePoint random_point(const WalkMesh& wm, std::mt19937_64& rng) {
  std::uniform_int_distribution<Index> face(0, wm.num_faces() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  double a = u(rng), b = u(rng);
  if (a + b > 1) a = 1 - a, b = 1 - b;
  return {face(rng), Vec3(1 - a - b, a, b)};
}

double max_abs(const Mat& m) {
  return m.cwiseAbs().maxCoeff();
}

class FramesReference : public ::testing::TestWithParam<int> {};

TEST_P(FramesReference, PlaneAtMatchesNxNEigenSolve) {
  const Fixture fx(case_mesh(GetParam()));
  const int n = fx.wm->dimension();
  std::mt19937_64 rng(11 + GetParam());
  double worst = 0, worst_orth = 0;
  for (int k = 0; k < 2000; ++k) {
    SurfacePoint p = random_point(*fx.wm, rng);
    if (k % 10 == 0) p.bary = Vec3(0, 0.3, 0.7);  // on an edge: one weight zero
    if (k % 10 == 1) p.bary = Vec3(1, 0, 0);      // at a vertex: the vertex plane itself
    const Mat fast = fx.tf->plane_at(p), ref = plane_reference(*fx.wm, *fx.tf, p);
    ASSERT_EQ(fast.rows(), n);
    worst = std::max(worst, max_abs(fast * fast.transpose() - ref * ref.transpose()));
    worst_orth = std::max(worst_orth, max_abs(fast.transpose() * fast - Mat::Identity(2, 2)));
    Mat into(n, 2);
    fx.tf->plane_at(p, into);
    ASSERT_EQ(max_abs(into - fast), 0.0);  // both overloads are the same computation
  }
  EXPECT_LT(worst, kAgree) << "N=" << n;
  EXPECT_LT(worst_orth, 1e-14) << "N=" << n;
}

TEST_P(FramesReference, RotatePlaneToXyMatchesMinimalRotation) {
  const Fixture fx(case_mesh(GetParam()));
  const int n = fx.wm->dimension();
  std::mt19937_64 rng(21 + GetParam());
  std::normal_distribution<double> g;
  double worst = 0, worst_rec = 0, worst_xy = 0;
  for (int k = 0; k < 500; ++k) {
    // A random frame and the tangent plane at a random point, as the tracker sees them;
    // every 4th time the plane already sits almost in x–y (the usual smooth-mode case).
    Mat a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = g(rng);
    Mat frame = Eigen::HouseholderQR<Mat>(a).householderQ();
    const SurfacePoint p = random_point(*fx.wm, rng);
    if (k % 4 == 0) {
      frame = complete_frame(fx.tf->plane_at(p));
      const Vec tilted = (Vec::Unit(n, 0) + 1e-3 * Vec::Unit(n, 2)).normalized();
      const Rotation tilt = hinge_rotation(Vec::Unit(n, 0), tilted);
      tilt.apply_left(frame);
    }
    const Mat plane = frame * fx.tf->plane_at(p);
    Mat ref = frame;
    const Rotation r = minimal_rotation(plane, Mat::Identity(n, 2));
    r.apply_left(ref);
    Mat fast = frame;
    Rotation rec;
    const bool moved = rotate_plane_to_xy(fast, plane, &rec);
    ASSERT_EQ(moved, !r.is_identity());
    worst = std::max(worst, max_abs(fast - ref));
    worst_rec = std::max(worst_rec, max_abs(rec.matrix(n) - r.matrix(n)));
    // The plane now lies in x–y: its view coordinates beyond y vanish.
    const Mat after = fast * fx.tf->plane_at(p);
    worst_xy = std::max(worst_xy, after.bottomRows(n - 2).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, kAgree);
  EXPECT_LT(worst_rec, kAgree);
  EXPECT_LT(worst_xy, 1e-13);
}

TEST_P(FramesReference, SmoothTracesMatchPlainTracker) {
  const Fixture fx(case_mesh(GetParam()));
  const int n = fx.wm->dimension();
  std::mt19937_64 rng(31 + GetParam());
  std::uniform_real_distribution<double> ang(0, 2 * std::numbers::pi);
  double mean_edge = 0;
  for (Index f = 0; f < fx.wm->num_faces(); ++f) mean_edge += fx.wm->layout(f, 1).x();
  mean_edge /= fx.wm->num_faces();
  double worst = 0;
  long long crossings = 0;
  for (int k = 0; k < 40; ++k) {
    WalkState st;
    st.at = random_point(*fx.wm, rng);
    st.direction = WalkMesh::direction_at_angle(ang(rng));
    const Mat start = face_frame(*fx.wm, st.at.face);
    FrameTracker fast(*fx.wm, ViewFrame{start, fx.wm->point(st.at)}, FrameMode::kSmooth,
                      NdStrategy::kZWFirst, fx.tf.get());
    PlainSmoothTracker plain;
    plain.wm = fx.wm.get();
    plain.tf = fx.tf.get();
    plain.frame = start;
    fast.reached(st.at);
    plain.reached(st.at);
    // Both observe the same walk (the walk itself does not depend on the frame).
    struct Both : WalkObserver {
      WalkObserver *a, *b;
      void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
        a->crossed(f, i, g, j, at);
        b->crossed(f, i, g, j, at);
      }
      void reached(const SurfacePoint& p) override {
        a->reached(p);
        b->reached(p);
      }
    } both;
    both.a = &fast;
    both.b = &plain;
    WalkStats stats;
    sw::walk::walk(*fx.wm, st, 200 * mean_edge, WalkOptions{}, &both, stats);
    crossings += stats.crossings;
    worst = std::max(worst, max_abs(fast.frame().rotation - plain.frame));
    EXPECT_LT(orthonormality_error(fast.frame().rotation), 1e-14);
    EXPECT_LT(max_abs(fast.frame().origin - fx.wm->point(st.at)), 1e-15);
  }
  EXPECT_GT(crossings, 40 * 100);  // the traces really crossed many edges
  EXPECT_LT(worst, kAgree) << "N=" << n;
}

std::string case_name(const ::testing::TestParamInfo<int>& info) {
  static const char* const kNames[] = {"TorusR3", "CliffordR4", "TorusR6", "TorusR9",
                                       "CoarseTorusR5"};
  return kNames[info.param];
}
INSTANTIATE_TEST_SUITE_P(Meshes, FramesReference, ::testing::Values(0, 1, 2, 3, 4), case_name);

TEST(FramesReference, RotatePlaneLeftIsEquationOne) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> g;
  for (int n : {2, 3, 4, 6, 17, 20}) {
    Mat a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = g(rng);
    const Mat frame = Eigen::HouseholderQR<Mat>(a).householderQ();
    Vec u(n), v(n);
    for (int i = 0; i < n; ++i) u(i) = g(rng), v(i) = g(rng);
    u.normalize();
    v = (v - v.dot(u) * u).normalized();
    const double th = 0.7;
    const Mat gm = Mat::Identity(n, n) +
                   (std::cos(th) - 1) * (u * u.transpose() + v * v.transpose()) +
                   std::sin(th) * (v * u.transpose() - u * v.transpose());
    Mat fast = frame;
    rotate_plane_left(fast, u, v, th);
    EXPECT_LT(max_abs(fast - gm * frame), 1e-14) << n;
    EXPECT_LT(max_abs(gm * u - (std::cos(th) * u + std::sin(th) * v)), 1e-15);  // u turns to v
  }
}

TEST(FramesReference, RotatePlaneToXyLargeNUsesHeapPathSameResult) {
  // N above kStackDimension: the heap instantiation, same arithmetic.
  const int n = kStackDimension + 4;
  std::mt19937_64 rng(51);
  std::normal_distribution<double> g;
  Mat a(n, n), b(n, 2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = g(rng);
  for (int i = 0; i < n; ++i) b(i, 0) = g(rng), b(i, 1) = g(rng);
  const Mat frame = Eigen::HouseholderQR<Mat>(a).householderQ();
  const Mat plane = Eigen::HouseholderQR<Mat>(b).householderQ() * Mat::Identity(n, 2);
  Mat ref = frame, fast = frame;
  minimal_rotation(plane, Mat::Identity(n, 2)).apply_left(ref);
  ASSERT_TRUE(rotate_plane_to_xy(fast, plane));
  EXPECT_LT(max_abs(fast - ref), kAgree);
  EXPECT_THROW(rotate_plane_to_xy(fast, Mat::Zero(n, 3)), ArgumentError);
}

}  // namespace
