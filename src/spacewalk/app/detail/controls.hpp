#pragma once
/// \file controls.hpp
/// The viewer's controls, as one table shown by the help overlay (h / ? / F1) and copied
/// into docs/user-guide.md, so the two cannot drift apart.
#include <array>

namespace sw::app {

struct Control {
  const char* keys;
  const char* action;
};

inline constexpr std::array kControls = {
    Control{"arrows / WASD", "walk (screen up = forward); hold for continuous walking"},
    Control{"Q / E or PageDown / PageUp",
            "3-manifolds: 3rd controller axis, back / forward along the gaze z"},
    Control{"left drag (walking view)", "walk: the drag is the controller displacement dx"},
    Control{"left drag (global inset)", "turn the overall view (rolling ball, Graphics Gems III)"},
    Control{
        "shift + drag",
        "N-D rolling ball: turns the plane of the drag and the hidden axis (w, or the panel's)"},
    Control{"shift + ctrl + drag", "N-D rolling ball in the z-hidden plane"},
    Control{"0", "snap the 4D orientation back to the walker's maximal projection"},
    Control{"click (no drag)", "pick the start point on the surface (face + barycentric)"},
    Control{"wheel / [ ]", "zoom the walking view"},
    Control{"+ / -", "walking speed"},
    Control{"gamepad",
            "left stick: walk x, y; right stick y or triggers (R +, L -): gaze axis z "
            "(3-manifolds); right stick x: heading; A: walk/push"},
    Control{"P", "walk / push the manifold (section 5)"},
    Control{"T", "screen / treadmill orientation (section 5)"},
    Control{"F",
            "control: facet, smooth, vertex frames in turn (sections 3, 4; curves skip smooth)"},
    Control{"1 2 3",
            "surfaces in R^N, N >= 4: N-D transition strategy (section 3); curves "
            "with Frenet: N-D choice (section 2)"},
    Control{"K",
            "curves in R^N, N >= 3: curve mode 2D tangent / 3D tangent 2D adjustment / "
            "3D adjustment / 2D screen (section 2)"},
    Control{"O", "curves in R^N, N >= 3: Frenet orientation on / off (section 2)"},
    Control{"G", "surface on / off"},
    Control{"L", "trail on / off"},
    Control{"C", "4D depth colour (blue near, red far) on / off"},
    Control{"X", "wireframe on / off"},
    Control{"M", "flat / smooth shading"},
    Control{"B", "paths as tubes / lines"},
    Control{"N", "fan of geodesics from the walker (again: clear)"},
    Control{"I", "global context inset on / off"},
    Control{"Z / Y (with Ctrl)", "undo / redo the walker's position"},
    Control{"Ctrl+C / Ctrl+V", "copy / paste the whole view state as JSON"},
    Control{"R", "reset: start position, no 4D rotation"},
    Control{"space", "pause / resume (walking input, animation, script)"},
    Control{"F2 / F3", "screenshot with / without the UI (auto-numbered, never overwrites)"},
    Control{"F5", "start / stop recording frames (numbered PNGs)"},
    Control{"Tab", "hide / show the panels"},
    Control{"H / ? / F1", "this help"},
    Control{"drop a file", "open it (any supported format); or type a file / shape in the panel"},
    Control{"Esc", "quit"},
};

}  // namespace sw::app
