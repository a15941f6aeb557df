#pragma once
/// \file walk_args.hpp
/// The flags `spacewalk trace`, `family` and `haptic` share, turned into the library's walk
/// requests (walk/walkable.hpp: every rule, the budget and the walking live there), and the
/// output of a walk.
#include "command.hpp"

#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sw::cli {

/// Output above which a walk warns about its size before writing.
inline constexpr double kLargeOutputBytes = 64e6;

struct TraceArgs {
  std::string mesh;                 ///< file or shape spec
  std::string start;                ///< "F:b0,b1,b2" (surface), "SEG:t" (curve), "T:b0..b3"
  std::vector<double> start_point;  ///< --start-point x1,...,xN (nearest mesh point)
  std::vector<double> direction;    ///< --direction v1,...,vN (ambient, projected)
  std::optional<double> angle_deg;  ///< --angle DEG
  double length = 1.0;              ///< --length L (negative walks backwards on curves)
  std::string mode = "facet";       ///< --mode facet|smooth|frames
  int strategy = 1;                 ///< --strategy 1|2|3 (N-D frame alternative, §3)
  std::string boundary = "stop";    ///< --boundary stop|reflect
  bool frames = false;              ///< --frames: frame after every crossing
  std::string format;               ///< --format json|csv|obj|vect|vtk ("" = from -o's extension)
  std::string output;               ///< -o FILE ("" = stdout)
  bool force = false;               ///< --force overwrite
  bool homogeneous = false;         ///< --homogeneous (4OFF)
  WeldOption weld;                  ///< --weld [TOL]
  long long max_crossings = walk::kDefaultMaxCrossings;  ///< --max-crossings (the call's)
  // curves
  std::string curve_mode = "3d-3d";  ///< --curve-mode 2d-tangent|3d-2d|3d-3d|screen-2d
  int nd_choice = 1;                 ///< --nd-choice 1|2|3
  bool frenet = false;               ///< --frenet
  std::set<std::string> given;       ///< long names of the flags given (record_given_flags)
};

/// "--" + word: the command line's spelling of an option in the library's messages.
std::string cli_spelling(std::string_view word);

/// Add the trace flags shared by `trace` and `family` to `sub`, storing into `a`; the
/// curve-only flags (--curve-mode, --nd-choice, --frenet) only when `curves`.
void add_trace_flags(CLI::App& sub, const std::shared_ptr<TraceArgs>& a, bool curves);

/// Record in args.given the long names of the flags given on the command line.
void record_given_flags(const CLI::App& sub, TraceArgs& args);

/// Set args.format from the extension of -o when --format is not given (json without -o or
/// for an extensionless name), and refuse an existing -o without --force.
/// \throw ArgumentError for an unknown extension without --format, or a --format that
///        contradicts a known extension; FileExistsError
void resolve_output(TraceArgs& args);

/// Open the mesh named by args (file or shape spec) with --homogeneous / --weld, as a
/// Walkable that names options the command line's way.
/// \throw as open_mesh
std::unique_ptr<walk::Walkable> open_walkable(const TraceArgs& args);

/// "S:x0,x1,..." (the --start of every walker) into a simplex number and its numbers.
/// \throw ArgumentError for a missing colon or a part that is not a number
walk::StartRequest parse_start(const std::string& spec);

/// The request of `spacewalk trace` (and the start of `family`, `haptic`) from the flags:
/// only the settings given are set, so the library refuses those that do not apply.
/// \throw ArgumentError for a bad --start, or --frames without JSON output
walk::TraceRequest trace_request(const TraceArgs& args);

/// Print the library's warnings ("spacewalk: warning: ...").
void print_warnings(const std::vector<std::string>& warnings);

/// Print a warning when `points` path points of dimension `n` in `format` make an output of
/// more than about 64 MB (an estimate from the bytes per coordinate of the format).
void warn_large_output(const TraceArgs& args, long long points, int n);

/// The text formats' view of the paths of walk results (any K).
std::vector<io::PathView> path_views(const std::vector<const walk::WalkResult*>& rs);

/// Stops the walks of its lifetime on SIGINT (their Cancel is `cancel`); the previous
/// handler is back afterwards, and a second Ctrl-C ends the process at once.
class InterruptibleWalk {
 public:
  InterruptibleWalk();
  ~InterruptibleWalk();
  InterruptibleWalk(const InterruptibleWalk&) = delete;
  InterruptibleWalk& operator=(const InterruptibleWalk&) = delete;
  walk::Cancel cancel;
};

}  // namespace sw::cli
