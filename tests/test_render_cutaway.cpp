// Cut-away and slice of a 3-manifold (render/cutaway.hpp) on a cube of Kuhn-split cells, where
// the answers are known: a slice of the unit cube across z has area 1, the cut-away of
// everything is the cube's boundary (area 6), and every cut-away surface is closed.
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/kuhn.hpp>
#include <spacewalk/render/cut_view.hpp>
#include <spacewalk/render/cutaway.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <array>
#include <cmath>
#include <map>

using namespace sw;

namespace {

// [0,1]^3 in n^3 cells, each split into the 6 Kuhn tetrahedra (mesh/kuhn.hpp).
SimplicialComplex cube(int n) {
  MeshData d;
  d.N = 3, d.K = 3;
  auto id = [n](int i, int j, int k) { return Index((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        d.positions.insert(d.positions.end(), {double(i) / n, double(j) / n, double(k) / n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index c[8];
        for (int bits = 0; bits < 8; ++bits)
          c[bits] = id(i + (bits & 1), j + (bits >> 1 & 1), k + (bits >> 2 & 1));
        kuhn_tetrahedra(c, d.simplices);
      }
  return SimplicialComplex::build(std::move(d));
}

double area(const SimplicialComplex& s) {
  double a = 0;
  for (Index t = 0; t < s.num_simplices(); ++t) {
    const auto v = s.simplex(t);
    const Vec e1 = s.position(v[1]) - s.position(v[0]), e2 = s.position(v[2]) - s.position(v[0]);
    a += 0.5 *
         std::sqrt(std::max(0.0, e1.squaredNorm() * e2.squaredNorm() - std::pow(e1.dot(e2), 2)));
  }
  return a;
}

// Every edge of a closed surface is shared by an even number of its triangles.
bool closed(const SimplicialComplex& s) {
  std::map<std::pair<Index, Index>, int> edges;
  for (Index t = 0; t < s.num_simplices(); ++t) {
    const auto v = s.simplex(t);
    for (int i = 0; i < 3; ++i) {
      Index a = v[size_t(i)], b = v[size_t((i + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [e, n] : edges)
    if (n % 2) return false;
  return !edges.empty();
}

ViewFrame at_centre() {
  ViewFrame f = ViewFrame::identity(3);
  f.origin = Vec3(0.5, 0.5, 0.5);
  return f;
}

}  // namespace

TEST(Slice, UnitCubeAcrossTheGazeHasAreaOne) {
  const SimplicialComplex m = cube(4);
  ViewFrame f = at_centre();
  f.origin = Vec3(0.5, 0.5, 0.3);  // not on a grid plane: every crossed tetrahedron is cut
  const render::CutSurface s = render::slice(m, f);
  EXPECT_EQ(s.surface.simplex_dimension(), 2);
  EXPECT_NEAR(area(s.surface), 1.0, 1e-9);
  for (Index v = 0; v < s.surface.num_vertices(); ++v)
    EXPECT_NEAR(s.surface.position(v)[2], 0.3, 1e-12) << "on the plane z = 0.3";
  // Corners on shared edges are shared: the slice is one connected sheet, not loose triangles.
  EXPECT_LT(s.surface.num_vertices(), 3 * s.surface.num_simplices() / 2);
  EXPECT_EQ(s.source_tet.size(), size_t(s.surface.num_simplices()));
}

TEST(Slice, TurnedGazeCutsTheDiagonalPlane) {
  const SimplicialComplex m = cube(6);
  ViewFrame f = at_centre();
  // Gaze g = (1, 0, 1)/√2 from P = centre + 0.01 g: the plane x + z = c, c = 1 + 0.01 √2,
  // a rectangle from (c − 1, y, 1) to (1, y, c − 1): (2 − c) √2 by 1.
  f.rotation = (Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()).toRotationMatrix()).transpose();
  const Vec3 g = f.rotation.row(2).transpose();
  f.origin = Vec3(0.5, 0.5, 0.5) + 0.01 * g;
  const double c = 1 + 0.01 * std::sqrt(2.0);
  const render::CutSurface s = render::slice(m, f);
  EXPECT_NEAR(area(s.surface), (2 - c) * std::sqrt(2.0), 1e-9);
}

TEST(CutAway, EverythingKeptShowsTheCubeBoundary) {
  const SimplicialComplex m = cube(3);
  const render::CutSurface s = render::cut_away(m, at_centre(), render::CutShape::kBall, 10.0);
  EXPECT_EQ(s.kept, m.num_simplices());
  EXPECT_NEAR(area(s.surface), 6.0, 1e-9);
  EXPECT_TRUE(closed(s.surface));
}

TEST(CutAway, BallAroundTheWalkerIsClosedAndGrowsWithItsRadius) {
  const SimplicialComplex m = cube(8);
  Index prev = 0;
  for (double r : {0.1, 0.2, 0.3}) {
    const render::CutSurface s = render::cut_away(m, at_centre(), render::CutShape::kBall, r);
    EXPECT_TRUE(closed(s.surface)) << r;
    EXPECT_GT(s.kept, prev) << r;
    // Every kept tetrahedron's centre is within r of P.
    for (Index t : s.source_tet) {
      Vec c = Vec::Zero(3);
      for (Index v : m.simplex(t)) c += m.position(v);
      EXPECT_LE((c / 4 - Vec3(0.5, 0.5, 0.5)).norm(), r + 1e-12);
    }
    prev = s.kept;
  }
}

TEST(CutAway, SlabKeepsALayerAcrossTheGaze) {
  const SimplicialComplex m = cube(8);
  const render::CutSurface s = render::cut_away(m, at_centre(), render::CutShape::kSlab, 0.125);
  EXPECT_TRUE(closed(s.surface));
  // Whole cells of the two middle layers (|z_centre − 0.5| <= 1/8 catches them all): a 1 × 1
  // × 1/4 box, area 2 + 4/4 = 3, plus nothing else.
  EXPECT_NEAR(area(s.surface), 3.0, 1e-9);
}

TEST(CutAway, GeodesicBallStartsAtTheWalkersTetrahedron) {
  const SimplicialComplex m = cube(6);
  const render::CutSurface tiny =
      render::cut_away(m, at_centre(), render::CutShape::kGeodesic, 0, 5);
  EXPECT_EQ(tiny.kept, 1) << "only the walker's own tetrahedron";
  EXPECT_EQ(tiny.surface.num_simplices(), 4);
  const render::CutSurface s =
      render::cut_away(m, at_centre(), render::CutShape::kGeodesic, 0.4, 5);
  EXPECT_GT(s.kept, 1);
  EXPECT_TRUE(closed(s.surface));
  EXPECT_THROW(render::cut_away(SimplicialComplex::build(shapes::make_shape("torus")),
                                ViewFrame::identity(3), render::CutShape::kBall, 1),
               ArgumentError);
}

TEST(CutAway, S3InR4) {
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("s3"));
  ViewFrame f = ViewFrame::identity(4);
  f.origin = Vec::Zero(4);
  for (Index v : m.simplex(0)) f.origin += m.position(v) / 4;
  const render::CutSurface s = render::cut_away(m, f, render::CutShape::kBall, 0.5, 0);
  EXPECT_EQ(s.surface.ambient_dimension(), 4);
  EXPECT_GT(s.kept, 1);
  EXPECT_LT(s.kept, m.num_simplices());
  EXPECT_TRUE(closed(s.surface));
  const render::CutSurface sl = render::slice(m, f);
  EXPECT_GT(sl.surface.num_simplices(), 0);
  EXPECT_TRUE(closed(sl.surface)) << "a slice of a closed 3-manifold is a closed surface";
}

namespace {

struct Colours {
  size_t object = 0, red = 0, blue = 0, grey = 0;
};

// The object's pixels (not the white background, not the faint silhouette of what a cut-away
// or slice leaves out, not the colour bar at the right) by hue.
Colours colours(const render::Image& img) {
  const render::Rgba sil = render::silhouette_pixel({1, 1, 1, 1});
  int tint[3];
  for (int k = 0; k < 3; ++k) tint[k] = int(std::lround(255 * sil[size_t(k)]));
  Colours c;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width * 4 / 5; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const int R = p[0], G = p[1], B = p[2];
      if (R > 235 && G > 235 && B > 235) continue;
      if (std::abs(R - tint[0]) <= 1 && std::abs(G - tint[1]) <= 1 && std::abs(B - tint[2]) <= 1)
        continue;
      ++c.object;
      c.red += R > B + 40;
      c.blue += B > R + 40;
      // Near and far blended: red and blue alike, less green, neither light nor dark.
      c.grey += std::abs(R - B) < 20 && R > 70 && R < 200 && G < std::min(R, B) - 8;
    }
  return c;
}

}  // namespace

TEST(CutAwayPicture, S3CutShowsNearAndFarApartNotBlended) {
  NEED_GL();
  // Around the walker, in its frame (the walking view's; `render --frame`), and without one
  // (`render s3 --cut`: opened where S^3 leans into w across the screen, picture.cpp).
  const app::Session s("s3");
  const render::SceneState at = s.walking_scene();
  for (bool walker : {true, false}) {
    render::PictureOptions o;
    o.width = 640, o.height = 480;
    render::set_picture_option(o, "cut", walker ? 0.45 : 0.6, "--cut");
    const Colours c =
        colours(walker ? render::render_picture(s.mesh(), "s3", o, &at.frame, at.face).image
                       : render::render_picture(s.mesh(), "s3", o).image);
    SCOPED_TRACE(walker ? "walker's frame" : "whole");
    ASSERT_GT(c.object, size_t(640 * 480 / 20)) << "the cut-away is in the picture";
    EXPECT_GT(c.red, c.object / 20) << "far reads red";
    EXPECT_GT(c.blue, c.object / 20) << "near reads blue";
    EXPECT_LT(c.grey, c.object * 3 / 10) << "no grey-purple blend over 30 % of the object";
  }
}

TEST(CutAwayPicture, S3SliceIsASurfaceInDepthColours) {
  NEED_GL();
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("s3"));
  render::PictureOptions o;
  o.width = 640, o.height = 480;
  render::set_picture_option(o, "slice", true, "--slice");
  const Colours c = colours(render::render_picture(m, "s3", o).image);
  ASSERT_GT(c.object, size_t(640 * 480 / 20));
  EXPECT_GT(c.red + c.blue, c.object / 4) << "coloured by depth, not grey";
  EXPECT_LT(c.grey, c.object * 3 / 10);
}

TEST(CutAwayPicture, OnlyA3ManifoldIsCut) {
  NEED_GL();
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("torus:res=16x8"));
  render::PictureOptions o;
  render::set_picture_option(o, "cut", 0.5, "--cut");
  try {
    render::render_picture(m, "torus", o);
    FAIL() << "a surface was cut";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("torus: --cut: only a 3-manifold"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(render::set_picture_option(o, "cut", 11.0, "--cut"), ArgumentError);
  EXPECT_THROW(render::set_picture_option(o, "cut_shape", std::string("cube"), "--cut-shape"),
               ArgumentError);
}

namespace {

// Neighbouring pixels (across and down) of opposite colour families, far red-ish and near
// blue-ish: a clean picture changes family only along the curves where a sheet ends.
size_t speckle(const render::Image& img) {
  auto family = [&](int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return p[0] > p[2] + 40 ? 1 : p[2] > p[0] + 40 ? -1 : 0;
  };
  size_t flips = 0;
  for (int y = 0; y + 1 < img.height; ++y)
    for (int x = 0; x + 1 < img.width * 4 / 5; ++x) {
      const int f = family(x, y);
      flips += f * family(x + 1, y) < 0;
      flips += f * family(x, y + 1) < 0;
    }
  return flips;
}

}  // namespace

TEST(CutAwayPicture, S3SliceShowsTheSheetNearerIn4D) {
  NEED_GL();
  // The slice of S^3 is a round 2-sphere; the 3D projection lays its two hemispheres (w below
  // and above its centre, the middle of its depth range) on one disc, exactly in the plane of
  // the screen, so their 3D depths tie everywhere. The 4D eye sees the near hemisphere: the
  // near half of the colour map, with no red and no speckle, the same on every run.
  const app::Session s("s3");
  const render::SceneState at = s.walking_scene();
  for (const char* projection : {"perspective", "orthographic"})
    for (bool walker : {false, true}) {
      render::PictureOptions o;
      o.width = 640, o.height = 480;
      render::set_picture_option(o, "slice", true, "--slice");
      render::set_picture_option(o, "projection", std::string(projection), "--projection");
      auto draw = [&] {
        return walker ? render::render_picture(s.mesh(), "s3", o, &at.frame, at.face).image
                      : render::render_picture(s.mesh(), "s3", o).image;
      };
      const render::Image img = draw();
      const Colours c = colours(img);
      SCOPED_TRACE(std::string(projection) + (walker ? ", walker's frame" : ", whole"));
      ASSERT_GT(c.object, size_t(640 * 480 / 20));
      EXPECT_LT(c.red, c.object / 100) << "the far hemisphere is hidden";
      EXPECT_GT(c.blue, c.object / 4) << "the near one shows";
      EXPECT_LT(speckle(img), c.object / 200);
      EXPECT_EQ(draw().rgba, img.rgba) << "deterministic";
    }
}

namespace {

// Two unit squares at the same x, y, z (0) in R^4, at w = 0 and w = 1, the far one first or
// last in the file.
SimplicialComplex two_sheets(bool far_first) {
  MeshData d;
  d.N = 4, d.K = 2;
  for (double w : far_first ? std::array{1.0, 0.0} : std::array{0.0, 1.0})
    for (int k = 0; k < 4; ++k)
      d.positions.insert(d.positions.end(), {double(k & 1), double(k >> 1), 0.0, w});
  for (Index s = 0; s < 8; s += 4)
    d.simplices.insert(d.simplices.end(), {s, s + 1, s + 3, s, s + 3, s + 2});
  return SimplicialComplex::build(std::move(d));
}

}  // namespace

TEST(CutAwayPicture, CoincidentSheetsShowTheOneNearerIn4D) {
  NEED_GL();
  // Orthographic 4D projection: the sheets coincide in 3D; whichever is drawn first, the near
  // one (w = 0, the blue end) is what shows, in every pixel.
  for (bool far_first : {false, true}) {
    const SimplicialComplex m = two_sheets(far_first);
    render::PictureOptions o;
    o.width = 320, o.height = 240;
    render::set_picture_option(o, "projection", std::string("orthographic"), "--projection");
    render::set_picture_option(o, "turn", std::string("x:0"), "--turn");
    render::set_picture_option(o, "color_bar", false, "--no-colorbar");
    const Colours c = colours(render::render_picture(m, "two sheets", o).image);
    ASSERT_GT(c.object, size_t(320 * 240 / 10)) << far_first;
    EXPECT_EQ(c.red, 0u) << far_first;
    EXPECT_GT(c.blue, c.object * 9 / 10) << far_first;
  }
}

TEST(CutAwayPicture, TheRestIsAFaintSilhouetteTintedOnce) {
  NEED_GL();
  // Around the cut surface, what its projection covers of the rest of S^3 is tinted once:
  // one colour, however many tetrahedra lie over a pixel (the projection covers each twice).
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("s3"));
  render::PictureOptions o;
  o.width = 640, o.height = 480;
  render::set_picture_option(o, "cut", 0.3, "--cut");
  render::set_picture_option(o, "distance", 4.0, "--distance");
  const render::Image img = render::render_picture(m, "s3", o).image;
  const render::Rgba ink = render::silhouette_options(render::DrawOptions{}).surface_color;
  auto tinted = [&](int times) {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      double v = 1.0;  // the white background
      for (int i = 0; i < times; ++i) v = v * (1 - ink[3]) + ink[size_t(k)] * ink[3];
      c[size_t(k)] = int(std::lround(255 * v));
    }
    return c;
  };
  size_t once = 0, twice = 0;
  const auto t1 = tinted(1), t2 = tinted(2);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      auto near = [&](const std::array<int, 3>& t) {
        return std::abs(p[0] - t[0]) <= 1 && std::abs(p[1] - t[1]) <= 1 &&
               std::abs(p[2] - t[2]) <= 1;
      };
      once += near(t1), twice += near(t2);
    }
  EXPECT_GT(once, size_t(640 * 480 / 10)) << "the rest of S^3 shows around the cut";
  EXPECT_LT(twice, once / 1000) << "tinted once, not once per sheet";
}
