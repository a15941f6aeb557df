#pragma once
/// \file controls.hpp
/// The viewer's controls as tables: the key bindings (what each key press does, keys.cpp
/// carries the actions out), the held walking keys, and the pointer and gamepad controls.
/// The help overlay (H / ? / F1), `spacewalk view --help` and docs/user-guide.md all list
/// control_rows(), built from these tables, so no key can be bound without being listed.
// epoxy must come before any GL header (GLFW pulls in GL/gl.h).
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <array>
#include <string>
#include <vector>

namespace sw::app {

/// What a key press does.
enum class KeyAction {
  kWalkPush,
  kOrientation,
  kFrameMode,
  kChoice,  ///< 1, 2, 3: the key's number
  kCurveMode,
  kFrenet,
  kReset4,
  kSurface,
  kTrail,
  kDepth,
  kWireframe,
  kShading,
  kTubes,
  kVolume,
  kCutSmaller,
  kCutLarger,
  kFamily,
  kInset,
  kCloser,
  kFarther,
  kFaster,
  kSlower,
  kUndo,
  kRedo,
  kCopy,
  kPaste,
  kReset,
  kPause,
  kShotWithUi,
  kShotWithoutUi,
  kRecord,
  kPanels,
  kHelp,
  kQuit,
  kCount  ///< the number of actions (not an action)
};

/// Modifiers a binding asks for (GLFW's bits; shift and ctrl only).
inline constexpr int kNoMods = 0, kShift = GLFW_MOD_SHIFT, kCtrl = GLFW_MOD_CONTROL;

/// One key press: a GLFW key with exactly these modifiers (a binding without shift also takes
/// the key with shift, unless another binding asks for the shifted key).
struct KeyBinding {
  int key;
  int mods;
  KeyAction action;
  const char* name;  ///< as the help shows it ("H", "?", "Ctrl+Z", "PageUp")
};

inline constexpr std::array kKeyBindings = {
    KeyBinding{GLFW_KEY_P, kNoMods, KeyAction::kWalkPush, "P"},
    KeyBinding{GLFW_KEY_T, kNoMods, KeyAction::kOrientation, "T"},
    KeyBinding{GLFW_KEY_F, kNoMods, KeyAction::kFrameMode, "F"},
    KeyBinding{GLFW_KEY_1, kNoMods, KeyAction::kChoice, "1"},
    KeyBinding{GLFW_KEY_2, kNoMods, KeyAction::kChoice, "2"},
    KeyBinding{GLFW_KEY_3, kNoMods, KeyAction::kChoice, "3"},
    KeyBinding{GLFW_KEY_K, kNoMods, KeyAction::kCurveMode, "K"},
    KeyBinding{GLFW_KEY_O, kNoMods, KeyAction::kFrenet, "O"},
    KeyBinding{GLFW_KEY_0, kNoMods, KeyAction::kReset4, "0"},
    KeyBinding{GLFW_KEY_G, kNoMods, KeyAction::kSurface, "G"},
    KeyBinding{GLFW_KEY_L, kNoMods, KeyAction::kTrail, "L"},
    KeyBinding{GLFW_KEY_C, kNoMods, KeyAction::kDepth, "C"},
    KeyBinding{GLFW_KEY_X, kNoMods, KeyAction::kWireframe, "X"},
    KeyBinding{GLFW_KEY_M, kNoMods, KeyAction::kShading, "M"},
    KeyBinding{GLFW_KEY_B, kNoMods, KeyAction::kTubes, "B"},
    KeyBinding{GLFW_KEY_V, kNoMods, KeyAction::kVolume, "V"},
    KeyBinding{GLFW_KEY_COMMA, kNoMods, KeyAction::kCutSmaller, ","},
    KeyBinding{GLFW_KEY_PERIOD, kNoMods, KeyAction::kCutLarger, "."},
    KeyBinding{GLFW_KEY_N, kNoMods, KeyAction::kFamily, "N"},
    KeyBinding{GLFW_KEY_I, kNoMods, KeyAction::kInset, "I"},
    KeyBinding{GLFW_KEY_LEFT_BRACKET, kNoMods, KeyAction::kCloser, "["},
    KeyBinding{GLFW_KEY_RIGHT_BRACKET, kNoMods, KeyAction::kFarther, "]"},
    KeyBinding{GLFW_KEY_EQUAL, kNoMods, KeyAction::kFaster, "+"},
    KeyBinding{GLFW_KEY_KP_ADD, kNoMods, KeyAction::kFaster, "keypad +"},
    KeyBinding{GLFW_KEY_MINUS, kNoMods, KeyAction::kSlower, "-"},
    KeyBinding{GLFW_KEY_KP_SUBTRACT, kNoMods, KeyAction::kSlower, "keypad -"},
    KeyBinding{GLFW_KEY_Z, kCtrl, KeyAction::kUndo, "Ctrl+Z"},
    KeyBinding{GLFW_KEY_Y, kCtrl, KeyAction::kRedo, "Ctrl+Y"},
    KeyBinding{GLFW_KEY_Z, kCtrl | kShift, KeyAction::kRedo, "Ctrl+Shift+Z"},
    KeyBinding{GLFW_KEY_C, kCtrl, KeyAction::kCopy, "Ctrl+C"},
    KeyBinding{GLFW_KEY_V, kCtrl, KeyAction::kPaste, "Ctrl+V"},
    KeyBinding{GLFW_KEY_R, kNoMods, KeyAction::kReset, "R"},
    KeyBinding{GLFW_KEY_SPACE, kNoMods, KeyAction::kPause, "Space"},
    KeyBinding{GLFW_KEY_F2, kNoMods, KeyAction::kShotWithUi, "F2"},
    KeyBinding{GLFW_KEY_F3, kNoMods, KeyAction::kShotWithoutUi, "F3"},
    KeyBinding{GLFW_KEY_F5, kNoMods, KeyAction::kRecord, "F5"},
    KeyBinding{GLFW_KEY_TAB, kNoMods, KeyAction::kPanels, "Tab"},
    KeyBinding{GLFW_KEY_H, kNoMods, KeyAction::kHelp, "H"},
    KeyBinding{GLFW_KEY_SLASH, kShift, KeyAction::kHelp, "?"},
    KeyBinding{GLFW_KEY_F1, kNoMods, KeyAction::kHelp, "F1"},
    KeyBinding{GLFW_KEY_ESCAPE, kNoMods, KeyAction::kQuit, "Esc"},
};

/// What each action does, in the order the help lists them (one row per action).
struct ActionHelp {
  KeyAction action;
  const char* text;
};

inline constexpr std::array kActionHelp = {
    ActionHelp{KeyAction::kWalkPush, "walk / push the manifold (section 5)"},
    ActionHelp{KeyAction::kOrientation, "screen / treadmill orientation (section 5)"},
    ActionHelp{KeyAction::kFrameMode,
               "control: facet, smooth, vertex frames in turn (sections 3, 4; curves skip smooth)"},
    ActionHelp{KeyAction::kChoice,
               "surfaces in R^N, N >= 4: N-D transition strategy (section 3); curves with "
               "Frenet: N-D choice (section 2)"},
    ActionHelp{KeyAction::kCurveMode,
               "curves in R^N, N >= 3: curve mode 2D tangent / 3D tangent 2D adjustment / "
               "3D adjustment / 2D screen (section 2)"},
    ActionHelp{KeyAction::kFrenet,
               "curves in R^N, N >= 3: Frenet orientation on / off (section 2)"},
    ActionHelp{KeyAction::kReset4,
               "snap the 4D orientation back to the walker's maximal projection"},
    ActionHelp{KeyAction::kSurface, "surface (curve, volume) on / off"},
    ActionHelp{KeyAction::kTrail, "trail on / off"},
    ActionHelp{KeyAction::kDepth, "4D depth colour (blue near, red far) on / off"},
    ActionHelp{KeyAction::kWireframe, "wireframe on / off"},
    ActionHelp{KeyAction::kShading, "flat / smooth shading"},
    ActionHelp{KeyAction::kTubes, "curves and paths as shaded tubes / lines"},
    ActionHelp{KeyAction::kVolume,
               "3-manifolds: the whole volume / cut-away around the walker / slice through it"},
    ActionHelp{KeyAction::kCutSmaller, "3-manifolds: cut-away radius smaller"},
    ActionHelp{KeyAction::kCutLarger, "3-manifolds: cut-away radius larger"},
    ActionHelp{KeyAction::kFamily, "fan of geodesics from the walker (again: clear)"},
    ActionHelp{KeyAction::kInset, "global context inset on / off"},
    ActionHelp{KeyAction::kCloser, "walking view: camera closer"},
    ActionHelp{KeyAction::kFarther, "walking view: camera farther"},
    ActionHelp{KeyAction::kFaster, "walk faster"},
    ActionHelp{KeyAction::kSlower, "walk slower"},
    ActionHelp{KeyAction::kUndo, "undo the walker's last move"},
    ActionHelp{KeyAction::kRedo, "redo"},
    ActionHelp{KeyAction::kCopy, "copy the whole view state as JSON"},
    ActionHelp{KeyAction::kPaste, "paste a view state"},
    ActionHelp{KeyAction::kReset, "reset: start position, no 4D rotation"},
    ActionHelp{KeyAction::kPause, "pause / resume (walking input, animation, script)"},
    ActionHelp{KeyAction::kShotWithUi,
               "screenshot with the panels (auto-numbered, never overwrites)"},
    ActionHelp{KeyAction::kShotWithoutUi, "screenshot without the panels"},
    ActionHelp{KeyAction::kRecord, "start / stop recording frames (numbered PNGs)"},
    ActionHelp{KeyAction::kPanels, "hide / show the panels"},
    ActionHelp{KeyAction::kHelp, "this help"},
    ActionHelp{KeyAction::kQuit, "quit"},
};

/// A key held down walks: along screen axis `axis` (0 = x, 1 = y, 2 = the gaze z of a
/// 3-manifold) in direction `sign`, every frame it is down (not with Ctrl).
struct HeldKey {
  int key;
  int axis;
  int sign;
  const char* name;
};

inline constexpr std::array kHeldKeys = {
    HeldKey{GLFW_KEY_UP, 1, +1, "Up"},       HeldKey{GLFW_KEY_W, 1, +1, "W"},
    HeldKey{GLFW_KEY_DOWN, 1, -1, "Down"},   HeldKey{GLFW_KEY_S, 1, -1, "S"},
    HeldKey{GLFW_KEY_RIGHT, 0, +1, "Right"}, HeldKey{GLFW_KEY_D, 0, +1, "D"},
    HeldKey{GLFW_KEY_LEFT, 0, -1, "Left"},   HeldKey{GLFW_KEY_A, 0, -1, "A"},
    HeldKey{GLFW_KEY_E, 2, +1, "E"},         HeldKey{GLFW_KEY_PAGE_UP, 2, +1, "PageUp"},
    HeldKey{GLFW_KEY_Q, 2, -1, "Q"},         HeldKey{GLFW_KEY_PAGE_DOWN, 2, -1, "PageDown"},
};

/// What the held keys of one axis do, per axis.
inline constexpr std::array<const char*, 3> kHeldAxisHelp = {
    "walk right / left (hold for continuous walking)",
    "walk forward (screen up) / back (hold for continuous walking)",
    "3-manifolds: 3rd controller axis, forward / back along the gaze z",
};

/// One row of the help: the keys or input, and what it does.
struct Control {
  std::string keys;
  std::string action;
};

/// The pointer and gamepad controls (not keys).
inline constexpr std::array<std::array<const char*, 2>, 9> kPointerControls = {{
    {"left drag (walking view)", "walk: the drag is the controller displacement dx"},
    {"left drag (global inset)", "turn the overall view (rolling ball, Graphics Gems III)"},
    {"shift + drag",
     "N-D rolling ball: turns the plane of the drag and the hidden axis (w, or the panel's)"},
    {"shift + ctrl + drag", "N-D rolling ball in the z-hidden plane"},
    {"click (no drag)", "pick the start point on the surface (simplex + barycentric)"},
    {"wheel", "walking view: camera closer / farther"},
    {"gamepad",
     "left stick: walk x, y; right stick y or triggers (R +, L -): gaze axis z (3-manifolds); "
     "right stick x: heading; A: walk/push"},
    {"3D mouse", "translation walks, rotation turns the 4D view; buttons: walk/push, reset"},
    {"drop a file", "open it (any supported format); or type a file / shape in the panel"},
}};

/// Every control, in the order of the help: held keys, pointer and gamepad, then one row per
/// key action with all its keys ("H / ? / F1").
std::vector<Control> control_rows();

/// The binding of a key press, or null. \param mods GLFW modifier bits
const KeyBinding* find_binding(int key, int mods);

}  // namespace sw::app
