// The interactive walker (walk/walker.hpp) for K = 1, 2, 3: a straight drag is the
// straightest geodesic (also through cone and saddle vertices), the frame keeps the maximal
// projection, the state is an undo value, and a surface step allocates nothing once warm.
#include "walk_meshes.hpp"

#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/walker.hpp>

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
}
}  // namespace

// Every heap allocation is counted at the C allocator, so Eigen's (which calls malloc itself)
// is seen as well as operator new's. Under AddressSanitizer, whose allocator replaces glibc's,
// through its allocation hook instead.
#if defined(__SANITIZE_ADDRESS__)
#define SW_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SW_TEST_ASAN 1
#endif
#endif

#ifdef SW_TEST_ASAN
#include <sanitizer/allocator_interface.h>
namespace {
void on_malloc(const volatile void*, std::size_t) {
  count_allocation();
}
void on_free(const volatile void*) {}
const int g_hooks = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) noexcept {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) noexcept {
  count_allocation();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) noexcept {
  count_allocation();
  return __libc_realloc(p, n);
}
}
#endif

namespace {

/// Heap allocations made while f runs.
template <class F>
long long allocations_during(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

/// Keeps the compiler from eliding an allocation whose result is otherwise unused.
void escape(const void* p) {
  asm volatile("" : : "g"(p) : "memory");
}

}  // namespace

namespace {

using sw::Index;
using sw::Mat;
using sw::MeshData;
using sw::SimplicialComplex;
using sw::Vec;
using sw::Vec2;
using sw::Vec3;
using sw::Vec4;
namespace walk = sw::walk;

constexpr double kAgree = 1e-9;  // walker vs trace: the same geodesic up to round-off

/// Pyramid apex: centre (0,0,h) over k rim vertices on the unit circle, total angle < 2π.
SimplicialComplex cone_apex(int k, double h) {
  MeshData d;
  d.N = 3;
  d.K = 2;
  d.positions = {0, 0, h};
  for (int i = 0; i < k; ++i) {
    const double u = 2 * M_PI * i / k;
    d.positions.insert(d.positions.end(), {std::cos(u), std::sin(u), 0.0});
  }
  for (int i = 0; i < k; ++i)
    d.simplices.insert(d.simplices.end(), {0, Index(1 + i), Index(1 + (i + 1) % k)});
  return SimplicialComplex::build(d);
}

/// Total angle around vertex v (sum of its corner angles).
double total_angle(const walk::WalkMesh& wm, Index v) {
  double theta = 0;
  for (Index f = 0; f < wm.num_faces(); ++f)
    for (int i = 0; i < 3; ++i)
      if (wm.mesh().simplex(f)[i] == v) theta += wm.corner_angle(f, i);
  return theta;
}

/// |row k · e| for the face's edges, k >= 2: zero when the face lies in the frame's x–y plane.
double off_plane(const walk::WalkMesh& wm, const Mat& frame, Index f) {
  const auto s = wm.mesh().simplex(f);
  double worst = 0;
  for (int e = 1; e < 3; ++e) {
    const Vec edge = wm.mesh().position(s[e]) - wm.mesh().position(s[0]);
    for (Index k = 2; k < frame.rows(); ++k)
      worst = std::max(worst, std::abs(frame.row(k).dot(edge)) / edge.norm());
  }
  return worst;
}

/// Drag the walker straight (the same screen displacement `steps` times) from `start` with
/// layout heading `dir` for `length`, and trace the same geodesic; both must end together.
void expect_drag_is_trace(const walk::WalkMesh& wm, const walk::SurfacePoint& start,
                          const Vec2& dir, double length, int steps, long long min_vertices) {
  walk::TraceOptions to;
  to.length = length;
  const walk::TraceResult tr = walk::trace_geodesic(wm, start, dir, to);
  ASSERT_EQ(tr.stopped, walk::StopReason::kLength);
  ASSERT_GE(tr.vertex_hits, min_vertices);

  walk::Walker w(wm, start, dir);
  // face_frame's rows x, y are the start face's layout axes: the layout heading is on screen.
  const Vec2 dx = dir.normalized() * (length / steps);
  for (int i = 0; i < steps; ++i) {
    ASSERT_EQ(w.step(dx), walk::StopReason::kLength) << "step " << i;
    // Maximal projection kept through every vertex: the current face in x–y.
    EXPECT_LT(off_plane(wm, w.frame().rotation, w.position().face), 1e-9) << "step " << i;
    // And the heading stays where the drag points on screen.
    EXPECT_LT((w.screen_direction() - dir.normalized()).norm(), 1e-9) << "step " << i;
  }
  EXPECT_EQ(w.stats().vertex_hits, tr.vertex_hits);
  EXPECT_LT((w.point() - tr.end_point).norm(), kAgree)
      << "walker " << w.point().transpose() << " trace " << tr.end_point.transpose();
  EXPECT_LT((w.direction() - tr.end_direction).norm(), kAgree);
}

/// Start in face f at barycentrics b, heading for the face's local vertex lv.
Vec2 towards_vertex(const walk::WalkMesh& wm, Index f, const Vec3& b, int lv, double* dist) {
  const Vec2 d = wm.layout(f, lv) - wm.layout_point(f, b);
  *dist = d.norm();
  return d.normalized();
}

TEST(Walker, StraightDragThroughAConeApexIsTheStraightestGeodesic) {
  const auto mesh = cone_apex(5, 0.8);
  walk::WalkMesh wm(mesh);
  ASSERT_LT(total_angle(wm, 0), 2 * M_PI - 0.5);  // a real cone
  const walk::SurfacePoint start{0, Vec3(0.3, 0.35, 0.35)};
  double dist = 0;
  const Vec2 dir = towards_vertex(wm, 0, start.bary, 0, &dist);
  expect_drag_is_trace(wm, start, dir, dist + 0.3, 23, 1);
}

TEST(Walker, StraightDragThroughASaddleVertexIsTheStraightestGeodesic) {
  const auto mesh = walktest::star(6, 0.6);
  walk::WalkMesh wm(mesh);
  ASSERT_GT(total_angle(wm, 0), 2 * M_PI + 0.5);  // a real saddle
  const walk::SurfacePoint start{1, Vec3(0.3, 0.35, 0.35)};
  double dist = 0;
  const Vec2 dir = towards_vertex(wm, 1, start.bary, 0, &dist);
  expect_drag_is_trace(wm, start, dir, dist + 0.3, 19, 1);
}

TEST(Walker, StraightDragThroughIcosahedronVerticesIsTheStraightestGeodesic) {
  const auto mesh = SimplicialComplex::build(walktest::icosahedron_data());
  walk::WalkMesh wm(mesh);
  const walk::SurfacePoint start{0, Vec3::Constant(1.0 / 3)};
  double dist = 0;
  const Vec2 dir = towards_vertex(wm, 0, start.bary, 0, &dist);
  // Each vertex has 5 × 60° = 300°: a fan unfolded one way round would turn the screen
  // heading by 30° there; three vertices deep, an error would be far above 1e-9.
  expect_drag_is_trace(wm, start, dir, 4.0, 97, 2);
}

/// The same straight drag in facet, smooth and vertex-frame control ends where `trace` ends:
/// §4 changes what the view shows, not the straightest geodesic walked (the heading is kept in
/// the face layout; only a change of the drag direction turns it).
TEST(Walker, StraightDragIsTheTraceInEveryModeOnCurvedMeshes) {
  struct Case {
    const char* name;
    SimplicialComplex mesh;
    double length;
  };
  std::vector<Case> cases;
  cases.push_back({"torus", walktest::torus(2.0, 0.7, 24, 12), 6.0});
  cases.push_back({"icosphere(1)", walktest::icosphere(1), 2.0});
  cases.push_back({"icosphere(3)", walktest::icosphere(3), 2.0});
  cases.push_back({"klein bottle in R^4", walktest::klein(2.0, 1.0, 32, 16), 6.0});
  for (const Case& c : cases) {
    walk::WalkMesh wm(c.mesh);
    const walk::TangentField tf(wm);
    const walk::VertexFrames vf(wm, tf);
    const walk::SurfacePoint start{3, Vec3(0.2, 0.3, 0.5)};
    double dist = 0;
    const Vec2 at_vertex = towards_vertex(wm, start.face, start.bary, 1, &dist);
    for (const Vec2& dir : {walk::WalkMesh::direction_at_angle(0.7), at_vertex}) {
      walk::TraceOptions to;
      to.length = c.length;
      const walk::TraceResult tr = walk::trace_geodesic(wm, start, dir, to);
      ASSERT_EQ(tr.stopped, walk::StopReason::kLength) << c.name;
      if (dir == at_vertex) {
        ASSERT_GE(tr.vertex_hits, 1) << c.name;
      }
      for (walk::FrameMode mode :
           {walk::FrameMode::kFacet, walk::FrameMode::kSmooth, walk::FrameMode::kFrames}) {
        walk::WalkerOptions o;
        o.mode = mode;
        walk::Walker w(wm, start, dir, o, &tf, &vf);
        // The drag points where the start heading is shown: the §4 frames are tilted from the
        // face, so that is not the layout direction.
        const int steps = 97;
        const Vec2 dx = w.screen_direction() * (c.length / steps);
        for (int k = 0; k < steps; ++k) ASSERT_EQ(w.step(dx), walk::StopReason::kLength);
        EXPECT_EQ(w.stats().vertex_hits, tr.vertex_hits) << c.name << " mode " << int(mode);
        EXPECT_LT((w.point() - tr.end_point).norm(), kAgree) << c.name << " mode " << int(mode);
        EXPECT_LT((w.direction() - tr.end_direction).norm(), kAgree)
            << c.name << " mode " << int(mode);
      }
    }
  }
}

// Turning the drag by 90° on screen turns the walk by 90° in the surface, in every mode.
TEST(Walker, TurningTheDragTurnsTheHeadingByTheSameAngle) {
  const auto mesh = walktest::icosphere(2);
  walk::WalkMesh wm(mesh);
  const walk::TangentField tf(wm);
  const walk::VertexFrames vf(wm, tf);
  for (walk::FrameMode mode :
       {walk::FrameMode::kFacet, walk::FrameMode::kSmooth, walk::FrameMode::kFrames}) {
    walk::WalkerOptions o;
    o.mode = mode;
    walk::Walker w(wm, {3, Vec3(0.2, 0.3, 0.5)}, Vec2(1, 0), o, &tf, &vf);
    const Vec2 d = w.screen_direction();
    for (int k = 0; k < 20; ++k) w.step(0.05 * d);
    const Vec before = w.direction();
    const Index face = w.position().face;
    w.step(1e-7 * Vec2(-d.y(), d.x()));  // a quarter turn on screen, then a tiny step
    ASSERT_EQ(w.position().face, face);
    EXPECT_LT(std::abs(w.direction().dot(before)), 1e-12) << int(mode);
  }
}

TEST(Walker, VertexPassIsAnimatedAsATurnAboutTheGaze) {
  const auto mesh = cone_apex(5, 0.8);
  walk::WalkMesh wm(mesh);
  const walk::SurfacePoint start{0, Vec3(0.3, 0.35, 0.35)};
  double dist = 0;
  const Vec2 dir = towards_vertex(wm, 0, start.bary, 0, &dist);
  walk::WalkerOptions o;
  o.record_transitions = true;
  o.record_path = true;
  walk::Walker w(wm, start, dir, o);
  const Mat before = w.frame().rotation;
  w.step(dir * (dist + 0.2));
  ASSERT_EQ(w.stats().vertex_hits, 1);
  ASSERT_FALSE(w.last_transitions().empty());
  // The transitions chain from the old frame to the new one.
  EXPECT_LT((w.last_transitions().front().before - before).norm(), 1e-12);
  EXPECT_LT((w.last_transitions().back().after - w.frame().rotation).norm(), 1e-12);
  Mat mid;
  ASSERT_TRUE(w.transition_frame(1.0, mid));
  EXPECT_LT((mid - w.frame().rotation).norm(), 1e-12);
  // The path: start, the apex (plus the fan's edge points), end.
  ASSERT_GE(w.last_path().size(), 3u);
  EXPECT_LT((Vec(w.last_path()[0]) - wm.point(start)).norm(), 1e-12);
  EXPECT_LT((Vec(w.last_path()[w.last_path().size() - 1]) - w.point()).norm(), 1e-12);
}

TEST(Walker, HittingTheCrossingLimitSaysSo) {
  const auto mesh = walktest::torus(1.0, 0.4, 40, 20);
  walk::WalkMesh wm(mesh);
  walk::TraceOptions to;
  to.length = 50;
  to.walk.max_crossings = 25;
  const auto r = walk::trace_geodesic(wm, {0, Vec3::Constant(1.0 / 3)}, Vec2(1, 0.3), to);
  EXPECT_EQ(r.stopped, walk::StopReason::kMaxCrossings);
  EXPECT_EQ(r.crossings, 25);
  EXPECT_STREQ(walk::to_string(r.stopped), "max-crossings");
}

TEST(Walker, StateIsAnUndoValue) {
  const auto mesh = walktest::torus(1.0, 0.4, 40, 20);
  walk::WalkMesh wm(mesh);
  walk::Walker w(wm, {3, Vec3(0.2, 0.3, 0.5)}, Vec2(0, 1));
  const walk::Walker::State s0 = w.state();
  const Vec p0 = w.point();
  const Mat r0 = w.frame().rotation;
  for (int i = 0; i < 20; ++i) w.step(Vec2(0.05, 0.02 * i));
  ASSERT_GT((w.point() - p0).norm(), 0.1);
  w.restore(s0);
  EXPECT_EQ((w.point() - p0).norm(), 0.0);
  EXPECT_EQ((w.frame().rotation - r0).norm(), 0.0);
  // Placing puts P at the point asked, the simplex in the x–y plane.
  walk::SimplexPoint p;
  p.simplex = 17;
  p.bary = Vec3(2, 1, 1);  // renormalised
  w.place(p);
  EXPECT_EQ(w.where().simplex, 17);
  EXPECT_NEAR(w.where().bary[0], 0.5, 1e-15);
  EXPECT_LT(off_plane(wm, w.frame().rotation, 17), 1e-12);
  p.bary = Vec4(1, 1, 1, 1);
  EXPECT_THROW(w.place(p), sw::ArgumentError);
  p.simplex = wm.num_faces();
  p.bary = Vec3(1, 1, 1);
  EXPECT_THROW(w.place(p), sw::ArgumentError);
}

TEST(Walker, PushMovesAgainstTheController) {
  const auto mesh = walktest::plane(8, 8, 0.25);
  walk::WalkMesh wm(mesh);
  walk::WalkerOptions o;
  o.control = walk::Control::kPush;
  walk::Walker a(wm, {40, Vec3::Constant(1.0 / 3)}, Vec2(1, 0));
  walk::Walker b(wm, {40, Vec3::Constant(1.0 / 3)}, Vec2(1, 0), o);
  const Vec p0 = a.point();
  a.step(Vec2(0.1, 0.05));
  b.step(Vec2(0.1, 0.05));
  EXPECT_LT(((a.point() - p0) + (b.point() - p0)).norm(), 1e-12);  // flat: exact mirror
  EXPECT_NEAR((a.point() - p0).norm(), std::hypot(0.1, 0.05), 1e-12);
}

TEST(Walker, AllocationCounterSeesEveryHeapAllocation) {
  const long long n = allocations_during([] {
    auto* v = new std::vector<double>(100);  // the vector and its elements
    escape(v->data());
    delete v;
    Vec x = Vec::Ones(50);  // Eigen: malloc, not operator new
    escape(x.data());
    void* p = std::malloc(10);
    escape(p);
    std::free(p);
  });
  EXPECT_EQ(n, 4);
}

/// 400 warm steps of a slowly turning drag (after 5 that size the buffers): the heap
/// allocations they made, and the edges they crossed.
template <class Step>
std::array<long long, 2> warm_drag(walk::Walker& w, Step step) {
  double heading = 0;
  auto drag = [&](int n) {
    for (int i = 0; i < n; ++i) {
      heading += 0.07;
      step(w, heading, i);
    }
  };
  drag(5);
  const long long crossings0 = w.stats().crossings;
  const long long allocations = allocations_during([&] { drag(400); });
  return {allocations, w.stats().crossings - crossings0};
}

void surface_step(walk::Walker& w, double heading, int) {
  w.step(0.03 * Vec2(std::cos(heading), std::sin(heading)));
}

TEST(Walker, SurfaceStepAllocatesNothingOnceWarm) {
  const auto mesh = walktest::torus(1.0, 0.4, 120, 60);
  walk::WalkMesh wm(mesh);
  walk::Walker w(wm, {5, Vec3(0.2, 0.3, 0.5)}, Vec2(1, 0));
  const auto [allocations, crossings] = warm_drag(w, surface_step);
  EXPECT_GT(crossings, 400);  // the steps did cross edges
  EXPECT_EQ(allocations, 0);
}

TEST(Walker, SurfaceStepInR4AllocatesNothingOnceWarmForEveryStrategyAndSmoothMode) {
  const SimplicialComplex meshes[] = {
      SimplicialComplex::build(sw::shapes::make_shape("klein-bottle:res=120x60")),
      SimplicialComplex::build(sw::shapes::make_shape("clifford-torus:res=120x60"))};
  for (const SimplicialComplex& mesh : meshes) {
    ASSERT_EQ(mesh.ambient_dimension(), 4);
    walk::WalkMesh wm(mesh);
    const walk::TangentField tf(wm);
    for (int mode = 0; mode < 4; ++mode) {  // facet with strategies 1, 2, 3; smooth
      walk::WalkerOptions o;
      o.mode = mode == 3 ? walk::FrameMode::kSmooth : walk::FrameMode::kFacet;
      o.strategy = static_cast<walk::NdStrategy>(mode == 3 ? 1 : mode + 1);
      walk::Walker w(wm, {5, Vec3(0.2, 0.3, 0.5)}, Vec2(1, 0), o, &tf);
      const auto [allocations, crossings] = warm_drag(w, surface_step);
      EXPECT_GT(crossings, 150) << mesh.name() << " mode " << mode;
      EXPECT_EQ(allocations, 0) << mesh.name() << " mode " << mode;
      // The frame still shows the maximal projection: the current face in x–y (facet mode).
      if (mode < 3) {
        EXPECT_LT(off_plane(wm, w.frame().rotation, w.position().face), 1e-9);
      }
    }
  }
}

TEST(Walker, CurveStepAllocatesNothingOnceWarmInEveryMode) {
  const SimplicialComplex curves[] = {
      SimplicialComplex::build(sw::shapes::make_shape("torus-knot")),
      SimplicialComplex::build(sw::shapes::make_shape("s3-curve"))};
  const walk::CurveMode modes[] = {walk::CurveMode::kTangent2D, walk::CurveMode::kTangent3DAdjust2D,
                                   walk::CurveMode::kTangent3DAdjust3D, walk::CurveMode::kScreen2D};
  for (const SimplicialComplex& curve : curves)
    for (const walk::CurveMode mode : modes) {
      walk::WalkerOptions o;
      o.curve_mode = mode;
      o.record_path = true;
      walk::Walker w(curve, {0, Vec2(0.5, 0.5)}, o);
      // Forwards, and every seventh step backwards (the other walking sense).
      const auto [allocations, crossings] = warm_drag(
          w, [](walk::Walker& w, double, int i) { w.step(Vec2(i % 7 ? 0.05 : -0.03, 0)); });
      EXPECT_GT(crossings, 100) << curve.name() << " " << walk::to_string(mode);
      EXPECT_EQ(allocations, 0) << curve.name() << " " << walk::to_string(mode);
    }
}

TEST(Walker, CurveWalkIntoAKeptResultAllocatesNothingWithAndWithoutFrenet) {
  const auto curve = SimplicialComplex::build(sw::shapes::make_shape("torus-knot"));
  for (const walk::CurveMode mode :
       {walk::CurveMode::kTangent3DAdjust2D, walk::CurveMode::kTangent3DAdjust3D})
    for (int choice = 0; choice <= 3; ++choice) {  // 0: frenet off; 1..3: the N-D choices
      walk::CurveWalkOptions o;
      o.mode = mode;
      o.frenet = choice > 0;
      o.nd_choice = std::max(choice, 1);
      walk::CurveWalker cw(curve, o);
      cw.reset({0, 0.5});
      walk::CurveWalkResult r;
      for (int i = 0; i < 5; ++i) cw.walk(0.05, r);
      long long crossings = 0;
      const long long allocations = allocations_during([&] {
        for (int i = 0; i < 400; ++i) {
          cw.walk(i % 7 ? 0.05 : -0.03, r);
          crossings += r.crossings;
        }
      });
      EXPECT_GT(crossings, 100);
      EXPECT_EQ(allocations, 0) << walk::to_string(mode) << " choice " << choice;
      // Maximal projection (§2): the tangent on the screen line, the frame orthonormal.
      EXPECT_NEAR(std::abs(cw.frame().rotation.row(0).dot(cw.tangent())), 1.0, 1e-12);
      const Mat rr = cw.frame().rotation * cw.frame().rotation.transpose();
      EXPECT_LT((rr - Mat::Identity(3, 3)).norm(), 1e-12);
    }
}

/// Kuhn triangulation of an n³ grid of unit cubes in R^3 (6 tetrahedra per cube).
SimplicialComplex tet_cube(int n) {
  MeshData d;
  d.N = 3;
  d.K = 3;
  const int m = n + 1;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        d.positions.insert(d.positions.end(), {double(i), double(j), double(k)});
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          d.simplices.push_back(Index((c[2] * m + c[1]) * m + c[0]));
          for (int a = 0; a < 3; ++a) {
            ++c[p[a]];
            d.simplices.push_back(Index((c[2] * m + c[1]) * m + c[0]));
          }
        }
  return SimplicialComplex::build(d);
}

TEST(Walker, VolumeStepAllocatesNothingOnceWarm) {
  const SimplicialComplex meshes[] = {SimplicialComplex::build(sw::shapes::make_shape("s3")),
                                      tet_cube(6)};
  for (const SimplicialComplex& mesh : meshes) {
    const walk::VolumeWalker vw(mesh);
    walk::Walker w(vw, {mesh.num_simplices() / 2, Vec4(0.1, 0.2, 0.3, 0.4)});
    // A drag turning in all three controller axes, back and forth, so the cube's walker stays
    // inside it.
    const double len = mesh.ambient_dimension() == 3 ? 0.4 : 0.05;
    const auto [allocations, crossings] = warm_drag(w, [len](walk::Walker& w, double h, int i) {
      const double sense = i % 2 ? -1.0 : 1.0;
      w.step3(sense * len *
              Vec3(std::cos(h), std::sin(h) * std::cos(0.3 * h), std::sin(h) * std::sin(0.3 * h)));
    });
    EXPECT_GT(crossings, 400) << mesh.name();
    EXPECT_EQ(w.stats().stopped, walk::StopReason::kLength) << mesh.name();
    EXPECT_EQ(allocations, 0) << mesh.name();
  }
}

TEST(Walker, FamilyFromTheCurrentPointIsTraceFamily) {
  const auto mesh = walktest::torus(1.0, 0.4, 40, 20);
  walk::WalkMesh wm(mesh);
  walk::Walker w(wm, {7, Vec3::Constant(1.0 / 3)}, Vec2(1, 0));
  w.step(Vec2(0.1, 0.2));
  walk::FamilyOptions fo;
  fo.count = 6;
  fo.trace.length = 0.5;
  const walk::FamilyResult r = w.family(fo);
  ASSERT_EQ(r.paths.size(), 6u);
  // Member 0 of a full fan leaves along screen up.
  const Vec up = w.frame().rotation.row(1).transpose();
  EXPECT_NEAR(r.paths[0].start_direction.dot(up), 1.0, 1e-12);
  for (const auto& p : r.paths) {
    EXPECT_LT((p.start_point - w.point()).norm(), 1e-12);
    EXPECT_NEAR(p.length, 0.5, 1e-12);
  }
}

MeshData polygon(int n, bool closed) {
  MeshData d;
  d.N = 3;
  d.K = 1;
  for (int i = 0; i < n; ++i) {
    const double u = 2 * M_PI * i / n;
    d.positions.insert(d.positions.end(), {std::cos(u), std::sin(u), 0.1 * std::sin(3 * u)});
  }
  for (int i = 0; i + 1 < n || (closed && i < n); ++i)
    d.simplices.insert(d.simplices.end(), {Index(i), Index((i + 1) % n)});
  return d;
}

TEST(Walker, CurveDragIsTheCurveWalk) {
  const auto c = SimplicialComplex::build(polygon(30, true));
  walk::SimplexPoint p;
  p.simplex = 4;
  p.bary = Vec2(0.7, 0.3);
  walk::Walker w(c, p);
  ASSERT_EQ(w.simplex_dimension(), 1);
  for (int i = 0; i < 40; ++i) w.step(Vec2(0.05, 0.3));  // screen y does nothing on a curve
  walk::CurveStart cs;
  cs.segment = 4;
  cs.t = 0.3;
  walk::CurveWalkOptions co;
  co.mode = walk::CurveMode::kScreen2D;
  const auto r = walk::walk_curve(c, cs, 2.0, co);
  EXPECT_LT((w.point() - r.end_point).norm(), kAgree);
  EXPECT_EQ(w.where().simplex, r.end.simplex);
  EXPECT_LT((w.frame().origin - w.point()).norm(), 1e-15);
  // An open curve ends: the stop reason says so.
  const auto open = SimplicialComplex::build(polygon(30, false));
  walk::Walker e(open, p);
  EXPECT_EQ(e.step(Vec2(-100, 0)), walk::StopReason::kEndOfCurve);
}

TEST(Walker, VolumeDragIsTheVolumeWalk) {
  const auto c = SimplicialComplex::build(sw::shapes::make_shape("s3"));
  walk::VolumeWalker vw(c);
  walk::SimplexPoint p;
  p.simplex = 0;
  p.bary = Vec4(0.1, 0.2, 0.3, 0.4);
  walk::Walker w(vw, p);
  ASSERT_EQ(w.simplex_dimension(), 3);
  const Vec up = w.frame().rotation.row(1).transpose();  // a straight drag up the screen
  for (int i = 0; i < 30; ++i) w.step3(Vec3(0, 0.04, 0));
  walk::VolumeStart vs;
  vs.tet = 0;
  vs.barycentric = p.bary;
  vs.direction = up;
  const auto r = vw.walk(vs, 1.2);
  EXPECT_GT(r.crossings, 2);
  EXPECT_LT((w.point() - r.end_point).norm(), kAgree);
  EXPECT_EQ(w.where().simplex, r.end.simplex);
  // Rows x, y, z span the tetrahedron: the frame keeps the maximal projection.
  const Mat q = vw.basis(w.where().simplex);
  for (Index k = 3; k < w.frame().rotation.rows(); ++k)
    EXPECT_LT((q.transpose() * w.frame().rotation.row(k).transpose()).norm(), 1e-9);
}

}  // namespace
