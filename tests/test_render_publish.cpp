// Publication output: opaque images, formats by extension, framing that never clips, seamless
// shading on one-sided surfaces in R^4, the x-ray of the walker, data-driven depth colours.
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/render/view.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "render_support.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;
using namespace sw;
using namespace sw::render;

namespace {

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("sw_publish_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

SimplicialComplex shape(const std::string& spec) {
  return SimplicialComplex::build(shapes::make_shape(spec));
}

// The whole-object view `spacewalk render MESH` draws: identity frame on the centre, the
// default turn, fitted.
struct WholeView {
  SceneState s;
  ViewOptions v;
  DrawOptions d;
};
WholeView whole_view(Renderer& r, const SimplicialComplex& c, int w, int h, bool fit = true) {
  WholeView out;
  out.s.frame = ViewFrame::identity(c.ambient_dimension());
  out.s.frame.origin = r.center();
  out.d.marker = false;
  out.d.near_radius = 0;
  out.v.turn = default_turn();
  if (fit) r.fit_view(out.s, out.v, out.d, w, h);
  return out;
}

bool white(const std::uint8_t* p) {
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

}  // namespace

TEST(PublishImage, OpaqueByDefaultStraightAlphaWhenTransparent) {
  NEED_GL();
  SimplicialComplex c = shape("torus:res=48x16");
  Renderer r;
  r.set_mesh(c);
  WholeView wv = whole_view(r, c, 160, 120);
  wv.d.opacity = 0.5f;  // translucent surface blended over the background
  Image img = r.render_image(wv.s, wv.v, wv.d, 160, 120);
  size_t shaded = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    ASSERT_EQ(img.rgba[i + 3], 255) << "pixel " << i / 4 << " is not opaque";
    shaded += img.rgba[i] < 250;
  }
  EXPECT_GT(shaded, 500u) << "the torus is drawn";
  wv.d.background = {0, 0, 0, 0};
  Image glass = r.render_image(wv.s, wv.v, wv.d, 160, 120);
  EXPECT_EQ(glass.pixel(0, 0)[3], 0) << "background is transparent";
  size_t partial = 0;
  for (size_t i = 3; i < glass.rgba.size(); i += 4) partial += glass.rgba[i] > 60;
  EXPECT_GT(partial, 500u) << "the surface carries its opacity";
}

TEST(PublishImage, FormatFollowsTheExtension) {
  EXPECT_EQ(image_format("a.png"), ImageFormat::kPng);
  EXPECT_EQ(image_format("dir/a.JPG"), ImageFormat::kJpeg);
  EXPECT_EQ(image_format("a.jpeg"), ImageFormat::kJpeg);
  EXPECT_THROW(image_format("a.bmp"), ArgumentError);
  EXPECT_THROW(image_format("noext"), ArgumentError);
  Image img(8, 6);
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    img.rgba[i] = 200, img.rgba[i + 1] = 30, img.rgba[i + 2] = 30, img.rgba[i + 3] = 255;
  const fs::path jpg = temp_dir() / "x.jpg";
  fs::remove(jpg);
  write_image(jpg, img, false);
  std::ifstream in(jpg, std::ios::binary);
  unsigned char magic[3] = {};
  in.read(reinterpret_cast<char*>(magic), 3);
  EXPECT_EQ(magic[0], 0xFF);  // JPEG SOI marker, not PNG bytes
  EXPECT_EQ(magic[1], 0xD8);
  Image back = read_png(jpg);
  EXPECT_EQ(back.width, 8);
  EXPECT_NEAR(back.pixel(4, 3)[0], 200, 12);
  img.rgba[3] = 10;  // JPEG cannot keep alpha: refused rather than silently dropped
  EXPECT_THROW(write_image(temp_dir() / "y.jpg", img, true), ArgumentError);
  EXPECT_THROW(write_image(temp_dir(), img, true), IoError) << "a folder is not a file name";
  EXPECT_THROW(check_image_path(temp_dir() / "none" / "z.png", false), IoError);
  EXPECT_THROW(check_image_path(jpg, false), IoError) << "exists without force";
  EXPECT_NO_THROW(check_image_path(jpg, true));
}

TEST(PublishImage, SizesUpTo8k) {
  int w = 0, h = 0;
  parse_size("8192x4320", w, h);
  EXPECT_EQ(w, 8192);
  EXPECT_EQ(h, 4320);
  EXPECT_THROW(parse_size("8193x100", w, h), ArgumentError);
}

TEST(PublishFraming, NoBuiltInShapeTouchesTheImageBorder) {
  NEED_GL();
  const int w = 160, h = 120;
  int clipped_unfitted = 0;
  for (const auto& info : shapes::list_shapes()) {
    SimplicialComplex c = shape(info.name);
    Renderer r;
    r.set_mesh(c);
    WholeView wv = whole_view(r, c, w, h);
    Image img = r.render_image(wv.s, wv.v, wv.d, w, h);
    int border = 0, object = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1;
        const bool drawn = !white(img.pixel(x, y));
        border += edge && drawn;
        object += drawn;
      }
    EXPECT_EQ(border, 0) << info.name << ": drawn pixels on the image border";
    EXPECT_GT(object, w * h / 40) << info.name << ": the object fills a fair part of the image";
    // The same view from close up is clipped: the border check can see clipping.
    WholeView close = whole_view(r, c, w, h, false);
    close.v.distance = 1.2;
    Image near = r.render_image(close.s, close.v, close.d, w, h);
    for (int x = 0; x < w; ++x)
      if (!white(near.pixel(x, h / 2)) && (x == 0 || x == w - 1)) ++clipped_unfitted;
  }
  EXPECT_GT(clipped_unfitted, 5);
}

