#pragma once
/// \file script.hpp
/// The controller script of `spacewalk walk MESH --script FILE` and `spacewalk view --script`:
/// a text file of one command per line (`#` starts a comment, blank lines are ignored).
/// Every command is also what a key or panel button of the viewer does, so a script is a
/// recorded session. Lengths are arc lengths in mesh units; angles in degrees; angles on
/// screen are measured from screen +x towards +y (0 = right, 90 = up).
///
/// Commands (the full table with every value: docs/user-guide.md, "Controller scripts"):
///  - `step DX DY [DZ]`, `walk ANGLE LENGTH [STEPS]`, `frames N`, `start FACE B0 B1 [B2 [B3]]`,
///    `heading DEG`: move and place the walker (DZ: 3-manifolds);
///  - positioning choices, each refused with its line where it does not apply
///    (Session::inapplicable): `mode facet|smooth|frames` (§3, §4; smooth: surfaces only),
///    `strategy 1|2|3`
///    (surfaces in R^N, N >= 4, facet mode, §3), `curve-mode 2d-tangent|3d-2d|3d-3d|screen-2d`,
///    `frenet on|off`, `nd-choice 1|2|3` (curves in R^N, N >= 3, §2);
///  - `orientation screen|treadmill`, `push on|off` (§5), `shading flat|smooth`,
///    `surface|trail|depth|wireframe|tubes|inset|ui|marker|xray on|off`,
///    `projection perspective|orthographic`, `eye4 E`, `distance D`, `rotate4 AB DEG`,
///    `turn DX DY`: the view;
///  - `family fan COUNT SPREAD LENGTH`, `family parallel COUNT SPACING LENGTH`, `family clear`;
///  - `anim SECONDS`, `speed S`, `max-crossings N` (the crossing budget of a step, a `walk`
///    line or a family: walk/budget.hpp), `undo`, `redo`, `reset`, `screenshot [FILE]`;
///  - viewer only: `window W H`, `iconify`, `restore`, `gamepad LX LY RX RY [LT RT [A]]` or
///    `gamepad none`, `key NAME` (a key press by its name in the help: `key H`, `key Ctrl+Z`),
///    `sections on|off` (open or close every section of the panel), `ui-report FILE` (the
///    panel's font size, the width each label and value needs and has, and the inset's place,
///    as JSON).
#include <filesystem>
#include <string>
#include <vector>

namespace sw::app {

/// One parsed line of a script.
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
/// \param text       the script
/// \param file_name  its name, for messages
/// \return the commands, in order
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file_name);
/// \throw ParseError / IoError when the file cannot be read
/// Read and parse a script file.
/// \param file  the script
/// \return the commands, in order
std::vector<ScriptCommand> read_script(const std::filesystem::path& file);

/// Whether a command needs the interactive viewer (a window, input devices, the panel).
/// \param command  a script command's name
/// \return true when only the viewer can run it
bool viewer_only(const std::string& command);

/// Argument helpers that throw ParseError(file, line, ...) with the command's context.
/// \param c     the command
/// \param i     the argument's index
/// \param file  the script's name, for messages
/// \return argument i as a finite number
double arg_number(const ScriptCommand& c, size_t i, const std::string& file);
/// Argument i of a command as on (true) or off (false).
/// \param c     the command
/// \param i     the argument's index
/// \param file  the script's name, for messages
/// \return true for "on" (or 1, true), false for "off" (or 0, false)
/// \throw ParseError(file, c.line, ...) for another word or a missing argument
bool arg_on_off(const ScriptCommand& c, size_t i, const std::string& file);

}  // namespace sw::app
