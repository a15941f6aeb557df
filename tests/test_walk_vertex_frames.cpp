// Vertex-frame control (§4, walk/vertex_frames.hpp) and transitions about their pivot (§2,
// §3): frames are rotations spanning the vertex tangent planes, the view frame is continuous
// along a walk (change per step linear in the step, across edges and vertices), the gaze
// converges to the true normal of a sphere and a torus with second order, a flat mesh shows
// what facet mode shows, curve frames carry the vertex tangent line and Frenet normal, and
// during an animated transition the hinge edge stays fixed on screen.
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/walker.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

using namespace sw;
using namespace sw::walk;

namespace {

double det_error(const Mat& f) {
  return std::abs(f.determinant() - 1.0);
}

/// |P_a − P_b| for the projectors onto span(rows 0, 1 of a) and span(columns of b).
double plane_error(const Mat& frame, const Mat& plane) {
  const Mat p = frame.topRows(2).transpose() * frame.topRows(2);
  return (p - plane * plane.transpose()).norm();
}

/// Largest frame change per step of a walk of `length` in steps of h: a straight drag along
/// the start heading's screen direction (surfaces: the straightest geodesic of the start
/// heading; curves: forward).
double max_change(Walker& w, double h, double length) {
  double worst = 0;
  const int steps = int(std::lround(length / h));
  const Vec2 drag = w.simplex_dimension() == 1 ? Vec2(1, 0) : w.screen_direction();
  for (int k = 0; k < steps; ++k) {
    const Mat before = w.frame().rotation;
    w.step(h * drag);
    worst = std::max(worst, (w.frame().rotation - before).norm());
  }
  return worst;
}

/// Polyline through f(2πk/n), closed.
SimplicialComplex closed_curve(int N, int n, const std::function<Vec(double)>& f) {
  MeshData d;
  d.N = N;
  d.K = 1;
  for (int k = 0; k < n; ++k) {
    const Vec p = f(2 * M_PI * k / n);
    for (int i = 0; i < N; ++i) d.positions.push_back(p(i));
  }
  for (int k = 0; k < n; ++k) d.simplices.insert(d.simplices.end(), {Index(k), Index((k + 1) % n)});
  d.name = "test-curve";
  return SimplicialComplex::build(std::move(d));
}

}  // namespace

TEST(VertexFrames, SurfaceFramesAreRotationsOnTheTangentPlanes) {
  for (const auto& mesh : {walktest::icosphere(2), walktest::torus(2.0, 0.7, 24, 12),
                           walktest::klein(2.0, 1.0, 24, 12)}) {
    const WalkMesh wm(mesh);
    const TangentField tf(wm);
    const VertexFrames vf(wm, tf);
    EXPECT_EQ(vf.num_roots(), 1);
    double orth = 0, det = 0, plane = 0;
    for (Index v = 0; v < mesh.num_vertices(); ++v) {
      const Mat f = vf.vertex_frame(v);
      orth = std::max(orth, orthonormality_error(f));
      det = std::max(det, det_error(f));
      plane = std::max(plane, plane_error(f, tf.vertex_plane(v)));
    }
    Mat f;
    for (Index face = 0; face < mesh.num_simplices(); face += 7) {
      vf.frame_at(SurfacePoint{face, Vec3(0.2, 0.3, 0.5)}, f);
      orth = std::max(orth, orthonormality_error(f));
      det = std::max(det, det_error(f));
      // At a corner the interpolated frame is that vertex's frame (up to the face's half-turn,
      // which keeps the plane).
      vf.frame_at(SurfacePoint{face, Vec3(0, 1, 0)}, f);
      plane = std::max(plane, plane_error(f, tf.vertex_plane(mesh.simplex(face)[1])));
    }
    EXPECT_LT(orth, 1e-12) << mesh.name();
    EXPECT_LT(det, 1e-12) << mesh.name();
    EXPECT_LT(plane, 1e-12) << mesh.name();
  }
}

