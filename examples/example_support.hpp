#pragma once
// What the numbered examples share: the output folder from the command line and PNG output.
#include <spacewalk/core/error.hpp>

#include <filesystem>
#include <string>

namespace example {

/// `example [OUT_DIR] [--force]`: the folder the example writes into (created; default the
/// current folder) and whether it may replace files it wrote before.
struct Args {
  std::filesystem::path out = ".";
  bool force = false;
};

inline Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--force")
      a.force = true;
    else if (!s.empty() && s[0] == '-')
      throw sw::ArgumentError(s + ": unknown option (usage: " + argv[0] + " [OUT_DIR] [--force])");
    else
      a.out = s;
  }
  std::filesystem::create_directories(a.out);
  return a;
}

}  // namespace example
