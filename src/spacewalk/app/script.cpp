#include <spacewalk/app/script.hpp>
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/number_text.hpp>
#include <spacewalk/render/cutaway.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace sw::app {
namespace {

struct Arity {
  int min, max;
};

const std::map<std::string, Arity>& commands() {
  static const std::map<std::string, Arity> m = {
      {"step", {2, 3}},
      {"walk", {2, 3}},
      {"frames", {1, 1}},
      {"start", {3, 5}},
      {"heading", {1, 1}},
      {"mode", {1, 1}},
      {"strategy", {1, 1}},
      {"curve-mode", {1, 1}},
      {"frenet", {1, 1}},
      {"nd-choice", {1, 1}},
      {"orientation", {1, 1}},
      {"push", {1, 1}},
      {"shading", {1, 1}},
      {"surface", {1, 1}},
      {"trail", {1, 1}},
      {"depth", {1, 1}},
      {"wireframe", {1, 1}},
      {"tubes", {1, 1}},
      {"inset", {1, 1}},
      {"ui", {1, 1}},
      {"marker", {1, 1}},
      {"xray", {1, 1}},
      {"cut", {1, 2}},
      {"slice", {1, 1}},
      {"projection", {1, 1}},
      {"eye4", {1, 1}},
      {"distance", {1, 1}},
      {"rotate4", {2, 2}},
      {"turn", {2, 2}},
      {"family", {1, 4}},
      {"max-crossings", {1, 1}},
      {"anim", {1, 1}},
      {"speed", {1, 1}},
      {"undo", {0, 0}},
      {"redo", {0, 0}},
      {"reset", {0, 0}},
      {"screenshot", {0, 1}},
      // viewer only (window and input devices):
      {"window", {2, 2}},
      {"iconify", {0, 0}},
      {"restore", {0, 0}},
      {"gamepad", {1, 7}},
      {"key", {1, 1}},
      {"sections", {1, 1}},
      {"ui-report", {1, 1}},
  };
  return m;
}

bool is_number(const std::string& s) {
  double v;
  return parse_double(s, v) && std::isfinite(v);
}

/// The first argument must be a word of table t (or one of `extra`).
template <class E, size_t M>
void check_enum(const ScriptCommand& c, const std::string& file, const NameTable<E, M>& t,
                std::string_view extra = {}) {
  if (value_of(t, c.args[0]) || (!extra.empty() && c.args[0] == extra)) return;
  std::string list;
  for (const auto& [e, n] : t) list.append(list.empty() ? "" : "|").append(n);
  if (!extra.empty()) list.append("|").append(extra);
  throw ParseError(file, c.line, fmt::format("{}: expected {}, got '{}'", c.name, list, c.args[0]));
}

}  // namespace

bool viewer_only(const std::string& command) {
  for (const char* c : {"window", "iconify", "restore", "gamepad", "key", "sections", "ui-report"})
    if (command == c) return true;
  return false;
}

double arg_number(const ScriptCommand& c, size_t i, const std::string& file) {
  if (i >= c.args.size() || !is_number(c.args[i]))
    throw ParseError(file, c.line, fmt::format("{}: argument {} must be a number", c.name, i + 1));
  double v = 0;
  parse_double(c.args[i], v);
  return v;
}

