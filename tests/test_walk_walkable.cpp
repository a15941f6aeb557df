// walk::Walkable, the one object every front end walks through: its crossing density against
// Crofton's formula on flat meshes, the budget (refused before walking, dry runs where a walk
// can stop early, the whole family, a Walker step), cancellation, the rules of a request for
// every K, families on a 3-manifold, the mesh record and the check of files against it.
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/kuhn.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/walk/mesh_record.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/walkable.hpp>
#include <spacewalk/walk/words.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

using namespace sw;
using namespace sw::walk;

namespace {

/// The cube [0, n·h]^3 in R^3 split into Kuhn tetrahedra: a flat 3-manifold with boundary.
SimplicialComplex box(int n, double h) {
  MeshData d;
  d.N = 3;
  d.K = 3;
  const auto id = [&](int i, int j, int k) { return Index(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) d.positions.insert(d.positions.end(), {i * h, j * h, k * h});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index c[8];
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        kuhn_tetrahedra(c, d.simplices);
      }
  return SimplicialComplex::build(std::move(d));
}

/// A regular n-gon of circumradius 1 in the plane (a closed curve).
SimplicialComplex polygon(int n) {
  MeshData d;
  d.N = 2;
  d.K = 1;
  for (int i = 0; i < n; ++i) {
    d.positions.push_back(std::cos(2 * M_PI * i / n));
    d.positions.push_back(std::sin(2 * M_PI * i / n));
    d.simplices.insert(d.simplices.end(), {Index(i), Index((i + 1) % n)});
  }
  return SimplicialComplex::build(std::move(d));
}

TraceRequest at(Index simplex, std::vector<double> bary, double length) {
  TraceRequest t;
  t.start.simplex = simplex;
  t.start.barycentric = std::move(bary);
  t.length = length;
  return t;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// ---- Crofton: the crossing density is the mean rate of straight walks ----------------------

TEST(WalkableDensity, FlatTorusFanCrossesAtCroftonsRate) {
  // The Clifford torus mesh is flat: its geodesics are straight lines, and over the directions
  // of a full fan the mean number of edges crossed per unit length is (2/π) × edge length per
  // area (Cauchy–Crofton).
  const Walkable w(walktest::clifford(24, 16), "clifford");
  FamilyRequest f;
  f.trace = at(5, {0.2, 0.3, 0.5}, 40.0);
  f.trace.direction.angle_deg = 11.0;
  f.trace.path = false;
  f.trace.frame = false;
  f.count = 720;
  const FamilyResult r = w.family(f);
  const double rate = double(r.crossings) / (f.count * f.trace.length);
  EXPECT_NEAR(rate / w.crossing_density(), 1.0, 0.02) << rate << " vs " << w.crossing_density();
}

TEST(WalkableDensity, FlatBoxIsotropicWalksCrossAtCroftonsRate) {
  // A line through a flat 3-manifold meets triangles of area S per volume V about S/(2V)
  // times per unit length, averaged over isotropic directions (Crofton in R^3). A Kuhn cube
  // of side h owns 3 of its face squares (h² each) and has 6 inner triangles through its
  // diagonal (right triangles h, √2 h, √3 h: h²/√2 each): inside the grid S/V = (3 + 3√2)/h.
  // The whole box counts only its interior triangles: 3n²(n+1) − 6n² face squares.
  const int n = 8;
  const double h = 1.0 / n;
  const Walkable w(box(n, h), "box");
  const double inner = 6 * n * n * n * h * h / std::sqrt(2.0);
  const double faces = (3.0 * n * n * (n + 1) - 6.0 * n * n) * h * h;
  EXPECT_NEAR(w.crossing_density(), (faces + inner) / (2 * n * n * n * h * h * h), 1e-9);
  const double interior_rate = (3 + 3 * std::sqrt(2.0)) / h / 2;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.35, 0.65);
  double crossings = 0, length = 0;
  for (int i = 0; i < 3000; ++i) {
    TraceRequest t;
    t.start.point = {u(rng), u(rng), u(rng)};
    t.direction.direction = {g(rng), g(rng), g(rng)};
    t.length = 0.3;  // stays inside: every start is 0.35 from the boundary
    t.path = false;
    const WalkResult r = w.trace(t);
    ASSERT_EQ(r.stopped, StopReason::kLength);
    crossings += double(r.crossings);
    length += r.length;
  }
  EXPECT_NEAR(crossings / length / interior_rate, 1.0, 0.03);
}

TEST(WalkableDensity, ACurveCrossesOneVertexPerSegment) {
  const Walkable w(polygon(50), "50-gon");
  const double side = 2 * std::sin(M_PI / 50);
  EXPECT_NEAR(w.crossing_density(), 1 / side, 1e-9);
  const WalkResult r = w.trace(at(0, {0.5}, 30 * side));
  EXPECT_EQ(r.crossings, 30);  // from a segment's middle, 30 sides cross 30 vertices
}

// ---- the budget ------------------------------------------------------------------------------

TEST(WalkableBudget, AnEndlessTraceIsRefusedBeforeWalkingWithItsEstimate) {
  const Walkable w(open_mesh("torus"), "torus");
  TraceRequest t = at(0, {1, 1, 1}, 1e12);
  t.direction.angle_deg = 10;
  try {
    w.trace(t);  // walking 1e12 would not end: returning at all means nothing was walked
    FAIL() << "not refused";
  } catch (const BudgetError& e) {
    EXPECT_NEAR(e.estimate(), w.crossing_density() * 1e12, 1e-6 * e.estimate());
    EXPECT_EQ(e.budget(), kDefaultMaxCrossings);
    const std::string m = e.what();
    EXPECT_NE(m.find("over the crossing budget: this walk of length 1e+12 would make about"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("more than max-crossings 1000000"), std::string::npos) << m;
  }
  t.length = 10;  // within it: walked
  EXPECT_EQ(w.trace(t).stopped, StopReason::kLength);
}

TEST(WalkableBudget, AFamilyIsHeldToOneBudgetForAllItsMembers) {
  const Walkable w(open_mesh("torus"), "torus");
  FamilyRequest f;
  f.trace = at(0, {1, 1, 1}, 2.0);
  f.trace.direction.angle_deg = 0;
  f.count = 600;
  const FamilyResult fine = w.family(f);
  long long most = 0;
  for (const WalkResult& p : fine.paths) most = std::max(most, p.crossings);
  // Each member is far under a budget the whole family is over.
  f.trace.max_crossings = fine.crossings / 2;
  ASSERT_LT(most, f.trace.max_crossings);
  EXPECT_THROW(w.family(f), BudgetError);
  long long batches = 0;
  EXPECT_THROW(w.family_each(f, [&](int, std::span<const WalkResult>) { ++batches; }), BudgetError);
  EXPECT_EQ(batches, 0) << "refused before the first batch";
  const std::string m = error_of([&] { w.family(f); });
  EXPECT_NE(m.find("this family of 600 paths of length 2"), std::string::npos) << m;
}

TEST(WalkableBudget, AWalkThatStopsEarlyIsWalkedWhateverItsLength) {
  // A plane with a boundary: a length of 1e9 ends at the boundary after a few crossings, so a
  // dry run within the budget lets it through; reflecting, it would never end: refused.
  const Walkable w(walktest::plane(10, 10, 0.1), "plane");
  TraceRequest t = at(12, {1, 1, 1}, 1e9);
  t.direction.angle_deg = 20;
  const WalkResult r = w.trace(t);
  EXPECT_EQ(r.stopped, StopReason::kBoundary);
  EXPECT_LT(r.crossings, 100);
  t.settings.boundary = BoundaryPolicy::kReflect;
  EXPECT_THROW(w.trace(t), BudgetError);
  // The whole family too: 1000 members, each ending at the boundary.
  FamilyRequest f;
  f.trace = at(12, {1, 1, 1}, 1e9);
  f.trace.direction.angle_deg = 20;
  f.count = 1000;
  EXPECT_EQ(w.family(f).paths.size(), 1000u);
}

TEST(WalkableBudget, AnUnderestimateIsStoppedAtTheBudget) {
  // A long walk on a budget below its estimate … and one the estimate lets through but the
  // walk exceeds: stopped at the budget and refused with the rate it walked at.
  const Walkable w(open_mesh("torus"), "torus");
  TraceRequest t = at(0, {1, 1, 1}, 10.0);
  t.direction.angle_deg = 10;
  const long long need = w.trace(t).crossings;
  t.max_crossings = need - 1;
  const double estimate = w.crossing_density() * t.length;
  if (estimate > double(t.max_crossings)) {
    EXPECT_THROW(w.trace(t), BudgetError);
  } else {
    const std::string m = error_of([&] { w.trace(t); });
    EXPECT_NE(m.find("reached max-crossings"), std::string::npos) << m;
  }
}

TEST(WalkableBudget, AWalkerStepOverTheBudgetMovesNothing) {
  const Walkable w(open_mesh("torus"), "torus");
  Walker k = w.walker(w.default_origin());
  const SimplexPoint before = k.where();
  try {
    k.step(Vec2(1e9, 0));
    FAIL() << "not refused";
  } catch (const BudgetError& e) {
    EXPECT_NE(std::string(e.what()).find("this step of length 1e+09"), std::string::npos);
  }
  EXPECT_EQ(k.where().simplex, before.simplex);
  EXPECT_EQ((k.where().bary - before.bary).norm(), 0.0);
  EXPECT_EQ(k.step(Vec2(0.5, 0)), StopReason::kLength);
  // On a plane with a boundary the same step ends there: walked.
  const Walkable p(walktest::plane(10, 10, 0.1), "plane");
  Walker q = p.walker(p.default_origin());
  EXPECT_EQ(q.step(Vec2(1e9, 0)), StopReason::kBoundary);
  // A 3-manifold's step and a curve's.
  const Walkable s3(open_mesh("s3"), "s3");
  Walker v = s3.walker(s3.default_origin());
  EXPECT_THROW(v.step3(Vec3(0, 1e9, 0)), BudgetError);
  const Walkable knot(open_mesh("torus-knot"), "torus-knot");
  Walker c = knot.walker(knot.default_origin());
  EXPECT_THROW(c.step(Vec2(1e9, 0)), BudgetError);
}

// ---- cancellation ------------------------------------------------------------------------

TEST(WalkableCancel, APollThatSaysStopEndsEveryKindOfWalk) {
  int polls = 0;
  const auto long_walk = [&](const Walkable& w, TraceRequest t) {
    const Cancel cancel([&] { return ++polls >= 2; });
    t.length = 2e8 / w.crossing_density();  // far within the budget, far beyond two looks
    t.max_crossings = kLargestMaxCrossings;
    t.path = false;
    t.cancel = &cancel;
    polls = 0;
    EXPECT_THROW(w.trace(t), Cancelled) << w.record().source;
    EXPECT_EQ(polls, 2) << w.record().source << ": the second look stopped it";
  };
  const Walkable torus(open_mesh("torus"), "torus");
  TraceRequest t = at(0, {1, 1, 1}, 0);
  t.direction.angle_deg = 10;
  t.frame = false;
  long_walk(torus, t);
  const Walkable knot(open_mesh("torus-knot"), "torus-knot");
  long_walk(knot, at(0, {0.5}, 0));
  const Walkable s3(open_mesh("s3"), "s3");
  TraceRequest v = at(0, {1, 1, 1, 1}, 0);
  v.direction.direction = {1, 0.2, 0.1, 0};
  long_walk(s3, v);
  // A family on its worker threads: the poll's own thread looks, the others see the flag.
  FamilyRequest f;
  f.trace = t;
  f.trace.length = 2e8 / torus.crossing_density();
  f.trace.path = false;
  f.trace.max_crossings = kLargestMaxCrossings;
  const Cancel cancel([&] { return ++polls >= 2; });
  f.trace.cancel = &cancel;
  f.count = 4;
  f.threads = 2;
  polls = 0;
  EXPECT_THROW(torus.family(f), Cancelled);
}

// ---- the rules of a request ------------------------------------------------------------------

TEST(WalkableRules, StartsAreCheckedForEveryK) {
  const Walkable surface(open_mesh("torus"), "torus");
  const Walkable curve(open_mesh("torus-knot"), "torus-knot");
  const Walkable volume(open_mesh("s3"), "s3");
  DirectionRequest none;
  const auto start = [](Index s, std::vector<double> b) {
    StartRequest r;
    r.simplex = s;
    r.barycentric = std::move(b);
    return r;
  };
  EXPECT_NE(error_of([&] {
              surface.origin(start(99999, {1, 1, 1}), none, false);
            }).find("start: triangle 99999 out of range"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              surface.origin(start(0, {1, 1}), none, false);
            }).find("a triangle needs 3 barycentrics, got 2"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              surface.origin(start(0, {1, -1, 1}), none, false);
            }).find(">= 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              surface.origin(start(0, {1, NAN, 1}), none, false);
            }).find("finite"),
            std::string::npos);
  EXPECT_NE(error_of([&] { curve.origin(start(0, {1.5}), none, false); }).find("in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              volume.origin(start(0, {1, 1, 1}), none, false);
            }).find("a tetrahedron needs 4 barycentrics"),
            std::string::npos);
  StartRequest both = start(0, {1, 1, 1});
  both.point = {1, 0, 0};
  EXPECT_NE(error_of([&] { surface.origin(both, none, false); }).find("not both"),
            std::string::npos);
  StartRequest far;
  far.point = {5, 5, 5, 5};
  EXPECT_NE(error_of([&] { volume.origin(far, none, false); }).find("lies in no tetrahedron"),
            std::string::npos);
  // A curve's SEG:t and two barycentrics are the same start.
  EXPECT_NEAR(curve.origin(start(3, {0.25}), none, false).at.bary[1], 0.25, 1e-15);
  EXPECT_NEAR(curve.origin(start(3, {3, 1}), none, false).at.bary[1], 0.25, 1e-15);
}

