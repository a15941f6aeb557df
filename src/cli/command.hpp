#pragma once
/// \file command.hpp
/// Subcommand registry of the `spacewalk` executable. Each cmd_*.cpp registers itself with
/// a static SW_COMMAND(...) so commands can be added without editing main.cpp.
#include <spacewalk/mesh/complex.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sw::cli {

/// Adds the subcommand's options to `sub`; returns the function run when it is chosen.
/// The run function returns the process exit code.
using Setup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandSpec {
  std::string name;
  std::string description;
  Setup setup;
  int order;  ///< position in --help
};

std::vector<CommandSpec>& registry();

/// `--weld [TOL]`, the one spelling on every command that reads a mesh.
struct WeldOption {
  bool on = false;         ///< --weld given
  double tolerance = 0.0;  ///< its TOL; 0 = the default (BuildOptions::weld_tolerance)
};

/// Add `--weld [TOL]` to `sub`. Without TOL the default distance is used (1e-3 × the mean
/// edge length: docs/formats.md, "Welding"); TOL must be a positive number.
void add_weld_option(CLI::App& sub, WeldOption& weld);

/// The build options of a --weld choice.
BuildOptions build_options(const WeldOption& weld);

/// Add `-f,--force` (the one meaning of -f): allow replacing an existing `what`.
void add_force_flag(CLI::App& sub, bool& force, const std::string& what = "output file");

/// The command line with `--weld` followed by something other than a number (a mesh name, an
/// option, nothing) written `--weld=default`, so an optional TOL never swallows the MESH.
std::vector<std::string> normalized_arguments(int argc, const char* const* argv);

struct Registrar {
  Registrar(std::string name, std::string description, int order, Setup setup) {
    registry().push_back({std::move(name), std::move(description), std::move(setup), order});
  }
};

}  // namespace sw::cli

#define SW_CONCAT2(a, b) a##b
#define SW_CONCAT(a, b) SW_CONCAT2(a, b)
/// Register a subcommand: SW_COMMAND("info", "Describe a mesh", 10, [](CLI::App& a) {...})
/// Variadic so that commas inside the setup lambda (capture lists like [a, &sub]) are fine.
#define SW_COMMAND(name, desc, order, ...)                   \
  static ::sw::cli::Registrar SW_CONCAT(sw_cmd_, __LINE__) { \
    name, desc, order, __VA_ARGS__                           \
  }
