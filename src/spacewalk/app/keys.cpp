// The keys (viewer_app.hpp, controls.hpp): what each one does.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/app/detail/names.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::app {

void Viewer::on_key(int key, int mods) {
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
        say("curve mode " + std::string(name_of(kCurveModeNames, st.curve_mode)));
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


}  // namespace sw::app