TEST(WalkableRules, TheFiveAndFortyFiveDegreeRule) {
  // Face 0 of the default torus is nearly vertical at the outer equator: its normal is ~x.
  const Walkable w(open_mesh("torus"), "torus");
  StartRequest s;
  s.simplex = 0;
  s.barycentric = {1, 1, 1};
  const Mat basis = w.walk_mesh().face_basis(0);
  const Vec3 e = basis.col(0), second = basis.col(1);
  const Vec3 n = e.cross(second);
  const auto lean = [&](double deg) {
    const Vec3 d = std::cos(deg * M_PI / 180) * e + std::sin(deg * M_PI / 180) * n;
    DirectionRequest r;
    r.direction = {d.x(), d.y(), d.z()};
    return r;
  };
  EXPECT_TRUE(w.origin(s, lean(3), true).warnings.empty());
  const Origin o = w.origin(s, lean(20), true);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("20.0° out of the plane of start triangle 0"), std::string::npos)
      << o.warnings[0];
  EXPECT_NEAR((o.layout - Vec2(1, 0)).norm(), 0.0, 1e-12) << "its projection is walked";
  EXPECT_NE(error_of([&] { w.origin(s, lean(50), true); }).find("50.0° out of the plane"),
            std::string::npos);
  EXPECT_NE(error_of([&] { w.origin(s, lean(90), true); }).find("perpendicular"),
            std::string::npos);
  DirectionRequest nan;
  nan.direction = {NAN, 0, 0};
  EXPECT_NE(error_of([&] { w.origin(s, nan, true); }).find("finite nonzero"), std::string::npos);
  EXPECT_NE(error_of([&] { w.origin(s, DirectionRequest{}, true); }).find("give a direction"),
            std::string::npos);
}

