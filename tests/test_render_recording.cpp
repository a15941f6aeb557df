// Headless recording (`spacewalk walk`, app::HeadlessFrames): the mesh is uploaded once and a
// frame sends only its view and the trail, the inset's surface is drawn once and reused; the
// pictures are those of a renderer that is given the mesh afresh and draws everything before
// every frame. Culling the walking view's chunks outside the view changes no pixel.
#include <spacewalk/app/headless_frames.hpp>
#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/render/renderer.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

#include <utility>
#include <vector>

using namespace sw;

namespace {

// The same frame drawn by a renderer that uploads the mesh for this frame alone.
render::Image fresh_upload_frame(const app::Session& s, int w, int h) {
  render::Renderer r;
  r.set_mesh(s.mesh());
  r.set_trail(s.trail());
  r.set_paths(s.family_paths());
  render::Framebuffer fb(w, h, 4);
  fb.bind();
  r.draw(s.walking_scene(), s.walking_view(), s.walking_draw(), {0, 0, w, h});
  const int iw = w * 3 / 10, ih = h * 3 / 10;
  r.draw(s.global_scene(), s.global_view(), s.global_draw(), {w - iw - 8, 8, iw, ih});
  return fb.read();
}

}  // namespace

TEST(RenderRecording, TwentyFrameWalkUploadsTheMeshOnceAndDrawsTheSamePictures) {
  NEED_GL();
  app::Session s("torus:res=60x30");
  const int w = 320, h = 240;  // large enough for the inset
  ASSERT_TRUE(s.settings.inset);
  app::HeadlessFrames frames(s, w, h);
  const auto at_start = frames.renderer().upload_stats();
  EXPECT_EQ(at_start.mesh_uploads, 1);
  EXPECT_GT(at_start.mesh_bytes, size_t(60 * 30 * 2 * 16));  // at least the triangle records

  const auto script = app::parse_script("anim 0\nwalk 30 1.2 20\n", "walk.txt");
  int n = 0, differing = 0;
  std::vector<std::uint8_t> first_frame;
  bool moved = false;
  auto frame_done = [&] {
    const render::Image img = frames.draw();
    const render::Image ref = fresh_upload_frame(s, w, h);
    ASSERT_EQ(img.rgba.size(), ref.rgba.size());
    differing += img.rgba != ref.rgba;
    if (first_frame.empty()) first_frame = img.rgba;
    moved = moved || img.rgba != first_frame;
    ++n;
  };
  for (const auto& c : script)
    s.run(
        c, "walk.txt", [](const std::string&) {}, frame_done);
  EXPECT_EQ(n, 20);
  EXPECT_TRUE(moved) << "the walk changed nothing on screen";
  EXPECT_EQ(differing, 0) << "frames differ from the per-frame upload path";
  // The global view did not change: its surface was drawn for the first frame alone.
  EXPECT_EQ(frames.inset_redraws(), 1);
  const auto at_end = frames.renderer().upload_stats();
  EXPECT_EQ(at_end.mesh_uploads, 1);
  EXPECT_EQ(at_end.mesh_bytes, at_start.mesh_bytes) << "mesh data re-sent during the walk";
  // The trail grew by one point per frame: each re-upload is the trail, O(frames), not O(mesh).
  EXPECT_GT(at_end.line_bytes, at_start.line_bytes);
  EXPECT_LT(at_end.line_bytes - at_start.line_bytes, at_start.mesh_bytes / 4);
}

TEST(RenderRecording, TheInsetIsDrawnAgainWhenItsOptionsChange) {
  NEED_GL();
  app::Session s("torus:res=60x30");
  const int w = 320, h = 240;
  app::HeadlessFrames frames(s, w, h);
  frames.draw();
  s.settings.shading = render::Shading::kSmooth;
  s.settings.opacity = 0.6;  // translucent: the transparency pass is part of the fixed layer
  const render::Image img = frames.draw();
  EXPECT_EQ(frames.inset_redraws(), 2);
  EXPECT_TRUE(img.rgba == fresh_upload_frame(s, w, h).rgba);
  s.step(Vec2(0.0, 0.05));
  const render::Image moved = frames.draw();
  EXPECT_EQ(frames.inset_redraws(), 2);
  EXPECT_TRUE(moved.rgba == fresh_upload_frame(s, w, h).rgba);
}

namespace {

// The walking view of `spec` drawn with and without culling; `drawn` and `total` are the
// triangles sent with culling and the mesh's.
void walking_view_culled(const char* spec, double distance, render::Image& culled,
                         render::Image& full, size_t& drawn, size_t& total) {
  app::Session s(spec);
  s.settings.distance = distance;
  render::Renderer r;
  r.set_mesh(s.mesh());
  const int w = 320, h = 240;
  render::DrawOptions d = s.walking_draw();
  d.detail_px = 0;  // every triangle: what culling alone leaves out
  d.cull = true;
  culled = r.render_image(s.walking_scene(), s.walking_view(), d, w, h);
  drawn = r.last_drawn_triangles();
  d.cull = false;
  full = r.render_image(s.walking_scene(), s.walking_view(), d, w, h);
  EXPECT_EQ(r.last_drawn_triangles(), r.drawn_triangles(false));
  total = r.drawn_triangles(false);
}

}  // namespace

TEST(RenderRecording, CullingTheWalkingViewChangesNoPixel) {
  NEED_GL();
  // A plane and a torus in R^3 seen from close by (most of a torus lies behind the patch in
  // view, inside the view volume: only a close view culls), and the Clifford torus in R^4
  // through the 4D perspective (a chunk's ball bounded through e / (e + w)).
  const std::pair<const char*, double> cases[] = {
      {"plane:res=200x200", 1.2}, {"torus:res=400x100", 0.3}, {"clifford-torus:res=240x120", 1.2}};
  for (const auto& [spec, distance] : cases) {
    SCOPED_TRACE(spec);
    render::Image culled, full;
    size_t drawn = 0, total = 0;
    walking_view_culled(spec, distance, culled, full, drawn, total);
    EXPECT_LT(drawn, total) << "no chunk was culled";
    EXPECT_GT(drawn, 0u);
    EXPECT_TRUE(culled.rgba == full.rgba) << "culling changed the picture";
  }
}
