// How much of the surface a frame sends through the vertex stage without changing what it
// shows: a flat surface drawn through the element array of its vertices gives the pixels of
// the triangle records; the far surface's coarse versions (DrawOptions::detail_px) keep the
// silhouette of a sphere and the patch around the walker, and change few pixels elsewhere.
#include <spacewalk/app/session.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/view.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <cmath>
#include <cstdlib>

using namespace sw;
using namespace sw::render;

namespace {

using rendertest::count_object;

// Pixels whose colour differs by more than `tol` in some channel, and the mean absolute
// difference per channel over the whole image.
void compare(const Image& a, const Image& b, int tol, size_t& differing, double& mean_diff) {
  differing = 0;
  double sum = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k]));
      worst = std::max(worst, d);
      sum += d;
    }
    differing += worst > tol;
  }
  mean_diff = sum / double(a.rgba.size() / 4 * 3);
}

// The whole object seen from the default distance, from its centre.
SceneState whole(const Renderer& r, int n) {
  SceneState s;
  s.frame = ViewFrame::identity(n);
  s.frame.origin = r.center();
  return s;
}

}  // namespace

TEST(RenderDetail, FlatSurfaceThroughTheElementArrayDrawsTheRecordsPixels) {
  NEED_GL();
  // Per-simplex colours make the renderer read every corner's record; coloured in the surface
  // colour, the picture must be the one drawn through the vertices alone. A torus in R^3 and
  // the Clifford torus in R^4 with depth colour (its sheets' 4D depth ties).
  for (const char* spec : {"torus:res=180x100", "clifford-torus:res=180x100"}) {
    SCOPED_TRACE(spec);
    MeshData plain = shapes::make_shape(spec);
    MeshData coloured = plain;
    const DrawOptions defaults;
    for (size_t s = 0; s < plain.simplices.size() / 3; ++s)
      coloured.simplex_colors.insert(coloured.simplex_colors.end(), defaults.surface_color.begin(),
                                     defaults.surface_color.end());
    const auto a = SimplicialComplex::build(std::move(plain));
    const auto b = SimplicialComplex::build(std::move(coloured));
    Renderer ra, rb;
    ra.set_mesh(a);
    rb.set_mesh(b);
    for (const float detail : {0.0f, 1.0f}) {
      DrawOptions d;
      d.depth_color = a.ambient_dimension() == 4;
      d.detail_px = detail;
      ViewOptions v;
      const Image ia = ra.render_image(whole(ra, a.ambient_dimension()), v, d, 200, 150);
      const size_t drawn = ra.last_drawn_triangles();
      const Image ib = rb.render_image(whole(rb, b.ambient_dimension()), v, d, 200, 150);
      EXPECT_EQ(rb.last_drawn_triangles(), drawn);
      EXPECT_GT(count_object(ia), 5000u);
      EXPECT_TRUE(ia.rgba == ib.rgba) << "detail_px " << detail;
    }
  }
}

TEST(RenderDetail, FarSphereDrawnCoarserKeepsItsDisc) {
  NEED_GL();
  // 392k triangles on the unit sphere seen from 5.5 radii: a disc some 120 pixels across,
  // its triangles a third of a pixel wide.
  const auto mesh = SimplicialComplex::build(shapes::make_shape("icosphere:res=140"));
  Renderer r;
  r.set_mesh(mesh);
  const int w = 240, h = 240;
  ViewOptions v;
  v.distance = 5.5;
  DrawOptions d;
  d.detail_px = 0;
  const Image full = r.render_image(whole(r, 3), v, d, w, h);
  const size_t all = r.last_drawn_triangles();
  d.detail_px = 1;
  const Image coarse = r.render_image(whole(r, 3), v, d, w, h);
  const size_t drawn = r.last_drawn_triangles();
  EXPECT_EQ(all, size_t(mesh.num_simplices()));
  EXPECT_LT(drawn, all / 2) << "the far sphere was not drawn coarser";
  // The unit sphere seen from D = distance · radius: a disc of angular radius asin(1 / D).
  const double D = v.distance * r.radius();
  const double t = std::tan(std::asin(1.0 / D)) / std::tan(v.fov_deg * M_PI / 360.0);
  const double disc = M_PI * std::pow(t * h / 2.0, 2);
  for (const Image* img : {&full, &coarse})
    EXPECT_NEAR(double(count_object(*img)), disc, 0.01 * disc);
  EXPECT_NEAR(double(count_object(coarse)), double(count_object(full)), 0.002 * disc);
  size_t differing = 0;
  double mean = 0;
  compare(full, coarse, 24, differing, mean);
  EXPECT_LT(double(differing), 0.02 * disc) << "pixels changed by more than 24 levels";
  EXPECT_LT(mean, 1.0) << "mean change per channel";
}

TEST(RenderDetail, ThePatchAroundTheWalkerKeepsEveryTriangle) {
  NEED_GL();
  // Triangles about two pixels wide around the walker, under one on the far side of the torus.
  app::Session s("torus:res=800x400");
  Renderer r;
  r.set_mesh(s.mesh());
  const int w = 400, h = 300;
  DrawOptions d = s.walking_draw();
  d.detail_px = 0;
  const Image full = r.render_image(s.walking_scene(), s.walking_view(), d, w, h);
  const size_t all = r.last_drawn_triangles();
  d.detail_px = 1;
  const Image coarse = r.render_image(s.walking_scene(), s.walking_view(), d, w, h);
  const size_t drawn = r.last_drawn_triangles();
  EXPECT_LT(drawn, all) << "nothing of the far surface was drawn coarser";
  // The walker stands at the centre of the walking view: the middle fifth of the image.
  for (int y = h * 2 / 5; y < h * 3 / 5; ++y)
    for (int x = w * 2 / 5; x < w * 3 / 5; ++x)
      for (int k = 0; k < 4; ++k)
        ASSERT_EQ(full.pixel(x, y)[k], coarse.pixel(x, y)[k]) << "pixel " << x << ", " << y;
  size_t differing = 0;
  double mean = 0;
  compare(full, coarse, 24, differing, mean);
  EXPECT_LT(double(differing), 0.03 * w * h);
}