TEST(WalkableRules, SettingsThatDoNotApplyAreRefusedWithTheirNames) {
  const Walkable surface(open_mesh("torus"), "torus");
  const Walkable curve(open_mesh("torus-knot"), "torus-knot");
  const Walkable volume(open_mesh("s3"), "s3",
                        [](std::string_view w) { return "--" + std::string(w); });
  WalkSettings frenet;
  frenet.frenet = true;
  EXPECT_NE(error_of([&] {
              surface.check_settings(frenet);
            }).find("frenet does not apply here: torus is a surface; it is a curve-only option"),
            std::string::npos);
  WalkSettings reflect;
  reflect.boundary = BoundaryPolicy::kReflect;
  EXPECT_NE(error_of([&] { volume.check_settings(reflect); }).find("--boundary reflect"),
            std::string::npos)
      << "the front end's spelling";
  WalkSettings smooth;
  smooth.mode = FrameMode::kSmooth;
  EXPECT_NE(error_of([&] { curve.check_settings(smooth); }).find("facet or frames"),
            std::string::npos);
  WalkSettings frames;
  frames.mode = FrameMode::kFrames;
  EXPECT_NO_THROW(curve.check_settings(frames));
  WalkSettings fixed_plane;
  fixed_plane.frenet = true;
  fixed_plane.curve_mode = CurveMode::kTangent2D;
  EXPECT_THROW(curve.check_settings(fixed_plane), ArgumentError);
  EXPECT_THROW(surface.check_length(-1), ArgumentError);
  EXPECT_NO_THROW(curve.check_length(-1));  // a curve walks backwards
  EXPECT_THROW(curve.check_length(INFINITY), ArgumentError);
}

