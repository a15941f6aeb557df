// A session's frames drawn offscreen with the mesh uploaded once (headless_frames.hpp).
#include <spacewalk/app/headless_frames.hpp>

namespace sw::app {

HeadlessFrames::HeadlessFrames(const Session& s, int width, int height)
    : session_(s), width_(width), height_(height), fb_(width, height, 4) {
  renderer_.set_mesh(s.mesh());
}

render::Image HeadlessFrames::draw() {
  const Session& s = session_;
  if (trail_v_ != s.trail_version()) renderer_.set_trail(s.trail()), trail_v_ = s.trail_version();
  if (family_v_ != s.family_version())
    renderer_.set_paths(s.family_paths()), family_v_ = s.family_version();
  const int w = width_, h = height_;
  fb_.bind();
  renderer_.draw(s.walking_scene(), s.walking_view(), s.walking_draw(), {0, 0, w, h});
  if (s.settings.inset && w > 300 && h > 200) {
    const int iw = w * 3 / 10, ih = h * 3 / 10;
    renderer_.draw(s.global_scene(), s.global_view(), s.global_draw(), {w - iw - 8, 8, iw, ih});
  }
  return fb_.read();
}

}  // namespace sw::app
