// The three N-D alternatives of §3 (walk/frames.hpp) against closed-form geometry: flat grids
// and a grid with one fold embedded in R^4 and R^5 by random rotations (no rotation where the
// facets are coplanar, the fold unfolded exactly), 10^4-crossing walks on the paper's surfaces in
// R^4 (det +1, the facet in x–y, the winged edge in x–y–z, the alternatives' routes ending in one
// frame, and that frame independent of round-off: a rotated copy of the mesh gives the rotated
// frames), and the staged animation of alternatives 1 and 2 ("first … then").
#include "walk_meshes.hpp"

#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr NdStrategy kStrategies[] = {NdStrategy::kZWFirst, NdStrategy::kHingeFirst,
                                      NdStrategy::kGeodesic};

/// Largest |view coordinate k >= first| of face f's edges, relative to the edge length: zero
/// when the face lies in the span of the frame's rows 0..first−1.
double off_span(const SimplicialComplex& m, const Mat& r, Index f, int first) {
  const auto s = m.simplex(f);
  double worst = 0;
  for (int e = 0; e < 3; ++e) {
    const Vec edge = m.position(s[(e + 1) % 3]) - m.position(s[e]);
    const Vec v = r * edge;
    worst = std::max(worst, v.tail(v.size() - first).cwiseAbs().maxCoeff() / edge.norm());
  }
  return worst;
}

/// The sine of the bend between faces f and g of an edge from their vertices alone (extended
/// precision): the distance of g's far vertex from f's plane over its distance from the edge.
double bend_of(const SimplicialComplex& m, Index f, Index g) {
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const auto sf = m.simplex(f), sg = m.simplex(g);
  Index far = -1;
  for (Index v : sg)
    if (v != sf[0] && v != sf[1] && v != sf[2]) far = v;
  auto at = [&](Index v) { return LVec(m.position(v).cast<long double>()); };
  const LVec p0 = at(sf[0]);
  LVec e1 = at(sf[1]) - p0, e2 = at(sf[2]) - p0;
  e1.normalize();
  e2 -= e2.dot(e1) * e1;
  e2.normalize();
  // The shared edge: the two of f's vertices that are in g.
  Index a = -1, b = -1;
  for (Index v : sf)
    if (v == sg[0] || v == sg[1] || v == sg[2]) (a < 0 ? a : b) = v;
  LVec ed = at(b) - at(a);
  ed.normalize();
  LVec q = at(far) - p0;
  const LVec out = q - q.dot(e1) * e1 - q.dot(e2) * e2;
  LVec qa = at(far) - at(a);
  const LVec across = qa - qa.dot(ed) * ed;
  return double(out.norm() / across.norm());
}

/// One FrameTracker per alternative, recording transitions, and one that does not (the
/// allocation-free path), following the same walk; §3 checked after every crossing.
struct AllAlternatives : WalkObserver {
  const WalkMesh* wm;
  std::vector<std::unique_ptr<FrameTracker>> recorded;
  std::unique_ptr<FrameTracker> plain;
  double worst_det = 0, worst_xy = 0, worst_xyz = 0, worst_route = 0, worst_agree = 0;
  double worst_plain = 0, worst_flat_move = 0;
  long long crossings = 0, flat = 0, flat_rotated = 0, bent = 0, bent_still = 0;
  std::vector<Mat> frames;  ///< the frame after every crossing (alternative 1)

