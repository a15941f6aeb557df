// The interactive viewer (see viewer.hpp): start-up, the frame loop, the GLFW callbacks and the
// exit line. Input → Session calls; Session → Renderer (the parts: detail/viewer_app.hpp).
#include <spacewalk/app/detail/ui_widgets.hpp>
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/image.hpp>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sw::app {

void Viewer::frame() {
  glfwPollEvents();
  if (win->should_close()) quit = true;
  const double now = glfwGetTime();
  const double dt = std::clamp(now - last_time, 0.0, 0.1);
  frame_ms = 0.9 * frame_ms + 0.1 * (now - last_time) * 1000.0;
  last_time = now;
  if (content_scale_changed) {  // between frames: the font atlas is rebuilt
    content_scale_changed = false;
    if (const float s = wanted_ui_scale(); s != ui_scale) apply_ui_scale(s, false);
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ui::begin_frame();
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
    if (!ui_report_path.empty()) write_ui_report();
    help_window();
    message_line();
    scanline_strip();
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

void Viewer::say(const std::string& m) {
  message = m;
  message_until = glfwGetTime() + 4.0;
  std::fprintf(stderr, "spacewalk view: %s\n", m.c_str());
}

render::SceneState Viewer::walking_scene() const {
  render::SceneState sc = session->walking_scene();
  haptics->adjust(sc);
  return sc;
}

namespace {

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
  g_viewer->on_scroll(dy);
}
void content_scale_cb(GLFWwindow*, float, float) {
  if (g_viewer) g_viewer->content_scale_changed = true;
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
  glfwSetWindowContentScaleCallback(w, content_scale_cb);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the working folder
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  v.apply_ui_scale(v.wanted_ui_scale(), true);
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