TEST(WalkableRules, TheWordsOfEverySettingRoundTrip) {
  for (const auto& [e, n] : kModeNames) EXPECT_EQ(value_of(kModeNames, n), e);
  for (const auto& [e, n] : kCurveModeNames) EXPECT_EQ(name_of(kCurveModeNames, e), n);
  EXPECT_EQ(word_list(kBoundaryNames), "stop or reflect");
  EXPECT_EQ(error_of([] { parse_word(kModeNames, "flat", "mode"); }),
            "mode: 'flat' is not facet, smooth or frames");
  EXPECT_EQ(to_string(parse_curve_mode("3d-2d")), "3d-2d");
}

// ---- every K through one object: the engine's own results ------------------------------------

TEST(WalkableTrace, EachKIsTheEnginesWalk) {
  const Walkable surface(open_mesh("torus"), "torus");
  TraceRequest t = at(7, {0.2, 0.3, 0.5}, 6.0);
  t.direction.angle_deg = 33;
  TraceOptions o;
  o.length = 6.0;
  o.compute_frame = true;
  const TraceResult direct = trace_geodesic(surface.walk_mesh(), {7, Vec3(0.2, 0.3, 0.5)},
                                            WalkMesh::direction_at_angle(33 * M_PI / 180), o);
  const WalkResult r = surface.trace(t);
  EXPECT_EQ(trace_to_json(direct).dump(), [&] {
    nlohmann::json j = trace_to_json(r);
    j.erase("mesh");
    return j.dump();
  }());
  const Walkable curve(open_mesh("torus-knot"), "torus-knot");
  CurveWalker cw(curve.mesh());
  cw.reset({4, 0.3});
  const WalkResult cd = cw.walk(-2.5);
  const WalkResult cr = curve.trace(at(4, {0.3}, -2.5));
  EXPECT_EQ(cr.path.points.size(), cd.path.points.size());
  EXPECT_EQ((cr.end_point - cd.end_point).norm(), 0.0);
  EXPECT_EQ((cr.frame.rotation - cd.frame.rotation).norm(), 0.0);
  const Walkable volume(open_mesh("s3"), "s3");
  VolumeStart vs;
  vs.tet = 2;
  vs.direction = Vec4(1, 0.3, -0.2, 0.1);
  const WalkResult vd = volume.volume().walk(vs, 1.5);
  TraceRequest v = at(2, {1, 1, 1, 1}, 1.5);
  v.direction.direction = {1, 0.3, -0.2, 0.1};
  const WalkResult vr = volume.trace(v);
  EXPECT_EQ((vr.end_point - vd.end_point).norm(), 0.0);
  EXPECT_EQ(vr.crossings, vd.crossings);
}