  AllAlternatives(const WalkMesh& m, const ViewFrame& start) : wm(&m) {
    for (NdStrategy s : kStrategies) {
      recorded.push_back(std::make_unique<FrameTracker>(m, start, FrameMode::kFacet, s));
      recorded.back()->record_transitions(true);
    }
    plain = std::make_unique<FrameTracker>(m, start, FrameMode::kFacet, NdStrategy::kZWFirst);
  }
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    const SimplicialComplex& m = wm->mesh();
    plain->crossed(f, i, g, j, at);
    const double bend = bend_of(m, f, g);
    const bool geometric_flat = bend<1e-11, geometric_bent = bend> 1e-8;
    flat += geometric_flat;
    bent += geometric_bent;
    for (size_t k = 0; k < recorded.size(); ++k) {
      FrameTracker& t = *recorded[k];
      t.crossed(f, i, g, j, at);
      const FrameTransition& tr = t.transitions().back();
      const Mat& r = tr.after;
      worst_det = std::max(worst_det, std::abs(r.determinant() - 1));
      worst_xy = std::max(worst_xy, off_span(m, r, g, 2));
      worst_xyz = std::max(worst_xyz, std::max(off_span(m, r, f, 3), off_span(m, r, g, 3)));
      Mat end = tr.before;
      tr.path.apply_left(end);  // the alternative's own route, played to its end
      worst_route = std::max(worst_route, (end - r).cwiseAbs().maxCoeff());
      worst_agree = std::max(worst_agree,
                             (r - recorded[0]->transitions().back().after).cwiseAbs().maxCoeff());
      if (geometric_flat) {
        flat_rotated += !tr.path.is_identity();
        worst_flat_move = std::max(worst_flat_move, (r - tr.before).cwiseAbs().maxCoeff());
      }
      if (geometric_bent && tr.path.is_identity()) ++bent_still;
    }
    worst_plain =
        std::max(worst_plain,
                 (plain->frame().rotation - recorded[0]->frame().rotation).cwiseAbs().maxCoeff());
    frames.push_back(recorded[0]->frame().rotation);
    for (auto& t : recorded) t->transitions().clear();
    ++crossings;
  }
  /// Walk `length` from `start` along layout direction `dir`, observed by every tracker.
  WalkStats walk(const SurfacePoint& start, const Vec2& dir, double length,
                 const WalkOptions& wo = {}, WalkState* end = nullptr) {
    WalkState st;
    st.at = start;
    st.direction = st.reference = dir;
    WalkStats stats;
    sw::walk::walk(*wm, st, length, wo, this, stats);
    if (end) *end = st;
    return stats;
  }
  void reached(const SurfacePoint& p) override {
    plain->reached(p);
    for (auto& t : recorded) t->reached(p);
  }
  void vertex_entered(Index f, const Vec2& in) override {
    plain->vertex_entered(f, in);
    for (auto& t : recorded) t->vertex_entered(f, in);
  }
  void vertex_left(Index g, const Vec2& out) override {
    plain->vertex_left(g, out);
    for (auto& t : recorded) t->vertex_left(g, out);
    for (auto& t : recorded) t->transitions().clear();
  }
};

/// A grid of nu × nv squares of side h in R^3 whose half x > fold_at is turned about the line
/// x = fold_at (a grid line) by `angle`; angle 0 is the flat grid.
MeshData folded_grid(int nu, int nv, double h, int fold_i, double angle) {
  return walktest::grid(nu, nv, false, false, 3, [&](int i, int j) {
    const double x = i * h, y = j * h, a = fold_i * h;
    if (i <= fold_i) return std::vector<double>{x, y, 0.0};
    return std::vector<double>{a + (x - a) * std::cos(angle), y, (x - a) * std::sin(angle)};
  });
}

/// The grid coordinates (i h, j h) of a vertex of walktest::grid(nu, nv, …) without periods.
Vec2 grid_coords(Index v, int nu, double h) {
  return Vec2(double(v % (nu + 1)) * h, double(v / (nu + 1)) * h);
}

}  // namespace