TEST(VertexFrames, InterpolationIsContinuousAcrossAnEdge) {
  // The same point of a shared edge seen from both faces: the same frame up to the
  // orientation half-turn of one face (a consistently wound mesh needs none).
  const auto mesh = walktest::torus(2.0, 0.7, 24, 12);
  const WalkMesh wm(mesh);
  const TangentField tf(wm);
  const VertexFrames vf(wm, tf);
  double worst = 0;
  for (Index f = 0; f < mesh.num_simplices(); f += 5) {
    const Index g = mesh.neighbor(f, 0);  // edge opposite local 0: local vertices 1, 2
    ASSERT_GE(g, 0);
    const Index a = mesh.simplex(f)[1], b = mesh.simplex(f)[2];
    Vec3 bf(0, 0.3, 0.7), bg = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      if (mesh.simplex(g)[i] == a) bg[i] = 0.3;
      if (mesh.simplex(g)[i] == b) bg[i] = 0.7;
    }
    Mat ff, fg;
    vf.frame_at(SurfacePoint{f, bf}, ff);
    vf.frame_at(SurfacePoint{g, bg}, fg);
    worst = std::max(worst, (ff - fg).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(VertexFrames, ViewFrameChangeShrinksLinearlyWithTheStep) {
  struct Case {
    SimplicialComplex mesh;
    SurfacePoint start;
    bool through_vertex;
  };
  std::vector<Case> cases;
  cases.push_back({walktest::icosphere(3), SurfacePoint{5, Vec3(0.3, 0.3, 0.4)}, false});
  cases.push_back(
      {walktest::klein(2.0, 1.0, 48, 24), SurfacePoint{30, Vec3(0.2, 0.3, 0.5)}, false});
  // From a torus face's centroid straight at one of its vertices: the walk passes the vertex.
  cases.push_back({walktest::torus(2.0, 0.7, 48, 24), SurfacePoint{0, Vec3(1, 1, 1) / 3.0}, true});
  for (const Case& c : cases) {
    const WalkMesh wm(c.mesh);
    const TangentField tf(wm);
    const VertexFrames vf(wm, tf);
    WalkerOptions o;
    o.mode = FrameMode::kFrames;
    Vec2 heading(1, 0);
    if (c.through_vertex)  // straight at local vertex 2
      heading = (wm.layout(0, 2) - wm.layout_point(0, c.start.bary)).normalized();
    double change[3];
    long long hits = 0;
    for (int r = 0; r < 3; ++r) {
      const double h = 0.02 / double(1 << r);
      if (c.through_vertex) {
        // The library walk in steps of h along one straightest geodesic (a screen drag in a
        // tilted view frame would bend it off the vertex), the tracker in frames mode.
        FrameTracker tr(wm, ViewFrame{face_frame(wm, 0), wm.point(c.start)}, FrameMode::kFrames,
                        NdStrategy::kZWFirst, &tf, &vf);
        tr.reached(c.start);
        WalkState st;
        st.at = c.start;
        st.direction = st.reference = heading;
        WalkStats stats;
        change[r] = 0;
        for (int k = 0; k < int(std::lround(1.0 / h)); ++k) {
          const Mat before = tr.frame().rotation;
          sw::walk::walk(wm, st, h, WalkOptions{}, &tr, stats);
          change[r] = std::max(change[r], (tr.frame().rotation - before).norm());
        }
        hits = std::max(hits, stats.vertex_hits);
        EXPECT_LT(orthonormality_error(tr.frame().rotation), 1e-12);
        continue;
      }
      Walker w(wm, c.start, heading, o, &tf, &vf);
      change[r] = max_change(w, h, 1.0);
      EXPECT_LT(orthonormality_error(w.frame().rotation), 1e-12);
      EXPECT_LT(det_error(w.frame().rotation), 1e-12);
    }
    std::printf("%s: frame change per step %.3e %.3e %.3e, vertex hits %lld\n",
                c.mesh.name().c_str(), change[0], change[1], change[2], hits);
    EXPECT_NEAR(change[0] / change[1], 2.0, 0.3) << c.mesh.name();
    EXPECT_NEAR(change[1] / change[2], 2.0, 0.3) << c.mesh.name();
    if (c.through_vertex) {
      EXPECT_GE(hits, 1) << "the walk was meant to pass a vertex";
    }
  }
}

TEST(VertexFrames, GazeConvergesToTheNormalWithSecondOrder) {
  // Gaze (row z) of the interpolated frame against the exact normal at the point's projection
  // onto the smooth surface, at three points of every face; the RMS over the surface.
  auto rms_error = [](const SimplicialComplex& mesh, const std::function<Vec3(const Vec3&)>& n) {
    const WalkMesh wm(mesh);
    const TangentField tf(wm);
    const VertexFrames vf(wm, tf);
    double sum = 0;
    long count = 0;
    Mat f;
    // Faces touching a boundary vertex are left out: the normals there are one-sided.
    std::vector<char> rim(size_t(mesh.num_vertices()), 0);
    for (Index face = 0; face < mesh.num_simplices(); ++face)
      for (int i = 0; i < 3; ++i)
        if (mesh.neighbor(face, i) == kBoundary)
          for (int k = 1; k < 3; ++k) rim[size_t(mesh.simplex(face)[(i + k) % 3])] = 1;
    for (Index face = 0; face < mesh.num_simplices(); ++face) {
      bool skip = false;
      for (Index v : mesh.simplex(face)) skip |= rim[size_t(v)] != 0;
      if (skip) continue;
      for (const Vec3& b :
           {Vec3(1 / 3., 1 / 3., 1 / 3.), Vec3(0.6, 0.2, 0.2), Vec3(0.1, 0.3, 0.6)}) {
        const SurfacePoint p{face, b};
        vf.frame_at(p, f);
        const Vec3 x = wm.point(p);
        const double c = std::abs(Vec3(f.row(2).transpose()).dot(n(x)));
        const double e = std::acos(std::min(1.0, c));
        sum += e * e;
        ++count;
      }
    }
    return std::sqrt(sum / double(count));
  };
  const auto sphere_normal = [](const Vec3& x) { return Vec3(x.normalized()); };
  const double R = 2.0, r = 0.7;
  const auto torus_normal = [&](const Vec3& x) {
    const Vec3 c = R * Vec3(x.x(), x.y(), 0).normalized();
    return Vec3((x - c).normalized());
  };
  // A latitude–longitude band of the unit sphere (polar angle 20°–160°), whose vertex stars
  // are alike enough for the angle-weighted normals to be second order (an icosphere's
  // distorted stars give first-order vertex normals, whatever the interpolation).
  auto band = [](int nu, int nv) {
    return SimplicialComplex::build(walktest::grid(nu, nv, true, false, 3, [&](int i, int j) {
      const double u = 2 * M_PI * i / nu, v = (20 + 140.0 * j / nv) * M_PI / 180;
      return std::vector<double>{std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)};
    }));
  };
  double s[4], t[4];
  for (int k = 0; k < 4; ++k) {
    s[k] = rms_error(band(16 << k, 8 << k), sphere_normal);
    t[k] = rms_error(walktest::torus(R, r, 12 << k, 6 << k), torus_normal);
  }
  std::printf("sphere gaze error %.3e %.3e %.3e %.3e\n", s[0], s[1], s[2], s[3]);
  std::printf("torus  gaze error %.3e %.3e %.3e %.3e\n", t[0], t[1], t[2], t[3]);
  for (int k = 1; k < 4; ++k) {
    // Halving the edge length divides the error by about 4: second order.
    EXPECT_GT(s[k - 1] / s[k], 3.3) << "sphere refinement " << k;
    EXPECT_LT(s[k - 1] / s[k], 4.7) << "sphere refinement " << k;
    EXPECT_GT(t[k - 1] / t[k], 3.3) << "torus refinement " << k;
    EXPECT_LT(t[k - 1] / t[k], 4.7) << "torus refinement " << k;
  }
}

TEST(VertexFrames, FlatMeshShowsWhatFacetModeShows) {
  for (int n : {3, 4}) {
    const auto mesh = walktest::plane(12, 12, 0.1, n);
    const WalkMesh wm(mesh);
    const TangentField tf(wm);
    const VertexFrames vf(wm, tf);
    for (double deg : {0.0, 37.0, 45.0}) {
      TraceOptions o;
      o.length = 0.9;
      o.compute_frame = true;
      o.record_frames = true;
      const SurfacePoint s{0, Vec3(0.2, 0.3, 0.5)};
      const Vec2 d = WalkMesh::direction_at_angle(deg * M_PI / 180);
      const TraceResult facet = trace_geodesic(wm, s, d, o);
      o.mode = FrameMode::kFrames;
      const TraceResult frames = trace_geodesic(wm, s, d, o, &tf, &vf);
      ASSERT_GT(facet.crossings, 3);
      EXPECT_LT((facet.frame.rotation - frames.frame.rotation).norm(), 1e-12) << n << " " << deg;
      ASSERT_EQ(facet.frames.size(), frames.frames.size());
      for (size_t k = 0; k < facet.frames.size(); ++k)
        EXPECT_LT((facet.frames[k] - frames.frames[k]).norm(), 1e-12);
    }
  }
}

TEST(VertexFrames, CurveFrameCarriesTheVertexTangentLineAndFrenetNormal) {
  const double r = 1.0, c = 0.3;
  const auto helix = closed_curve(
      3, 40, [&](double s) { return Vec3(r * std::cos(s), r * std::sin(s), c * std::sin(2 * s)); });
  const auto curve4 = closed_curve(4, 40, [](double s) {
    return Vec4(std::cos(s), std::sin(s), 0.5 * std::cos(3 * s), 0.5 * std::sin(2 * s));
  });
  for (const auto* m : {&helix, &curve4}) {
    const VertexFrames vf(*m);
    const Index nv = m->num_vertices();
    double tangent = 0, normal = 0, orth = 0, det = 0;
    for (Index v = 0; v < nv; ++v) {
      const Vec x = m->position(v), prev = m->position((v + nv - 1) % nv),
                next = m->position((v + 1) % nv);
      const Vec din = (x - prev).normalized(), dout = (next - x).normalized();
      const Vec t = (din + dout).normalized();
      Vec k = dout - din;
      k = (k - k.dot(t) * t).normalized();
      const Mat f = vf.vertex_frame(v);
      tangent = std::max(tangent, 1 - std::abs(f.row(0).dot(t)));
      normal = std::max(normal, 1 - std::abs(f.row(1).dot(k)));
      orth = std::max(orth, orthonormality_error(f));
      det = std::max(det, det_error(f));
    }
    EXPECT_LT(tangent, 1e-12);
    EXPECT_LT(normal, 1e-12);
    EXPECT_LT(orth, 1e-12);
    EXPECT_LT(det, 1e-12);
    // Along the curve the walker's frame is continuous: change per step linear in the step.
    WalkerOptions o;
    o.mode = FrameMode::kFrames;
    double change[3];
    for (int q = 0; q < 3; ++q) {
      SimplexPoint p;
      p.simplex = 3;
      p.bary = Vec2(0.6, 0.4);
      Walker w(*m, p, o, &vf);
      change[q] = max_change(w, 0.02 / double(1 << q), 2.0);
      EXPECT_GT(w.stats().crossings, 5);
      EXPECT_GT(w.frame().rotation.row(0).dot(w.direction()), 0.99);  // row x: forward
    }
    EXPECT_NEAR(change[0] / change[1], 2.0, 0.3);
    EXPECT_NEAR(change[1] / change[2], 2.0, 0.3);
  }
}

TEST(VertexFrames, ModeNeedsItsFrames) {
  const auto mesh = walktest::icosphere(1);
  const WalkMesh wm(mesh);
  WalkerOptions o;
  o.mode = FrameMode::kFrames;
  EXPECT_THROW(Walker(wm, SurfacePoint{0, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0), o), ArgumentError);
  TraceOptions t;
  t.mode = FrameMode::kFrames;
  t.compute_frame = true;
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{0, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0), t),
               ArgumentError);
}

