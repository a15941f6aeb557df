// Headless rendering (EGL): pixels checked against geometry the test knows exactly.
#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/render/view.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace sw;
using namespace sw::render;

namespace {

using rendertest::context;

using rendertest::count_object;
using rendertest::is_background;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("sw_render_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A flat square in R^4 whose hidden coordinate is w = x: the 4D depth grows left to right.
SimplicialComplex depth_ramp() {
  MeshData d;
  d.N = 4;
  d.K = 2;
  const int g = 8;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i) {
      double x = -1 + 2.0 * i / g, y = -1 + 2.0 * j / g;
      d.positions.insert(d.positions.end(), {x, y, 0.0, x});
    }
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      int a = j * (g + 1) + i, b = a + 1, c = a + g + 1, e = c + 1;
      d.simplices.insert(d.simplices.end(), {a, b, e, a, e, c});
    }
  return SimplicialComplex::build(std::move(d));
}

}  // namespace

TEST(RenderImage, PngNeverOverwritesWithoutForceAndRoundTrips) {
  fs::path p = temp_dir() / "img.png";
  fs::remove(p);
  Image img(5, 3);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = std::uint8_t(i * 7);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  write_png(p, img, false);
  EXPECT_THROW(write_png(p, img, false), IoError);
  EXPECT_NO_THROW(write_png(p, img, true));
  Image back = read_png(p);
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, img.rgba);
  // No temporary files left behind.
  int files = 0;
  for (auto& e : fs::directory_iterator(p.parent_path()))
    files += e.path().filename().string().rfind("img.png", 0) == 0;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_png(temp_dir() / "no-such-dir" / "x.png", img, false), IoError);
}

TEST(RenderImage, NumberedPathsSkipExistingFiles) {
  fs::path d = temp_dir() / "numbered";
  fs::remove_all(d);
  fs::create_directories(d);
  EXPECT_EQ(next_numbered_path(d, "shot").filename(), "shot-0001.png");
  std::ofstream(d / "shot-0001.png") << "x";
  std::ofstream(d / "shot-0002.png") << "x";
  EXPECT_EQ(next_numbered_path(d, "shot").filename(), "shot-0003.png");
}

