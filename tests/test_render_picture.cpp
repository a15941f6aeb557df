// The picture policy (render/picture.hpp): one table of options with one set of checks for
// every front end, the defaults of a whole-object picture, depth colour in R^4 by default.
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace fs = std::filesystem;
using namespace sw;
using namespace sw::render;

namespace {

SimplicialComplex shape(const std::string& spec) {
  return SimplicialComplex::build(shapes::make_shape(spec));
}

// Pixels clearly blue (b − r > 80) and clearly red (r − b > 80): the two ends of the depth map.
std::pair<int, int> blue_and_red(const Image& img) {
  int blue = 0, red = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], b = img.rgba[i + 2];
    blue += b - r > 80;
    red += r - b > 80;
  }
  return {blue, red};
}

// The message of an ArgumentError from set_picture_option ("" when it accepts the value).
std::string refusal(const std::string& name, const OptionValue& v, const std::string& shown) {
  PictureOptions o;
  try {
    set_picture_option(o, name, v, shown);
  } catch (const ArgumentError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PictureOptions, EveryOptionIsNamedOnceWithItsFlags) {
  std::set<std::string> names, flags;
  for (const PictureOption& o : picture_options()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_EQ(find_picture_option(o.name), &o);
    EXPECT_TRUE(o.flag || o.off_flag) << o.name << " has a command-line spelling";
    for (const char* f : {o.flag, o.off_flag})
      if (f) {
        EXPECT_EQ(std::string(f).rfind("--", 0), 0u) << f;
        EXPECT_TRUE(flags.insert(f).second) << f;
      }
    if (o.off_flag) {
      EXPECT_EQ(o.kind, OptionKind::kFlag) << o.name;
      EXPECT_NE(o.off_help, nullptr) << o.name;
    }
    if (o.kind == OptionKind::kNumber || o.kind == OptionKind::kInteger) {
      EXPECT_LT(o.lo, o.hi) << o.name;
    }
  }
  EXPECT_EQ(find_picture_option("depht_color"), nullptr);
}

TEST(PictureOptions, ValuesAreCheckedWithTheNameTheUserWrote) {
  EXPECT_EQ(refusal("fov", 200.0, "--fov"), "--fov: 200 is outside 1..170");
  EXPECT_EQ(refusal("fov", 30.0, "--fov"), "");
  EXPECT_NE(refusal("fov", std::nan(""), "fov").find("outside"), std::string::npos);
  EXPECT_NE(refusal("face", 2.5, "face").find("not a whole number"), std::string::npos);
  EXPECT_NE(refusal("tubes", std::string("yes"), "tubes").find("True or False"), std::string::npos);
  EXPECT_NE(refusal("background", std::string("mauve"), "--background").find("#rrggbb"),
            std::string::npos);
  EXPECT_NE(refusal("colormap", std::string("jet"), "--colormap").find("viridis"),
            std::string::npos);
  EXPECT_NE(refusal("projection", std::string("fisheye"), "--projection").find("orthographic"),
            std::string::npos);
  EXPECT_NE(refusal("turn", std::string("q:30"), "--turn").find("--turn"), std::string::npos);
  EXPECT_NE(refusal("rotate4", std::string("xw:abc"), "rotate4").find("rotate4"),
            std::string::npos);
  EXPECT_NE(refusal("size", std::string("9000x10"), "--size").find("8192"), std::string::npos);
  EXPECT_EQ(refusal("colourmap", true, "colourmap"),
            "colourmap: unknown option; did you mean colormap?");
  PictureOptions o;
  set_picture_option(o, "size", std::string("320x200"), "size");
  set_picture_option(o, "background", std::string("#102030"), "background");
  set_picture_option(o, "depth_color", false, "--no-depth-color");
  EXPECT_EQ(o.width, 320);
  EXPECT_EQ(o.height, 200);
  EXPECT_NEAR(o.background[2], 0x30 / 255.0, 1e-6);
  ASSERT_TRUE(o.depth_color.has_value());
  EXPECT_FALSE(*o.depth_color);
}

TEST(PictureOptions, DepthColourIsOnByDefaultFromR4) {
  for (int n = 2; n <= 6; ++n) EXPECT_EQ(default_depth_color(n), n >= 4) << n;
  NEED_GL();
  const SimplicialComplex klein = shape("klein-bottle"), torus = shape("torus");
  PictureOptions o;
  o.width = 200, o.height = 150;
  o.color_bar = false;  // only the surface's colours count
  auto [blue, red] = blue_and_red(render_picture(klein, "klein-bottle", o).image);
  EXPECT_GT(blue, 300) << "near half of the Klein bottle in blue";
  EXPECT_GT(red, 300) << "far half in red";
  EXPECT_EQ(blue_and_red(render_picture(torus, "torus", o).image), std::make_pair(0, 0))
      << "a surface in R^3 has no depth w";
  o.depth_color = false;
  EXPECT_EQ(blue_and_red(render_picture(klein, "klein-bottle", o).image), std::make_pair(0, 0));
  // The viewer's first picture follows the same rule.
  EXPECT_TRUE(app::Session("klein-bottle").settings.depth);
  EXPECT_FALSE(app::Session("torus").settings.depth);
}

TEST(PictureOptions, WholeObjectDefaultsAndWalkerFrames) {
  NEED_GL();
  const SimplicialComplex s3 = shape("s3");
  Renderer r;
  r.set_mesh(s3);
  const PictureOptions o;
  const Picture whole = make_picture(r, o, "s3");
  EXPECT_FALSE(whole.draw.marker) << "the centre of the object is no interest point";
  EXPECT_EQ(whole.draw.near_radius, 0.0f) << "every tetrahedron of the 3-manifold";
  EXPECT_TRUE(whole.view.turn.isApprox(default_turn()));
  EXPECT_TRUE(whole.draw.depth_color);
  EXPECT_GT(whole.view.distance, 0.0);
  EXPECT_NE(whole.view.distance, ViewOptions{}.distance) << "the distance is fitted";
  PictureOptions fixed;
  fixed.distance = 5.0;
  EXPECT_EQ(make_picture(r, fixed, "s3").view.distance, 5.0);
  const ViewFrame f = ViewFrame::identity(4);
  const Picture walker = make_picture(r, o, "s3", &f, 7);
  EXPECT_TRUE(walker.draw.marker);
  EXPECT_EQ(walker.scene.face, 7);
  EXPECT_GT(walker.draw.near_radius, 0.0f) << "the tetrahedra near the walker";
  EXPECT_TRUE(walker.view.turn.isIdentity()) << "the walker's own view";
  PictureOptions bad_face;
  bad_face.face = s3.num_simplices();
  EXPECT_THROW(make_picture(r, bad_face, "s3"), ArgumentError);
  const ViewFrame f3 = ViewFrame::identity(3);
  EXPECT_THROW(make_picture(r, o, "s3", &f3), ArgumentError) << "a frame of another dimension";
  PictureOptions alpha;
  alpha.alpha = 30;
  EXPECT_THROW(make_picture(r, alpha, "s3"), ArgumentError) << "alpha: projective plane only";
}

TEST(PictureCli, ContradictingAndOutOfRangeFlagsFailWithOneLine) {
  const fs::path d = fs::temp_directory_path() / ("sw_picture_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto run = [&](const std::string& args) {
    const std::string cmd = std::string(SPACEWALK_BIN) + " " + args + " -o " +
                            (d / "p.png").string() + " > " + (d / "out.txt").string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(d / "out.txt");
    return std::make_pair(rc, std::string((std::istreambuf_iterator<char>(in)), {}));
  };
  auto [rc1, out1] = run("render klein-bottle --depth-color --no-depth-color");
  EXPECT_NE(rc1, 0);
  EXPECT_NE(out1.find("--depth-color and --no-depth-color"), std::string::npos) << out1;
  auto [rc2, out2] = run("render torus --opacity 2");
  EXPECT_NE(rc2, 0);
  EXPECT_NE(out2.find("--opacity: 2 is outside 0..1"), std::string::npos) << out2;
  EXPECT_FALSE(fs::exists(d / "p.png")) << "refused before anything is drawn";
  fs::remove_all(d);
}