namespace {

/// Cross the edge opposite local i of face f with a recorded transition, from f's maximal
/// projection; check that the hinge edge's endpoints keep their view coordinates through
/// {frame_at(s), pivot} for every s, and that the new face ends up in x–y.
void check_hinge_fixed(const SimplicialComplex& mesh, Index f, int i, NdStrategy strategy) {
  const WalkMesh wm(mesh);
  const Index g = mesh.neighbor(f, i);
  ASSERT_GE(g, 0);
  const int j = mesh.neighbor_facet(f, i);
  const Index a = mesh.simplex(f)[(i + 1) % 3], b = mesh.simplex(f)[(i + 2) % 3];
  Vec3 at = Vec3::Zero();  // 40 % of the way along the edge, in g's barycentrics
  for (int k = 0; k < 3; ++k) {
    if (mesh.simplex(g)[k] == a) at[k] = 0.6;
    if (mesh.simplex(g)[k] == b) at[k] = 0.4;
  }
  const SurfacePoint p{f, Vec3(1, 1, 1) / 3};
  FrameTracker tr(wm, ViewFrame{face_frame(wm, f), wm.point(p)}, FrameMode::kFacet, strategy);
  tr.record_transitions(true);
  tr.crossed(f, i, g, j, at);
  ASSERT_EQ(tr.transitions().size(), 1u);
  const FrameTransition& t = tr.transitions()[0];
  ASSERT_GT(t.path.total_angle(), 1e-3);  // a real hinge
  EXPECT_LT((t.pivot - wm.point(SurfacePoint{g, at})).norm(), 1e-14);
  const ViewFrame start{t.frame_at(0), t.pivot};
  double worst = 0;
  for (int q = 0; q <= 20; ++q) {
    const ViewFrame now{t.frame_at(q / 20.0), t.pivot};
    for (Index v : {a, b})
      worst =
          std::max(worst, (now.to_view(mesh.position(v)) - start.to_view(mesh.position(v))).norm());
  }
  EXPECT_LT(worst, 1e-12) << "strategy " << int(strategy);
  // …while the far vertex of the new face swings into the screen plane.
  const ViewFrame end{t.frame_at(1), t.pivot};
  const Vec far = end.to_view(mesh.position(mesh.simplex(g)[j]));
  EXPECT_LT(far.tail(far.size() - 2).norm(), 1e-12);
}

}  // namespace

