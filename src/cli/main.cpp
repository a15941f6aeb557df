// spacewalk: command-line entry point. Subcommands live in cmd_*.cpp (see command.hpp).
#include "command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/version.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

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
  auto& reg = sw::cli::registry();
  std::sort(reg.begin(), reg.end(), [](auto& a, auto& b) { return a.order < b.order; });
  std::function<int()> run;
  for (auto& spec : reg) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    auto fn = spec.setup(*sub);
    sub->callback([&run, fn] { run = fn; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return run ? run() : 0;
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