TEST(PublishFraming, FitKeepsClearOfTheColourBarAndTitle) {
  NEED_GL();
  SimplicialComplex c = shape("klein-bottle");
  Renderer r;
  r.set_mesh(c);
  WholeView wv = whole_view(r, c, 1, 1, false);
  wv.d.depth_color = true;
  wv.d.title = "A title";
  r.fit_view(wv.s, wv.v, wv.d, 400, 300);
  EXPECT_LT(wv.v.shift_x, 0.0) << "moved left of the bar";
  EXPECT_LT(wv.v.shift_y, 0.0) << "moved below the title";
  const double bar = r.color_bar_width(wv.s, wv.d, 400, 300);
  // Every vertex lands left of the bar and below the title.
  const Camera cam = make_camera(wv.v, r.radius(), 400.0 / 300.0);
  for (Index i = 0; i < c.num_vertices(); ++i) {
    Vec3 ndc;
    ASSERT_TRUE(project_to_ndc(wv.s.frame, cam, c.position(i), ndc));
    EXPECT_LT((ndc.x() + 1) * 200, 400 - bar) << "vertex " << i;
    EXPECT_LT((1 - ndc.y()) * 150, 300.0) << "vertex " << i;
    EXPECT_GT((1 - ndc.y()) * 150, r.title_height(wv.d, 300)) << "vertex " << i;
  }
}

TEST(PublishShading, SmoothRendersOfOneSidedSurfacesInR4HaveNoDarkSeams) {
  NEED_GL();
  // A seam is a line where smooth shading is far darker than flat shading of the same view:
  // corner normals of opposite sign interpolating through zero. Flat shading has no such
  // failure (its normal is the triangle's own), so it is the reference.
  for (const char* name : {"klein-bottle", "projective-plane", "clifford-torus"}) {
    SimplicialComplex c = shape(name);
    Renderer r;
    r.set_mesh(c);
    WholeView wv = whole_view(r, c, 320, 240);
    wv.d.shading = Shading::kFlat;
    const Image flat = r.render_image(wv.s, wv.v, wv.d, 320, 240);
    wv.d.shading = Shading::kSmooth;
    const Image smooth = r.render_image(wv.s, wv.v, wv.d, 320, 240);
    long surface = 0, dark = 0;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x) {
        if (white(flat.pixel(x, y)) || white(smooth.pixel(x, y))) continue;
        ++surface;
        dark += int(smooth.pixel(x, y)[1]) < int(flat.pixel(x, y)[1]) - 45;
      }
    ASSERT_GT(surface, 5000) << name;
    EXPECT_LT(double(dark) / surface, 0.004) << name << ": " << dark << " seam pixels";
  }
}