bool arg_on_off(const ScriptCommand& c, size_t i, const std::string& file) {
  if (i < c.args.size() && (c.args[i] == "on" || c.args[i] == "1" || c.args[i] == "true"))
    return true;
  if (i < c.args.size() && (c.args[i] == "off" || c.args[i] == "0" || c.args[i] == "false"))
    return false;
  throw ParseError(file, c.line, fmt::format("{}: expected on|off", c.name));
}

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ws(line);
    ScriptCommand c;
    c.line = no;
    if (!(ws >> c.name)) continue;
    std::transform(c.name.begin(), c.name.end(), c.name.begin(),
                   [](unsigned char ch) { return std::tolower(ch); });
    for (std::string a; ws >> a;) c.args.push_back(a);
    auto it = commands().find(c.name);
    if (it == commands().end())
      throw ParseError(file, no, fmt::format("unknown command '{}'", c.name));
    const int n = int(c.args.size());
    if (n < it->second.min || n > it->second.max)
      throw ParseError(
          file, no,
          it->second.min == it->second.max
              ? fmt::format("{}: expected {} argument(s), got {}", c.name, it->second.min, n)
              : fmt::format("{}: expected {} to {} arguments, got {}", c.name, it->second.min,
                            it->second.max, n));
    // Types checked now so a long scripted render fails before it starts.
    static const char* numeric[] = {"step",     "walk",   "frames",    "start",        "heading",
                                    "strategy", "eye4",   "distance",  "turn",         "anim",
                                    "speed",    "window", "nd-choice", "max-crossings"};
    if (std::find(std::begin(numeric), std::end(numeric), c.name) != std::end(numeric))
      for (size_t i = 0; i < c.args.size(); ++i) arg_number(c, i, file);
    static const char* toggles[] = {"push",  "surface", "trail",  "depth", "wireframe", "tubes",
                                    "inset", "ui",      "marker", "xray",  "frenet",    "slice"};
    if (std::find(std::begin(toggles), std::end(toggles), c.name) != std::end(toggles))
      arg_on_off(c, 0, file);
    if (c.name == "cut") {
      render::CutShape shape;
      if (c.args[0] != "off" && !render::parse_cut_shape(c.args[0], shape))
        throw ParseError(file, no,
                         fmt::format("cut: expected off|ball|geodesic|slab, got '{}'", c.args[0]));
      if (c.args.size() == 2 && !(arg_number(c, 1, file) >= 0 && arg_number(c, 1, file) <= 10))
        throw ParseError(file, no, "cut: RADIUS must be 0..10 object radii");
    }
    if (c.name == "mode") check_enum(c, file, walk::kModeNames);
    if (c.name == "shading") check_enum(c, file, render::kShadingNames);
    if (c.name == "orientation") check_enum(c, file, render::kOrientationNames);
    if (c.name == "projection") check_enum(c, file, render::kProjectionNames);
    if (c.name == "strategy") check_enum(c, file, walk::kStrategyNames);
    if (c.name == "nd-choice" && c.args[0] != "1" && c.args[0] != "2" && c.args[0] != "3")
      throw ParseError(file, no, fmt::format("nd-choice: expected 1|2|3, got '{}'", c.args[0]));
    if (c.name == "curve-mode") check_enum(c, file, walk::kCurveModeNames);
    if (c.name == "rotate4") {
      try {
        parse_axis_pair(c.args[0]);
      } catch (const ArgumentError& e) {
        throw ParseError(file, no, std::string("rotate4: ") + e.what());
      }
      arg_number(c, 1, file);
    }
    if (c.name == "frames" && (arg_number(c, 0, file) < 0 || arg_number(c, 0, file) > 1e6))
      throw ParseError(file, no, "frames: expected 0..1000000");
    if (c.name == "walk" && c.args.size() == 3 &&
        (arg_number(c, 2, file) < 1 || arg_number(c, 2, file) > 1e6))
      throw ParseError(file, no, "walk: STEPS must be 1..1000000");
    if (c.name == "window")
      for (size_t i = 0; i < 2; ++i)
        if (arg_number(c, i, file) < 1 || arg_number(c, i, file) > 16384 ||
            arg_number(c, i, file) != std::floor(arg_number(c, i, file)))
          throw ParseError(file, no, "window: W and H must be whole numbers 1..16384");
    if (c.name == "gamepad") {
      if (c.args[0] == "none" ? c.args.size() != 1 : c.args.size() < 4)
        throw ParseError(file, no, "gamepad: expected 'LX LY RX RY [LT RT [A]]' or 'none'");
      if (c.args[0] != "none")
        for (size_t i = 0; i < c.args.size(); ++i)
          if (std::abs(arg_number(c, i, file)) > 1)
            throw ParseError(file, no, "gamepad: axes and the A button are in -1..1");
    }
    if (c.name == "family") {
      check_enum(c, file, walk::kFamilyNames, "clear");
      if (c.args[0] == "clear" ? c.args.size() != 1 : c.args.size() != 4)
        throw ParseError(file, no,
                         "family: expected 'fan COUNT SPREAD LENGTH', 'parallel COUNT SPACING "
                         "LENGTH' or 'clear'");
      for (size_t i = 1; i < c.args.size(); ++i) arg_number(c, i, file);
      if (c.args[0] != "clear" && (arg_number(c, 1, file) < 1 || arg_number(c, 1, file) > 10000))
        throw ParseError(file, no, "family: COUNT must be 1..10000");
    }
    if (out.size() >= kMaxScriptCommands)
      throw ParseError(file, no, fmt::format("more than {} commands", kMaxScriptCommands));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ScriptCommand> read_script(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open script", file.string()));
  std::error_code ec;
  auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > (64u << 20)) throw ParseError(file.string(), 0, "script larger than 64 MiB");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), file.string());
}

}  // namespace sw::app