// ---- families on a 3-manifold ----------------------------------------------------------------

TEST(WalkableFamily, AFanAndParallelLinesInAFlatBox) {
  const Walkable w(box(6, 1.0 / 6), "box");
  FamilyRequest f;
  f.trace.start.point = {0.51, 0.47, 0.53};
  f.trace.direction.direction = {1, 0.4, 0.2};
  f.trace.length = 0.2;
  f.count = 12;
  const FamilyResult fan = w.family(f);
  ASSERT_EQ(fan.paths.size(), 12u);
  const Vec x = fan.paths[0].start_direction;
  const Vec y = fan.paths[3].start_direction;  // a quarter turn on (2π·3/12)
  EXPECT_NEAR(x.dot(Vec3(1, 0.4, 0.2).normalized()), 1.0, 1e-12);
  EXPECT_NEAR(x.dot(y), 0.0, 1e-12);
  for (int k = 0; k < 12; ++k) {  // member k at angle 2πk/12 in the plane of x, y; straight
    const WalkResult& p = fan.paths[size_t(k)];
    const double a = 2 * M_PI * k / 12;
    EXPECT_NEAR((p.start_direction - (std::cos(a) * x + std::sin(a) * y)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.end_point - p.start_point).norm(), 0.2, 1e-12) << "a straight line";
  }
  f.kind = FamilyOptions::Kind::kParallel;
  f.count = 5;
  f.spacing = 0.05;
  const FamilyResult par = w.family(f);
  const Vec s0 = par.paths[2].start_point;  // the middle member starts at the start
  EXPECT_NEAR((s0 - Vec3(0.51, 0.47, 0.53)).norm(), 0.0, 1e-12);
  for (int k = 0; k < 5; ++k) {
    const WalkResult& p = par.paths[size_t(k)];
    // Flat: the offset is a straight segment along y, the transported direction is x.
    EXPECT_NEAR((p.start_point - s0).norm(), std::abs(k - 2) * 0.05, 1e-12);
    EXPECT_NEAR((p.start_point - s0).dot(x), 0.0, 1e-12);
    EXPECT_NEAR((p.start_direction - x).norm(), 0.0, 1e-12);
  }
}

