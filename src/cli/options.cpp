// Options shared by several commands: one spelling and one meaning each.
#include "command.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string_view>

namespace sw::cli {

namespace {

bool is_number(std::string_view s) {
  double v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

void add_weld_option(CLI::App& sub, WeldOption& weld) {
  sub.add_option_function<std::string>(
         "--weld",
         [&weld](const std::string& text) {
           weld.on = true;
           weld.tolerance = 0;
           if (text.empty() || text == "default") return;
           double v = 0;
           auto r = std::from_chars(text.data(), text.data() + text.size(), v);
           if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) ||
               v <= 0)
             throw CLI::ValidationError(
                 "--weld", fmt::format("TOL must be a positive distance, got '{}'", text));
           weld.tolerance = v;
         },
         "merge vertices closer than TOL (default: 1e-3 x the mean edge length), e.g. for "
         "seams printed with 6 digits")
      ->expected(0, 1)
      ->type_name("[TOL]");
}

BuildOptions build_options(const WeldOption& weld) {
  BuildOptions b;
  b.weld = weld.on;
  b.weld_tolerance = weld.tolerance;
  return b;
}

void add_force_flag(CLI::App& sub, bool& force, const std::string& what) {
  sub.add_flag("-f,--force", force, fmt::format("overwrite an existing {}", what));
}

std::vector<std::string> normalized_arguments(int argc, const char* const* argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--weld" && (i + 1 >= argc || !is_number(argv[i + 1])))
      out.emplace_back("--weld=default");
    else
      out.emplace_back(a);
  }
  return out;
}

}  // namespace sw::cli