// Coplanar neighbours: the paper's "no rotation takes place" at every crossing, for every
// alternative and every mode, in R^4 and R^5 with generic coordinates.
TEST(NdAlternatives, FlatGridsInR4AndR5NeverRotate) {
  for (int n : {4, 5}) {
    for (unsigned seed : {1u, 2u}) {
      const SimplicialComplex mesh =
          SimplicialComplex::build(walktest::rotated(folded_grid(16, 16, 0.1, 8, 0.0), n, seed));
      const WalkMesh wm(mesh);
      const SurfacePoint start{Index(2 * (16 * 8 + 7)), Vec3(0.2, 0.3, 0.5)};  // the middle
      const ViewFrame f0{face_frame(wm, start.face), wm.point(start)};
      const Vec2 to_vertex = (wm.layout(start.face, 0) - wm.layout_point(start.face, start.bary));
      for (double deg : {17.0, 71.0, -1.0}) {  // −1: through a vertex of the start face
        const Vec2 dir =
            deg < 0 ? Vec2(to_vertex.normalized()) : WalkMesh::direction_at_angle(deg * M_PI / 180);
        AllAlternatives all(wm, f0);
        const WalkStats stats = all.walk(start, dir, 0.7);
        ASSERT_EQ(stats.stopped, StopReason::kLength);
        ASSERT_GT(all.crossings, 10);
        EXPECT_EQ(all.flat, all.crossings);  // the oracle agrees that every hinge is flat
        EXPECT_EQ(all.flat_rotated, 0) << "n " << n << " seed " << seed << " " << deg;
        EXPECT_EQ(all.worst_flat_move, 0.0);  // the frame is untouched, bit for bit
        EXPECT_LT(all.worst_det, 1e-12);
        EXPECT_LT(all.worst_xy, 1e-12);
        EXPECT_LT(all.worst_plain, 1e-15);
        if (deg < 0) {
          EXPECT_GE(stats.vertex_hits, 1);
        }
        // Smooth and vertex-frame control show the same frame as facet control on a flat
        // mesh (the tangent planes are the face planes).
        const TangentField tf(wm);
        const VertexFrames vf(wm, tf);
        for (FrameMode mode : {FrameMode::kFacet, FrameMode::kSmooth, FrameMode::kFrames}) {
          for (NdStrategy s : kStrategies) {
            TraceOptions o;
            o.length = 0.7;
            o.compute_frame = o.record_frames = true;
            o.mode = mode;
            o.strategy = s;
            const TraceResult tr = trace_geodesic(wm, start, dir, o, &tf, &vf);
            ASSERT_FALSE(tr.frames.empty());
            for (const Mat& r : tr.frames)
              EXPECT_LT((r - f0.rotation).cwiseAbs().maxCoeff(), 1e-12)
                  << "mode " << int(mode) << " strategy " << int(s);
          }
        }
      }
    }
  }
}

// One fold: coplanar crossings do nothing, the fold crossing unfolds the far half exactly into
// the screen plane (the development of the grid), both halves in the projection volume, and
// the three alternatives end in one frame whose route each plays to the end.
TEST(NdAlternatives, AGridWithOneFoldUnfoldsExactlyInR4AndR5) {
  const int nu = 16, nv = 12, fold = 8;
  const double h = 0.1;
  for (int n : {4, 5}) {
    const MeshData base = folded_grid(nu, nv, h, fold, 0.9);
    const SimplicialComplex mesh = SimplicialComplex::build(walktest::rotated(base, n, 7));
    const WalkMesh wm(mesh);
    // Start in the left half, heading across the fold (the +x of the grid, 20° up).
    const SurfacePoint start{Index(2 * (5 * nu + 3)), Vec3(0.2, 0.3, 0.5)};
    const ViewFrame f0{face_frame(wm, start.face), wm.point(start)};
    // Layout heading of grid direction (cos 20°, sin 20°): through the start face's layout.
    const auto s0 = mesh.simplex(start.face);
    Eigen::Matrix2d lay, grd;
    lay << wm.layout(start.face, 1) - wm.layout(start.face, 0),
        wm.layout(start.face, 2) - wm.layout(start.face, 0);
    grd << grid_coords(s0[1], nu, h) - grid_coords(s0[0], nu, h),
        grid_coords(s0[2], nu, h) - grid_coords(s0[0], nu, h);
    const Eigen::Matrix2d grid_to_layout = lay * grd.inverse();
    const Vec2 dir = (grid_to_layout * Vec2(std::cos(0.35), std::sin(0.35))).normalized();
    AllAlternatives all(wm, f0);
    WalkState st;
    const WalkStats stats = all.walk(start, dir, 0.8, {}, &st);
    ASSERT_EQ(stats.stopped, StopReason::kLength);
    ASSERT_GT(all.crossings, 8);
    EXPECT_EQ(all.bent, 1);  // one fold crossing, the rest coplanar
    EXPECT_EQ(all.flat, all.crossings - 1);
    EXPECT_EQ(all.flat_rotated, 0);
    EXPECT_EQ(all.bent_still, 0);
    EXPECT_LT(all.worst_det, 1e-12);
    EXPECT_LT(all.worst_xy, 1e-12);
    EXPECT_LT(all.worst_xyz, 1e-12);
    EXPECT_LT(all.worst_route, 1e-12) << "n " << n;
    EXPECT_LT(all.worst_agree, 1e-12) << "n " << n;
    EXPECT_LT(all.worst_plain, 1e-12);
    // The end frame against the development: every vertex of the far half (and, the mesh being
    // one fold, of the whole grid's 3-space) where the unfolded grid puts it on screen.
    ASSERT_GT(grid_coords(mesh.simplex(st.at.face)[0], nu, h).x(), fold * h);
    const Mat& r = all.recorded[0]->frame().rotation;
    const Vec p = wm.point(st.at);
    Vec2 pg = Vec2::Zero();  // P' in grid coordinates
    for (int k = 0; k < 3; ++k)
      pg += st.at.bary[k] * grid_coords(mesh.simplex(st.at.face)[k], nu, h);
    // Screen = Q (grid − P') with Q the start frame's map from grid to screen.
    Eigen::Matrix2d q;
    for (int c = 0; c < 2; ++c) {
      const Vec2 g = grid_to_layout.col(c);
      const Vec amb = wm.lift(start.face, g);
      q(0, c) = f0.rotation.row(0).dot(amb);
      q(1, c) = f0.rotation.row(1).dot(amb);
    }
    double worst_dev = 0, worst_hidden = 0;
    for (Index v = 0; v < mesh.num_vertices(); ++v) {
      const Vec x = r * (mesh.position(v) - p);
      worst_hidden = std::max(worst_hidden, x.tail(n - 3).cwiseAbs().maxCoeff());
      const Vec2 g = grid_coords(v, nu, h);
      if (g.x() < fold * h - 1e-12) continue;
      worst_dev = std::max(worst_dev, (x.head<2>() - q * (g - pg)).norm());
    }
    EXPECT_LT(worst_dev, 1e-12) << "n " << n;
    EXPECT_LT(worst_hidden, 1e-12) << "n " << n;
  }
}

