// The mouse (viewer_app.hpp): a drag walks or turns, a click picks the start point, the wheel
// zooms, a dropped file opens.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sw::app {

void Viewer::on_button(int button, int action, int mods) {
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

void Viewer::pick(double x, double y) {
  const FramePoint p = frame_point(x, y);
  const bool ins = in_inset(x, y);
  const render::Viewport& vp = ins ? p.inset : p.main;
  const double px = p.x - vp.x, py = vp.y + vp.height - p.y;  // from vp's top left, y down
  Index face;
  Vec bary;
  if (renderer->pick(ins ? session->global_scene() : session->walking_scene(),
                     ins ? session->global_view() : session->walking_view(), vp, px, py, face,
                     bary)) {
    try {
      session->place(face, bary);
      say(fmt::format("start: face {} barycentric ({:.3f}, {:.3f}, {:.3f})", face, bary[0], bary[1],
                      bary[2]));
    } catch (const Error& e) {
      say(e.what());
    }
  }
}

void Viewer::on_move(double x, double y) {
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

void Viewer::open(const std::string& spec) {
  try {
    session->open(spec);
    strip_half_width = 0;
    say("opened " + spec);
  } catch (const Error& e) {
    say(e.what());
  }
}

void Viewer::on_scroll(double dy) {
  if (haptics->scroll(dy)) return;  // haptics on: the wheel sets the probe depth
  auto& d = session->settings.distance;
  d = std::clamp(d * std::pow(1.1, -dy), 0.02, 50.0);
}

}  // namespace sw::app
