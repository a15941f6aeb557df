#pragma once
/// \file viewer_app.hpp
/// The running viewer (viewer.hpp): its state and the one method per question, each question
/// in its own file — viewer.cpp (start, the frame loop, the exit line), keys.cpp (the key
/// bindings), pointer.cpp (mouse buttons, drags, picks, the wheel, dropped files),
/// controllers.cpp (held keys, the gamepad, the 3D mouse), layout.cpp (where the views sit in
/// the window), frame_draw.cpp (the GL part of a frame: uploads, level of detail, the cached
/// inset), screenshots.cpp, panel.cpp (the settings panel), overlay.cpp (help, the 1D screen
/// of a curve), window_commands.cpp (the script commands that act on the window).
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/detail/haptics_panel.hpp>
#include <spacewalk/app/detail/spacemouse_input.hpp>
#include <spacewalk/app/detail/window.hpp>
#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/app/viewer.hpp>
#include <spacewalk/render/renderer.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

// epoxy must come before any GL header (GLFW pulls in GL/gl.h).
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

namespace sw::app {

/// Radius in pixels of the N-D rolling ball (a small drag of r pixels turns by r / radius).
inline constexpr double kBall4Pixels = 250.0;
/// A press and release closer than this (pixels) is a click (pick), not a drag.
inline constexpr double kClickSlop = 3.0;
/// Gamepad stick dead zone.
inline constexpr float kDeadZone = 0.15f;
/// Frame budget: after the last input, keep the decimated mesh this long (seconds) before the
/// full one is drawn again (renderer.hpp, DrawOptions::reduced), so a walk does not flicker
/// between the two levels of detail at every key repeat.
inline constexpr double kIdleSeconds = 0.35;
/// Frames slower than this (ms) while interacting switch to the decimated mesh on any GL.
inline constexpr double kFrameBudgetMs = 40.0;
/// While the inset's content changes, redraw it at most this often (seconds); it is cached
/// in an offscreen target and copied into each frame otherwise (single-sample windows only).
inline constexpr double kInsetPeriod = 0.25;
/// When even the decimated frame is over kFrameBudgetMs (fill-bound: e.g. the translucent
/// tetrahedra right in front of the camera when walking a 3-manifold), the walking view is
/// drawn at this fraction of the window's resolution while moving and scaled up.
inline constexpr int kReducedScale = 2;
/// The panels' font size at UI scale 1, in pixels.
inline constexpr float kFontPixels = 15.0f;
/// The UI scales a user or a monitor may ask for.
inline constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;

struct Viewer {
  ViewerOptions opts;
  std::unique_ptr<Window> win;
  std::unique_ptr<Session> session;
  std::unique_ptr<render::Renderer> renderer;
  /// A 3-manifold's cut-away or slice surface (Session::cut_surface), made on first use.
  std::unique_ptr<render::Renderer> cut_renderer;
  unsigned long cut_v = ~0ul;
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
  /// A screenshot requested for the end of this frame.
  struct Shot {
    std::filesystem::path path;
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
  float panel_width = 0;                    ///< the open panel's width (pixels)
  float ui_scale = 0;                       ///< the scale the fonts and sizes are built for
  bool content_scale_changed = false;       ///< the window moved to a monitor of another scale
  std::string ui_report_path;               ///< `ui-report FILE`: write the measurements here
  bool font_fallback_said = false;
  int sections_open = -1;    ///< `sections on|off`: open (1) or close (0) every panel section once
  bool cache_inset = false;  ///< window is single-sampled: the inset can be blitted
  double last_input = -1e9;  ///< time of the last walking / dragging input
  std::unique_ptr<render::Framebuffer> inset_fb;
  std::unique_ptr<render::Framebuffer> low_fb;  ///< reduced-resolution walking view
  bool low_res = false;
  std::vector<double> inset_key;
  double inset_drawn_at = -1e9;
  long inset_redraws = 0, total_frames = 0, reduced_frames = 0, low_res_frames = 0;
  bool reduced_now = false, inset_was_reduced = false;
  // gamepad: a real one (GLFW's mapping database) or the script's `gamepad` command
  bool scripted_pad = false;
  GLFWgamepadstate pad_state{};
  bool pad_a_was = false;  ///< A button edge detection (reset when the pad is lost)
  // §5 haptics and the 3D mouse (haptics_panel.hpp, spacemouse_input.hpp)
  std::unique_ptr<HapticsPanel> haptics;
  SpaceMouseInput spacemouse;

