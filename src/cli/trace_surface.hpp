#pragma once
/// \file trace_surface.hpp
/// Shared by `spacewalk trace` (K = 2) and `spacewalk family`: trace flags, start resolution
/// and output for surface walks.
#include "trace_dispatch.hpp"

#include <spacewalk/walk/trace.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace sw::cli {

/// Add the trace flags shared by `trace` and `family` to `sub`, storing into `a`; the
/// curve-only flags (--curve-mode, --nd-choice, --frenet) only when `curves`.
void add_trace_flags(CLI::App& sub, const std::shared_ptr<TraceArgs>& a, bool curves);

/// Record in args.given the long names of the flags given on the command line.
void record_given_flags(const CLI::App& sub, TraceArgs& args);

/// Set args.format from the extension of -o when --format is not given (json without -o or
/// for an extensionless name).
/// \throw ArgumentError for an unknown extension without --format, or a --format that
///        contradicts a known extension
void resolve_output_format(TraceArgs& args);

/// Open the mesh named by args (file or shape spec) with --homogeneous / --weld.
SimplicialComplex open_trace_mesh(const TraceArgs& args);

/// The start point and layout direction of a surface walk from --start / --start-point and
/// --direction / --angle. \throw ArgumentError with a message naming the flag
void resolve_surface_start(const TraceArgs& args, const walk::WalkMesh& wm, walk::SurfacePoint& at,
                           Vec2& direction);

/// TraceOptions from the flags. \throw ArgumentError on bad values
walk::TraceOptions surface_trace_options(const TraceArgs& args);

}  // namespace sw::cli
