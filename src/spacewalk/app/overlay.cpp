// What is drawn over the walking view besides the panel (viewer_app.hpp): the 1D screen of a
// curve (§2), the help window and the last message.
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/mesh/bounds.hpp>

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
  if (strip_half_width <= 0) strip_half_width = bounding_sphere(m).radius;
  const render::SceneState scene = session->walking_scene();
  const ViewFrame& f = scene.frame;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float em = ImGui::GetFontSize();
  float y1 = size.y - 0.7f * em;
  if (session->settings.inset) {  // above the inset (bottom right), never under it
    int fw, fh;
    win->framebuffer_size(fw, fh);
    render::Viewport main, inset;
    viewports(fw, fh, main, inset);
    y1 = size.y - float(inset.y + inset.height) * size.y / float(std::max(fh, 1)) - 0.8f * em;
  }
  // Centred on the screen centre, where the interest point is; beside the panel when the
  // panel reaches down to it (a curve's panel is tall), so neither hides the other.
  const float y0 = y1 - 1.75f * em;
  const bool beside = session->settings.ui && panel_bottom > y0 - 1.5f * em;
  const float x0 = std::min(
                  beside ? std::max(size.x * 0.08f, panel_right + 0.7f * em) : size.x * 0.08f,
                  size.x * 0.5f),
              x1 = size.x - x0;
  if (y0 < 3 * em || x1 - x0 < 6 * em) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();  // under the panels and the help
  const ImU32 backing = IM_COL32(20, 20, 28, 220);
  dl->AddRectFilled({x0, y0}, {x1, y1}, backing);
  // The caption on its own tab of the strip's backing: legible over any surface or background.
  const char* caption = "1D screen (scanline, section 2)";
  const ImVec2 cs = ImGui::CalcTextSize(caption);
  dl->AddRectFilled({x0, y0 - cs.y - 0.4f * em}, {x0 + cs.x + 0.8f * em, y0}, backing, 0.25f * em,
                    ImDrawFlags_RoundCornersTop);
  dl->AddText({x0 + 0.4f * em, y0 - cs.y - 0.2f * em}, IM_COL32(235, 235, 235, 255), caption);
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
}

void Viewer::message_line() {
  if (glfwGetTime() >= message_until || message.empty()) return;
  const float em = ImGui::GetFontSize();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * size.x, size.y - 0.6f * em), ImGuiCond_Always,
                          ImVec2(0.5f, 1));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("##message", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(std::min(size.x * 0.6f, 40 * em));
  ImGui::TextUnformatted(message.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void Viewer::help_window() {
  if (!help) return;
  const float em = ImGui::GetFontSize();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  // Beside the panel, as wide as the text needs up to the window: the actions wrap.
  const float x = std::min(panel_right + 0.6f * em, 0.5f * size.x);
  const float w = std::min(size.x - x - 0.6f * em, 46 * em);
  ImGui::SetNextWindowPos(ImVec2(x, 0.6f * em), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(w, size.y - 1.2f * em), ImGuiCond_Appearing);
  ImGui::Begin("help: every control (H / ? / F1 closes)", &help);
  if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, 11 * em);
    ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
    for (const Control& c : control_rows()) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextWrapped("%s", c.keys.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextWrapped("%s", c.action.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace sw::app
