#pragma once
/// \file command.hpp
/// Subcommand registry of the `spacewalk` executable. Each cmd_*.cpp registers itself with
/// a static SW_COMMAND(...) so commands can be added without editing main.cpp.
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