namespace {

struct LongWalk {
  std::string spec;
  double angle;
};

}  // namespace

// 10^4 crossings on the paper's surfaces in R^4, every alternative: det +1, the facet in x–y and
// the winged edge in x–y–z after every crossing; each alternative's route ends in the common
// frame; no rotation at coplanar neighbours (the spun trefoil has many). And the frames do not
// depend on round-off: the same walk on a rigidly rotated copy of the mesh gives the rotated
// frames (a tie decided by the sign of a round-off b_z would not).
TEST(NdAlternatives, LongWalksOnThePapersSurfacesInR4) {
  const std::vector<LongWalk> walks = {{"spun-trefoil", 0.7},
                                       {"klein-bottle", 0.9},
                                       {"clifford-torus", 0.61},
                                       {"projective-plane", 1.1}};
  for (const LongWalk& lw : walks) {
    const MeshData data = shapes::make_shape(lw.spec);
    const SimplicialComplex mesh = SimplicialComplex::build(data);
    ASSERT_EQ(mesh.ambient_dimension(), 4) << lw.spec;
    const WalkMesh wm(mesh);
    Index f = 0;
    while (wm.degenerate(f)) ++f;
    const SurfacePoint start{f, Vec3(0.2, 0.3, 0.5)};
    const ViewFrame f0{face_frame(wm, start.face), wm.point(start)};
    WalkOptions wo;
    wo.max_crossings = 10000;
    AllAlternatives all(wm, f0);
    const Vec2 dir = WalkMesh::direction_at_angle(lw.angle);
    const WalkStats stats = all.walk(start, dir, 1e9, wo);
    EXPECT_EQ(stats.stopped, StopReason::kMaxCrossings) << lw.spec;
    EXPECT_EQ(all.crossings, 10000) << lw.spec;
    std::printf("%s: %lld flat and %lld bent crossings of %lld, %lld vertex hits\n",
                lw.spec.c_str(), all.flat, all.bent, all.crossings, stats.vertex_hits);
    EXPECT_GT(all.bent, 100) << lw.spec;
    EXPECT_LT(all.worst_det, 1e-12) << lw.spec;
    EXPECT_LT(all.worst_xy, 1e-12) << lw.spec;
    EXPECT_LT(all.worst_xyz, 1e-12) << lw.spec;
    EXPECT_LT(all.worst_route, 1e-12) << lw.spec;
    EXPECT_LT(all.worst_agree, 1e-12) << lw.spec;
    EXPECT_LT(all.worst_plain, 1e-12) << lw.spec;
    EXPECT_EQ(all.flat_rotated, 0) << lw.spec;
    EXPECT_EQ(all.bent_still, 0) << lw.spec;

    // The same walk on Q·mesh from the frame R0 Qᵀ: frames R_k Qᵀ.
    const MeshData moved = walktest::rotated(data, 4, 11);
    const SimplicialComplex mesh_q = SimplicialComplex::build(moved);
    const WalkMesh wm_q(mesh_q);
    const Index v0 = mesh.simplex(0)[0];
    Mat qm(4, 4);  // Q from the two embeddings (a rigid map: Q = X_q X⁺ on the vertices)
    {
      Mat x(4, mesh.num_vertices()), xq(4, mesh.num_vertices());
      for (Index v = 0; v < mesh.num_vertices(); ++v) {
        x.col(v) = mesh.position(v);
        xq.col(v) = mesh_q.position(v);
      }
      qm = xq * x.transpose() * (x * x.transpose()).inverse();
    }
    ASSERT_LT((mesh_q.position(v0) - qm * mesh.position(v0)).norm(), 1e-12);
    AllAlternatives all_q(wm_q, ViewFrame{f0.rotation * qm.transpose(), wm_q.point(start)});
    all_q.walk(start, dir, 1e9, wo);
    // The engine's path is intrinsic; compare frames while the two walks still agree.
    size_t same = 0;
    double worst_cov = 0;
    for (size_t k = 0; k < std::min(all.frames.size(), all_q.frames.size()); ++k) {
      const double d = (all_q.frames[k] - all.frames[k] * qm.transpose()).cwiseAbs().maxCoeff();
      if (d > 1e-3) break;
      worst_cov = std::max(worst_cov, d);
      ++same;
    }
    EXPECT_GT(same, 2000u) << lw.spec << ": frames follow the round-off after crossing " << same;
    EXPECT_LT(worst_cov, 1e-9) << lw.spec;
  }
}