TEST(Transitions, HingeEdgeStaysFixedOnScreenInR3) {
  const auto mesh = walktest::icosphere(1);
  check_hinge_fixed(mesh, 4, 0, NdStrategy::kZWFirst);
  check_hinge_fixed(mesh, 9, 2, NdStrategy::kZWFirst);
}

TEST(Transitions, HingeEdgeStaysFixedOnScreenInR4) {
  const auto mesh = walktest::klein(2.0, 1.0, 12, 8);
  for (NdStrategy s : {NdStrategy::kZWFirst, NdStrategy::kHingeFirst, NdStrategy::kGeodesic}) {
    check_hinge_fixed(mesh, 10, 0, s);
    check_hinge_fixed(mesh, 17, 1, s);
  }
}

TEST(Transitions, WalkerAnimatesAboutThePivot) {
  // A short walker step across one edge of an icosahedron: t = 0 shows the old view, t = 1
  // the new one, and through the rotation phase (t ∈ [1/3, 2/3]) the crossed edge is fixed.
  const auto mesh = walktest::icosphere(0);
  const WalkMesh wm(mesh);
  WalkerOptions o;
  o.record_transitions = true;
  Walker w(wm, SurfacePoint{0, Vec3(0.1, 0.45, 0.45)}, Vec2(1, 0), o);
  const ViewFrame before = w.frame();
  // Towards the edge opposite local vertex 0 (local 1–2), just across it.
  const Vec2 to_edge =
      0.5 * (wm.layout(0, 1) + wm.layout(0, 2)) - wm.layout_point(0, w.position().bary);
  const Vec sv = before.rotation * wm.lift(0, to_edge);
  w.step(Vec2(sv(0), sv(1)) * 1.2);
  ASSERT_EQ(w.stats().crossings, 1);
  ASSERT_EQ(w.last_transitions().size(), 1u);
  ViewFrame v;
  ASSERT_TRUE(w.transition_view(0, v));
  EXPECT_LT((v.rotation - before.rotation).norm(), 1e-14);
  EXPECT_LT((v.origin - before.origin).norm(), 1e-14);
  ASSERT_TRUE(w.transition_view(1, v));
  EXPECT_LT((v.rotation - w.frame().rotation).norm(), 1e-14);
  EXPECT_LT((v.origin - w.frame().origin).norm(), 1e-14);
  const Index a = mesh.simplex(0)[1], b = mesh.simplex(0)[2];
  w.transition_view(1.0 / 3, v);
  const Vec a0 = v.to_view(mesh.position(a)), b0 = v.to_view(mesh.position(b));
  double worst = 0;
  for (int q = 0; q <= 10; ++q) {
    w.transition_view(1.0 / 3 + q / 30.0, v);
    worst = std::max({worst, (v.to_view(mesh.position(a)) - a0).norm(),
                      (v.to_view(mesh.position(b)) - b0).norm()});
  }
  EXPECT_LT(worst, 1e-12);
  // The rotation turns about a point of that edge.
  const Vec e = (mesh.position(b) - mesh.position(a)).normalized(), d = v.origin - mesh.position(a);
  EXPECT_LT((d - d.dot(e) * e).norm(), 1e-12);
}

