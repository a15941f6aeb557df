// Placeholder until the curve walker lands (issue 4): refuses clearly instead of guessing.
#include "trace_dispatch.hpp"

#include <spacewalk/core/error.hpp>

namespace sw::cli {
int trace_curve_command(const TraceArgs& args, const SimplicialComplex& mesh) {
  throw ArgumentError(args.mesh + ": walking curves is not implemented yet");
}
}  // namespace sw::cli