TEST(WalkableFamily, ACurveHasNoFamily) {
  const Walkable w(open_mesh("torus-knot"), "torus-knot");
  FamilyRequest f;
  f.trace = at(0, {0.5}, 1);
  EXPECT_NE(error_of([&] { w.family(f); }).find("a curve has one geodesic through a point"),
            std::string::npos);
}

namespace {

/// Member k of `paths` holds exactly the points, simplices, length, crossings and stop of m.
void expect_member(const WalkPaths& paths, size_t k, const WalkResult& m) {
  SCOPED_TRACE(testing::Message() << "member " << k);
  ASSERT_EQ(paths.arrays.path_size(k), m.path.size());
  EXPECT_EQ(0, std::memcmp(paths.arrays.path_points(k), m.path.points.data(),
                           m.path.size() * size_t(m.dimension) * sizeof(double)));
  const Index* faces = paths.arrays.path_faces(k);
  for (size_t i = 0; i < m.path.size(); ++i)
    EXPECT_EQ(faces[i], i < m.path.simplices.size() ? m.path.simplices[i] : m.end.simplex);
  EXPECT_EQ(paths.lengths[k], m.length);
  EXPECT_EQ(paths.crossings[k], m.crossings);
  EXPECT_EQ(paths.stopped[k], m.stopped);
}

/// A fan of `count` from simplex `s` at barycentrics `b`, heading `angle` degrees.
FamilyRequest fan(Index s, std::vector<double> b, double length, double angle, int count) {
  FamilyRequest f;
  f.trace = at(s, std::move(b), length);
  f.trace.direction.angle_deg = angle;
  f.count = count;
  return f;
}

/// family_paths() and family_paths_each() (batches of 7) against family(), member by member.
void expect_paths_are_the_family(const Walkable& w, const FamilyRequest& f) {
  FamilyRequest kept = f;  // without the view frame, as the bulk walks: the engine's loop
  kept.trace.frame = false;
  const FamilyResult whole = w.family(kept);
  WalkPaths paths;
  const FamilyResult bulk = w.family_paths(f, paths);
  EXPECT_EQ(bulk.crossings, whole.crossings);
  EXPECT_EQ(bulk.mesh, whole.mesh);
  ASSERT_EQ(paths.size(), whole.paths.size());
  EXPECT_EQ(paths.arrays.dimension, w.dimension());
  for (size_t k = 0; k < paths.size(); ++k) expect_member(paths, k, whole.paths[k]);
  size_t next = 0;
  w.family_paths_each(
      f,
      [&](int first, const WalkPaths& batch) {
        ASSERT_EQ(size_t(first), next);
        for (size_t k = 0; k < batch.size(); ++k) expect_member(batch, k, whole.paths[next + k]);
        next += batch.size();
      },
      7);
  EXPECT_EQ(next, whole.paths.size());
}

}  // namespace