TEST(RenderImage, ParseSize) {
  int w, h;
  parse_size("640x480", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  for (const char* bad : {"640", "x480", "0x10", "10x-1", "20000x10", "10x10x", "axb"})
    EXPECT_THROW(parse_size(bad, w, h), ArgumentError) << bad;
}

TEST(RenderView, PerspectiveFrom4DEyeScalesByDepth) {
  ViewFrame f = ViewFrame::identity(4);
  ViewOptions v;
  v.eye4d = 2.0;
  Camera cam = make_camera(v, 1.0, 1.0);
  // e/(e+w): w = +1 (far) shrinks by 2/3, w = -1 (near) grows by 2.
  Vec4 far = project_to_volume(f, cam, Vec4(1, 0, 0, 1));
  Vec4 near = project_to_volume(f, cam, Vec4(1, 0, 0, -1));
  EXPECT_NEAR(far[0], 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(near[0], 2.0, 1e-15);
  v.projection = Projection4D::kOrthographic;
  EXPECT_NEAR(project_to_volume(f, make_camera(v, 1.0, 1.0), Vec4(1, 0, 0, 1))[0], 1.0, 1e-15);
}

TEST(RenderPixels, TorusFromItsAxisShowsTheHole) {
  NEED_GL();
  SimplicialComplex c = SimplicialComplex::build(shapes::make_shape("torus:R=1,r=0.4,res=48x24"));
  Renderer r;
  r.set_mesh(c);
  SceneState s;
  s.frame = ViewFrame::identity(3);
  s.frame.origin = r.center();
  DrawOptions d;
  d.marker = false;
  Image img = r.render_image(s, ViewOptions{}, d, 200, 200);
  // The torus's axis is z (the gaze): the hole (radius R - r = 0.6) is background at the
  // centre, the tube at radius R is object, and the far corners are background.
  EXPECT_TRUE(is_background(img.pixel(100, 100)));
  EXPECT_TRUE(is_background(img.pixel(2, 2)));
  // Where radius 1 lands on screen, from the CPU mirror of the shader.
  Vec3 ndc;
  Camera cam = make_camera(ViewOptions{}, r.radius(), 1.0);
  ASSERT_TRUE(project_to_ndc(s.frame, cam, Vec3(1.0, 0, 0), ndc));
  int px = int((ndc.x() + 1) * 0.5 * 200), py = int((1 - ndc.y()) * 0.5 * 200);
  EXPECT_FALSE(is_background(img.pixel(px, py))) << px << "," << py;
  EXPECT_GT(count_object(img), size_t(200 * 200 / 8));
}

TEST(RenderPixels, DepthColourBlueNearRedFar) {
  NEED_GL();
  SimplicialComplex c = depth_ramp();
  Renderer r;
  r.set_mesh(c);
  SceneState s;
  s.frame = ViewFrame::identity(4);
  s.frame.origin = r.center();
  ViewOptions v;
  v.projection = Projection4D::kOrthographic;  // keep the square a square
  DrawOptions d;
  d.depth_color = true;
  d.color_bar = false;
  d.marker = false;
  d.depth_lo = -1, d.depth_hi = 1;
  Image img = r.render_image(s, v, d, 240, 240);
  // x = w: left third near (blue), right third far (red); the middle is the neutral mid colour.
  auto left = img.pixel(120 - 45, 120), right = img.pixel(120 + 45, 120);
  EXPECT_GT(int(left[2]), int(left[0]) + 40) << "left should be blue";
  EXPECT_GT(int(right[0]), int(right[2]) + 40) << "right should be red";
  // Reversing the hidden axis (w -> -w) swaps near and far.
  s.frame.rotation(3, 3) = -1;
  Image flipped = r.render_image(s, v, d, 240, 240);
  auto l2 = flipped.pixel(120 - 45, 120);
  EXPECT_GT(int(l2[0]), int(l2[2]) + 40) << "after the flip the left is the far (red) side";
}

TEST(RenderPixels, ColourBarDrawnWithDepthColour) {
  NEED_GL();
  SimplicialComplex c = depth_ramp();
  Renderer r;
  r.set_mesh(c);
  SceneState s;
  s.frame = ViewFrame::identity(4);
  s.frame.origin = r.center();
  DrawOptions d;
  d.depth_color = true;
  d.marker = false;
  ViewOptions v;
  v.distance = 6;  // small object, the bar stands alone on the right
  Image img = r.render_image(s, v, d, 400, 300);
  // The bar: red at its top, blue at its bottom, near the right edge.
  int reds = 0, blues = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 300; x < 400; ++x) {
      auto p = img.pixel(x, y);
      reds += p[0] > 150 && p[2] < 80 && y < 150;
      blues += p[2] > 150 && p[0] < 90 && y > 150;
    }
  EXPECT_GT(reds, 50);
  EXPECT_GT(blues, 50);
}

TEST(RenderPixels, GpuTransformMatchesCpuMirrorForManyDimensions) {
  NEED_GL();
  // A tiny triangle around a random point of R^N seen through a random frame: its pixel,
  // predicted on the CPU, must be covered. N = 3, 5 (two attribute blocks), 16 (four) and
  // 20 (the CPU fallback path beyond 16).
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n : {3, 5, 16, 20}) {
    MeshData d;
    d.N = n;
    d.K = 2;
    Vec p(n), e1(n), e2(n);
    for (int k = 0; k < n; ++k) p[k] = 0.3 * g(rng), e1[k] = g(rng), e2[k] = g(rng);
    e1 = 0.03 * e1.normalized(), e2 = 0.03 * e2.normalized();
    Vec far = Vec::Zero(n);  // a far vertex triangle so the bounding sphere has radius ~1
    far[0] = 1;
    for (const Vec& q :
         {Vec(p - e1 - e2), Vec(p + e1 - e2), Vec(p + e2), Vec(far), Vec(far + e1), Vec(-far)})
      d.positions.insert(d.positions.end(), q.data(), q.data() + n);
    d.simplices = {0, 1, 2, 3, 4, 5};
    SimplicialComplex c = SimplicialComplex::build(std::move(d));
    Mat q = Mat::NullaryExpr(n, n, [&] { return g(rng); });
    Eigen::HouseholderQR<Mat> qr(q);
    Mat R = qr.householderQ();
    Renderer r;
    r.set_mesh(c);
    SceneState s;
    s.frame.rotation = R.transpose();
    s.frame.origin = r.center();
    DrawOptions dr;
    dr.marker = false;
    dr.surface_color = {0, 0, 0, 1};
    // Move the camera so the small triangle is in view.
    Image img = r.render_image(s, ViewOptions{}, dr, 300, 300);
    Vec3 ndc;
    ASSERT_TRUE(
        project_to_ndc(s.frame, make_camera(ViewOptions{}, r.radius(), 1.0), (p - e1 / 3), ndc));
    if (std::abs(ndc.x()) > 0.95 || std::abs(ndc.y()) > 0.95) continue;  // off screen for this draw
    int px = int((ndc.x() + 1) * 150), py = int((1 - ndc.y()) * 150);
    // Within a 2-pixel neighbourhood (rasterisation rounding of a ~3-pixel triangle).
    bool hit = false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        hit |= !is_background(img.pixel(std::clamp(px + dx, 0, 299), std::clamp(py + dy, 0, 299)));
    EXPECT_TRUE(hit) << "N=" << n << " pixel " << px << "," << py;
  }
}

