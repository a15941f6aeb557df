// `spacewalk trace MESH ...`: one straightest geodesic on a curve, surface or 3-manifold. The
// flags become a walk::TraceRequest (walk_args.cpp); the library checks, budgets and walks it.
#include "command.hpp"
#include "walk_args.hpp"

#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/result_json.hpp>

#include <memory>

namespace sw::cli {
namespace {

int run_trace(TraceArgs& args) {
  resolve_output(args);
  const std::unique_ptr<walk::Walkable> w = open_walkable(args);
  walk::TraceRequest t = trace_request(args);
  InterruptibleWalk interrupt;
  t.cancel = &interrupt.cancel;
  std::vector<std::string> warnings;
  const walk::WalkResult r = w->trace(t, &warnings);
  print_warnings(warnings);
  warn_large_output(args, (long long)r.path.size(), r.dimension);
  if (args.format == "json")
    io::write_json_output(args.output, walk::trace_to_json(r), args.force);
  else
    io::write_paths_output(args.output, args.format, path_views({&r}), args.force);
  return 0;
}

}  // namespace
}  // namespace sw::cli

SW_COMMAND("trace", "Walk one straightest geodesic on a curve, surface or 3-manifold", 30,
           [](CLI::App& sub) {
             auto args = std::make_shared<sw::cli::TraceArgs>();
             sw::cli::add_trace_flags(sub, args, true);
             return [args, &sub]() -> int {
               sw::cli::record_given_flags(sub, *args);
               return sw::cli::run_trace(*args);
             };
           });