TEST(WalkableFamily, PathsInBulkAreTheFamilysPathsOnSurfacesAndThreeManifolds) {
  // A surface (its paths the same in every frame mode: the bulk lanes know none), a surface
  // with a boundary reflected at, and a 3-manifold (its members copied in).
  const Walkable torus(open_mesh("torus"), "torus");
  FamilyRequest f = fan(3, {1, 2, 3}, 4.0, 25, 40);
  f.threads = 2;
  for (const FrameMode m : {FrameMode::kFacet, FrameMode::kSmooth, FrameMode::kFrames}) {
    f.trace.settings.mode = m;
    expect_paths_are_the_family(torus, f);
  }
  const Walkable plane(walktest::plane(10, 10, 0.1), "plane");
  FamilyRequest p = fan(12, {1, 1, 1}, 3.0, 20, 30);
  p.trace.settings.boundary = BoundaryPolicy::kReflect;
  p.kind = FamilyOptions::Kind::kParallel;
  p.spacing = 0.05;  // the outer members start off the plane: empty, stopped at the boundary
  expect_paths_are_the_family(plane, p);
  const Walkable b(box(6, 1.0 / 6), "box");
  FamilyRequest v;
  v.trace.start.point = {0.51, 0.47, 0.53};
  v.trace.direction.direction = {1, 0.4, 0.2};
  v.trace.length = 0.4;
  v.count = 20;
  expect_paths_are_the_family(b, v);
}

