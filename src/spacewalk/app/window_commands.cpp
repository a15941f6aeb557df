// The script commands that act on the window and the input devices (viewer_app.hpp,
// script.hpp): window size, iconify / restore, a scripted gamepad, a key press, the panel's
// sections and its measurements.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace sw::app {
namespace {

bool equal_words(const std::string& a, const char* b) {
  const size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

bool Viewer::window_command(const ScriptCommand& c, const std::string& file) {
  GLFWwindow* w = win->handle();
  if (c.name == "key") {
    for (const KeyBinding& b : kKeyBindings)
      if (equal_words(c.args[0], b.name)) {
        act(b.action, b.key);
        frame();
        return true;
      }
    throw ParseError(file, c.line,
                     fmt::format("key: no key '{}' (spacewalk view --help lists them)", c.args[0]));
  }
  if (c.name == "sections") {
    sections_open = arg_on_off(c, 0, file) ? 1 : 0;
    frame();
    sections_open = -1;  // forced once; then each section keeps what it is
    return true;
  }
  if (c.name == "ui-report") {
    for (int i = 0; i < 3; ++i) frame();  // the auto-sized panel settles on its width
    ui_report_path = c.args[0];
    frame();
    return true;
  }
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

}  // namespace sw::app
