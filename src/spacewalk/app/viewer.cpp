// The interactive viewer (see viewer.hpp). Input → Session calls; Session → Renderer.
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/detail/haptics_panel.hpp>
#include <spacewalk/app/detail/spacemouse_input.hpp>
#include <spacewalk/app/detail/window.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/app/viewer.hpp>
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/rolling_ball.hpp>
#include <spacewalk/walk/words.hpp>

// epoxy must come before any GL header (GLFW pulls in GL/gl.h).
#include <epoxy/gl.h>

// libepoxy must come before any GL header (GLFW includes GL/gl.h).
#include <epoxy/gl.h>

// epoxy first: it must precede every other GL header (GLFW includes GL/gl.h).
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace sw::app {
namespace {

namespace fs = std::filesystem;

/// Radius in pixels of the N-D rolling ball (a small drag of r pixels turns by r / radius).
constexpr double kBall4Pixels = 250.0;
/// A press and release closer than this (pixels) is a click (pick), not a drag.
constexpr double kClickSlop = 3.0;
/// Gamepad stick dead zone.
constexpr float kDeadZone = 0.15f;
/// Frame budget: after the last input, keep the decimated mesh this long (seconds) before the
/// full one is drawn again (renderer.hpp, DrawOptions::reduced), so a walk does not flicker
/// between the two levels of detail at every key repeat.
constexpr double kIdleSeconds = 0.35;
/// Frames slower than this (ms) while interacting switch to the decimated mesh on any GL.
constexpr double kFrameBudgetMs = 40.0;
/// While the inset's content changes, redraw it at most this often (seconds); it is cached
/// in an offscreen target and copied into each frame otherwise (single-sample windows only).
constexpr double kInsetPeriod = 0.25;
/// When even the decimated frame is over kFrameBudgetMs (fill-bound: e.g. the translucent
/// tetrahedra right in front of the camera when walking a 3-manifold), the walking view is
/// drawn at this fraction of the window's resolution while moving and scaled up.
constexpr int kReducedScale = 2;

struct Viewer {
  ViewerOptions opts;
  std::unique_ptr<Window> win;
  std::unique_ptr<Session> session;
  std::unique_ptr<render::Renderer> renderer;
  unsigned long mesh_v = 0, trail_v = 0, family_v = 0;
  bool help = false, paused = false, recording = false, quit = false;
  bool in_script = false;  ///< --exit-after counts the frames after the script
  long frames = 0;
  std::string message;
  double message_until = 0;
  // mouse
  bool dragging = false, drag_in_inset = false, drag_moved = false;
  int failed_shots = 0;
  double press_x = 0, press_y = 0, last_x = 0, last_y = 0;
  // screenshots requested for the end of this frame
  struct Shot {
    fs::path path;
    bool with_ui;
    bool force;
  };
  std::vector<Shot> shots;
  char open_buf[512] = "";
  int family_count = 9;
  float family_spread = 60.0f, family_length = 3.0f, family_spacing = 0.1f;
  bool family_parallel = false;
  double last_time = 0, frame_ms = 0;
  // frame budget / level of detail
  bool software = false;        ///< Mesa llvmpipe & co: no MSAA, decimate while interacting
  double strip_half_width = 0;  ///< scanline strip scale (mesh units), set on first use
  float panel_right = 0, panel_bottom = 0;  ///< the main panel's extent this frame (0: hidden)
  bool cache_inset = false;                 ///< window is single-sampled: the inset can be blitted
  double last_input = -1e9;                 ///< time of the last walking / dragging input
  std::unique_ptr<render::Framebuffer> inset_fb;
  std::unique_ptr<render::Framebuffer> low_fb;  ///< reduced-resolution walking view
  bool low_res = false;
  std::vector<double> inset_key;
  double inset_drawn_at = -1e9;
  long inset_redraws = 0, total_frames = 0, reduced_frames = 0, low_res_frames = 0;
  bool reduced_now = false, inset_was_reduced_ = false;
  // gamepad: a real one (GLFW's mapping database) or the script's `gamepad` command
  bool scripted_pad = false;
  GLFWgamepadstate pad_state{};
  bool pad_a_was = false;  ///< A button edge detection (reset when the pad is lost)
  // §5 haptics and the 3D mouse (haptics_panel.hpp, spacemouse_input.hpp)
  std::unique_ptr<HapticsPanel> haptics;
  SpaceMouseInput spacemouse;
  render::SceneState walking_scene() const {
    render::SceneState sc = session->walking_scene();
    haptics->adjust(sc);
    return sc;
  }
  void haptics_frame(double dt) {
    auto tell = [this](const std::string& m) { say(m); };
    spacemouse.open(tell);
    const auto sm = spacemouse.poll(*session);
    if (haptics->active() && opts.haptic_device == "spacemouse")
      haptics->set_spacemouse(sm.translation);
    else if (!paused)
      apply_spacemouse(*session, sm, dt, renderer->radius());
    haptics->frame(*session, win->handle(), units_per_pixel(), tell);
  }

  void touched() { last_input = glfwGetTime(); }
  /// Draw the decimated mesh this frame? Never for screenshots (they are the full mesh).
  bool want_reduced() const {
    if (!shots.empty()) return false;
    const bool active = glfwGetTime() - last_input < kIdleSeconds || session->animating();
    return active && (software || frame_ms > kFrameBudgetMs);
  }
  /// Everything the global inset depends on; it is redrawn only when this changes.
  std::vector<double> inset_inputs(int iw, int ih) const {
    const Session& s = *session;
    std::vector<double> k{double(iw), double(ih), double(s.mesh_version()),
                          double(s.trail_version()), double(s.family_version())};
    const auto sc = s.global_scene();
    k.push_back(double(sc.face));
    k.insert(k.end(), sc.marker_point.data(), sc.marker_point.data() + sc.marker_point.size());
    k.insert(k.end(), sc.frame.rotation.data(),
             sc.frame.rotation.data() + sc.frame.rotation.size());
    const auto v = s.global_view();
    k.insert(k.end(), v.turn.data(), v.turn.data() + 9);
    const Settings& t = s.settings;
    k.insert(k.end(), {double(t.surface), double(t.trail), double(t.depth), double(t.wireframe),
                       double(t.tubes), double(t.shading), double(t.projection), t.eye4, t.opacity,
                       double(t.marker)});
    return k;
  }

  void say(const std::string& m) {
    message = m;
    message_until = glfwGetTime() + 4.0;
    std::fprintf(stderr, "spacewalk view: %s\n", m.c_str());
  }

  // Layout: walking view = whole framebuffer; inset = bottom-right quarter.
  void viewports(int fw, int fh, render::Viewport& main, render::Viewport& inset) const {
    main = {0, 0, fw, fh};
    const int iw = std::max(120, fw * 3 / 10), ih = std::max(90, fh * 3 / 10);
    inset = {fw - iw - 10, 10, iw, ih};
  }
  bool in_inset(double x, double y) const {
    if (!session->settings.inset) return false;
    int fw, fh, ww, wh;
    win->framebuffer_size(fw, fh);
    glfwGetWindowSize(win->handle(), &ww, &wh);
    const double sx = double(fw) / std::max(ww, 1), sy = double(fh) / std::max(wh, 1);
    render::Viewport m, in;
    viewports(fw, fh, m, in);
    const double px = x * sx, py = fh - y * sy;  // GL coordinates
    return px >= in.x && px < in.x + in.width && py >= in.y && py < in.y + in.height;
  }
  /// Mesh units per pixel at the interest point in the walking view.
  double units_per_pixel() const {
    int fw, fh;
    win->framebuffer_size(fw, fh);
    auto v = session->walking_view();
    return 2.0 * v.distance * renderer->radius() * std::tan(v.fov_deg * M_PI / 360.0) /
           std::max(fh, 1);
  }

  void sync_uploads() {
    if (mesh_v != session->mesh_version()) {
      renderer->set_mesh(session->mesh());
      mesh_v = session->mesh_version();
      trail_v = family_v = ~0ul;
    }
    if (trail_v != session->trail_version()) {
      renderer->set_trail(session->trail());
      trail_v = session->trail_version();
    }
    if (family_v != session->family_version()) {
      renderer->set_paths(session->family_paths());
      family_v = session->family_version();
    }
  }

  void screenshot(const std::string& file, bool with_ui) {
    fs::path p =
        file.empty() ? render::next_numbered_path(opts.shot_dir, "spacewalk") : fs::path(file);
    shots.push_back({p, with_ui, !file.empty() && opts.force});
  }

  void capture(bool with_ui) {
    for (auto it = shots.begin(); it != shots.end();) {
      if (it->with_ui != with_ui) {
        ++it;
        continue;
      }
      int fw, fh;
      win->framebuffer_size(fw, fh);
      render::Image img(fw, fh);
      std::vector<std::uint8_t> tmp(img.rgba.size());
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glReadBuffer(GL_BACK);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, tmp.data());
      for (int y = 0; y < fh; ++y)
        std::memcpy(&img.rgba[size_t(y) * fw * 4], &tmp[size_t(fh - 1 - y) * fw * 4],
                    size_t(fw) * 4);
      for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
      try {
        render::write_image(it->path, img, it->force);
        if (!recording) say("wrote " + it->path.string());
      } catch (const Error& e) {
        say(e.what());
        ++failed_shots;  // the exit status says so (a requested image is missing)
      }
      it = shots.erase(it);
    }
  }

  void draw_scene(int fw, int fh) {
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
      renderer->draw(walking_scene(), session->walking_view(), d, {0, 0, lw, lh});
      low_fb->blit_to(0, 0, 0, fw, fh);
      glViewport(0, 0, fw, fh);
    } else {
      renderer->draw(walking_scene(), session->walking_view(), d, main);
    }
    if (session->settings.inset && fw > 300 && fh > 200) {
      auto gd = session->global_draw();
      gd.reduced = reduced_now;
      if (!cache_inset) {
        renderer->draw(session->global_scene(), session->global_view(), gd, inset);
        ++inset_redraws;
      } else {
        // Redraw the cached inset only when what it shows changed, and while that keeps
        // changing (walking) at most every kInsetPeriod; full detail once input stops.
        const double now = glfwGetTime();
        auto key = inset_inputs(inset.width, inset.height);
        const bool changed = key != inset_key, stale = !inset_fb ||
                                                       inset_fb->width() != inset.width ||
                                                       inset_fb->height() != inset.height;
        const bool idle_upgrade = inset_was_reduced_ && !reduced_now;
        if (stale || idle_upgrade ||
            (changed && (now - inset_drawn_at >= kInsetPeriod || !reduced_now))) {
          if (stale) inset_fb = std::make_unique<render::Framebuffer>(inset.width, inset.height, 0);
          inset_fb->bind();
          renderer->draw(session->global_scene(), session->global_view(), gd,
                         {0, 0, inset.width, inset.height});
          inset_key = std::move(key);
          inset_drawn_at = now;
          inset_was_reduced_ = reduced_now;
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
  // from the line (the "tube" y² + z² = r² of §5 through which the curve is pulled).
  void scanline_strip() {
    const SimplicialComplex& m = session->mesh();
    if (m.simplex_dimension() != 1 || m.num_simplices() == 0) return;
    if (strip_half_width <= 0) strip_half_width = bounding_sphere(m).radius;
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

  void panels() {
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
        changed |=
            ImGui::RadioButton(name_of(walk::kModeNames, walk::FrameMode(m)).data(), &mode, m);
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
      const std::string name = axis_name(h);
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
    if (help) {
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
  }

  // §2: the curve's positioning choices, each only where it applies (Session::inapplicable).
  bool curve_choices(Session& s) {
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
  void set_curve_mode(walk::CurveMode m) {
    Settings& st = session->settings;
    st.curve_mode = m;
    if (m == walk::CurveMode::kTangent2D && st.frenet) {
      st.frenet = false;
      say("2D tangent: the projection plane is fixed, Frenet orientation off");
    }
  }

  void make_family() {
    const double r = renderer->radius();
    try {  // a family over the crossing budget is said, not walked
      session->set_family(!family_parallel, family_count,
                          family_parallel ? family_spacing * r : family_spread, family_length * r);
    } catch (const Error& e) {
      say(e.what());
    }
  }
  void open(const std::string& spec) {
    try {
      session->open(spec);
      strip_half_width = 0;
      say("opened " + spec);
    } catch (const Error& e) {
      say(e.what());
    }
  }
  void paste() {
    const char* t = glfwGetClipboardString(win->handle());
    try {
      session->apply_state_string(t ? t : "");
      say("view state pasted");
    } catch (const Error& e) {
      say(e.what());
    }
  }
  void toggle_recording() {
    recording = !recording;
    say(recording ? "recording frames to " + opts.shot_dir : "recording stopped");
  }

  void on_key(int key, int mods) {
    Session& s = *session;
    Settings& st = s.settings;
    const bool ctrl = mods & GLFW_MOD_CONTROL;
    auto flip = [](bool& b) { b = !b; };
    if (ctrl) {
      if (key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT))
        s.redo();
      else if (key == GLFW_KEY_Z)
        s.undo();
      else if (key == GLFW_KEY_Y)
        s.redo();
      else if (key == GLFW_KEY_C)
        glfwSetClipboardString(win->handle(), s.state_string().c_str()), say("view state copied");
      else if (key == GLFW_KEY_V)
        paste();
      return;
    }
    switch (key) {
      case GLFW_KEY_ESCAPE:
        quit = true;
        break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1:
        help = !help;
        break;
      case GLFW_KEY_SLASH:
        if (mods & GLFW_MOD_SHIFT) help = !help;
        break;
      case GLFW_KEY_R:
        s.reset();
        break;
      case GLFW_KEY_SPACE:
        paused = !paused;
        say(paused ? "paused" : "running");
        break;
      case GLFW_KEY_P:
        flip(st.push);
        break;
      case GLFW_KEY_T:
        st.orientation = st.orientation == render::Orientation::kScreen
                             ? render::Orientation::kTreadmill
                             : render::Orientation::kScreen;
        break;
      case GLFW_KEY_F:
        if (const std::string why = s.inapplicable(Choice::kFrameMode); !why.empty()) {
          say("control mode: " + why);
          break;
        }
        // Cycle facet → smooth → frames (curves skip smooth).
        st.frame_mode = walk::FrameMode((int(st.frame_mode) + 1) % 3);
        if (st.frame_mode == walk::FrameMode::kSmooth && s.mesh().simplex_dimension() != 2)
          st.frame_mode = walk::FrameMode::kFrames;
        s.apply_settings();
        break;
      case GLFW_KEY_1:
      case GLFW_KEY_2:
      case GLFW_KEY_3:
        if (s.inapplicable(Choice::kNdChoice).empty()) {  // curves (§2)
          st.nd_choice = key - GLFW_KEY_0;
          say(fmt::format("N-D choice {}", st.nd_choice));
        } else if (const std::string why = s.inapplicable(Choice::kStrategy); why.empty()) {
          st.strategy = key - GLFW_KEY_0;
          say(fmt::format("N-D strategy {}", st.strategy));
        } else {
          say("N-D strategy: " + why);
        }
        s.apply_settings();
        break;
      case GLFW_KEY_K:  // cycle the curve modes of §2
        if (const std::string why = s.inapplicable(Choice::kCurveMode); why.empty()) {
          set_curve_mode(walk::CurveMode((int(st.curve_mode) + 1) % 4));
          s.apply_settings();
          say("curve mode " + std::string(name_of(walk::kCurveModeNames, st.curve_mode)));
        } else {
          say("curve mode: " + why);
        }
        break;
      case GLFW_KEY_O:
        if (const std::string why = s.inapplicable(Choice::kFrenet); !why.empty()) {
          say("Frenet orientation: " + why);
        } else if (st.curve_mode == walk::CurveMode::kScreen2D) {
          say("Frenet orientation: screen-2d always shows the osculating plane");
        } else {
          flip(st.frenet);
          s.apply_settings();
          say(st.frenet ? "Frenet orientation on" : "Frenet orientation off");
        }
        break;
      case GLFW_KEY_0:
        s.reset4();
        break;
      case GLFW_KEY_G:
        flip(st.surface);
        break;
      case GLFW_KEY_L:
        flip(st.trail);
        break;
      case GLFW_KEY_C:
        flip(st.depth);
        break;
      case GLFW_KEY_X:
        flip(st.wireframe);
        break;
      case GLFW_KEY_B:
        flip(st.tubes);
        break;
      case GLFW_KEY_I:
        flip(st.inset);
        break;
      case GLFW_KEY_M:
        st.shading = st.shading == render::Shading::kFlat ? render::Shading::kSmooth
                                                          : render::Shading::kFlat;
        break;
      case GLFW_KEY_N:
        if (s.family_paths().empty())
          make_family();
        else
          s.clear_family();
        break;
      case GLFW_KEY_TAB:
        flip(st.ui);
        break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD:
        st.speed = std::min(st.speed * 1.25, 100.0);
        break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT:
        st.speed = std::max(st.speed / 1.25, 1e-4);
        break;
      case GLFW_KEY_LEFT_BRACKET:
        st.distance = std::max(st.distance / 1.15, 0.02);
        break;
      case GLFW_KEY_RIGHT_BRACKET:
        st.distance = std::min(st.distance * 1.15, 50.0);
        break;
      case GLFW_KEY_F2:
        screenshot("", true);
        break;
      case GLFW_KEY_F3:
        screenshot("", false);
        break;
      case GLFW_KEY_F5:
        toggle_recording();
        break;
      default:
        break;
    }
  }

  void on_button(int button, int action, int mods) {
    double x, y;
    glfwGetCursorPos(win->handle(), &x, &y);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    if (action == GLFW_PRESS) {
      dragging = true;
      drag_moved = false;
      drag_in_inset = in_inset(x, y);
      press_x = last_x = x, press_y = last_y = y;
    } else if (action == GLFW_RELEASE && dragging) {
      dragging = false;
      if (!drag_moved) pick(x, y);
    }
  }

  void pick(double x, double y) {
    int fw, fh, ww, wh;
    win->framebuffer_size(fw, fh);
    glfwGetWindowSize(win->handle(), &ww, &wh);
    const double sx = double(fw) / std::max(ww, 1), sy = double(fh) / std::max(wh, 1);
    render::Viewport main, inset;
    viewports(fw, fh, main, inset);
    const bool ins = in_inset(x, y);
    const render::Viewport& vp = ins ? inset : main;
    const double px = x * sx - vp.x, py = y * sy - (fh - vp.y - vp.height);  // top-left of vp
    Index face;
    Vec bary;
    if (renderer->pick(ins ? session->global_scene() : session->walking_scene(),
                       ins ? session->global_view() : session->walking_view(), vp, px, py, face,
                       bary)) {
      try {
        session->place(face, bary);
        say(fmt::format("start: face {} barycentric ({:.3f}, {:.3f}, {:.3f})", face, bary[0],
                        bary[1], bary[2]));
      } catch (const Error& e) {
        say(e.what());
      }
    }
  }

  void on_move(double x, double y) {
    if (!dragging) return;
    const double dx = x - last_x, dy = y - last_y;
    last_x = x, last_y = y;
    if (std::hypot(x - press_x, y - press_y) > kClickSlop) drag_moved = true;
    if (!drag_moved || paused) return;
    touched();
    const bool shift = glfwGetKey(win->handle(), GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(win->handle(), GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    const bool ctrl = glfwGetKey(win->handle(), GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(win->handle(), GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    if (shift) {  // N-D rolling ball (§5): the drag direction and the hidden axis
      session->roll4(ctrl ? Vec(Vec3(0, 0, dx - dy)) : Vec(Vec2(dx, -dy)), kBall4Pixels);
    } else if (drag_in_inset) {
      session->turn_global(dx, -dy, 150.0);
    } else {
      const double u = units_per_pixel();
      session->step(Vec2(dx * u, -dy * u));
    }
  }

  /// The script commands that act on the window and input devices (script.hpp); false for
  /// the others (the session runs those).
  bool window_command(const ScriptCommand& c, const std::string& file) {
    GLFWwindow* w = win->handle();
    if (c.name == "window") {
      const int ww = int(arg_number(c, 0, file)), wh = int(arg_number(c, 1, file));
      glfwSetWindowSize(w, ww, wh);
      // The X server answers asynchronously: let frames pass until the framebuffer follows
      // (or give up after a second: a window manager may refuse the size).
      for (int i = 0; i < 60; ++i) {
        frame();
        int fw, fh;
        win->framebuffer_size(fw, fh);
        if (fw == ww && fh == wh) break;
      }
      int fw, fh;
      win->framebuffer_size(fw, fh);
      say(fmt::format("window {}×{} (framebuffer {}×{})", ww, wh, fw, fh));
      return true;
    }
    if (c.name == "iconify" || c.name == "restore") {
      c.name == "iconify" ? glfwIconifyWindow(w) : glfwRestoreWindow(w);
      frame();
      return true;
    }
    if (c.name == "gamepad") {
      scripted_pad = c.args[0] != "none";
      pad_state = {};
      if (scripted_pad) {
        static constexpr int kAxes[6] = {
            GLFW_GAMEPAD_AXIS_LEFT_X,       GLFW_GAMEPAD_AXIS_LEFT_Y,
            GLFW_GAMEPAD_AXIS_RIGHT_X,      GLFW_GAMEPAD_AXIS_RIGHT_Y,
            GLFW_GAMEPAD_AXIS_LEFT_TRIGGER, GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER};
        pad_state.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER] =
            pad_state.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] = -1;
        for (size_t i = 0; i < std::min<size_t>(c.args.size(), 6); ++i)
          pad_state.axes[kAxes[i]] = float(arg_number(c, i, file));
        if (c.args.size() == 7 && arg_number(c, 6, file) >= 0.5)
          pad_state.buttons[GLFW_GAMEPAD_BUTTON_A] = GLFW_PRESS;
      }
      return true;
    }
    return false;
  }

  void poll_controls(double dt) {
    if (paused) return;
    ImGuiIO& io = ImGui::GetIO();
    GLFWwindow* w = win->handle();
    Vec d = Vec::Zero(3);
    if (!io.WantCaptureKeyboard) {
      auto down = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS; };
      const bool ctrl = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL);
      if (!ctrl) {
        if (down(GLFW_KEY_UP) || down(GLFW_KEY_W)) d[1] += 1;
        if (down(GLFW_KEY_DOWN) || down(GLFW_KEY_S)) d[1] -= 1;
        if (down(GLFW_KEY_RIGHT) || down(GLFW_KEY_D)) d[0] += 1;
        if (down(GLFW_KEY_LEFT) || down(GLFW_KEY_A)) d[0] -= 1;
        if (down(GLFW_KEY_E) || down(GLFW_KEY_PAGE_UP)) d[2] += 1;
        if (down(GLFW_KEY_Q) || down(GLFW_KEY_PAGE_DOWN)) d[2] -= 1;
      }
    }
    // Gamepad: the first pad GLFW maps, or the script's; a lost pad simply stops contributing.
    bool have_pad = scripted_pad;
    GLFWgamepadstate g = pad_state;
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST && !have_pad; ++j)
      have_pad = glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &g);
    if (have_pad) {
      auto ax = [&](int a) {
        float v = g.axes[a];
        return std::abs(v) < kDeadZone ? 0.0f : v;
      };
      d[0] += ax(GLFW_GAMEPAD_AXIS_LEFT_X);
      d[1] -= ax(GLFW_GAMEPAD_AXIS_LEFT_Y);
      d[2] -= ax(GLFW_GAMEPAD_AXIS_RIGHT_Y);
      // Triggers rest at -1 and go to +1: right trigger = +z (into the screen), left = -z.
      auto trig = [&](int a) {
        float v = 0.5f * (g.axes[a] + 1.0f);
        return v < kDeadZone ? 0.0f : v;
      };
      d[2] += trig(GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER) - trig(GLFW_GAMEPAD_AXIS_LEFT_TRIGGER);
      const float turn = ax(GLFW_GAMEPAD_AXIS_RIGHT_X);
      if (turn != 0) session->heading(-turn * 90.0 * dt), touched();
      const bool a_now = g.buttons[GLFW_GAMEPAD_BUTTON_A] == GLFW_PRESS;
      if (a_now && !pad_a_was) session->settings.push = !session->settings.push;
      pad_a_was = a_now;
    } else {
      pad_a_was = false;  // a pad that comes back with A held does not toggle push
    }
    if (d.head(2).norm() > 0 || d[2] != 0) {
      touched();
      const double len = session->settings.speed * renderer->radius() * dt;
      Vec step = session->mesh().simplex_dimension() == 3 ? Vec(d * len) : Vec(d.head(2) * len);
      try {  // a step over the crossing budget (an absurd speed) is said, not walked
        session->step(step);
      } catch (const Error& e) {
        say(e.what());
      }
    }
  }

  void frame() {
    glfwPollEvents();
    if (win->should_close()) quit = true;
    const double now = glfwGetTime();
    const double dt = std::clamp(now - last_time, 0.0, 0.1);
    frame_ms = 0.9 * frame_ms + 0.1 * (now - last_time) * 1000.0;
    last_time = now;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    poll_controls(dt);
    if (!paused) session->update(dt);
    haptics_frame(dt);
    int fw, fh;
    win->framebuffer_size(fw, fh);
    // Minimised windows have a 0×0 framebuffer (or report GLFW_ICONIFIED): nothing is drawn,
    // input and animations go on.
    if (glfwGetWindowAttrib(win->handle(), GLFW_ICONIFIED)) fw = fh = 0;
    if (fw > 0 && fh > 0) {
      draw_scene(fw, fh);
      capture(false);
      if (session->settings.ui) panels();
      scanline_strip();
      if (session->settings.ui) haptics->panel(*session, [this](const std::string& m) { say(m); });
      haptics->overlay(walking_scene(), session->walking_view(), renderer->radius());
    }
    ImGui::Render();
    if (fw > 0 && fh > 0) {
      glViewport(0, 0, fw, fh);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (recording) screenshot(render::next_numbered_path(opts.shot_dir, "record").string(), true);
      capture(true);
    }
    win->swap();
    ++frames;
    ++total_frames;
    reduced_frames +=
        reduced_now && renderer->drawn_triangles(true) < renderer->drawn_triangles(false);
    low_res_frames += low_res;
    if (opts.exit_after >= 0 && frames >= opts.exit_after && !in_script) quit = true;
  }
};

Viewer* g_viewer = nullptr;

void key_cb(GLFWwindow*, int key, int, int action, int mods) {
  if (!g_viewer || action != GLFW_PRESS) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  g_viewer->on_key(key, mods);
}
void button_cb(GLFWwindow*, int b, int action, int mods) {
  if (!g_viewer) return;
  if (action == GLFW_PRESS && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  g_viewer->on_button(b, action, mods);
}
void move_cb(GLFWwindow*, double x, double y) {
  if (g_viewer) g_viewer->on_move(x, y);
}
void scroll_cb(GLFWwindow*, double, double dy) {
  if (!g_viewer || (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse)) return;
  if (g_viewer->haptics->scroll(dy)) return;  // haptics on: the wheel sets the probe depth
  auto& d = g_viewer->session->settings.distance;
  d = std::clamp(d * std::pow(1.1, -dy), 0.02, 50.0);
}
void drop_cb(GLFWwindow*, int count, const char** paths) {
  if (g_viewer && count > 0) g_viewer->open(paths[0]);
}

}  // namespace

int run_viewer(const ViewerOptions& opts) {
  std::string why;
  if (!display_available(why)) {
    std::fprintf(stderr,
                 "spacewalk view: %s.\n"
                 "  The viewer needs a display. Without one, make images headless (EGL):\n"
                 "    spacewalk render %s -o walk.png\n"
                 "    spacewalk figure all -o figures/\n"
                 "    spacewalk walk %s --script walk.txt -o frames/\n"
                 "  or run the viewer under a virtual display: xvfb-run -a spacewalk view\n",
                 why.c_str(), opts.mesh.c_str(), opts.mesh.c_str());
    return kNoDisplayExit;
  }
  Viewer v;
  v.opts = opts;
  std::vector<ScriptCommand> script;
  if (!opts.script.empty()) script = read_script(opts.script);  // fail before opening a window
  v.session = std::make_unique<Session>(opts.mesh, opts.open);
  if (opts.no_depth_color) v.session->settings.depth = false;
  v.haptics =
      std::make_unique<HapticsPanel>(HapticsViewOptions{.mode = opts.haptic,
                                                        .constraint = opts.haptic_constraint,
                                                        .probe = opts.haptic_probe,
                                                        .device = opts.haptic_device,
                                                        .log = opts.haptic_log,
                                                        .force_log = opts.force});
  v.win =
      std::make_unique<Window>(opts.width, opts.height, "spacewalk: " + opts.mesh, !opts.hidden);
  // Software GL (Mesa llvmpipe) pays for every MSAA sample on the CPU: reopen without it.
  v.software = render::software_gl();
  const char* msaa_env = std::getenv("SPACEWALK_MSAA");  // force: 0 = off, N = samples
  const int samples = msaa_env ? std::clamp(std::atoi(msaa_env), 0, 16) : v.software ? 0 : 4;
  if (samples != 4) {
    v.win.reset();
    v.win = std::make_unique<Window>(opts.width, opts.height, "spacewalk: " + opts.mesh,
                                     !opts.hidden, samples);
  }
  GLint win_samples = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glGetIntegerv(GL_SAMPLES, &win_samples);
  v.cache_inset = win_samples == 0;
  v.renderer = std::make_unique<render::Renderer>();
  if (const char* b = std::getenv("SPACEWALK_TRIANGLE_BUDGET"))  // 0 = never decimate
    v.renderer->set_triangle_budget(size_t(std::max(0L, std::atol(b))));
  g_viewer = &v;
  struct Reset {
    ~Reset() { g_viewer = nullptr; }
  } reset_global;
  GLFWwindow* w = v.win->handle();
  // Our callbacks first: ImGui's GLFW backend chains to them.
  glfwSetKeyCallback(w, key_cb);
  glfwSetMouseButtonCallback(w, button_cb);
  glfwSetCursorPosCallback(w, move_cb);
  glfwSetScrollCallback(w, scroll_cb);
  glfwSetDropCallback(w, drop_cb);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  struct ImGuiDown {
    ~ImGuiDown() {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
  } imgui_down;
  std::fprintf(stderr, "spacewalk view: %s; %s\n", v.win->description().c_str(),
               v.session->status().c_str());
  v.last_time = glfwGetTime();
  const double t_start = v.last_time;
  struct Stats {  // one line at exit, for timed runs (e.g. under xvfb-run)
    Viewer& v;
    double t0;
    ~Stats() {
      const double s = glfwGetTime() - t0;
      std::fprintf(stderr,
                   "spacewalk view: %ld frames in %.2f s (%.1f ms/frame), %ld decimated, %ld half "
                   "resolution, inset drawn %ld times\n",
                   v.total_frames, s, v.total_frames ? 1000.0 * s / double(v.total_frames) : 0.0,
                   v.reduced_frames, v.low_res_frames, v.inset_redraws);
      std::fprintf(stderr, "spacewalk view: end: %s\n", v.session->status().c_str());
    }
  } stats{v, t_start};
  if (!opts.haptic.empty()) v.haptics->start(*v.session, [&](const std::string& m) { v.say(m); });
  v.in_script = true;
  for (auto& c : script) {
    if (v.quit) break;
    while (v.paused && !v.quit) v.frame();
    if (v.window_command(c, opts.script)) continue;
    // A screenshot is taken from a frame drawn right away, before later commands change it.
    v.session->run(
        c, opts.script,
        [&](const std::string& f) {
          v.screenshot(f, v.session->settings.ui);
          v.frame();
        },
        [&] {
          v.touched();  // scripted steps are input: they get the interactive frame budget
          v.frame();
        });
  }
  v.in_script = false;
  v.frames = 0;
  while (!v.quit) v.frame();
  if (!opts.screenshot.empty()) {
    v.shots.push_back({opts.screenshot, v.session->settings.ui, opts.force});
    v.frames = 0;
    v.opts.exit_after = -1;
    v.quit = false;
    v.frame();  // the shot is taken from this last frame
  }
  int failed_log = 0;
  try {
    v.haptics->write_log();
  } catch (const Error& e) {
    std::fprintf(stderr, "spacewalk view: %s\n", e.what());
    failed_log = 1;
  }
  return v.failed_shots > 0 || failed_log ? 1 : 0;
}

}  // namespace sw::app