TEST(PublishXray, WalkerFaceBehindAnotherSheetStaysVisible) {
  NEED_GL();
  // Two parallel squares, z = 0 (near the eye) and z = 1 (behind it); the highlighted face is
  // on the far one, exactly behind the near one.
  MeshData m;
  m.N = 3;
  m.K = 2;
  for (double z : {0.0, 1.0})
    for (double y : {-1.0, 1.0})
      for (double x : {-1.0, 1.0}) m.positions.insert(m.positions.end(), {x, y, z});
  m.simplices = {0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6};
  SimplicialComplex c = SimplicialComplex::build(std::move(m));
  Renderer r;
  r.set_mesh(c);
  SceneState s;
  s.frame = ViewFrame::identity(3);  // gaze +z: z = 0 is nearer than z = 1
  s.frame.origin = r.center();
  s.face = 2;
  ViewOptions v;
  v.distance = 3;
  DrawOptions d;
  d.marker = false;
  auto yellow = [](const Image& img) {
    auto p = img.pixel(img.width / 2 + 6, img.height / 2 + 6);
    return int(p[0]) + int(p[1]) - 2 * int(p[2]);
  };
  d.xray = false;
  const int hidden = yellow(r.render_image(s, v, d, 120, 120));
  d.xray = true;
  const int shown = yellow(r.render_image(s, v, d, 120, 120));
  EXPECT_GT(shown, hidden + 60) << "the far face shows through in the highlight colour";
  s.face = 0;  // the near face is not drawn twice: the same colour with and without x-ray
  d.xray = false;
  const int near_off = yellow(r.render_image(s, v, d, 120, 120));
  d.xray = true;
  EXPECT_NEAR(yellow(r.render_image(s, v, d, 120, 120)), near_off, 3);
}

TEST(PublishDepth, ColourRangeIsTheWRangeOfTheData) {
  NEED_GL();
  // The Klein bottle in R^4 has w = b sin v sin(u/2) in [-b, b], b = 1 by default, far inside
  // its bounding sphere.
  SimplicialComplex c = shape("klein-bottle");
  Renderer r;
  r.set_mesh(c);
  ViewFrame f = ViewFrame::identity(4);
  f.origin = r.center();
  DrawOptions d;
  auto [lo, hi] = r.depth_range(f, d);
  EXPECT_NEAR(lo, -1.0, 0.02);
  EXPECT_NEAR(hi, 1.0, 0.02);
  EXPECT_GT(r.radius(), 1.5) << "the old range (bounding sphere) was wider";
  d.depth_lo = -5, d.depth_hi = 7;  // a fixed range wins
  auto fixed = r.depth_range(f, d);
  EXPECT_EQ(fixed.first, -5);
  EXPECT_EQ(fixed.second, 7);
}

TEST(PublishColours, TwelvePathColoursAreDistinctAndMapsAreMonotone) {
  for (size_t i = 0; i < 12; ++i)
    for (size_t j = i + 1; j < 12; ++j) {
      Rgba a = family_color(i), b = family_color(j);
      const double dist =
          std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
      EXPECT_GT(dist, 0.15) << "colours " << i << " and " << j;
    }
  EXPECT_EQ(parse_colormap("viridis"), ColorMap::kViridis);
  EXPECT_THROW(parse_colormap("jet"), ArgumentError);
  // Perceptual maps: viridis brightens monotonically; coolwarm runs blue -> red.
  double prev = -1;
  for (int i = 0; i <= 20; ++i) {
    Rgba c = depth_colormap(i / 20.0, ColorMap::kViridis);
    const double l = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
    EXPECT_GT(l, prev) << i;
    prev = l;
  }
  EXPECT_GT(depth_colormap(0, ColorMap::kCoolwarm)[2], depth_colormap(0, ColorMap::kCoolwarm)[0]);
  EXPECT_GT(depth_colormap(1, ColorMap::kCoolwarm)[0], depth_colormap(1, ColorMap::kCoolwarm)[2]);
}