TEST(RenderPixels, InterestMarkerAtTheCentreOfTheWalkingView) {
  NEED_GL();
  app::Session s("torus:res=48x24");
  s.settings.anim_seconds = 0;  // frames jump at once (the animation has its own test)
  Renderer r;
  r.set_mesh(s.mesh());
  s.step(Vec2(0.0, 0.3));
  DrawOptions d = s.walking_draw();
  Image with = r.render_image(s.walking_scene(), s.walking_view(), d, 201, 201);
  auto c = with.pixel(100, 100);
  EXPECT_GT(int(c[0]), 180);
  EXPECT_LT(int(c[1]), 80);
  EXPECT_LT(int(c[2]), 80);
  d.marker = false;
  Image without = r.render_image(s.walking_scene(), s.walking_view(), d, 201, 201);
  auto c2 = without.pixel(100, 100);
  EXPECT_FALSE(c2[0] > 180 && c2[1] < 80 && c2[2] < 80) << "no marker: the surface under P shows";
  EXPECT_FALSE(is_background(c2)) << "P lies on the surface, so the centre is object";
}

TEST(RenderPixels, PickFindsTheFaceUnderTheCentre) {
  NEED_GL();
  app::Session s("torus:res=48x24");
  s.settings.anim_seconds = 0;  // frames jump at once (the animation has its own test)
  Renderer r;
  r.set_mesh(s.mesh());
  s.step(Vec2(0.2, 0.1));
  Index face;
  Vec bary;
  Viewport vp{0, 0, 300, 200};
  ASSERT_TRUE(r.pick(s.walking_scene(), s.walking_view(), vp, 150, 100, face, bary));
  // The interest point is at the centre: the picked face is the walker's, and the picked
  // barycentrics reproduce its point.
  EXPECT_EQ(face, s.walking_scene().face);
  Vec p = Vec::Zero(3);
  auto t = s.mesh().simplex(face);
  for (int k = 0; k < 3; ++k) p += bary[k] * s.mesh().position(t[k]);
  EXPECT_LT((p - s.walking_scene().frame.origin).norm(), 0.02);
}

TEST(RenderScene, ReadsTraceAndFamilyJsonAndRejectsBadFrames) {
  fs::path d = temp_dir();
  std::ofstream(d / "trace.json") << R"({"path": [[0,0,0],[1,0,0],[1,1,0]],
    "frame": [[0,1,0],[1,0,0],[0,0,-1]], "end": {"face": 7, "point": [1,1,0]}})";
  std::ofstream(d / "family.json")
      << R"({"paths": [{"path": [[0,0],[1,1]]}, {"path": [[2,0],[3,1],[4,4]]}]})";
  std::ofstream(d / "bad.json") << R"({"rotation": [[1,0,0],[1,0,0],[0,0,1]]})";
  std::ofstream(d / "mixed.json") << R"({"paths": [{"path": [[0,0],[1,1]]}, {"path": [[2,0,0]]}]})";
  std::ofstream(d / "broken.json") << R"({"paths": [)";
  auto t = read_paths_json(d / "trace.json");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].dimension, 3);
  EXPECT_EQ(t[0].size(), 3u);
  auto f = read_paths_json(d / "family.json");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].size(), 3u);
  Index face;
  ViewFrame fr = read_frame_json(d / "trace.json", face);
  EXPECT_EQ(face, 7);
  EXPECT_EQ(fr.origin, Vec3(1, 1, 0));
  EXPECT_DOUBLE_EQ(fr.rotation(0, 1), 1.0);
  EXPECT_THROW(read_frame_json(d / "bad.json", face), ParseError);
  EXPECT_THROW(read_paths_json(d / "mixed.json"), ParseError);
  EXPECT_THROW(read_paths_json(d / "broken.json"), ParseError);
  EXPECT_THROW(read_paths_json(d / "missing.json"), ParseError);
}

TEST(RenderScript, ParsesCommandsAndReportsTheLine) {
  auto cmds = app::parse_script(
      "# comment\nwalk 90 0.5 5\n\norientation treadmill  # x\nshading smooth\n", "s.txt");
  ASSERT_EQ(cmds.size(), 3u);
  EXPECT_EQ(cmds[0].name, "walk");
  EXPECT_EQ(cmds[1].line, 4);
  try {
    app::parse_script("walk 90 1\nfly 3\n", "s.txt");
    FAIL() << "unknown command accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("s.txt:2:"), std::string::npos);
  }
  EXPECT_THROW(app::parse_script("step 1\n", "s"), ParseError);
  EXPECT_THROW(app::parse_script("step 1 x\n", "s"), ParseError);
  EXPECT_THROW(app::parse_script("surface maybe\n", "s"), ParseError);
  EXPECT_THROW(app::parse_script("strategy 4\n", "s"), ParseError);
  EXPECT_THROW(app::parse_script("family fan 0 10 1\n", "s"), ParseError);
}

