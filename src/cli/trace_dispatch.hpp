#pragma once
/// \file trace_dispatch.hpp
/// `spacewalk trace` parses its flags once (cmd_trace.cpp) and dispatches on the simplex
/// dimension of the mesh: surfaces (K=2) in cmd_trace.cpp, curves (K=1) in
/// cmd_trace_curve.cpp, 3-manifolds (K=3) in cmd_trace_volume.cpp.
#include "command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/vocabulary.hpp>
#include <spacewalk/walk/volume.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sw::cli {

/// Edges one path may cross before the walk is refused: a path of a million points is about
/// 100 MB of JSON, and a mistyped length (1e12) must not run for ever.
inline constexpr long long kDefaultMaxCrossings = 1'000'000;

/// Output above which a walk warns about its size before writing.
inline constexpr double kLargeOutputBytes = 64e6;

/// A --direction leaning further than this out of the start triangle's plane (degrees) is
/// warned about with its angle (a smooth tangent direction on a coarse mesh leans a few
/// degrees); beyond kMaxDirectionTiltDeg it is more normal than tangent and refused.
inline constexpr double kWarnDirectionTiltDeg = 5.0;
inline constexpr double kMaxDirectionTiltDeg = 45.0;

struct TraceArgs {
  std::string mesh;                 ///< file or shape spec
  std::string start;                ///< "F:b0,b1,b2" (surface), "SEG:t" (curve), "T:b0..b3"
  std::vector<double> start_point;  ///< --start-point x1,...,xN (nearest mesh point)
  std::vector<double> direction;    ///< --direction v1,...,vN (ambient, projected)
  std::optional<double> angle_deg;  ///< --angle DEG
  double length = 1.0;              ///< --length L (negative walks backwards on curves)
  std::string mode = "facet";       ///< --mode facet|smooth
  int strategy = 1;                 ///< --strategy 1|2|3 (N-D frame alternative, §3)
  std::string boundary = "stop";    ///< --boundary stop|reflect
  bool frames = false;              ///< --frames: frame after every crossing
  std::string format;               ///< --format json|csv|obj|vect|vtk ("" = from -o's extension)
  std::string output;               ///< -o FILE ("" = stdout)
  bool force = false;               ///< --force overwrite
  bool homogeneous = false;         ///< --homogeneous (4OFF)
  WeldOption weld;                  ///< --weld [TOL]
  long long max_crossings = kDefaultMaxCrossings;  ///< --max-crossings (per path)
  // curves
  std::string curve_mode = "3d-3d";  ///< --curve-mode 2d-tangent|3d-2d|3d-3d
  int nd_choice = 1;                 ///< --nd-choice 1|2|3
  bool frenet = false;               ///< --frenet
  std::set<std::string> given;       ///< long names of the flags given (record_given_flags)
};

/// "S:x0,x1,..." (the --start of every walker) -> simplex index S, checked against `count`,
/// and the numbers after the colon. `syntax` is shown when the colon is missing; `noun`
/// ("triangle", "segment", "tetrahedron") and `coords` ("barycentric", "parameter") name
/// the parts in the messages. Implemented in cmd_trace_curve.cpp.
/// \throw ArgumentError for a missing colon, a non-number, or S out of range
Index parse_start_spec(const std::string& spec, Index count, const std::string& syntax,
                       const std::string& noun, const std::string& coords,
                       std::vector<double>& numbers);

/// The error of a walk that reached --max-crossings after walking `walked` of `requested`.
ArgumentError max_crossings_error(const TraceArgs& args, long long crossings, double walked);

/// Refuse the flags that do not apply to a mesh of simplex dimension `k` (curve-only flags on
/// a surface, --boundary reflect or --mode smooth on a 3-manifold, ...) and the combinations
/// the output format cannot hold (--frames without JSON).
/// \throw ArgumentError naming the flag and why
void check_trace_flags(const TraceArgs& args, int k);

/// Print a warning when `points` path points of dimension `n` in `format` make an output of
/// more than about 64 MB (an estimate from the bytes per coordinate of the format).
void warn_large_output(const TraceArgs& args, long long points, int n);

/// The start of a 3-manifold walk from --start T:b0,b1,b2,b3 or --start-point (the
/// tetrahedron containing the point); the direction is left empty. In cmd_trace_volume.cpp.
/// \throw ArgumentError for both or neither, a bad spec, a point in no tetrahedron
walk::VolumeStart volume_start(const TraceArgs& args, const walk::VolumeWalker& w);
/// The text formats' view of the paths of walk results (any K).
std::vector<io::PathView> path_views(const std::vector<const walk::WalkResult*>& rs);

/// Write one walk result of any K to args.output (standard output when empty) in
/// args.format: json (walk::trace_to_json), csv, obj, vect or vtk (io::write_paths).
/// \throw ArgumentError for a format that cannot hold the path; FileExistsError, IoError as
///        io::write_output
void write_trace_output(const TraceArgs& args, const walk::WalkResult& r);

/// Implemented in cmd_trace_curve.cpp / cmd_trace_volume.cpp. Return the exit code.
int trace_curve_command(const TraceArgs& args, const SimplicialComplex& mesh);
int trace_volume_command(const TraceArgs& args, const SimplicialComplex& mesh);

}  // namespace sw::cli
