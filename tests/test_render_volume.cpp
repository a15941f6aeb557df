// Walking 3-manifolds through the viewer's Session (3-DOF controller, walk/volume.hpp) and
// drawing the walk headless: the frame invariant of the volume walker — rows x, y, z span the
// current tetrahedron — is the oracle, plus object pixels in the render.
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sw;

namespace {

using rendertest::context;

/// Largest distance (relative to the edge length) of a tetrahedron edge from span(rows 0..2).
double span_residual(const app::Session& s) {
  const auto sc = s.walking_scene();
  const Mat& r = sc.frame.rotation;
  const Mat x3 = r.topRows(3);
  const auto& c = s.mesh();
  const auto tet = c.simplex(sc.face);
  double worst = 0;
  for (int i = 1; i < 4; ++i) {
    const Vec e = c.position(tet[i]) - c.position(tet[0]);
    worst = std::max(worst, (e - x3.transpose() * (x3 * e)).norm() / e.norm());
  }
  return worst;
}

/// The interest point (frame origin) lies in the current tetrahedron: its barycentrics in the
/// tetrahedron's affine 3-space are >= 0 and it is in that 3-space.
void expect_origin_in_tet(const app::Session& s) {
  const auto sc = s.walking_scene();
  const auto& c = s.mesh();
  const auto tet = c.simplex(sc.face);
  Mat e(c.ambient_dimension(), 3);
  for (int i = 0; i < 3; ++i) e.col(i) = c.position(tet[i + 1]) - c.position(tet[0]);
  const Vec rel = sc.frame.origin - c.position(tet[0]);
  const Vec b = e.colPivHouseholderQr().solve(rel);
  EXPECT_LT((e * b - rel).norm(), 1e-9);
  EXPECT_GE(b.minCoeff(), -1e-9);
  EXPECT_LE(b.sum(), 1 + 1e-9);
}

}  // namespace

TEST(RenderVolume, SessionWalksS3WithA3DofControllerKeepingTheTetInXYZ) {
  app::Session s("s3");
  ASSERT_EQ(s.mesh().simplex_dimension(), 3);
  ASSERT_TRUE(s.has_walker()) << "3-manifolds must be walkable";
  s.settings.anim_seconds = 0;
  EXPECT_LT(span_residual(s), 1e-9);
  const Vec p0 = s.walking_scene().frame.origin;
  const Index t0 = s.walking_scene().face;
  std::vector<Index> tets{t0};
  // A walk using all three controller axes (x, y and the gaze z).
  const Vec3 steps[] = {
      {0, 0.15, 0}, {0.1, 0.05, 0}, {0, 0, 0.12}, {-0.05, 0.1, -0.08}, {0.0, 0.2, 0.0}};
  for (int rep = 0; rep < 4; ++rep)
    for (const Vec3& d : steps) {
      s.step(d);
      const auto sc = s.walking_scene();
      EXPECT_LT(span_residual(s), 1e-9) << "rep " << rep;
      EXPECT_LT(orthonormality_error(sc.frame.rotation), 1e-12);
      EXPECT_NEAR(sc.frame.rotation.determinant(), 1.0, 1e-9);
      // s3 is the unit 3-sphere: the walker stays on its polytope (|P| <= 1, not far inside).
      EXPECT_LE(sc.frame.origin.norm(), 1.0 + 1e-9);
      EXPECT_GT(sc.frame.origin.norm(), 0.8);
      expect_origin_in_tet(s);
      tets.push_back(sc.face);
    }
  std::sort(tets.begin(), tets.end());
  EXPECT_GT(std::unique(tets.begin(), tets.end()) - tets.begin(), 3) << "the walk crossed facets";
  // The trail holds every event point in R^4.
  EXPECT_EQ(s.trail().dimension, 4);
  EXPECT_GT(s.trail().points.size() / 4, size_t(20));
  // Undo the whole walk, then redo it.
  const Vec p_end = s.walking_scene().frame.origin;
  const Mat r_end = s.walking_scene().frame.rotation;
  for (int i = 0; i < 20; ++i) s.undo();
  EXPECT_LT((s.walking_scene().frame.origin - p0).norm(), 1e-12);
  EXPECT_EQ(s.walking_scene().face, t0);
  for (int i = 0; i < 20; ++i) s.redo();
  EXPECT_LT((s.walking_scene().frame.origin - p_end).norm(), 1e-12);
  EXPECT_LT((s.walking_scene().frame.rotation - r_end).norm(), 1e-12);
}

