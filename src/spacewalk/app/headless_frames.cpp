// A session's frames drawn offscreen with the mesh uploaded once (headless_frames.hpp).
#include <spacewalk/app/headless_frames.hpp>

namespace sw::app {
namespace {

// The frame, view and viewport the inset's fixed layer was drawn with.
std::vector<double> inset_key(const Session& s, const render::Viewport& vp) {
  const render::SceneState sc = s.global_scene();
  const render::ViewOptions v = s.global_view();
  std::vector<double> k{double(vp.x),
                        double(vp.y),
                        double(vp.width),
                        double(vp.height),
                        double(s.mesh_version()),
                        double(sc.frame.rotation.rows())};
  k.insert(k.end(), sc.frame.rotation.data(), sc.frame.rotation.data() + sc.frame.rotation.size());
  k.insert(k.end(), sc.frame.origin.data(), sc.frame.origin.data() + sc.frame.origin.size());
  k.insert(k.end(), {double(v.projection), v.eye4d, v.distance, v.fov_deg, double(v.orientation),
                     v.treadmill_pitch_deg, v.shift_x, v.shift_y});
  k.insert(k.end(), v.turn.data(), v.turn.data() + 9);
  return k;
}

}  // namespace

HeadlessFrames::HeadlessFrames(const Session& s, int width, int height)
    : session_(s),
      width_(width),
      height_(height),
      fb_(width, height, 4),
      mesh_v_(s.mesh_version()) {
  renderer_.set_mesh(s.mesh());
}

render::Image HeadlessFrames::draw() {
  const Session& s = session_;
  if (mesh_v_ != s.mesh_version()) {
    renderer_.set_mesh(s.mesh());
    mesh_v_ = s.mesh_version();
    trail_v_ = family_v_ = ~0ul;
  }
  if (trail_v_ != s.trail_version()) renderer_.set_trail(s.trail()), trail_v_ = s.trail_version();
  if (family_v_ != s.family_version())
    renderer_.set_paths(s.family_paths()), family_v_ = s.family_version();
  const int w = width_, h = height_;
  fb_.bind();
  renderer_.draw(s.walking_scene(), s.walking_view(), s.walking_draw(), {0, 0, w, h});
  drawn_ = renderer_.last_drawn_triangles();
  if (s.settings.inset && w > 300 && h > 200) {
    const int iw = w * 3 / 10, ih = h * 3 / 10;
    const render::Viewport vp{w - iw - 8, 8, iw, ih};
    const render::SceneState sc = s.global_scene();
    const render::ViewOptions v = s.global_view();
    render::DrawOptions d = s.global_draw();
    auto key = inset_key(s, vp);
    if (!inset_fb_ || key != inset_key_ || !(d == inset_draw_)) {
      if (!inset_fb_) inset_fb_ = std::make_unique<render::Framebuffer>(w, h, fb_.samples());
      inset_fb_->bind();
      d.layer = render::Layer::kFixed;
      renderer_.draw(sc, v, d, vp);
      drawn_ += renderer_.last_drawn_triangles();
      d.layer = render::Layer::kAll;
      inset_key_ = std::move(key);
      inset_draw_ = d;
      ++inset_redraws_;
    }
    inset_fb_->copy_rect_to(fb_, vp.x, vp.y, vp.width, vp.height);
    d.layer = render::Layer::kWalker;
    renderer_.draw(sc, v, d, vp);
  }
  return fb_.read();
}

}  // namespace sw::app
