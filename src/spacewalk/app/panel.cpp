// The settings panel (viewer_app.hpp): one narrow window of collapsible sections, each with
// only the controls that apply to the mesh (K, N), every widget sized in ems and measured for
// fit (ui_widgets.hpp).
#include <spacewalk/app/detail/ui_widgets.hpp>
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/simplex_names.hpp>
#include <spacewalk/walk/rolling_ball.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <vector>

namespace sw::app {
namespace {

// A checkbox for a setting, two to a line: `second` puts it beside the previous one.
bool toggle(const char* label, bool* v, bool second) {
  if (second) ImGui::SameLine(0, ImGui::GetFontSize());
  return ui::checkbox(label, v);
}

// A collapsible section; a script's `sections on|off` opens or closes all of them once.
bool section(const char* name, int force_open, bool default_open = false) {
  if (force_open >= 0) ImGui::SetNextItemOpen(force_open == 1, ImGuiCond_Always);
  return ImGui::CollapsingHeader(name, default_open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

}  // namespace

void Viewer::panels() {
  Session& s = *session;
  Settings& st = s.settings;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(0.6f * em, 0.6f * em), ImGuiCond_FirstUseEver);
  const bool open_panel = ImGui::Begin("spacewalk", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  panel_right = panel_bottom = 0;
  if (!open_panel) {  // collapsed to its title bar
    panel_right = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x;
    panel_bottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
    ImGui::End();
    return;
  }
  const int K = s.mesh().simplex_dimension(), N = s.mesh().ambient_dimension();
  ui::wrapped(s.status());
  const size_t drawn = renderer->drawn_triangles(reduced_now);
  const std::string counts =
      K == 1   ? fmt::format("{} segments", s.mesh().num_simplices())
      : K == 3 ? fmt::format("{} tetrahedra, {} triangles drawn", s.mesh().num_simplices(), drawn)
               : fmt::format("{} triangles{}", drawn, reduced_now ? " (fewer while moving)" : "");
  ui::wrapped(fmt::format("{:.1f} ms/frame{} | {}", frame_ms, paused ? " (paused)" : "", counts));
  if (ui::button("help (H)")) help = !help;
  ImGui::SameLine();
  if (ui::button("reset (R)")) s.reset();
  ImGui::SameLine();
  if (ui::button("undo")) s.undo();
  ImGui::SameLine();
  if (ui::button("redo")) s.redo();

  bool changed = false;
  if (section("walk", sections_open, true)) {
    changed |= ui::checkbox("push (P)", &st.push);
    if (s.inapplicable(Choice::kFrameMode).empty()) {  // §3, §4: smooth is for surfaces
      std::vector<const char*> words;
      std::vector<walk::FrameMode> modes;
      for (const auto& [m, w] : walk::kModeNames)
        if (m != walk::FrameMode::kSmooth || K == 2) modes.push_back(m), words.push_back(w.data());
      int i = int(std::find(modes.begin(), modes.end(), st.frame_mode) - modes.begin());
      if (ui::combo("control (F)", &i, words.data(), int(words.size()))) {
        st.frame_mode = modes[size_t(i)];
        changed = true;
      }
    }
    static const char* const kOrientations[] = {"screen", "treadmill"};
    int orient = st.orientation == render::Orientation::kScreen ? 0 : 1;
    if (ui::combo("orientation (T)", &orient, kOrientations, 2))
      st.orientation = orient ? render::Orientation::kTreadmill : render::Orientation::kScreen;
    if (s.inapplicable(Choice::kStrategy).empty())
      changed |= ui::slider_int("N-D strategy (1-3)", &st.strategy, 1, 3);
    changed |= curve_choices(s);
    float speed = float(st.speed), anim = float(st.anim_seconds);
    if (ui::slider("speed (+ -)", &speed, 0.01f, 2.0f, "%.2f radii/s", true)) st.speed = speed;
    if (ui::slider("transition", &anim, 0.0f, 2.0f, "%.2f s")) st.anim_seconds = anim;
  }
  if (changed) s.apply_settings();

  if (section("show", sections_open)) {
    toggle(K == 1 ? "curve (G)" : K == 3 ? "volume (G)" : "surface (G)", &st.surface, false);
    toggle("trail (L)", &st.trail, true);
    bool second = false;
    if (N >= 4) toggle("depth (C)", &st.depth, second), second = !second;
    if (K >= 2) toggle("wireframe (X)", &st.wireframe, second), second = !second;
    toggle("tubes (B)", &st.tubes, second), second = !second;
    toggle("inset (I)", &st.inset, second), second = !second;
    if (K >= 2) {
      bool smooth_shade = st.shading == render::Shading::kSmooth;
      if (toggle("smooth (M)", &smooth_shade, second))
        st.shading = smooth_shade ? render::Shading::kSmooth : render::Shading::kFlat;
      second = !second;
    }
    toggle("x-ray", &st.xray, second);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the walker, trail and paths through the sheets");
    if (N >= 4) {
      bool ortho = st.projection == render::Projection4D::kOrthographic;
      if (ui::checkbox("4D orthographic", &ortho))
        st.projection =
            ortho ? render::Projection4D::kOrthographic : render::Projection4D::kPerspective;
    }
    if (K == 3) {  // seeing into the volume (render/cutaway.hpp)
      static const char* const kViews[] = {"whole", "cut-away", "slice"};
      int view = int(st.volume_view);
      if (ui::combo("volume (V)", &view, kViews, 3)) st.volume_view = VolumeView(view);
      if (st.volume_view == VolumeView::kCut) {
        static const char* const kShapes[] = {"ball", "geodesic ball", "slab"};
        int shape = int(st.cut_shape);
        if (ui::combo("cut shape", &shape, kShapes, 3)) st.cut_shape = render::CutShape(shape);
        float r = float(st.cut_radius);
        if (ui::slider("cut radius (, .)", &r, 0.02f, 2.0f, "%.2f radii", true)) st.cut_radius = r;
      }
    }
    float eye4 = float(st.eye4), dist = float(st.distance), op = float(st.opacity);
    if (ui::slider("distance ([ ])", &dist, 0.05f, 10.0f, "%.2f radii", true)) st.distance = dist;
    if (N >= 4 && ui::slider("4D eye", &eye4, 0.3f, 20.0f, "%.2f radii", true)) st.eye4 = eye4;
    if (ui::slider("opacity", &op, 0.05f, 1.0f, "%.2f")) st.opacity = op;
    if (N >= 4 && ui::button("reset 4D (0)")) s.reset4();
    if (N >= 5) {  // any hidden axis beyond w
      int h = s.hidden_axis();
      const std::string name = axis_name(h);
      if (ui::slider_int("N-D ball axis", &h, 3, N - 1, name.c_str())) s.set_hidden_axis(h);
    }
  }

  if (K == 2 && section("geodesic family (N)", sections_open)) {
    ui::checkbox("parallel (else fan)", &family_parallel);
    ui::slider_int("count", &family_count, 1, 64);
    if (family_parallel)
      ui::slider("spacing", &family_spacing, 0.005f, 1.0f, "%.3f radii", true);
    else
      ui::slider("spread", &family_spread, 1.0f, 360.0f, "%.0f deg");
    ui::slider("length", &family_length, 0.1f, 50.0f, "%.2f radii", true);
    if (ui::button("trace")) make_family();
    ImGui::SameLine();
    if (ui::button("clear")) s.clear_family();
  }

  if (section("haptics (section 5)", sections_open))
    haptics->panel(*session, [this](const std::string& m) { say(m); });

  if (section("devices", sections_open)) devices_section();

  if (section("save", sections_open)) {
    if (ui::button("screenshot (F2)")) screenshot("", true);
    ImGui::SameLine();
    if (ui::button("no UI (F3)")) screenshot("", false);
    if (ui::button(recording ? "stop recording (F5)" : "record (F5)")) toggle_recording();
    if (ui::button("copy view")) glfwSetClipboardString(win->handle(), s.state_string().c_str());
    ImGui::SameLine();
    if (ui::button("paste view")) paste();
  }

  if (section("open", sections_open)) {
    ImGui::SetNextItemWidth(ui::kWrapEms * em);
    ImGui::InputText("##spec", open_buf, sizeof open_buf);
    if (ui::button("open")) open(open_buf);
    ui::wrapped(
        "a file (.off .obj .ply .stl .vtk .msh ...) or a shape: torus, spun-trefoil, "
        "projective-plane, klein-bottle, s3, torus-knot, ...; or drop a file on the window");
  }
  panel_right = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x;
  panel_bottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  panel_width = ImGui::GetWindowSize().x;
  ImGui::End();
}

void Viewer::devices_section() {
  ui::wrapped(
      fmt::format("display: {}{}", win->description(), software ? "; software GL, no MSAA" : ""));
  ui::wrapped(spacemouse.status());
  ui::wrapped(gamepad_status());
  ui::wrapped("haptic device: " + haptics->device_status());
}

// §2: the curve's positioning choices, each only where it applies (Session::inapplicable).
bool Viewer::curve_choices(Session& s) {
  Settings& st = s.settings;
  bool changed = false;
  if (s.inapplicable(Choice::kCurveMode).empty()) {
    const char* words[walk::kCurveModeNames.size()];
    for (size_t i = 0; i < walk::kCurveModeNames.size(); ++i)
      words[i] = walk::kCurveModeNames[i].second.data();
    int m = int(st.curve_mode);
    if (ui::combo("curve mode (K)", &m, words, int(walk::kCurveModeNames.size()))) {
      set_curve_mode(walk::CurveMode(m));
      changed = true;
    }
    if (ImGui::IsItemHovered()) {
      static const char* const kMeaning[] = {"2D tangent", "3D tangent, 2D adjustment",
                                             "3D tangent, 3D adjustment",
                                             "2D screen (the osculating plane on the screen)"};
      ImGui::SetTooltip("%s (section 2)", kMeaning[std::clamp(m, 0, 3)]);
    }
  }
  if (s.inapplicable(Choice::kFrenet).empty()) {
    const bool implied = st.curve_mode == walk::CurveMode::kScreen2D;
    bool on = st.frenet || implied;
    ImGui::BeginDisabled(implied);  // screen-2d always shows the osculating plane
    if (ui::checkbox("Frenet (O)", &on)) st.frenet = on, changed = true;
    ImGui::EndDisabled();
  }
  if (s.inapplicable(Choice::kNdChoice).empty())
    changed |= ui::slider_int("N-D choice (1-3)", &st.nd_choice, 1, 3);
  return changed;
}

// 2d-tangent keeps its projection plane fixed, so choosing it turns the Frenet turn off.
void Viewer::set_curve_mode(walk::CurveMode m) {
  Settings& st = session->settings;
  st.curve_mode = m;
  if (m == walk::CurveMode::kTangent2D && st.frenet) {
    st.frenet = false;
    say("2D tangent: the projection plane is fixed, Frenet orientation off");
  }
}

void Viewer::make_family() {
  const double r = renderer->radius();
  try {  // a family over the crossing budget is said, not walked
    session->set_family(!family_parallel, family_count,
                        family_parallel ? family_spacing * r : family_spread, family_length * r);
  } catch (const Error& e) {
    say(e.what());
  }
}

void Viewer::paste() {
  const char* t = glfwGetClipboardString(win->handle());
  try {
    session->apply_state_string(t ? t : "");
    say("view state pasted");
  } catch (const Error& e) {
    say(e.what());
  }
}

}  // namespace sw::app