TEST(WalkableFamily, PathsInBulkKeepTheRulesTheBudgetAndCancel) {
  const Walkable w(open_mesh("torus"), "torus");
  FamilyRequest f = fan(0, {1, 1, 1}, 2.0, 0, 600);
  const FamilyResult fine = w.family(f);
  f.trace.max_crossings = fine.crossings / 2;  // the whole family over, each member under
  WalkPaths paths;
  EXPECT_THROW(w.family_paths(f, paths), BudgetError);
  long long batches = 0;
  EXPECT_THROW(w.family_paths_each(f, [&](int, const WalkPaths&) { ++batches; }), BudgetError);
  EXPECT_EQ(batches, 0) << "refused before the first batch";
  f.trace.max_crossings = kDefaultMaxCrossings;
  f.trace.direction.angle_deg.reset();
  EXPECT_THROW(w.family_paths(f, paths), ArgumentError) << "a family needs a direction";
  f.trace.direction.angle_deg = 0;
  f.count = 0;
  EXPECT_THROW(w.family_paths(f, paths), ArgumentError);
  const Walkable knot(open_mesh("torus-knot"), "torus-knot");
  FamilyRequest c;
  c.trace = at(0, {0.5}, 1);
  EXPECT_THROW(knot.family_paths(c, paths), ArgumentError) << "a curve has no family";
  // Cancelled inside a long member (looked at as its crossings are recorded) and across
  // short ones, on one thread and on two.
  int polls = 0;
  for (const int threads : {1, 2})
    for (const int count : {1, 4000}) {
      SCOPED_TRACE(testing::Message() << threads << " threads, " << count << " members");
      const Cancel cancel([&] { return ++polls >= 2; });  // once asked, it stays cancelled
      FamilyRequest g = fan(0, {1, 1, 1}, 4e6 / w.crossing_density() / count, 10, count);
      g.trace.max_crossings = kLargestMaxCrossings;
      g.trace.cancel = &cancel;
      g.threads = threads;
      polls = 0;
      EXPECT_THROW(w.family_paths(g, paths), Cancelled);
      EXPECT_EQ(polls, 2) << "the second look stopped it";
    }
}

// ---- the mesh record ------------------------------------------------------------------------

TEST(WalkableRecord, ResultsKnowTheirMeshAndFilesAreCheckedAgainstIt) {
  const Walkable w(open_mesh("torus:res=16x8"), "torus:res=16x8");
  TraceRequest t = at(0, {1, 1, 1}, 3);
  t.direction.angle_deg = 5;
  const WalkResult r = w.trace(t);
  const nlohmann::json j = trace_to_json(r);
  EXPECT_EQ(j["mesh"]["source"], "torus:res=16x8");
  EXPECT_EQ(j["mesh"]["vertices"], 128);
  EXPECT_EQ(j["mesh"]["simplices"], 256);
  EXPECT_EQ(j["mesh"]["dimension"], 3);
  EXPECT_EQ(j["mesh"]["simplex_dimension"], 2);
  const auto dir =
      std::filesystem::temp_directory_path() / ("sw_walkable_record-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "t.json";
  std::ofstream(file) << j.dump(2);
  EXPECT_NO_THROW(check_walked_on(file, "paths", w.mesh(), "torus:res=16x8"));
  const SimplicialComplex other = open_mesh("torus:res=16x9");
  const std::string m = error_of([&] { check_walked_on(file, "paths", other, "torus:res=16x9"); });
  EXPECT_NE(m.find("paths walked on torus:res=16x8 (128 vertices, 256 triangles in R^3), not on "
                   "torus:res=16x9 (144 vertices, 288 triangles in R^3)"),
            std::string::npos)
      << m;
  const WalkedOn read = read_walked_on(file);
  ASSERT_TRUE(read.mesh.has_value());
  EXPECT_EQ(read.mesh->vertices, 128);
  EXPECT_EQ(read.dimension, 3);
  std::filesystem::remove_all(dir);
}

TEST(WalkableRecord, ADirectoryHidesNoShapeAndIsNoMesh) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sw_walkable_dirs-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "torus");
  std::filesystem::create_directories(dir / "folder");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_EQ(open_mesh("torus").simplex_dimension(), 2) << "the shape, not the folder";
  const std::string m = error_of([] { open_mesh("folder"); });
  std::filesystem::current_path(cwd);
  EXPECT_EQ(m, "folder: is a directory, not a mesh file");
  std::filesystem::remove_all(dir);
}
