// The panels' look at a UI scale (viewer_app.hpp): DejaVu Sans at kFontPixels × scale, ImGui's
// dark style with every size scaled, and the panel's measurements (and where the inset is) as
// JSON for `ui-report`.
#include <spacewalk/app/detail/ui_widgets.hpp>
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/read_file.hpp>
#include <spacewalk/render/font_file.hpp>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace sw::app {

float Viewer::wanted_ui_scale() const {
  if (opts.ui_scale > 0) return float(opts.ui_scale);
  float xs = 1, ys = 1;
  glfwGetWindowContentScale(win->handle(), &xs, &ys);
  const float s = std::max(xs, ys);
  return std::isfinite(s) ? std::clamp(s, kMinUiScale, kMaxUiScale) : 1.0f;
}

void Viewer::apply_ui_scale(float s, bool first) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const std::string path = render::font_file();
  bool loaded = false;
  try {
    const std::string ttf = read_file(path);
    // The atlas frees the data with ImGui's allocator, so it gets a copy made by it.
    void* data = ImGui::MemAlloc(ttf.size());
    std::memcpy(data, ttf.data(), ttf.size());
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    io.Fonts->AddFontFromMemoryTTF(data, int(ttf.size()), kFontPixels * s, &cfg);
    loaded = io.Fonts->Build();
  } catch (const Error&) {
  }
  if (!loaded) {  // not there, or not a TrueType font: ImGui's own bitmap font, scaled
    io.Fonts->Clear();
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * s;
    io.Fonts->AddFontDefault(&cfg);
    io.Fonts->Build();
    if (!font_fallback_said)
      std::fprintf(stderr, "spacewalk view: %s: cannot load the font; panels use ImGui's own\n",
                   path.c_str());
    font_fallback_said = true;
  }
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.WindowPadding = ImVec2(7, 7);
  style.ItemSpacing = ImVec2(6, 4);
  style.ScaleAllSizes(s);
  ImGui::GetStyle() = style;
  if (!first) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  ui_scale = s;
}

void Viewer::write_ui_report() {
  nlohmann::json items = nlohmann::json::array(), cut = nlohmann::json::array();
  for (const ui::FitRecord& r : ui::fit_records()) {
    items.push_back({{"text", r.what}, {"need", r.need}, {"room", r.room}, {"fits", r.fits()}});
    if (!r.fits()) cut.push_back(r.what);
  }
  const ImVec2 text = ImGui::CalcTextSize("Hg");
  int fw, fh;
  win->framebuffer_size(fw, fh);
  render::Viewport main, inset;
  viewports(fw, fh, main, inset);
  const nlohmann::json j = {
      {"ui_scale", ui_scale},
      {"font_pixels", ImGui::GetFontSize()},
      {"text_height", text.y},
      {"panel", {{"width", panel_width}, {"right", panel_right}, {"bottom", panel_bottom}}},
      {"display", {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y}},
      // The inset in image pixels, from the top left (a screenshot's coordinates).
      {"inset",
       {{"shown", session->settings.inset},
        {"x", inset.x},
        {"y", fh - inset.y - inset.height},
        {"width", inset.width},
        {"height", inset.height}}},
      {"items", items},
      {"cut", cut}};
  try {
    write_file_atomic(ui_report_path, opts.force, j.dump(2) + "\n");
    say("wrote " + ui_report_path);
  } catch (const Error& e) {
    say(e.what());
    ++failed_shots;
  }
  ui_report_path.clear();
}

}  // namespace sw::app
