// Curves with depth: tubes that differ from lines, and halo gaps where curves cross in the
// picture (render/draw.cpp), so that over and under read as in a knot diagram.
#include <spacewalk/render/picture.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <cstdlib>

using namespace sw;

namespace {

bool background(const std::uint8_t* p) {
  return p[0] > 240 && p[1] > 240 && p[2] > 240;
}

// Two straight curves crossing at the centre of the picture: A along x at z = -0.5, nearer
// the eye (which looks along the gaze +z), B along y at z = +0.5.
SimplicialComplex crossing() {
  MeshData d;
  d.N = 3, d.K = 1;
  const int n = 20;
  for (int i = 0; i <= n; ++i) d.positions.insert(d.positions.end(), {-1 + 2.0 * i / n, 0, -0.5});
  for (int i = 0; i <= n; ++i) d.positions.insert(d.positions.end(), {0, -1 + 2.0 * i / n, 0.5});
  for (int i = 0; i < n; ++i) {
    d.simplices.insert(d.simplices.end(), {Index(i), Index(i + 1)});
    d.simplices.insert(d.simplices.end(), {Index(n + 1 + i), Index(n + 2 + i)});
  }
  return SimplicialComplex::build(std::move(d));
}

}  // namespace

TEST(CurvePicture, TubesDifferFromLines) {
  NEED_GL();
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("torus-knot"));
  render::PictureOptions o;
  o.width = 640, o.height = 480;
  const render::Image lines = render::render_picture(m, "torus-knot", o).image;
  render::set_picture_option(o, "tubes", true, "--tubes");
  const render::Image tubes = render::render_picture(m, "torus-knot", o).image;
  size_t curve = 0, differ = 0, dark_rim = 0;
  for (int y = 0; y < lines.height; ++y)
    for (int x = 0; x < lines.width; ++x) {
      const std::uint8_t *a = lines.pixel(x, y), *b = tubes.pixel(x, y);
      if (background(a) && background(b)) continue;
      ++curve;
      differ += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30;
      dark_rim += !background(b) && b[0] + b[1] + b[2] < 90;
    }
  ASSERT_GT(curve, 1000u);
  EXPECT_GT(differ, curve / 20) << "tubes differ from lines in more than 5 % of the curve's pixels";
  EXPECT_GT(dark_rim, curve / 50) << "the tube has a darker rim";
}

TEST(CurvePicture, TheFartherCurveBreaksOffWhereTheNearerCrossesIt) {
  NEED_GL();
  const SimplicialComplex m = crossing();
  render::PictureOptions o;
  o.width = 400, o.height = 400;
  render::set_picture_option(o, "turn", std::string("x:0"), "--turn");  // the eye on -z
  const render::Image img = render::render_picture(m, "crossing", o).image;
  const int cx = img.width / 2, cy = img.height / 2;
  // A (horizontal, nearer) runs through the crossing unbroken.
  for (int dx = -6; dx <= 6; ++dx) EXPECT_FALSE(background(img.pixel(cx + dx, cy))) << dx;
  // B (vertical, farther) is drawn away from the crossing ...
  EXPECT_FALSE(background(img.pixel(cx, cy - 60)));
  EXPECT_FALSE(background(img.pixel(cx, cy + 60)));
  // ... and has a gap on both sides of A: background right beside A's line.
  int above = 0, below = 0;
  for (int dy = 4; dy <= 12; ++dy) {
    above += background(img.pixel(cx, cy - dy));
    below += background(img.pixel(cx, cy + dy));
  }
  EXPECT_GT(above, 0) << "a halo gap above the nearer curve";
  EXPECT_GT(below, 0) << "a halo gap below the nearer curve";
}
