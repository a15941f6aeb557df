// The positioning choices of §2 (curves: curve mode, Frenet orientation, N-D choice) and §3
// (surfaces in R^N: the three N-D strategies) in the walker, the scripts and the view state.
// The choices that end in the same frame differ in the path to it, i.e. in their animation:
// the end frames agree to round-off (and match the analytic target: the new facet in x–y, or
// the new tangent on x with the Frenet normal on y), the frames half way differ.
#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/walker.hpp>
#include <spacewalk/walk/words.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace sw;

constexpr double kEnd = 1e-12;      // same end frame: round-off apart
constexpr double kApart = 1e-3;     // animations that differ: far beyond round-off
constexpr double kExactly = 1e-14;  // a change of option moves nothing

/// Two triangles in R^4 hinged on the edge (1,0,0,0)–(0,1,0,0); the second leaves the x–y
/// plane in both z and w, so B̂ has a hidden component ŵ and the three strategies of §3
/// take different paths to the same frame.
SimplicialComplex hinge_in_r4() {
  MeshData d;
  d.N = 4;
  d.K = 2;
  d.positions = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0.6, 0.8};
  d.simplices = {0, 1, 2, 2, 1, 3};
  return SimplicialComplex::build(d);
}

/// A space curve x0..x3 in R^3: planar at x1 (in z = 0), leaving that plane at x2.
SimplicialComplex twisted_polyline() {
  MeshData d;
  d.N = 3;
  d.K = 1;
  d.positions = {-1, 0, 0, 0, 0, 0, 1, 0.5, 0, 2, 0.5, 0.8};
  d.simplices = {0, 1, 1, 2, 2, 3};
  return SimplicialComplex::build(d);
}

struct Crossing {
  Mat end, half;
};

/// Walk from face 0's centre across the hinge with strategy s; the end frame and the
/// animation's frame half way through the crossing.
Crossing cross_hinge(const walk::WalkMesh& wm, walk::NdStrategy s) {
  walk::WalkerOptions o;
  o.strategy = s;
  o.record_transitions = true;
  walk::Walker w(wm, {0, Vec3(1 / 3., 1 / 3., 1 / 3.)}, Vec2(1, 0), o);
  // Towards the edge x + y = 1 (0.236 away), then 0.16 into the second face.
  w.step(Vec2(0.4 / std::sqrt(2.0), 0.4 / std::sqrt(2.0)));
  EXPECT_EQ(w.where().simplex, 1);
  EXPECT_EQ(w.last_transitions().size(), 1u);
  Crossing c;
  c.end = w.frame().rotation;
  EXPECT_TRUE(w.transition_frame(0.5, c.half));
  return c;
}

TEST(Choices, TheThreeStrategiesEndInOneFrameAndAnimateDifferently) {
  const SimplicialComplex m = hinge_in_r4();
  const walk::WalkMesh wm(m);
  const Crossing s1 = cross_hinge(wm, walk::NdStrategy::kZWFirst);
  const Crossing s2 = cross_hinge(wm, walk::NdStrategy::kHingeFirst);
  const Crossing s3 = cross_hinge(wm, walk::NdStrategy::kGeodesic);
  // The maximal projection of the new face: both its edges lie in the x–y plane (rows 0, 1).
  const Vec e1 = m.position(1) - m.position(2), e2 = m.position(3) - m.position(2);
  for (const Crossing* c : {&s1, &s2, &s3}) {
    EXPECT_LT(orthonormality_error(c->end), kEnd);
    EXPECT_NEAR(c->end.determinant(), 1.0, kEnd);
    for (int r = 2; r < 4; ++r) {
      EXPECT_NEAR(c->end.row(r).dot(e1), 0.0, kEnd);
      EXPECT_NEAR(c->end.row(r).dot(e2), 0.0, kEnd);
    }
    EXPECT_LT(orthonormality_error(c->half), kEnd);
  }
  EXPECT_LT((s1.end - s2.end).norm(), kEnd);
  EXPECT_LT((s1.end - s3.end).norm(), kEnd);
  EXPECT_GT((s1.half - s2.half).norm(), kApart);
  EXPECT_GT((s1.half - s3.half).norm(), kApart);
  EXPECT_GT((s2.half - s3.half).norm(), kApart);
}