TEST(Transitions, CurveVertexStaysFixedOnScreen) {
  const auto curve = closed_curve(
      3, 12, [](double s) { return Vec3(std::cos(s), std::sin(s), 0.4 * std::sin(3 * s)); });
  for (CurveMode m : {CurveMode::kTangent3DAdjust3D, CurveMode::kTangent3DAdjust2D}) {
    WalkerOptions o;
    o.record_transitions = true;
    o.curve_mode = m;
    SimplexPoint p;
    p.simplex = 0;
    p.bary = Vec2(0.2, 0.8);
    Walker w(curve, p, o);
    w.step(Vec2(0.3, 0));
    ASSERT_EQ(w.stats().crossings, 1);
    const Vec vertex = curve.position(curve.simplex(0)[1]);
    ViewFrame v, v0;
    ASSERT_TRUE(w.transition_view(1.0 / 3, v0));
    double worst = 0, swing = 0;
    // A point one unit back along the old segment: it swings (the rotation is real).
    const Vec back =
        vertex - (curve.position(curve.simplex(0)[1]) - curve.position(curve.simplex(0)[0]));
    for (int q = 0; q <= 10; ++q) {
      w.transition_view(1.0 / 3 + q / 30.0, v);
      worst = std::max(worst, (v.to_view(vertex) - v0.to_view(vertex)).norm());
      swing = std::max(swing, (v.to_view(back) - v0.to_view(back)).norm());
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(swing, 1e-2);
    EXPECT_LT(v0.to_view(vertex).norm(), 1e-12);  // the pivot is at the screen centre
  }
}

TEST(VertexFrames, SwitchingModesKeepsEachModesPlaneOnScreen) {
  const auto mesh = walktest::klein(2.0, 1.0, 24, 12);
  const WalkMesh wm(mesh);
  const TangentField tf(wm);
  const VertexFrames vf(wm, tf);
  Walker w(wm, SurfacePoint{7, Vec3(0.2, 0.3, 0.5)}, Vec2(1, 0), WalkerOptions{}, &tf, &vf);
  auto off_screen = [&] {  // largest hidden view coordinate of the current face's vertices
    double worst = 0;
    for (Index v : mesh.simplex(w.position().face)) {
      const Vec x = w.frame().to_view(mesh.position(v));
      worst = std::max(worst, x.tail(x.size() - 2).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  WalkerOptions o;
  o.mode = FrameMode::kFrames;
  w.set_options(o);
  for (int k = 0; k < 20; ++k) w.step(Vec2(0.05, 0.02));
  Mat f;
  vf.frame_at(w.position(), f);  // frames mode: the vertex frame's plane is on screen
  EXPECT_LT(plane_error(w.frame().rotation, f.topRows(2).transpose()), 1e-12);
  EXPECT_GT(off_screen(), 1e-4);  // … which is not the face's
  o.mode = FrameMode::kFacet;
  w.set_options(o);
  EXPECT_LT(off_screen(), 1e-12);  // facet mode: the face again
  EXPECT_LT(orthonormality_error(w.frame().rotation), 1e-12);
}
