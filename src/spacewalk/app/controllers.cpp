// Held input, read once per frame (viewer_app.hpp): walking keys, the gamepad (a real one
// through GLFW's mapping database, or a script's) and the 3D mouse.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/error.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sw::app {

void Viewer::haptics_frame(double dt) {
  auto tell = [this](const std::string& m) { say(m); };
  // A missing 3D mouse is no news to most: said once on stderr, shown in the devices section.
  spacemouse.open(
      [](const std::string& m) { std::fprintf(stderr, "spacewalk view: %s\n", m.c_str()); });
  const auto sm = spacemouse.poll(*session);
  if (haptics->active() && opts.haptic_device == "spacemouse")
    haptics->set_spacemouse(sm.translation);
  else if (!paused)
    apply_spacemouse(*session, sm, dt, renderer->radius());
  haptics->frame(*session, win->handle(), units_per_pixel(), tell);
}

void Viewer::touched() {
  last_input = glfwGetTime();
}

std::string Viewer::gamepad_status() const {
  if (scripted_pad) return "gamepad: the script's";
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j)
    if (glfwJoystickIsGamepad(j)) {
      const char* name = glfwGetGamepadName(j);
      return std::string("gamepad: ") + (name ? name : "connected");
    }
  return "gamepad: none";
}

void Viewer::poll_controls(double dt) {
  if (paused) return;
  ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* w = win->handle();
  Vec d = Vec::Zero(3);
  if (!io.WantCaptureKeyboard) {
    auto down = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS; };
    const bool ctrl = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL);
    if (!ctrl) {
      bool held[3][2] = {};  // each direction once, however many of its keys are down
      for (const HeldKey& h : kHeldKeys) held[h.axis][h.sign > 0] |= down(h.key);
      for (int a = 0; a < 3; ++a) d[a] += double(held[a][1]) - double(held[a][0]);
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

}  // namespace sw::app
