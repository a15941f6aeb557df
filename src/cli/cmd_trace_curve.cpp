// `spacewalk trace` on a curve (K = 1): parses the curve start, runs walk::CurveWalker and
// prints the trace (JSON keys as the surface trace, see docs/curves-and-volumes.md).
#include "trace_dispatch.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace sw::cli {

static double parse_start_number(const std::string& s, const std::string& what) {
  const char* b = s.data();
  const char* e = b + s.size();
  while (b < e && *b == ' ') ++b;
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v))
    throw ArgumentError(what + ": '" + s + "' is not a finite number");
  return v;
}

Index parse_start_spec(const std::string& spec, Index count, const std::string& syntax,
                       const std::string& noun, const std::string& coords,
                       std::vector<double>& numbers) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw ArgumentError("--start: expected " + syntax + ", got '" + spec + "'");
  const double s = parse_start_number(spec.substr(0, colon), "--start " + noun);
  if (s != std::floor(s) || s < 0 || s >= count)
    throw ArgumentError("--start: " + noun + " " + spec.substr(0, colon) +
                        " out of range (the mesh has " + std::to_string(count) + " " + noun +
                        "s, numbered from 0)");
  numbers.clear();
  const std::string rest = spec.substr(colon + 1);
  size_t pos = 0;
  while (true) {
    const size_t comma = rest.find(',', pos);
    numbers.push_back(parse_start_number(
        rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos),
        "--start " + coords));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return static_cast<Index>(s);
}

/// Vertex-frame control (§4): the frames of the result become the interpolated vertex frames
/// at the start, at every vertex crossed and at the end, row x along the way walked (the
/// frames the walker shows in `frames` mode).
static void use_vertex_frames(const SimplicialComplex& mesh, walk::CurveWalkResult& r) {
  const walk::VertexFrames vf(mesh);
  const auto view = [&](Index seg, double u, const Vec& forward, Mat& f) {
    vf.curve_frame_at(seg, u, f);
    if (f.row(0).dot(forward) < 0) {  // a half-turn in x–y: row x along the way walked
      f.row(0) *= -1.0;
      f.row(1) *= -1.0;
    }
  };
  view(r.start.simplex, r.start.bary[1], r.start_direction, r.start_frame.rotation);
  view(r.end.simplex, r.end.bary[1], r.end_direction, r.frame.rotation);
  for (size_t i = 0;
       i < r.frames.size() && i < r.crossed_vertices.size() && i + 1 < r.path.simplices.size();
       ++i) {
    const Index v = r.crossed_vertices[i], seg = r.path.simplices[i + 1];
    const auto s = mesh.simplex(seg);
    const double u = s[0] == v ? 0.0 : 1.0;
    // Leaving v along the new segment: towards its other vertex.
    const Vec forward = (u == 0.0 ? 1.0 : -1.0) * (mesh.position(s[1]) - mesh.position(s[0]));
    view(seg, u, forward, r.frames[i]);
  }
}

int trace_curve_command(const TraceArgs& args, const SimplicialComplex& mesh) {
  const int n = mesh.ambient_dimension();
  walk::CurveWalkOptions o;
  o.mode = walk::parse_curve_mode(args.curve_mode);
  o.frenet = args.frenet;
  o.nd_choice = args.nd_choice;
  o.record_frames = args.frames;
  o.max_crossings = args.max_crossings;
  if (args.angle_deg) throw ArgumentError("--angle is for surfaces; a curve has one direction");
  if (!std::isfinite(args.length)) throw ArgumentError("--length must be finite");
  walk::CurveStart st;
  if (!args.start.empty() && !args.start_point.empty())
    throw ArgumentError("give either --start or --start-point, not both");
  if (!args.start.empty()) {
    std::vector<double> nums;
    st.segment =
        parse_start_spec(args.start, mesh.num_simplices(), "SEG:t (segment, parameter in [0,1])",
                         "segment", "parameter", nums);
    if (nums.size() != 1)
      throw ArgumentError("--start: a curve start is SEG:t with one parameter, got " +
                          std::to_string(nums.size()) + " numbers");
    st.t = nums[0];
  } else if (!args.start_point.empty()) {
    if (int(args.start_point.size()) != n)
      throw ArgumentError("--start-point has " + std::to_string(args.start_point.size()) +
                          " coordinates, the curve lives in R^" + std::to_string(n));
    const walk::SimplexPoint p =
        walk::locate(mesh, Eigen::Map<const Vec>(args.start_point.data(), n));
    st.segment = p.simplex;
    st.t = p.bary[1];
  } else {
    throw ArgumentError("give a start: --start SEG:t or --start-point x1,...,xN");
  }
  if (!args.direction.empty()) {
    if (int(args.direction.size()) != n)
      throw ArgumentError("--direction has " + std::to_string(args.direction.size()) +
                          " components, the curve lives in R^" + std::to_string(n));
    st.up = Eigen::Map<const Vec>(args.direction.data(), n);  // spans the projection plane with T
  }
  walk::CurveWalker w(mesh, o);
  w.reset(st);
  walk::CurveWalkResult r = w.walk(args.length);
  if (r.stopped == walk::StopReason::kMaxCrossings)
    throw max_crossings_error(args, r.crossings, r.length);
  if (args.mode == "frames") use_vertex_frames(mesh, r);
  warn_large_output(args, (long long)r.path.size(), n);
  write_trace_output(args, r);
  return 0;
}

}  // namespace sw::cli