TEST(RenderVolume, ZAxisMovesAlongTheGazeInsideATetAndPushNegates) {
  app::Session a("s3"), b("s3");
  a.settings.anim_seconds = b.settings.anim_seconds = 0;
  const Vec p0 = a.walking_scene().frame.origin;
  const Vec z = a.walking_scene().frame.rotation.row(2).transpose();
  // A step far shorter than the tetrahedron's size stays inside it: a straight line along z.
  a.step(Vec3(0, 0, 0.01));
  EXPECT_EQ(a.walking_scene().face, b.walking_scene().face);
  EXPECT_LT((a.walking_scene().frame.origin - (p0 + 0.01 * z)).norm(), 1e-12);
  b.settings.push = true;
  b.step(Vec3(0, 0, -0.01));
  EXPECT_LT((a.walking_scene().frame.origin - b.walking_scene().frame.origin).norm(), 1e-12);
  // View state round trip on a 3-manifold (4 barycentrics).
  app::Session c("s3");
  c.apply_state_string(a.state_string());
  EXPECT_LT((c.walking_scene().frame.origin - a.walking_scene().frame.origin).norm(), 1e-9);
  EXPECT_LT((c.walking_scene().frame.rotation - a.walking_scene().frame.rotation).norm(), 1e-9);
  // Reset goes back to the start.
  a.reset();
  EXPECT_LT((a.walking_scene().frame.origin - p0).norm(), 1e-12);
}

TEST(RenderVolume, ScriptStepAndStartDriveTheVolumeWalker) {
  app::Session s("16-cell");
  s.settings.anim_seconds = 0;
  auto run = [&](const std::string& text) {
    for (auto& c : app::parse_script(text, "volume.script"))
      s.run(c, "volume.script", nullptr, nullptr);
  };
  run("start 1 0.1 0.2 0.3 0.4\nstep 0 0.3 0.1\nstep 0.2 0 -0.1\n");
  EXPECT_LT(span_residual(s), 1e-9);
  EXPECT_THROW(run("start 0 0.5 0.5 0"), ParseError) << "3 barycentrics for a tetrahedron";
}

TEST(RenderVolume, HeadlessRenderOfAnS3WalkHasObjectPixels) {
  NEED_GL();
  app::Session s("s3");
  s.settings.anim_seconds = 0;
  for (int i = 0; i < 12; ++i) s.step(Vec3(0.02 * (i % 3), 0.12, 0.03));
  render::Renderer r;
  r.set_mesh(s.mesh());
  r.set_trail(s.trail());
  const int w = 320, h = 240;
  render::Image img = r.render_image(s.walking_scene(), s.walking_view(), s.walking_draw(), w, h);
  size_t object = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto* p = img.pixel(x, y);
      object += !(p[0] > 250 && p[1] > 250 && p[2] > 250);
    }
  EXPECT_GT(object, size_t(w * h / 20)) << "the tetrahedra near the walker are drawn";
  // Keep a copy to look at when asked (SW_KEEP_RENDER=dir).
  if (const char* keep = std::getenv("SW_KEEP_RENDER"))
    render::write_png(fs::path(keep) / "s3-walk.png", img, true);
}

