#pragma once
/// \file viewer.hpp
/// `spacewalk view [MESH]`: the interactive viewer (GLFW window, OpenGL 3.3 core, Dear ImGui
/// panels) around a Session: the walking view with the interest point at the centre, the
/// global-context inset, panels, help overlay, screenshots and recording. The controls are
/// tables (detail/controls.hpp), listed by controls_help().
#include <spacewalk/open.hpp>

#include <string>

namespace sw::app {

/// What `spacewalk view` was asked for: the mesh, a script, screenshots, the window, haptics.
struct ViewerOptions {
  std::string mesh = "torus";  ///< mesh file or shape spec
  std::string script;          ///< controller script run at start (script.hpp)
  std::string screenshot;      ///< write this PNG after the last frame (tests)
  long exit_after = -1;        ///< quit this many frames after the script (-1 = run until closed)
  std::string shot_dir = ".";  ///< where F2/F3/F5 write numbered PNGs
  /// \var width
  /// window width in pixels
  int width = 1280, height = 800;  ///< window height in pixels
  double ui_scale = 0;  ///< size of the panels' text and widgets; 0: the monitor's content scale
  bool force = false;   ///< --screenshot and the haptic log may overwrite
  bool hidden = false;  ///< invisible window (benchmarks)
  bool no_depth_color = false;  ///< start without depth colour, also in R^4 and beyond
  // Haptic walking (§5, haptics_panel.hpp): on at start when haptic is static or dynamic.
  /// \var haptic
  /// haptic mode at start: "static", "dynamic", or empty (off)
  /// \var haptic_constraint
  /// "barrier" or "cage"
  /// \var haptic_probe
  /// a probe script driving a simulated probe (haptics/device.hpp), or empty
  std::string haptic, haptic_constraint = "barrier", haptic_probe,
                      haptic_device = "mouse";  ///< the probe device: mouse, joystick or spacemouse
  /// CSV of the probe, proxy and force each drawn frame showed (HapticsViewOptions::log);
  /// written at exit, replacing a file only with `force`.
  std::string haptic_log;
  OpenOptions open;  ///< how the mesh is read and built (--weld)
};

/// Run the viewer. \return the process exit code: 0, 1 when a screenshot could not be
/// written, or 3 when there is no display (after printing where headless images can be made
/// instead).
/// \throw sw::Error for a bad mesh or script
/// \param opts  the mesh, script, window and haptic settings
int run_viewer(const ViewerOptions& opts);

/// Every control of the viewer (keys, pointer, gamepad) as text lines, for `view --help`; the
/// same rows as the help overlay.
/// \return the lines, newline-terminated
std::string controls_help();

/// Exit code when no display is available.
inline constexpr int kNoDisplayExit = 3;

}  // namespace sw::app
