#pragma once
// The command line every numbered example takes, and where its pictures go.
//   NNN_name [MESH] [--out DIR] [--force]
// MESH is a file or a built-in shape (`spacewalk shapes`), defaulting to the example's own;
// examples that draw write into --out (created; default: the current folder) and replace a
// picture they wrote before only with --force. example_support.py is the Python twin.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace example {

struct Args {
  std::string mesh;                 ///< file or shape spec
  std::filesystem::path out = ".";  ///< folder for the pictures (drawing examples only)
  bool force = false;               ///< replace pictures written before
};

/// Parse the command line; prints the help (exit 0) or the usage error (exit 2) and exits when
/// it cannot go on.
/// \param about         one line on what the example does (for --help)
/// \param default_mesh  the mesh when none is given
/// \param draws         whether the example writes pictures (then --out and --force exist)
inline Args parse_args(int argc, char** argv, const std::string& about,
                       const std::string& default_mesh, bool draws) {
  Args a;
  a.mesh = default_mesh;
  CLI::App app(about, std::filesystem::path(argv[0]).filename().string());
  app.add_option("mesh", a.mesh, "a mesh file or a built-in shape (default " + default_mesh + ")");
  if (draws) {
    app.add_option("--out", a.out, "folder for the pictures (created; default: the current one)");
    app.add_flag("--force", a.force, "replace pictures written before");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);  // --help, or a usage error (exit 2, as argparse)
  }
  if (draws) std::filesystem::create_directories(a.out);
  return a;
}

}  // namespace example
