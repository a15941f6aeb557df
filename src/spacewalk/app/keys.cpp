// The keys (viewer_app.hpp, controls.hpp): which binding a key press is, what each action
// does, and the help rows built from the tables.
#include <spacewalk/app/detail/controls.hpp>
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/mesh/simplex_names.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::app {

const KeyBinding* find_binding(int key, int mods) {
  mods &= kShift | kCtrl;
  for (const KeyBinding& b : kKeyBindings)
    if (b.key == key && b.mods == mods) return &b;
  if (mods & kShift)  // Shift+G toggles the surface as G does
    for (const KeyBinding& b : kKeyBindings)
      if (b.key == key && b.mods == (mods & ~kShift)) return &b;
  return nullptr;
}

std::vector<Control> control_rows() {
  std::vector<Control> rows;
  for (int axis : {1, 0, 2}) {
    std::string plus, minus;
    for (const HeldKey& h : kHeldKeys) {
      std::string& keys = h.sign > 0 ? plus : minus;
      if (h.axis == axis) keys += (keys.empty() ? "" : " ") + std::string(h.name);
    }
    rows.push_back({plus + " / " + minus, kHeldAxisHelp[size_t(axis)]});
  }
  for (const auto& [keys, action] : kPointerControls) rows.push_back({keys, action});
  for (const ActionHelp& a : kActionHelp) {
    std::string keys;
    for (const KeyBinding& b : kKeyBindings)
      if (b.action == a.action) keys += (keys.empty() ? "" : " / ") + std::string(b.name);
    rows.push_back({keys, a.text});
  }
  return rows;
}

std::string controls_help() {
  const std::vector<Control> rows = control_rows();
  size_t w = 0;
  for (const Control& c : rows) w = std::max(w, c.keys.size());
  std::string out = "Controls (also the H overlay):\n";
  for (const Control& c : rows) out += fmt::format("  {:<{}}  {}\n", c.keys, w, c.action);
  return out;
}

void Viewer::on_key(int key, int mods) {
  const KeyBinding* b = find_binding(key, mods);
  if (b) act(b->action, b->key);
}

void Viewer::act(KeyAction a, int key) {
  Session& s = *session;
  Settings& st = s.settings;
  auto flip = [](bool& b) { b = !b; };
  switch (a) {
    case KeyAction::kQuit:
      quit = true;
      break;
    case KeyAction::kHelp:
      help = !help;
      break;
    case KeyAction::kReset:
      s.reset();
      break;
    case KeyAction::kPause:
      paused = !paused;
      say(paused ? "paused" : "running");
      break;
    case KeyAction::kWalkPush:
      flip(st.push);
      break;
    case KeyAction::kOrientation:
      st.orientation = st.orientation == render::Orientation::kScreen
                           ? render::Orientation::kTreadmill
                           : render::Orientation::kScreen;
      break;
    case KeyAction::kFrameMode:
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
    case KeyAction::kChoice:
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
    case KeyAction::kCurveMode:  // cycle the curve modes of §2
      if (const std::string why = s.inapplicable(Choice::kCurveMode); why.empty()) {
        set_curve_mode(walk::CurveMode((int(st.curve_mode) + 1) % 4));
        s.apply_settings();
        say("curve mode " + std::string(name_of(walk::kCurveModeNames, st.curve_mode)));
      } else {
        say("curve mode: " + why);
      }
      break;
    case KeyAction::kFrenet:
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
    case KeyAction::kReset4:
      s.reset4();
      break;
    case KeyAction::kSurface:
      flip(st.surface);
      break;
    case KeyAction::kTrail:
      flip(st.trail);
      break;
    case KeyAction::kDepth:
      flip(st.depth);
      break;
    case KeyAction::kWireframe:
      flip(st.wireframe);
      break;
    case KeyAction::kTubes:
      flip(st.tubes);
      break;
    case KeyAction::kVolume:
      if (s.mesh().simplex_dimension() != 3) {
        say(fmt::format("cut-away and slice: this mesh is a {}; they open 3-manifolds",
                        complex_noun(s.mesh().simplex_dimension())));
        break;
      }
      st.volume_view = st.volume_view == VolumeView::kWhole ? VolumeView::kCut
                       : st.volume_view == VolumeView::kCut ? VolumeView::kSlice
                                                            : VolumeView::kWhole;
      say(st.volume_view == VolumeView::kWhole ? "the whole volume"
          : st.volume_view == VolumeView::kCut
              ? fmt::format("cut-away: radius {:.2f} radii", st.cut_radius)
              : "slice through the walker, across the gaze");
      break;
    case KeyAction::kCutSmaller:
    case KeyAction::kCutLarger:
      st.cut_radius =
          std::clamp(st.cut_radius * (a == KeyAction::kCutLarger ? 1.15 : 1 / 1.15), 0.02, 10.0);
      if (st.volume_view == VolumeView::kCut)
        say(fmt::format("cut-away: radius {:.2f} radii", st.cut_radius));
      break;
    case KeyAction::kInset:
      flip(st.inset);
      break;
    case KeyAction::kShading:
      st.shading =
          st.shading == render::Shading::kFlat ? render::Shading::kSmooth : render::Shading::kFlat;
      break;
    case KeyAction::kFamily:
      if (s.family_paths().empty())
        make_family();
      else
        s.clear_family();
      break;
    case KeyAction::kPanels:
      flip(st.ui);
      break;
    case KeyAction::kFaster:
      st.speed = std::min(st.speed * 1.25, 100.0);
      break;
    case KeyAction::kSlower:
      st.speed = std::max(st.speed / 1.25, 1e-4);
      break;
    case KeyAction::kCloser:
      st.distance = std::max(st.distance / 1.15, 0.02);
      break;
    case KeyAction::kFarther:
      st.distance = std::min(st.distance * 1.15, 50.0);
      break;
    case KeyAction::kUndo:
      s.undo();
      break;
    case KeyAction::kRedo:
      s.redo();
      break;
    case KeyAction::kCopy:
      glfwSetClipboardString(win->handle(), s.state_string().c_str());
      say("view state copied");
      break;
    case KeyAction::kPaste:
      paste();
      break;
    case KeyAction::kShotWithUi:
      screenshot("", true);
      break;
    case KeyAction::kShotWithoutUi:
      screenshot("", false);
      break;
    case KeyAction::kRecord:
      toggle_recording();
      break;
    case KeyAction::kCount:
      break;
  }
}

}  // namespace sw::app
