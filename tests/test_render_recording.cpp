// Headless recording (`spacewalk walk`, app::HeadlessFrames): the mesh is uploaded once and a
// frame sends only its view and the trail; the pictures are those of a renderer that is given
// the mesh afresh before every frame.
#include <spacewalk/app/headless_frames.hpp>
#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/render/renderer.hpp>

#include <gtest/gtest.h>

#include "render_support.hpp"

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
  const auto at_end = frames.renderer().upload_stats();
  EXPECT_EQ(at_end.mesh_uploads, 1);
  EXPECT_EQ(at_end.mesh_bytes, at_start.mesh_bytes) << "mesh data re-sent during the walk";
  // The trail grew by one point per frame: each re-upload is the trail, O(frames), not O(mesh).
  EXPECT_GT(at_end.line_bytes, at_start.line_bytes);
  EXPECT_LT(at_end.line_bytes - at_start.line_bytes, at_start.mesh_bytes / 4);
}
