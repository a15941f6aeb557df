// The GL part of a frame (viewer_app.hpp): uploads after a change, the level of detail while
// moving, the reduced-resolution walking view and the cached global inset.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/render/cut_view.hpp>

#include <algorithm>

namespace sw::app {

void Viewer::sync_uploads() {
  if (mesh_v != session->mesh_version()) {
    renderer->set_mesh(session->mesh());
    mesh_v = session->mesh_version();
    trail_v = family_v = cut_v = ~0ul;
  }
  const render::CutSurface* cut = session->cut_surface();
  if (cut && !cut_renderer) {
    cut_renderer = std::make_unique<render::Renderer>();
    cut_v = trail_v = ~0ul;
  }
  if (cut && cut_v != session->cut_version()) {
    cut_renderer->set_mesh(cut->surface, {renderer->center(), renderer->radius()});
    cut_v = session->cut_version();
  }
  if (trail_v != session->trail_version()) {
    renderer->set_trail(session->trail());
    if (cut_renderer) cut_renderer->set_trail(session->trail());
    trail_v = session->trail_version();
  }
  if (family_v != session->family_version()) {
    renderer->set_paths(session->family_paths());
    family_v = session->family_version();
  }
}

bool Viewer::want_reduced() const {
  if (!shots.empty()) return false;
  const bool active = glfwGetTime() - last_input < kIdleSeconds || session->animating();
  return active && (software || frame_ms > kFrameBudgetMs);
}
/// Everything the global inset depends on; it is redrawn only when this changes.
std::vector<double> Viewer::inset_inputs(int iw, int ih) const {
  const Session& s = *session;
  std::vector<double> k{double(iw), double(ih), double(s.mesh_version()), double(s.trail_version()),
                        double(s.family_version())};
  const auto sc = s.global_scene();
  k.push_back(double(sc.face));
  k.insert(k.end(), sc.marker_point.data(), sc.marker_point.data() + sc.marker_point.size());
  k.insert(k.end(), sc.frame.rotation.data(), sc.frame.rotation.data() + sc.frame.rotation.size());
  const auto v = s.global_view();
  k.insert(k.end(), v.turn.data(), v.turn.data() + 9);
  const Settings& t = s.settings;
  k.insert(k.end(), {double(t.surface), double(t.trail), double(t.depth), double(t.wireframe),
                     double(t.tubes), double(t.shading), double(t.projection), t.eye4, t.opacity,
                     double(t.marker), double(int(t.volume_view)), double(s.cut_version())});
  return k;
}

void Viewer::draw_view(const render::SceneState& sc, const render::ViewOptions& v,
                       const render::DrawOptions& d, const render::Viewport& vp) {
  const render::CutSurface* cut = session->cut_surface();
  if (!cut || !cut_renderer) {
    renderer->draw(sc, v, d, vp);
    return;
  }
  render::draw_cut_view(*renderer, *cut_renderer, sc, v, d, vp);
}

void Viewer::draw_scene(int fw, int fh) {
  sync_uploads();
  render::Viewport main, inset;
  viewports(fw, fh, main, inset);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  auto d = session->walking_draw();
  reduced_now = want_reduced();
  d.reduced = reduced_now;
  // Hysteresis: go low-res when a reduced frame is over budget, back when well under it.
  if (!reduced_now || !cache_inset)
    low_res = false;
  else if (frame_ms > kFrameBudgetMs)
    low_res = true;
  else if (frame_ms < 0.25 * kFrameBudgetMs)
    low_res = false;
  if (low_res) {
    const int lw = std::max(1, fw / kReducedScale), lh = std::max(1, fh / kReducedScale);
    if (!low_fb || low_fb->width() != lw || low_fb->height() != lh)
      low_fb = std::make_unique<render::Framebuffer>(lw, lh, 0);
    low_fb->bind();
    draw_view(walking_scene(), session->walking_view(), d, {0, 0, lw, lh});
    low_fb->blit_to(0, 0, 0, fw, fh);
    glViewport(0, 0, fw, fh);
  } else {
    draw_view(walking_scene(), session->walking_view(), d, main);
  }
  if (session->settings.inset && fw > 300 && fh > 200) {
    auto gd = session->global_draw();
    gd.reduced = reduced_now;
    if (!cache_inset) {
      draw_view(session->global_scene(), session->global_view(), gd, inset);
      ++inset_redraws;
    } else {
      // Redraw the cached inset only when what it shows changed, and while that keeps
      // changing (walking) at most every kInsetPeriod; full detail once input stops.
      const double now = glfwGetTime();
      auto key = inset_inputs(inset.width, inset.height);
      const bool changed = key != inset_key, stale = !inset_fb ||
                                                     inset_fb->width() != inset.width ||
                                                     inset_fb->height() != inset.height;
      const bool idle_upgrade = inset_was_reduced && !reduced_now;
      if (stale || idle_upgrade ||
          (changed && (now - inset_drawn_at >= kInsetPeriod || !reduced_now))) {
        if (stale) inset_fb = std::make_unique<render::Framebuffer>(inset.width, inset.height, 0);
        inset_fb->bind();
        draw_view(session->global_scene(), session->global_view(), gd,
                  {0, 0, inset.width, inset.height});
        inset_key = std::move(key);
        inset_drawn_at = now;
        inset_was_reduced = reduced_now;
        ++inset_redraws;
      }
      inset_fb->blit_to(0, inset.x, inset.y);
      glViewport(0, 0, fw, fh);
    }
  }
}

// §2, Figure 1: a curve walked on a 1D screen. The strip shows what a single scanline sees:
// every segment projected on the screen line (view row x), the interest point at the centre,
// the current segment in yellow, other segments fading with their distance r = sqrt(y² + z²)

}  // namespace sw::app