/// Walk the twisted polyline from segment 0 onto segment 1, then across x2 (where the curve
/// leaves the osculating plane of x1) with the given curve choices.
Crossing cross_twist(const SimplicialComplex& c, walk::CurveMode mode, bool frenet, int nd) {
  walk::WalkerOptions o;
  o.curve_mode = mode;
  o.frenet = frenet;
  o.nd_choice = nd;
  o.record_transitions = true;
  walk::SimplexPoint p;
  p.simplex = 0;
  p.bary = Vec2(0.5, 0.5);
  walk::Walker w(c, p, o);
  w.step(Vec2(1.0, 0));  // past x1, half way along segment 1 (length 1.118)
  EXPECT_EQ(w.where().simplex, 1);
  w.step(Vec2(1.0, 0));  // past x2 into segment 2
  EXPECT_EQ(w.where().simplex, 2);
  EXPECT_EQ(w.last_curve_transitions().size(), 1u);
  Crossing r;
  r.end = w.frame().rotation;
  EXPECT_TRUE(w.transition_frame(0.5, r.half));
  return r;
}

TEST(Choices, CurveModesAndNdChoicesEndInTheFrenetFrameAndAnimateDifferently) {
  const SimplicialComplex c = twisted_polyline();
  using walk::CurveMode;
  const Crossing m32 = cross_twist(c, CurveMode::kTangent3DAdjust2D, true, 1);
  const Crossing m33 = cross_twist(c, CurveMode::kTangent3DAdjust3D, true, 1);
  const Crossing n2 = cross_twist(c, CurveMode::kTangent3DAdjust3D, true, 2);
  const Crossing n3 = cross_twist(c, CurveMode::kTangent3DAdjust3D, true, 3);
  // The Frenet frame of x1 x2 x3: T = the new segment, N = the curvature vector's part ⟂ T.
  const Vec a = (c.position(2) - c.position(1)).normalized();
  const Vec b = (c.position(3) - c.position(2)).normalized();
  const Vec n = (b - a - (b - a).dot(b) * b).normalized();
  for (const Crossing* x : {&m32, &m33, &n2, &n3}) {
    EXPECT_NEAR(x->end.row(0).dot(b), 1.0, kEnd);
    EXPECT_NEAR(std::abs(x->end.row(1).dot(n)), 1.0, kEnd);
    EXPECT_NEAR(x->end.determinant(), 1.0, kEnd);
    EXPECT_LT(orthonormality_error(x->half), kEnd);
  }
  EXPECT_LT((m32.end - m33.end).norm(), kEnd);
  EXPECT_LT((m33.end - n2.end).norm(), kEnd);
  EXPECT_LT((m33.end - n3.end).norm(), kEnd);
  EXPECT_GT((m32.half - m33.half).norm(), kApart);
  EXPECT_GT((m33.half - n3.half).norm(), kApart);
  EXPECT_GT((m32.half - n3.half).norm(), kApart);
  // Without the Frenet turn the two adjustments end apart: 3d-2d rocks about the old line
  // first, 3d-3d turns in the plane of the two segments, and nothing brings them together.
  const Crossing f32 = cross_twist(c, CurveMode::kTangent3DAdjust2D, false, 1);
  const Crossing f33 = cross_twist(c, CurveMode::kTangent3DAdjust3D, false, 1);
  EXPECT_NEAR(f32.end.row(0).dot(b), 1.0, kEnd);
  EXPECT_NEAR(f33.end.row(0).dot(b), 1.0, kEnd);
  EXPECT_GT((f32.end - f33.end).norm(), kApart);
}

/// Parse `text` as s.txt and run it on the session (no display).
void run_script(app::Session& s, const std::string& text) {
  for (const app::ScriptCommand& c : app::parse_script(text, "s.txt")) s.run(c, "s.txt", {}, {});
}