TEST(RenderVolume, OctopusTetMeshFromLibiglIsWalkable) {
  const fs::path f =
      fs::path(SPACEWALK_TEST_DIR) / "data" / "libigl-tutorial-data" / "octopus-low.mesh";
  app::Session s(f.string());
  ASSERT_EQ(s.mesh().simplex_dimension(), 3);
  ASSERT_TRUE(s.has_walker());
  s.settings.anim_seconds = 0;
  for (int i = 0; i < 10; ++i) {
    s.step(Vec3(0.0, 0.02, 0.01));
    EXPECT_LT(span_residual(s), 1e-9);
    expect_origin_in_tet(s);
  }
}

// The interaction level of detail keeps every k-th simplex and its per-simplex colour: colour
// simplex s red when s % k == 0 and blue otherwise; the decimated draw must show red only
// (a wrong primitive -> simplex map would fetch the blue ones).
TEST(RenderLod, DecimatedDrawMeetsTheBudgetAndKeepsSimplexColours) {
  NEED_GL();
  MeshData d;
  d.N = 3;
  d.K = 2;
  const int g = 40;  // 2·g² = 3200 triangles
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i)
      d.positions.insert(d.positions.end(), {-1 + 2.0 * i / g, -1 + 2.0 * j / g, 0.0});
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      int a = j * (g + 1) + i, b = a + 1, c = a + g + 1, e = c + 1;
      d.simplices.insert(d.simplices.end(), {a, b, e, a, e, c});
    }
  const int k = 4;
  const size_t ns = d.simplices.size() / 3;
  for (size_t s = 0; s < ns; ++s) {
    const bool red = s % k == 0;
    d.simplex_colors.insert(d.simplex_colors.end(),
                            {red ? 1.0f : 0.0f, 0.0f, red ? 0.0f : 1.0f, 1.0f});
  }
  SimplicialComplex c = SimplicialComplex::build(std::move(d));
  render::Renderer r;
  r.set_triangle_budget(ns / k);
  r.set_mesh(c);
  EXPECT_EQ(r.drawn_triangles(false), ns);
  EXPECT_LE(r.drawn_triangles(true), ns / k);
  EXPECT_GE(r.drawn_triangles(true), ns / k - 1);
  render::SceneState sc;
  sc.frame = ViewFrame::identity(3);
  sc.frame.origin = r.center();
  render::DrawOptions o;
  o.marker = false;
  o.highlight_face = false;
  auto count = [&](const render::Image& img, size_t& red, size_t& blue) {
    red = blue = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const auto* p = img.pixel(x, y);
        red += p[0] > 60 && p[2] < 30;
        blue += p[2] > 60 && p[0] < 30;
      }
  };
  size_t red, blue;
  count(r.render_image(sc, render::ViewOptions{}, o, 200, 200), red, blue);
  EXPECT_GT(blue, 2 * red) << "full mesh: 3 of 4 simplices blue";
  o.reduced = true;
  count(r.render_image(sc, render::ViewOptions{}, o, 200, 200), red, blue);
  EXPECT_GT(red, size_t(200 * 200 / 40)) << "decimated mesh drawn";
  EXPECT_EQ(blue, size_t(0)) << "only the kept (red) simplices, with their own colours";
  // Under budget: nothing to decimate, the reduced draw is the full one.
  r.set_triangle_budget(ns);
  EXPECT_EQ(r.drawn_triangles(true), ns);
}

// docs/user-guide.md's controls table is a copy of app/detail/controls.hpp (the help overlay).
TEST(RenderDocs, UserGuideControlsTableMatchesControlsHpp) {
  const fs::path guide = fs::path(SPACEWALK_TEST_DIR) / ".." / "docs" / "user-guide.md";
  std::ifstream in(guide);
  ASSERT_TRUE(in) << guide;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (const auto& c : app::control_rows()) {
    const std::string row = std::string("| ") + c.keys + " | " + c.action + " |";
    EXPECT_NE(text.find(row), std::string::npos) << "missing in the user guide: " << row;
  }
}