TEST(PublishView, Rotate4AndTurnSpecs) {
  Mat r = Mat::Identity(4, 4);
  apply_rotate4(r, "xw:90");
  EXPECT_NEAR(r(0, 3), 1.0, 1e-12) << "screen x now looks along the old w";
  EXPECT_NEAR((r * r.transpose() - Mat::Identity(4, 4)).norm(), 0.0, 1e-12);
  Mat q = Mat::Identity(4, 4);
  apply_rotate4(q, "xw:30,yw:-15");
  EXPECT_NEAR((q * q.transpose() - Mat::Identity(4, 4)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(q(0, 3), std::sin(M_PI / 6), 1e-12);
  for (const char* bad : {"xq:3", "xw:abc", "xx:30", "xw", "xw:nan", "x:30"})
    EXPECT_THROW(apply_rotate4(q, bad), ArgumentError) << bad;
  Mat three = Mat::Identity(3, 3);
  EXPECT_THROW(apply_rotate4(three, "xw:10"), ArgumentError) << "no w in R^3";
  Mat3 t = parse_turn("x:90");
  EXPECT_NEAR((t * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_THROW(parse_turn("w:10"), ArgumentError);
  EXPECT_THROW(parse_turn("x:"), ArgumentError);
  // The default view is oblique: no coordinate axis points at the eye (volume z).
  const Mat3 d = default_turn();
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs((d * Vec3::Unit(k)).z()), 0.9) << k;
}

TEST(PublishText, TitleDrawnWithTheFontAndWithoutIt) {
  NEED_GL();
  SimplicialComplex c = shape("torus:res=24x8");
  auto dark_in_title = [&] {
    Renderer r;
    r.set_mesh(c);
    WholeView wv = whole_view(r, c, 320, 240);
    wv.d.surface = false;
    wv.d.title = "Spacewalk";
    Image img = r.render_image(wv.s, wv.v, wv.d, 320, 240);
    int dark = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 160; ++x) dark += img.pixel(x, y)[0] < 100;
    return dark;
  };
  EXPECT_GT(dark_in_title(), 40);
  ::setenv("SPACEWALK_FONT", "/nonexistent/font.ttf", 1);  // falls back, still legible
  EXPECT_GT(dark_in_title(), 40);
  ::unsetenv("SPACEWALK_FONT");
}

TEST(PublishCli, OutputMistakesFailWithOneLine) {
  const fs::path d = temp_dir();
  const std::string bin = SPACEWALK_BIN;
  auto run = [&](const std::string& args) {
    const std::string cmd = bin + " " + args + " > " + (d / "out.txt").string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(d / "out.txt");
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::make_pair(rc, all);
  };
  auto [rc1, out1] = run("render torus -o " + (d / "r.bmp").string());
  EXPECT_NE(rc1, 0);
  EXPECT_NE(out1.find("r.bmp"), std::string::npos) << out1;
  EXPECT_NE(out1.find(".png"), std::string::npos) << "names what it accepts: " << out1;
  std::ofstream(d / "shot.png") << "keep";
  auto [rc2, out2] = run("view torus --screenshot " + (d / "shot.png").string());
  EXPECT_NE(rc2, 0);
  EXPECT_NE(out2.find("exists"), std::string::npos) << out2;
  auto [rc3, out3] = run("view torus --screenshot " + (d / "missing" / "s.png").string());
  EXPECT_NE(rc3, 0);
  EXPECT_NE(out3.find("does not exist"), std::string::npos) << out3;
  auto [rc4, out4] = run("render torus --rotate4 xw:30 -o " + (d / "t.png").string());
  EXPECT_NE(rc4, 0) << "a 4D rotation of a surface in R^3 is refused";
  EXPECT_NE(out4.find("R^3"), std::string::npos) << out4;
  auto [rc5, out5] = run("render torus --alpha 30 -o " + (d / "t.png").string());
  EXPECT_NE(rc5, 0);
  EXPECT_NE(out5.find("projective-plane"), std::string::npos) << out5;
}

namespace {

// Two overlapping quads (red in front, blue behind, each two triangles with its own vertex
// colour), listed front-first or back-first.
SimplicialComplex two_sheets(bool back_first) {
  MeshData d;
  d.N = 3;
  d.K = 2;
  const double z[2] = {-0.5, 0.5};  // the gaze (+z) goes into the screen
  const float col[2][4] = {{0.7f, 0.1f, 0.1f, 1}, {0.1f, 0.1f, 0.7f, 1}};
  for (int s : {0, 1}) {
    const double o = 0.3 * s;  // offset so both sheets also show alone
    for (auto [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      d.positions.insert(d.positions.end(), {x + o, y + o, z[s]});
      d.vertex_colors.insert(d.vertex_colors.end(), col[s], col[s] + 4);
    }
  }
  std::vector<Index> tris[2];
  for (int s : {0, 1}) tris[s] = {4 * s, 4 * s + 1, 4 * s + 2, 4 * s, 4 * s + 2, 4 * s + 3};
  for (int s : back_first ? std::array{1, 0} : std::array{0, 1})
    d.simplices.insert(d.simplices.end(), tris[s].begin(), tris[s].end());
  return SimplicialComplex::build(std::move(d));
}

int max_difference(const Image& a, const Image& b) {
  int worst = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  return worst;
}

}  // namespace

TEST(PublishTransparency, TranslucentSheetsDoNotDependOnTriangleOrder) {
  NEED_GL();
  SimplicialComplex front_first = two_sheets(false), back_first = two_sheets(true);
  Image img[2][2];  // [oit][order]
  for (int oit : {0, 1})
    for (int order : {0, 1}) {
      const SimplicialComplex& c = order ? back_first : front_first;
      Renderer r;
      r.set_mesh(c);
      WholeView wv = whole_view(r, c, 128, 128);
      wv.v.turn = Eigen::Matrix3d::Identity();  // look straight down −z: red sheet in front
      r.fit_view(wv.s, wv.v, wv.d, 128, 128);
      wv.d.opacity = 0.5f;
      wv.d.oit = oit == 1;
      img[oit][order] = r.render_image(wv.s, wv.v, wv.d, 128, 128);
      if (const char* dir = std::getenv("SPACEWALK_TEST_IMAGES"))
        write_png(fs::path(dir) / fmt::format("oit{}-order{}.png", oit, order), img[oit][order],
                  true);
    }
  EXPECT_LE(max_difference(img[1][0], img[1][1]), 2) << "order-independent transparency";
  EXPECT_GT(max_difference(img[0][0], img[0][1]), 20)
      << "blending in drawing order does depend on it (so the first check can fail)";
  // Where both sheets overlap (the centre) the colour mixes red and blue; the nearer red
  // weighs more.
  const std::uint8_t* p = img[1][0].pixel(64, 64);
  EXPECT_GT(p[0], 60);
  EXPECT_GT(p[2], 60);
  EXPECT_GT(p[0], p[2]) << "nearer layer weighs more";
  EXPECT_EQ(p[3], 255);
}

namespace {

// Three circles of latitude of the unit sphere, in three colours.
std::vector<Polyline> latitude_circles() {
  std::vector<Polyline> out;
  const Rgba col[3] = {{0.9f, 0.1f, 0.1f, 1}, {0.1f, 0.6f, 0.1f, 1}, {0.1f, 0.1f, 0.9f, 1}};
  for (int i = 0; i < 3; ++i) {
    Polyline l;
    l.dimension = 3;
    l.color = col[i];
    const double z = -0.5 + 0.5 * i, r = std::sqrt(1 - z * z);
    for (int k = 0; k <= 64; ++k) {
      const double a = 2 * M_PI * k / 64 + 0.7 * i;
      l.points.insert(l.points.end(), {r * std::cos(a), r * std::sin(a), z});
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace

TEST(PublishSvg, PathsAsPolylinesWhereTheImageDrawsThem) {
  NEED_GL();
  SimplicialComplex c = shape("icosphere:res=4");
  Renderer r;
  r.set_mesh(c);
  const auto paths = latitude_circles();
  r.set_paths(paths);
  WholeView wv = whole_view(r, c, 240, 180);
  wv.d.surface = false;  // the paths alone, so every point of them is visible in the image
  wv.d.line_px = 4.0f;
  Image img = r.render_image(wv.s, wv.v, wv.d, 240, 180);
  const std::string svg = r.paths_svg(wv.s, wv.v, wv.d, 240, 180);
  const fs::path file = temp_dir() / "paths.svg";
  write_svg(file, svg, true);
  EXPECT_THROW(write_svg(file, svg, false), IoError) << "no overwrite without force";
  EXPECT_THROW(write_svg(temp_dir() / "paths.png", svg, true), ArgumentError);
  // Well-formed XML (when Python is there to say so).
  if (std::system("command -v python3 > /dev/null 2>&1") == 0) {
    const std::string cmd =
        "python3 -c \"import sys, xml.dom.minidom as m; d = m.parse(sys.argv[1]); "
        "sys.exit(0 if d.documentElement.tagName == 'svg' else 1)\" " +
        file.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << svg;
  }
  // One polyline per path, starting where the image's path starts.
  size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    at = svg.find("<polyline", at);
    ASSERT_NE(at, std::string::npos) << "polyline " << i;
    const size_t q = svg.find("points=\"", at) + 8;
    double x = 0, y = 0;
    ASSERT_EQ(std::sscanf(svg.c_str() + q, "%lf,%lf", &x, &y), 2);
    EXPECT_NE(svg.find(fmt::format("data-path=\"{}\"", i), at), std::string::npos);
    // The SVG's start matches the projected start of the path (the camera's own maths) ...
    const Camera cam = make_camera(wv.v, r.radius(), 240.0 / 180.0);
    Vec3 ndc;
    ASSERT_TRUE(project_to_ndc(wv.s.frame, cam,
                               Eigen::Map<const Vec>(paths[size_t(i)].points.data(), 3), ndc));
    EXPECT_NEAR(x, (ndc.x() + 1) * 120, 0.01);
    EXPECT_NEAR(y, (1 - ndc.y()) * 90, 0.01);
    // ... and the image has that path's colour there.
    ASSERT_TRUE(x >= 0 && x < 240 && y >= 0 && y < 180);
    const std::uint8_t* p = img.pixel(int(x), int(y));
    const int want = i == 0 ? 0 : i == 1 ? 1 : 2;
    for (int k = 0; k < 3; ++k)
      if (k != want) {
        EXPECT_GT(p[want], p[k] + 40) << "path " << i << " at " << x << "," << y;
      }
    ++at;
  }
  EXPECT_EQ(svg.find("<polyline", at), std::string::npos) << "no more polylines than paths";
}

namespace {

// n short horizontal segments stacked in the middle of the unit square (nothing near the
// image's corners), in the twelve family colours as a caller would set them.
std::vector<Polyline> stacked_segments(size_t n) {
  std::vector<Polyline> out;
  for (size_t i = 0; i < n; ++i) {
    Polyline l;
    l.dimension = 3;
    l.color = family_color(i);
    const double y = -0.4 + 0.8 * double(i) / double(std::max<size_t>(n - 1, 1));
    l.points = {-0.4, y, 0.0, 0.4, y, 0.0};
    out.push_back(l);
  }
  return out;
}

}  // namespace

TEST(PublishColours, MoreThanTwelvePathsGetAnIndexBar) {
  NEED_GL();
  SimplicialComplex c = shape("icosphere:res=2");
  const int w = 320, h = 240;
  auto render_with = [&](size_t n, std::string* svg) {
    Renderer r;
    r.set_mesh(c);
    r.set_paths(stacked_segments(n));
    WholeView wv = whole_view(r, c, w, h);
    wv.d.surface = false;
    wv.d.xray = false;
    wv.v.turn = Eigen::Matrix3d::Identity();
    if (svg) *svg = r.paths_svg(wv.s, wv.v, wv.d, w, h);
    return r.render_image(wv.s, wv.v, wv.d, w, h);
  };
  // Non-white pixels in the bottom-left corner, where the bar goes.
  auto corner_ink = [&](const Image& img) {
    size_t ink = 0;
    for (int y = h - 50; y < h; ++y)
      for (int x = 0; x < w / 3; ++x) ink += !white(img.pixel(x, y));
    return ink;
  };
  std::string svg13;
  EXPECT_EQ(corner_ink(render_with(12, nullptr)), 0u) << "twelve paths: no bar";
  EXPECT_EQ(corner_ink(render_with(1, nullptr)), 0u);
  EXPECT_GT(corner_ink(render_with(13, &svg13)), 200u) << "thirteen paths: the bar is drawn";
  EXPECT_GT(corner_ink(render_with(40, nullptr)), 200u);
  // Thirteen paths, thirteen different colours (the palette alone would repeat path 0's).
  std::set<std::string> strokes;
  for (size_t at = svg13.find("stroke=\"rgb("); at != std::string::npos;
       at = svg13.find("stroke=\"rgb(", at + 1))
    strokes.insert(svg13.substr(at, svg13.find(')', at) - at));
  EXPECT_EQ(strokes.size(), 13u);
}