/// The message of the ParseError that running `text` raises ("" when none).
std::string script_error(app::Session& s, const std::string& text) {
  try {
    run_script(s, text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Choices, EveryCurveCommandReachesTheWalkerMidWalkWithoutMovingP) {
  app::Session s("s3-curve:res=400");  // a curve in R^4
  s.settings.anim_seconds = 0;
  run_script(s, "walk 0 0.3 3\n");
  const walk::Walker& w = *s.walker();
  const Vec p = w.point();
  const walk::SimplexPoint at = w.where();
  auto unmoved = [&] {
    EXPECT_LT((w.point() - p).norm(), kExactly);
    EXPECT_EQ(w.where().simplex, at.simplex);
    EXPECT_LT(orthonormality_error(w.frame().rotation), kEnd);
  };
  EXPECT_EQ(w.options().curve_mode, walk::CurveMode::kScreen2D);
  run_script(s, "curve-mode 3d-2d\n");
  EXPECT_EQ(w.options().curve_mode, walk::CurveMode::kTangent3DAdjust2D);
  unmoved();
  EXPECT_FALSE(w.options().frenet);
  run_script(s, "frenet on\n");
  EXPECT_TRUE(w.options().frenet);
  unmoved();
  run_script(s, "nd-choice 3\n");
  EXPECT_EQ(w.options().nd_choice, 3);
  unmoved();
  run_script(s, "frenet off\ncurve-mode 2d-tangent\n");
  EXPECT_FALSE(w.options().frenet);
  EXPECT_EQ(w.options().curve_mode, walk::CurveMode::kTangent2D);
  unmoved();
  // Back to a 3D mode: row 0 returns from the projected tangent to the tangent itself.
  run_script(s, "curve-mode 3d-3d\n");
  EXPECT_EQ(w.options().curve_mode, walk::CurveMode::kTangent3DAdjust3D);
  unmoved();
  EXPECT_NEAR(w.frame().rotation.row(0).dot(w.direction()), 1.0, kEnd);
  // The walk goes on in the new mode, and undo keeps it (the options are not history).
  run_script(s, "walk 0 0.3 3\n");
  EXPECT_GT((w.point() - p).norm(), 0.1);
  EXPECT_NEAR(w.frame().rotation.row(0).dot(w.direction()), 1.0, kEnd);
  run_script(s, "undo\n");
  EXPECT_EQ(w.options().curve_mode, walk::CurveMode::kTangent3DAdjust3D);
  EXPECT_NEAR(w.frame().rotation.row(0).dot(w.direction()), 1.0, kEnd);
}

TEST(Choices, StrategyAndModeReachTheSurfaceWalker) {
  app::Session s("clifford-torus:res=24x24");  // a surface in R^4
  run_script(s, "strategy 2\n");
  EXPECT_EQ(s.walker()->options().strategy, walk::NdStrategy::kHingeFirst);
  run_script(s, "strategy 3\n");
  EXPECT_EQ(s.walker()->options().strategy, walk::NdStrategy::kGeodesic);
  run_script(s, "mode smooth\n");
  EXPECT_EQ(s.walker()->options().mode, walk::FrameMode::kSmooth);
  run_script(s, "mode facet\n");
  EXPECT_EQ(s.walker()->options().mode, walk::FrameMode::kFacet);
}

TEST(Choices, AWrongValueOrAChoiceThatDoesNotApplyNamesTheLine) {
  // Wrong words: refused when the script is read, with the line.
  for (const char* bad : {"walk 0 0.1\ncurve-mode 4d\n", "walk 0 0.1\nnd-choice 4\n",
                          "walk 0 0.1\nfrenet maybe\n", "walk 0 0.1\nstrategy 0\n"}) {
    try {
      app::parse_script(bad, "s.txt");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), 2) << bad;
      EXPECT_NE(std::string(e.what()).find("s.txt:2:"), std::string::npos) << e.what();
    }
  }
  // A choice that does not apply to the loaded K, N or mode: refused when it runs.
  struct Case {
    const char* mesh;
    const char* script;
    const char* says;
  };
  const Case cases[] = {
      {"torus:res=24x12", "curve-mode 3d-3d", "curve-mode: applies to curves"},
      {"torus:res=24x12", "frenet on", "frenet: applies to curves"},
      {"torus:res=24x12", "nd-choice 2", "nd-choice: applies to curves"},
      {"torus:res=24x12", "strategy 2", "strategy: applies to facet mode on surfaces in R^N"},
      {"clifford-torus:res=24x24", "mode smooth\nstrategy 2", "smooth mode"},
      {"clifford-torus:res=24x24", "mode frames\nstrategy 2", "vertex-frame mode"},
      {"s3-curve:res=100", "mode frames\ncurve-mode 3d-2d", "vertex-frame mode"},
      {"s3-curve:res=100", "strategy 2", "this mesh is a curve in R^4"},
      {"s3-curve:res=100", "mode smooth",
       "mode: mode smooth does not apply here: s3-curve:res=100 is a curve; a curve walks in "
       "facet or frames mode"},
      {"s3-curve:res=100", "curve-mode 3d-3d\nnd-choice 2", "frenet on"},
      {"s3-curve:res=100", "curve-mode 3d-3d\nfrenet on\ncurve-mode 2d-tangent", "frenet off"},
      {"s3-curve:res=100", "curve-mode 2d-tangent\nfrenet on", "2d-tangent"},
      {"s3-curve:res=100", "frenet off", "screen-2d always"},
      {"figure8-curve:res=100", "curve-mode 3d-2d", "in the plane"},
      {"s3:res=4", "mode smooth", "3-manifold in R^4"},
      {"s3:res=4", "curve-mode 3d-3d", "3-manifold"},
      {"s3:res=4", "strategy 3", "3-manifold"},
  };
  for (const Case& c : cases) {
    app::Session s(c.mesh);
    const std::string script = std::string("anim 0\n") + c.script + "\n";
    const int line = int(std::count(script.begin(), script.end(), '\n'));
    const std::string e = script_error(s, script);
    EXPECT_NE(e.find("s.txt:" + std::to_string(line) + ":"), std::string::npos)
        << c.mesh << " / " << c.script << ": " << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.mesh << " / " << c.script << ": " << e;
  }
}