namespace {

/// A bent crossing in R^4 whose B̂ has both a z and a w component, in facet f's maximal
/// projection (the fold grid embedded generically).
struct BentCrossing {
  SimplicialComplex mesh;
  std::unique_ptr<WalkMesh> wm;
  Index f = 0, g = 0;
  int i = 0, j = 0;
  Mat r;
};

BentCrossing fold_crossing() {
  BentCrossing c{SimplicialComplex::build(walktest::rotated(folded_grid(4, 4, 0.1, 2, 0.8), 4, 3)),
                 nullptr,
                 0,
                 0,
                 0,
                 0,
                 Mat()};
  c.wm = std::make_unique<WalkMesh>(c.mesh);
  for (Index f = 0; f < c.mesh.num_simplices(); ++f)
    for (int i = 0; i < 3; ++i) {
      const Index g = c.mesh.neighbor(f, i);
      if (g < 0 || bend_of(c.mesh, f, g) < 0.1) continue;
      c.f = f, c.i = i, c.g = g, c.j = c.mesh.neighbor_facet(f, i);
      c.r = face_frame(*c.wm, f);
      return c;
    }
  return c;
}

}  // namespace

// §3: "(1) … rotate B̂ in the z–w plane …, then perform the standard 3D facet transition";
// "(2) First align the new B̂ with the original Â, then … eliminate the ŵ component". Each half
// of the animation turns one plane.
TEST(NdAlternatives, StagedAnimationTurnsOnePlaneAtATime) {
  const BentCrossing c = fold_crossing();
  ASSERT_NE(c.f, c.g);
  const Vec b = c.r * c.wm->lift(c.g, -c.wm->edge_outward(c.g, c.j));
  ASSERT_GT(std::abs(b(2)), 1e-2);  // the bend leaves x–y in z and in w
  ASSERT_GT(std::abs(b(3)), 1e-2);
  const auto s = c.mesh.simplex(c.f);
  const Vec edge = (c.mesh.position(s[(c.i + 2) % 3]) - c.mesh.position(s[(c.i + 1) % 3]))
                       .normalized();  // the hinge edge, opposite f's local i
  auto rows01 = [](const Mat& m) { return Mat(m.topRows(2)); };

  // (1): for t <= 1/2 only the z–ŵ plane turns: rows x, y fixed (the old facet stays on
  // screen), the relative rotation confined to the z, w block; then only the hinge: the edge
  // and the hidden row fixed.
  const FrameTransition t1 = facet_transition(*c.wm, c.r, c.f, c.i, c.g, c.j, NdStrategy::kZWFirst);
  ASSERT_EQ(t1.path.planes.size(), 2u);
  EXPECT_TRUE(t1.staged);
  const Mat half1 = t1.frame_at(0.5);
  for (double t : {0.1, 0.25, 0.4, 0.5}) {
    const Mat ft = t1.frame_at(t);
    EXPECT_LT((rows01(ft) - rows01(c.r)).cwiseAbs().maxCoeff(), 1e-15) << t;
    const Mat g = ft * c.r.transpose();  // the rotation so far, in view coordinates
    EXPECT_LT((g.topRows(2) - Mat::Identity(4, 4).topRows(2)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((g.leftCols(2) - Mat::Identity(4, 4).leftCols(2)).cwiseAbs().maxCoeff(), 1e-15);
    if (t > 0.2) {
      EXPECT_GT((ft - c.r).norm(), 1e-2) << t;  // it does turn
    }
  }
  for (double t : {0.6, 0.75, 0.9}) {
    const Mat ft = t1.frame_at(t);
    EXPECT_LT((ft * edge - half1 * edge).norm(), 1e-15) << t;  // the hinge edge stays
    EXPECT_LT((ft.row(3) - half1.row(3)).cwiseAbs().maxCoeff(), 1e-15) << t;
  }
  // Half way through (1) the new facet has left the hidden axis but is not yet on screen.
  EXPECT_LT(off_span(c.mesh, half1, c.g, 3), 1e-12);
  EXPECT_GT(off_span(c.mesh, half1, c.g, 2), 1e-2);

  // (2): for t <= 1/2 only the hinge: the edge fixed, the new facet on screen at t = 1/2; then
  // only the plane that brings the old facet back: rows x, y fixed.
  const FrameTransition t2 =
      facet_transition(*c.wm, c.r, c.f, c.i, c.g, c.j, NdStrategy::kHingeFirst);
  ASSERT_EQ(t2.path.planes.size(), 2u);
  EXPECT_TRUE(t2.staged);
  const Mat half2 = t2.frame_at(0.5);
  for (double t : {0.1, 0.25, 0.4, 0.5})
    EXPECT_LT((t2.frame_at(t) * edge - c.r * edge).norm(), 1e-15) << t;
  EXPECT_LT(off_span(c.mesh, half2, c.g, 2), 1e-12);
  EXPECT_GT(off_span(c.mesh, half2, c.f, 3), 1e-2);  // the old facet swung into ŵ
  for (double t : {0.6, 0.75, 0.9, 1.0})
    EXPECT_LT((rows01(t2.frame_at(t)) - rows01(half2)).cwiseAbs().maxCoeff(), 1e-15) << t;

  // Both end in the same frame; (3) is one geodesic, not staged: half way is half the angle.
  const FrameTransition t3 =
      facet_transition(*c.wm, c.r, c.f, c.i, c.g, c.j, NdStrategy::kGeodesic);
  EXPECT_FALSE(t3.staged);
  EXPECT_LT((t1.after - t2.after).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((t1.after - t3.after).cwiseAbs().maxCoeff(), 1e-15);
  const FrameGeodesic whole(t3.before, t3.after), half(t3.before, t3.frame_at(0.5));
  EXPECT_NEAR(half.angle(), whole.angle() / 2, 1e-12);
  // The stages are what tell (1) and (2) apart half way.
  EXPECT_GT((half1 - half2).norm(), 1e-2);
  EXPECT_GT((half1 - t3.frame_at(0.5)).norm(), 1e-2);
}
