// The settings panel (viewer_app.hpp): only the controls that apply to the mesh (K, N).
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/detail/names.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/rolling_ball.hpp>

#include <imgui.h>

namespace sw::app {

void Viewer::panels() {
  Session& s = *session;
  Settings& st = s.settings;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("spacewalk");
  ImGui::TextWrapped("%s", s.status().c_str());
  ImGui::Text("%.1f ms/frame%s", frame_ms, paused ? "  [paused]" : "");
  ImGui::Text("%zu triangles%s%s", renderer->drawn_triangles(reduced_now),
              reduced_now ? " (decimated while moving)" : "",
              software ? " | software GL: no MSAA" : "");
  ImGui::Separator();
  // Only the controls that apply to this mesh: K (curve, surface, 3-manifold) and N.
  const int K = s.mesh().simplex_dimension(), N = s.mesh().ambient_dimension();
  int orient = st.orientation == render::Orientation::kScreen ? 0 : 1;
  bool changed = false;
  changed |= ImGui::Checkbox("push (P)", &st.push);
  if (K <= 2) {  // control (§3, §4): smooth is for surfaces, vertex frames for K = 1, 2
    int mode = int(st.frame_mode);
    ImGui::TextUnformatted("control (F)");
    for (int m = 0; m < 3; ++m) {
      if (m == int(walk::FrameMode::kSmooth) && K != 2) continue;
      ImGui::SameLine();
      changed |= ImGui::RadioButton(name_of(kModeNames, walk::FrameMode(m)).data(), &mode, m);
    }
    st.frame_mode = walk::FrameMode(mode);
  }
  if (ImGui::RadioButton("screen", orient == 0)) orient = 0;
  ImGui::SameLine();
  if (ImGui::RadioButton("treadmill (T)", orient == 1)) orient = 1;
  st.orientation = orient ? render::Orientation::kTreadmill : render::Orientation::kScreen;
  if (s.inapplicable(Choice::kStrategy).empty())
    changed |= ImGui::SliderInt("N-D strategy", &st.strategy, 1, 3);
  changed |= curve_choices(s);
  ImGui::Checkbox(K == 1 ? "curve (G)" : "surface (G)", &st.surface);
  ImGui::SameLine();
  ImGui::Checkbox("trail (L)", &st.trail);
  if (N >= 4) {
    ImGui::SameLine();
    ImGui::Checkbox("depth (C)", &st.depth);
  }
  if (K >= 2) {
    ImGui::Checkbox("wireframe (X)", &st.wireframe);
    ImGui::SameLine();
  }
  ImGui::Checkbox("tubes (B)", &st.tubes);
  ImGui::SameLine();
  ImGui::Checkbox("inset (I)", &st.inset);
  if (K >= 2) {
    bool smooth_shade = st.shading == render::Shading::kSmooth;
    ImGui::Checkbox("smooth shading (M)", &smooth_shade);
    st.shading = smooth_shade ? render::Shading::kSmooth : render::Shading::kFlat;
  }
  if (N >= 4) {
    if (K >= 2) ImGui::SameLine();
    bool ortho = st.projection == render::Projection4D::kOrthographic;
    ImGui::Checkbox("4D orthographic", &ortho);
    st.projection =
        ortho ? render::Projection4D::kOrthographic : render::Projection4D::kPerspective;
  }
  ImGui::Checkbox("x-ray: the walker through the sheets", &st.xray);
  float speed = float(st.speed), anim = float(st.anim_seconds), eye4 = float(st.eye4),
        dist = float(st.distance), op = float(st.opacity);
  if (ImGui::SliderFloat("speed", &speed, 0.01f, 2.0f, "%.2f radii/s",
                         ImGuiSliderFlags_Logarithmic))
    st.speed = speed;
  if (ImGui::SliderFloat("transition", &anim, 0.0f, 2.0f, "%.2f s")) st.anim_seconds = anim;
  if (N >= 4 && ImGui::SliderFloat("4D eye", &eye4, 0.3f, 20.0f, "%.2f radii",
                                   ImGuiSliderFlags_Logarithmic))
    st.eye4 = eye4;
  if (ImGui::SliderFloat("distance", &dist, 0.05f, 10.0f, "%.2f radii",
                         ImGuiSliderFlags_Logarithmic))
    st.distance = dist;
  if (ImGui::SliderFloat("opacity", &op, 0.05f, 1.0f)) st.opacity = op;
  if (changed) s.apply_settings();
  if (ImGui::Button("undo")) s.undo();
  ImGui::SameLine();
  if (ImGui::Button("redo")) s.redo();
  ImGui::SameLine();
  if (ImGui::Button("reset (R)")) s.reset();
  if (N >= 4) {
    ImGui::SameLine();
    if (ImGui::Button("reset 4D (0)")) s.reset4();
  }
  if (const int n = s.mesh().ambient_dimension(); n >= 5) {  // any hidden axis beyond w
    int h = s.hidden_axis();
    const std::string name = walk::axis_name(h);
    if (ImGui::SliderInt("N-D ball axis", &h, 3, n - 1, name.c_str())) s.set_hidden_axis(h);
  }
  if (ImGui::Button("screenshot")) screenshot("", true);
  ImGui::SameLine();
  if (ImGui::Button("no UI")) screenshot("", false);
  ImGui::SameLine();
  if (ImGui::Button(recording ? "stop rec" : "record")) toggle_recording();
  if (ImGui::Button("copy view")) glfwSetClipboardString(win->handle(), s.state_string().c_str());
  ImGui::SameLine();
  if (ImGui::Button("paste view")) paste();
  ImGui::SameLine();
  if (ImGui::Button("help (H)")) help = !help;
  if (K == 2 && ImGui::CollapsingHeader("geodesic family")) {
    ImGui::Checkbox("parallel (else fan)", &family_parallel);
    ImGui::SliderInt("count", &family_count, 1, 64);
    if (family_parallel)
      ImGui::SliderFloat("spacing", &family_spacing, 0.005f, 1.0f, "%.3f",
                         ImGuiSliderFlags_Logarithmic);
    else
      ImGui::SliderFloat("spread", &family_spread, 1.0f, 360.0f, "%.0f deg");
    ImGui::SliderFloat("length", &family_length, 0.1f, 50.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    if (ImGui::Button("trace")) make_family();
    ImGui::SameLine();
    if (ImGui::Button("clear")) s.clear_family();
  }
  if (ImGui::CollapsingHeader("open")) {
    ImGui::InputText("file or shape", open_buf, sizeof open_buf);
    if (ImGui::Button("open")) open(open_buf);
    ImGui::TextWrapped(
        "e.g. torus, spun-trefoil, projective-plane, klein-bottle, a .off/.obj/.ply file, "
        "or drop a file on the window");
  }
  if (glfwGetTime() < message_until) ImGui::TextWrapped("%s", message.c_str());
  panel_right = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x;
  panel_bottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  ImGui::End();
}

// §2: the curve's positioning choices, each only where it applies (Session::inapplicable).
bool Viewer::curve_choices(Session& s) {
  Settings& st = s.settings;
  bool changed = false;
  if (s.inapplicable(Choice::kCurveMode).empty()) {
    static const char* labels[] = {"2D tangent", "3D tangent, 2D adjustment",
                                   "3D tangent, 3D adjustment", "2D screen (osculating plane)"};
    int m = int(st.curve_mode);
    if (ImGui::Combo("curve mode (K)", &m, labels, IM_ARRAYSIZE(labels))) {
      set_curve_mode(walk::CurveMode(m));
      changed = true;
    }
  }
  if (s.inapplicable(Choice::kFrenet).empty()) {
    const bool implied = st.curve_mode == walk::CurveMode::kScreen2D;
    bool on = st.frenet || implied;
    ImGui::BeginDisabled(implied);  // screen-2d always shows the osculating plane
    if (ImGui::Checkbox("Frenet orientation (O)", &on)) st.frenet = on, changed = true;
    ImGui::EndDisabled();
  }
  if (s.inapplicable(Choice::kNdChoice).empty())
    changed |= ImGui::SliderInt("N-D choice", &st.nd_choice, 1, 3);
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
  session->set_family(!family_parallel, family_count,
                      family_parallel ? family_spacing * r : family_spread, family_length * r);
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
