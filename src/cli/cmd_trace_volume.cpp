// Placeholder until the volume walker lands (issue 4): refuses clearly instead of guessing.
#include "trace_dispatch.hpp"

#include <spacewalk/core/error.hpp>

namespace sw::cli {
int trace_volume_command(const TraceArgs& args, const SimplicialComplex& mesh) {
  throw ArgumentError(args.mesh + ": walking volumes is not implemented yet");
}
}  // namespace sw::cli
