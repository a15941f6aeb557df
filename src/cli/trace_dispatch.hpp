#pragma once
/// \file trace_dispatch.hpp
/// `spacewalk trace` parses its flags once (cmd_trace.cpp) and dispatches on the simplex
/// dimension of the mesh: surfaces (K=2) in cmd_trace.cpp, curves (K=1) in
/// cmd_trace_curve.cpp, 3-manifolds (K=3) in cmd_trace_volume.cpp.
#include <spacewalk/mesh/complex.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sw::cli {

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
  std::string format = "json";      ///< --format json|csv|obj|vect
  std::string output;               ///< -o FILE ("" = stdout)
  bool force = false;               ///< --force overwrite
  bool homogeneous = false;         ///< --homogeneous (4OFF)
  bool weld = false;                ///< --weld
  // curves
  std::string curve_mode = "3d-3d";  ///< --curve-mode 2d-tangent|3d-2d|3d-3d
  int nd_choice = 1;                 ///< --nd-choice 1|2|3
  bool frenet = false;               ///< --frenet
};

/// "S:x0,x1,..." (the --start of every walker) -> simplex index S, checked against `count`,
/// and the numbers after the colon. `syntax` is shown when the colon is missing; `noun`
/// ("triangle", "segment", "tetrahedron") and `coords` ("barycentric", "parameter") name
/// the parts in the messages. Implemented in cmd_trace_curve.cpp.
/// \throw ArgumentError for a missing colon, a non-number, or S out of range
Index parse_start_spec(const std::string& spec, Index count, const std::string& syntax,
                       const std::string& noun, const std::string& coords,
                       std::vector<double>& numbers);

/// Implemented in cmd_trace_curve.cpp / cmd_trace_volume.cpp. Return the exit code.
int trace_curve_command(const TraceArgs& args, const SimplicialComplex& mesh);
int trace_volume_command(const TraceArgs& args, const SimplicialComplex& mesh);

}  // namespace sw::cli
