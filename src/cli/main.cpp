// spacewalk: command-line entry point. Subcommands live in cmd_*.cpp (see command.hpp).
#include "command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/suggest.hpp>
#include <spacewalk/version.hpp>
#include <spacewalk/walk/cancel.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace sw::cli {
std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> r;
  return r;
}
}  // namespace sw::cli

int main(int argc, char** argv) {
  CLI::App app{
      "spacewalk: walk curves, surfaces and 3-manifolds in R^3, R^4 and beyond\n"
      "(Hanson & Ma, \"Space Walking\")."};
  app.set_version_flag("--version", std::string("spacewalk ") + sw::kVersion);
  app.require_subcommand(1);
  // Every failure is one line, like the errors the commands throw.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("spacewalk: error: ") + e.what() + " (see --help)\n";
  });
  auto& reg = sw::cli::registry();
  std::sort(reg.begin(), reg.end(), [](auto& a, auto& b) { return a.order < b.order; });
  std::function<int()> run;
  for (auto& spec : reg) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    auto fn = spec.setup(*sub);
    sub->callback([&run, fn] { run = fn; });
  }
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& spec : reg) names.push_back(spec.name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = sw::closest_name(argv[1], names);
      std::fprintf(stderr, "spacewalk: error: unknown command '%s'%s\n", argv[1],
                   near.empty() ? " (spacewalk --help lists them)"
                                : (" (did you mean '" + near + "'?)").c_str());
      return 1;
    }
  }
  const std::vector<std::string> args = sw::cli::normalized_arguments(argc, argv);
  std::vector<const char*> arg_ptrs;
  for (const auto& a : args) arg_ptrs.push_back(a.c_str());
  try {
    app.parse(int(arg_ptrs.size()), arg_ptrs.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return run ? run() : 0;
  } catch (const sw::walk::Cancelled&) {
    std::fprintf(stderr, "spacewalk: interrupted\n");
    return 130;  // the shell's code for a command ended by SIGINT
  } catch (const sw::FileExistsError& e) {
    std::fprintf(stderr, "spacewalk: error: %s (use -f/--force to overwrite)\n", e.what());
    return 1;
  } catch (const sw::Error& e) {
    std::fprintf(stderr, "spacewalk: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "spacewalk: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spacewalk: internal error: %s\n", e.what());
    return 2;
  }
}
