// What is drawn over the walking view besides the panel (viewer_app.hpp): the 1D screen of a
// curve (§2) and the help window.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/app/detail/controls.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace sw::app {

// §2, Figure 1: a curve walked on a 1D screen. The strip shows what a single scanline sees:
// every segment projected on the screen line (view row x), the interest point at the centre,
// the current segment in yellow, other segments fading with their distance r = sqrt(y² + z²)
// from the line (the "tube" y² + z² = r² of §5 through which the curve is pulled).
void Viewer::scanline_strip() {
  const SimplicialComplex& m = session->mesh();
  if (m.simplex_dimension() != 1 || m.num_simplices() == 0) return;
  if (strip_half_width <= 0) {
    Vec lo = m.position(0), hi = lo;
    for (Index v = 1; v < m.num_vertices(); ++v) {
      lo = lo.cwiseMin(m.position(v));
      hi = hi.cwiseMax(m.position(v));
    }
    strip_half_width = std::max(0.5 * (hi - lo).norm(), 1e-12);
  }
  const render::SceneState scene = session->walking_scene();
  const ViewFrame& f = scene.frame;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  float y1 = size.y - 10.0f;
  if (session->settings.inset) {  // above the inset (bottom right), never under it
    int fw, fh;
    win->framebuffer_size(fw, fh);
    render::Viewport main, inset;
    viewports(fw, fh, main, inset);
    y1 = size.y - float(inset.y + inset.height) * size.y / float(std::max(fh, 1)) - 12.0f;
  }
  // Centred on the screen centre, where the interest point is; beside the panel when the
  // panel reaches down to it (a curve's panel is tall), so neither hides the other.
  const float y0 = y1 - 26.0f;
  const bool beside = session->settings.ui && panel_bottom > y0 - 20.0f;
  const float x0 = std::min(
                  beside ? std::max(size.x * 0.08f, panel_right + 10.0f) : size.x * 0.08f,
                  size.x * 0.5f),
              x1 = size.x - x0;
  if (y0 < 40.0f || x1 - x0 < 80.0f) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddRectFilled({x0, y0}, {x1, y1}, IM_COL32(20, 20, 28, 220));
  const double scale = (x1 - x0) * 0.5 / strip_half_width;
  const float xc = 0.5f * (x0 + x1);
  auto view = [&](Index v) { return f.rotation * (m.position(v) - f.origin); };
  for (Index s = 0; s < m.num_simplices(); ++s) {
    auto sv = m.simplex(s);
    const Vec a = view(sv[0]), b = view(sv[1]);
    const double r = 0.5 * (std::hypot(a[1], a.size() > 2 ? a[2] : 0.0) +
                            std::hypot(b[1], b.size() > 2 ? b[2] : 0.0));
    const float fade = float(std::exp(-r / (0.05 * strip_half_width)));
    if (fade < 0.02f || s == scene.face) continue;
    float xa = xc + float(a[0] * scale), xb = xc + float(b[0] * scale);
    if (xa > xb) std::swap(xa, xb);
    if (xb < x0 || xa > x1) continue;
    xa = std::max(xa, x0), xb = std::min(xb, x1);
    dl->AddRectFilled({xa, y0 + 5}, {std::max(xb, xa + 1.0f), y1 - 5},
                      IM_COL32(140, 190, 255, int(20 + 220 * fade)));
  }
  if (scene.face >= 0 && scene.face < m.num_simplices()) {  // the walker's segment, on top
    auto sv = m.simplex(scene.face);
    float xa = xc + float(view(sv[0])[0] * scale), xb = xc + float(view(sv[1])[0] * scale);
    if (xa > xb) std::swap(xa, xb);
    xa = std::clamp(xa, x0, x1), xb = std::clamp(xb, x0, x1);
    dl->AddRectFilled({std::min(xa, xc - 2), y0 + 2}, {std::max(xb, xc + 2), y1 - 2},
                      IM_COL32(255, 220, 40, 255));
  }
  dl->AddLine({xc, y0 - 3}, {xc, y1 + 3}, IM_COL32(230, 40, 40, 255), 2.0f);
  dl->AddText({x0, y0 - 16}, IM_COL32(220, 220, 220, 255), "1D screen (scanline, Sec. 2)");
}


void Viewer::help_window() {
  if (!help) return;
  ImGui::SetNextWindowPos(ImVec2(360, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("help: controls (H / ? / F1)", &help);
  if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders)) {
    for (auto& c : kControls) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(c.keys);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(c.action);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace sw::app