TEST(RenderSession, StepUndoRedoAndViewStateRoundTrip) {
  app::Session s("torus:res=48x24");
  s.settings.anim_seconds = 0;  // frames jump at once (the animation has its own test)
  const Vec p0 = s.walking_scene().frame.origin;
  s.step(Vec2(0.0, 0.5));
  const Vec p1 = s.walking_scene().frame.origin;
  // Walked 0.5 of arc length: the chord is at most that and not much shorter on a torus.
  EXPECT_LE((p1 - p0).norm(), 0.5 + 1e-9);
  EXPECT_GT((p1 - p0).norm(), 0.4);
  s.undo();
  EXPECT_LT((s.walking_scene().frame.origin - p0).norm(), 1e-12);
  s.redo();
  EXPECT_LT((s.walking_scene().frame.origin - p1).norm(), 1e-12);
  // The frame keeps the maximal projection: rows orthonormal, P at the origin.
  EXPECT_LT(orthonormality_error(s.walking_scene().frame.rotation), 1e-12);
  s.settings.depth = true;
  s.rotate4(0, 0.3);  // no-op in R^3
  std::string state = s.state_string();
  app::Session t("torus:res=48x24");
  t.apply_state_string(state);
  EXPECT_LT((t.walking_scene().frame.origin - p1).norm(), 1e-9);
  EXPECT_LT((t.walking_scene().frame.rotation - s.walking_scene().frame.rotation).norm(), 1e-9);
  EXPECT_TRUE(t.settings.depth);
  EXPECT_THROW(t.apply_state_string("{\"x\": 1}"), ParseError);
  EXPECT_THROW(t.apply_state_string("not json"), ParseError);
}

TEST(RenderSession, PushMovesTheOtherWay) {
  app::Session a("torus:res=48x24"), b("torus:res=48x24");
  a.settings.anim_seconds = b.settings.anim_seconds = 0;
  const Vec p0 = a.walking_scene().frame.origin;
  b.settings.push = true;
  a.step(Vec2(0.0, 0.2));
  b.step(Vec2(0.0, -0.2));
  EXPECT_LT((a.walking_scene().frame.origin - b.walking_scene().frame.origin).norm(), 1e-12);
  EXPECT_GT((a.walking_scene().frame.origin - p0).norm(), 0.1);
}

TEST(RenderSession, FourDRollingBallRotatesInTheHiddenPlanesAndSnapsBack) {
  app::Session s("clifford-torus:res=32x32");
  s.settings.anim_seconds = 0;
  const Mat r0 = s.walking_scene().frame.rotation;
  s.rotate4(0, 0.4);
  const Mat r1 = s.walking_scene().frame.rotation;
  // Only rows x and w changed, by a rotation of 0.4 rad in their plane.
  EXPECT_NEAR((r1.row(1) - r0.row(1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((r1.row(2) - r0.row(2)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r1.row(0).dot(r0.row(0)), std::cos(0.4), 1e-14);
  EXPECT_NEAR(r1.row(0).dot(r0.row(3)), std::sin(0.4), 1e-14);
  s.reset4();
  EXPECT_NEAR((s.walking_scene().frame.rotation - r0).norm(), 0.0, 1e-14);
}

TEST(RenderSession, TransitionsAreAnimatedFromTheOldFrameToTheNew) {
  app::Session s("torus:res=24x12");
  s.settings.anim_seconds = 1.0;
  const Mat before = s.walking_scene().frame.rotation;
  s.step(Vec2(0.0, 0.6));  // crosses several edges: the frame rotates
  ASSERT_TRUE(s.animating());
  EXPECT_LT((s.walking_scene().frame.rotation - before).norm(), 1e-9)
      << "t = 0 shows the old frame";
  s.update(0.5);
  const Mat mid = s.walking_scene().frame.rotation;
  EXPECT_LT(orthonormality_error(mid), 1e-12);
  s.update(0.6);
  EXPECT_FALSE(s.animating());
  const Mat after = s.walking_scene().frame.rotation;
  EXPECT_GT((after - before).norm(), 1e-3);
  EXPECT_GT((mid - before).norm(), 1e-6);
  EXPECT_GT((mid - after).norm(), 1e-6);
}