  // ui_style.cpp
  /// The UI scale to use: --ui-scale, else the monitor's content scale.
  float wanted_ui_scale() const;
  /// Build the panels' font (DejaVu Sans) and sizes for scale `s`. \param first before the
  /// first frame (the GL backend makes the font texture then)
  void apply_ui_scale(float s, bool first);
  /// Write the panel's measurements (ui_widgets.hpp) as JSON to ui_report_path.
  void write_ui_report();

  // viewer.cpp
  /// One frame: events, held input, animation, drawing, panels, screenshots, swap.
  void frame();
  /// A message in the panel for a few seconds, and on stderr.
  void say(const std::string& m);
  /// The session's walking scene, as dynamic haptics shows it.
  render::SceneState walking_scene() const;

  // keys.cpp
  void on_key(int key, int mods);
  /// Carry out a key action (`key`: the key pressed, for the 1 2 3 choices).
  void act(KeyAction a, int key);

  // pointer.cpp
  void on_button(int button, int action, int mods);
  void on_move(double x, double y);
  void on_scroll(double dy);
  void pick(double x, double y);
  void open(const std::string& spec);

  // controllers.cpp
  /// The gamepad GLFW reads, a script's, or none.
  std::string gamepad_status() const;
  /// Held keys and the gamepad walk and turn the walker (once per frame).
  void poll_controls(double dt);
  /// The 3D mouse and the haptic loop (once per frame).
  void haptics_frame(double dt);
  /// A walking or dragging input happened now (keeps the interactive frame budget).
  void touched();

  // layout.cpp
  /// Walking view = the whole framebuffer; inset = the bottom-right corner.
  void viewports(int fw, int fh, render::Viewport& main, render::Viewport& inset) const;
  /// A window point in framebuffer pixels, y up from the bottom (GL), with both viewports.
  struct FramePoint {
    double x = 0, y = 0;           ///< the point
    render::Viewport main, inset;  ///< the walking view and the inset
  };
  /// \param x, y  GLFW window coordinates (y down) \return the point in framebuffer pixels
  FramePoint frame_point(double x, double y) const;
  /// Whether window point (x, y) (GLFW window coordinates) lies in the inset.
  bool in_inset(double x, double y) const;
  /// Mesh units per pixel at the interest point in the walking view.
  double units_per_pixel() const;

  // frame_draw.cpp
  /// The walking view and the inset into the default framebuffer.
  void draw_scene(int fw, int fh);
  /// One view: the renderer's, or for a cut 3-manifold the faint volume and the cut over it.
  void draw_view(const render::SceneState& sc, const render::ViewOptions& v,
                 const render::DrawOptions& d, const render::Viewport& vp);
  void sync_uploads();
  /// Draw the decimated mesh this frame? Never for screenshots (they are the full mesh).
  bool want_reduced() const;
  /// Everything the global inset depends on; it is redrawn only when this changes.
  std::vector<double> inset_inputs(int iw, int ih) const;

  // screenshots.cpp
  /// Ask for a screenshot at the end of this frame (an empty file: the next numbered one).
  void screenshot(const std::string& file, bool with_ui);
  /// Write the shots asked for with or without the UI from the back buffer.
  void capture(bool with_ui);
  void toggle_recording();

  // panel.cpp
  void panels();
  /// Every input and output device and its state (device messages go here, not to toasts).
  void devices_section();
  bool curve_choices(Session& s);
  void set_curve_mode(walk::CurveMode m);
  void make_family();
  void paste();

  // overlay.cpp
  /// §2, Figure 1: a curve walked on a 1D screen, along the bottom of the walking view.
  void scanline_strip();
  /// The help window: every control (controls.hpp).
  void help_window();
  /// The last message, for a few seconds, at the bottom left.
  void message_line();

  // window_commands.cpp
  /// The script commands that act on the window and input devices (script.hpp).
  /// \return false for the others (the session runs those)
  bool window_command(const ScriptCommand& c, const std::string& file);
};

}  // namespace sw::app
