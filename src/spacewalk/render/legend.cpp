// What the 2D overlay shows over a frame: the interest-point marker, the 4D depth colour bar,
// the path-index bar of a large family and the title (renderer.hpp), and the room they take.
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::render {

namespace {

// Text colour readable on the background: light on a dark opaque one, else dark.
Rgba ink_on(const Rgba& background) {
  const bool dark = background[0] + background[1] + background[2] < 1.5f && background[3] > 0.5f;
  return dark ? Rgba{0.92f, 0.92f, 0.92f, 1} : Rgba{0.1f, 0.1f, 0.1f, 1};
}

}  // namespace

float Renderer::color_bar_width(const SceneState& s, const DrawOptions& d, int width, int height) {
  if (!(d.depth_color || d.paths_depth_color) || !d.color_bar || width < 120 || height < 120)
    return 0.0f;
  const auto [wlo, whi] = depth_range(s.frame, d);
  const float sc = std::max(1.0f, height / 500.0f);
  auto& o = impl_->overlay;
  const float label_w = std::max(o.text_width(fmt::format("far {:+.3g}", whi), sc),
                                 o.text_width(fmt::format("near {:+.3g}", wlo), sc));
  return std::max(12.0f, width / 50.0f) + label_w + 24 * sc;
}

float Renderer::title_height(const DrawOptions& d, int height) const {
  if (d.title.empty()) return 0.0f;
  const float sc = std::max(1.0f, height / 600.0f);
  return 10 * sc + 1.4f * 13 * sc * 1.3f;
}

void Renderer::Impl::draw_marker(const SceneState& s, const Camera& cam, const DrawOptions& d,
                                 const Viewport& vp, float ps) {
  const ViewFrame& f = s.frame;
  Vec3 ndc;
  Vec p =
      s.marker_at_origin || s.marker_point.size() != f.dimension() ? Vec(f.origin) : s.marker_point;
  if (!project_to_ndc(f, cam, p, ndc)) return;
  const float cx = float((ndc.x() + 1) * 0.5 * vp.width),
              cy = float((1 - ndc.y()) * 0.5 * vp.height);
  const float r = std::max(6.0f, std::min(vp.width, vp.height) / 60.0f);
  const float t = 1.5f * ps, o = 1.0f * ps;  // half thickness of the cross, white outline
  const Rgba& mc = d.marker_color;
  const Rgba white{1, 1, 1, 0.9f};
  overlay.rect(cx - r - o, cy - t - o, 2 * (r + o), 2 * (t + o), white);
  overlay.rect(cx - t - o, cy - r - o, 2 * (t + o), 2 * (r + o), white);
  overlay.rect(cx - r, cy - t, 2 * r, 2 * t, mc);
  overlay.rect(cx - t, cy - r, 2 * t, 2 * r, mc);
}

void Renderer::Impl::draw_color_bar(const DrawOptions& d, const Viewport& vp, double wlo,
                                    double whi, float title_h) {
  const float sc = std::max(1.0f, vp.height / 500.0f);
  const std::string far = fmt::format("far {:+.3g}", whi), near = fmt::format("near {:+.3g}", wlo),
                    mid = fmt::format("{:+.3g}", 0.5 * (wlo + whi));
  const float label_w = std::max(overlay.text_width(far, sc), overlay.text_width(near, sc));
  const float bw = std::max(12.0f, vp.width / 50.0f), bh = vp.height * 0.45f;
  const float bx = vp.width - bw - label_w - 16 * sc,
              by = std::max(vp.height * 0.12f, title_h + 2.2f * 13 * sc);
  const int steps = 64;
  overlay.rect(bx - 1, by - 1, bw + 2, bh + 2, {0.1f, 0.1f, 0.1f, 1});
  for (int i = 0; i < steps; ++i) {  // far at the top, near at the bottom
    Rgba c = depth_colormap(1.0 - (i + 0.5) / steps, d.colormap);
    overlay.rect(bx, by + bh * i / steps, bw, bh / steps + 0.5f, c);
  }
  const float th = 13 * sc;  // text height
  const Rgba ink = ink_on(d.background);
  overlay.text(bx + bw - overlay.text_width("4D depth w", sc), by - 1.6f * th, "4D depth w", ink,
               sc);
  for (float yy : {by, by + 0.5f * bh, by + bh})  // ticks at far, middle, near
    overlay.rect(bx + bw, yy - 0.5f * sc, 5 * sc, sc, ink);
  overlay.text(bx + bw + 7 * sc, by - 0.5f * th, far, ink, sc);
  overlay.text(bx + bw + 7 * sc, by + 0.5f * bh - 0.5f * th, mid, ink, sc);
  overlay.text(bx + bw + 7 * sc, by + bh - 0.5f * th, near, ink, sc);
}

void Renderer::Impl::draw_path_index_bar(const DrawOptions& d, const Viewport& vp) {
  // Colour by index: one cell per path (the colours of the drawing), 0 left, n − 1 right.
  const size_t npaths = path_lines.size();
  const float sc = std::max(1.0f, vp.height / 500.0f), th = 13 * sc;
  const float bw = std::min(vp.width * 0.28f, 220 * sc), bh = std::max(8.0f, 9 * sc);
  const float bx = 12 * sc, by = vp.height - 10 * sc - th * 1.2f - bh;
  const Rgba ink = ink_on(d.background);
  overlay.rect(bx - 1, by - 1, bw + 2, bh + 2, {0.1f, 0.1f, 0.1f, 1});
  for (size_t i = 0; i < npaths; ++i)
    overlay.rect(bx + bw * float(i) / float(npaths), by, bw / float(npaths) + 0.5f, bh,
                 path_lines[i].color);
  overlay.text(bx, by - 1.3f * th, "path index", ink, sc);
  const std::string last = fmt::format("{}", npaths - 1);
  overlay.text(bx, by + bh + 0.15f * th, "0", ink, sc);
  overlay.text(bx + bw - overlay.text_width(last, sc), by + bh + 0.15f * th, last, ink, sc);
}

void Renderer::Impl::draw_title(const DrawOptions& d, const Viewport& vp) {
  const float sc = std::max(1.0f, vp.height / 600.0f);
  overlay.text(12 * sc, 10 * sc, d.title, ink_on(d.background), sc * 1.4f);
}

}  // namespace sw::render