TEST(Choices, ViewStateCarriesTheCurveChoices) {
  app::Session a("s3-curve:res=200");
  run_script(a, "anim 0\ncurve-mode 3d-2d\nfrenet on\nnd-choice 3\nwalk 0 0.2 2\n");
  app::Session b("s3-curve:res=200");
  b.apply_state_string(a.state_string());
  EXPECT_EQ(b.settings.curve_mode, walk::CurveMode::kTangent3DAdjust2D);
  EXPECT_TRUE(b.settings.frenet);
  EXPECT_EQ(b.settings.nd_choice, 3);
  EXPECT_EQ(b.walker()->options().curve_mode, walk::CurveMode::kTangent3DAdjust2D);
  EXPECT_TRUE(b.walker()->options().frenet);
  EXPECT_EQ(b.walker()->options().nd_choice, 3);
  EXPECT_LT((b.walker()->point() - a.walker()->point()).norm(), 1e-9);
  // A state naming the Frenet turn with the fixed plane of 2d-tangent is refused.
  nlohmann::json j = nlohmann::json::parse(a.state_string());
  j["settings"]["curve_mode"] = "2d-tangent";
  EXPECT_THROW(b.apply_state_string(j.dump()), ParseError);
  // Surfaces: the strategy and the mode travel too.
  app::Session c("clifford-torus:res=24x24");
  run_script(c, "strategy 3\n");
  app::Session d("clifford-torus:res=24x24");
  d.apply_state_string(c.state_string());
  EXPECT_EQ(d.settings.strategy, 3);
  EXPECT_EQ(d.walker()->options().strategy, walk::NdStrategy::kGeodesic);
}

// What the viewer shows: the session animates a curve vertex with the walker's own staged
// rotations, so 3d-2d and 3d-3d look different on the way and the same at the end.
TEST(Choices, TheViewerAnimatesTheCurveModesDifferently) {
  auto half_and_end = [](const char* mode) {
    app::Session s("torus-knot:res=60");
    // Past the first vertex first: the start frame already holds the next segment in its
    // projection plane, so only from the second vertex on does the curve leave it (torsion).
    run_script(s,
               std::string("anim 0\nfrenet on\ncurve-mode ") + mode + "\nwalk 0 0.3 1\nanim 1\n");
    s.step(Vec2(0.3, 0));  // over a vertex or two (segments are about 0.28 long)
    EXPECT_TRUE(s.animating());
    s.update(0.5);
    const Mat half = s.walking_scene().frame.rotation;
    s.update(0.6);
    EXPECT_FALSE(s.animating());
    return std::pair<Mat, Mat>(half, s.walking_scene().frame.rotation);
  };
  const auto [h32, e32] = half_and_end("3d-2d");
  const auto [h33, e33] = half_and_end("3d-3d");
  EXPECT_LT((e32 - e33).norm(), kEnd);
  EXPECT_GT((h32 - h33).norm(), kApart);
}

}  // namespace
