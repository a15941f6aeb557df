#pragma once
/// \file script.hpp
/// The controller script of `spacewalk walk MESH --script FILE` and `spacewalk view --script`:
/// a text file of one command per line (`#` starts a comment, blank lines are ignored).
/// Every command is also what a key or panel button of the viewer does, so a script is a
/// recorded session. Lengths are arc lengths in mesh units; angles in degrees; angles on
/// screen are measured from screen +x towards +y (0 = right, 90 = up).
///
/// | command                        | effect |
/// |--------------------------------|-----------------------------------------------------------------|
/// | `step DX DY [DZ]`              | one controller step by (DX, DY[, DZ]) in screen units (DZ:
/// 3-manifolds) | | `walk ANGLE LENGTH [STEPS]`    | walk LENGTH towards screen ANGLE in STEPS
/// steps (default 10), one frame each | | `frames N`                     | let N frames pass
/// (animations run, one frame each in `walk`)     | | `start FACE B0 B1 [B2 [B3]]`   | put the
/// walker at a face with barycentrics                      | | `heading DEG`                  |
/// turn the walking direction on the face by DEG (screen rotates)  | | `mode facet\|smooth\|frames`
/// | facet, smooth or vertex-frame control (§3, §4)               | | `strategy 1\|2\|3` | the N-D
/// transition alternative of §3                             | | `orientation screen\|treadmill`|
/// maximal-projection plane on the screen or as the floor (§5)      | | `push on\|off` | push the
/// manifold instead of walking on it (§5)                  | | `shading flat\|smooth`         |
/// flat or smooth shading                                           | |
/// `surface\|trail\|depth\|wireframe\|tubes\|inset\|ui\|marker on\|off` | display toggles | |
/// `projection perspective\|orthographic` | 4D→3D projection                                 | |
/// `eye4 E` / `distance D`        | 4D eye distance / 3D camera distance, object radii | | `rotate4
/// xw\|yw\|zw DEG`       | 4D rolling ball: rotate the object in a plane with the hidden axis | |
/// `turn DX DY`                   | 3D rolling ball of the global inset by a drag of (DX, DY)
/// pixels | | `family fan COUNT SPREAD LENGTH` / `family parallel COUNT SPACING LENGTH` | geodesics
/// from the walker | | `family clear`                 | remove the family | | `anim SECONDS` |
/// duration of an edge transition (0 = instant)                      | | `speed S` | keyboard
/// speed, object radii per second                           | | `undo` / `redo` / `reset`      |
/// walker history; reset = start position and default view         | | `screenshot [FILE]` | write
/// a screenshot (auto-numbered when FILE is omitted)           | | `window W H`                   |
/// viewer: resize the window (waits until the framebuffer follows)  | | `iconify` / `restore` |
/// viewer: minimise / restore the window                             | | `gamepad LX LY RX RY [LT
/// RT [A]]` | viewer: a scripted pad (axes in −1..1, triggers rest at −1, A pressed ≥ 0.5), read
/// through the same mapping as a real one until `gamepad none` (the pad is lost) |
#include <filesystem>
#include <string>
#include <vector>

namespace sw::app {

struct ScriptCommand {
  std::string name;               ///< first word, lower case
  std::vector<std::string> args;  ///< the remaining words
  int line = 0;                   ///< 1-based line in the file
};

/// Upper bound on one script's commands (a script is hand-written or recorded; this keeps a
/// hostile file from exhausting memory).
inline constexpr size_t kMaxScriptCommands = 1'000'000;

/// Parse a script. Checks the command names and argument counts/types; values in range are
/// checked when the command runs.
/// \throw ParseError(file, line, message) for an unknown command or bad arguments
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file_name);
/// \throw ParseError / IoError when the file cannot be read
std::vector<ScriptCommand> read_script(const std::filesystem::path& file);

/// Argument helpers that throw ParseError(file, line, ...) with the command's context.
double arg_number(const ScriptCommand& c, size_t i, const std::string& file);
bool arg_on_off(const ScriptCommand& c, size_t i, const std::string& file);

}  // namespace sw::app
