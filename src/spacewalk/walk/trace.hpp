#pragma once
/// \file trace.hpp
/// The library entry points for whole geodesics on surfaces: one trace (options in, result
/// out) and families of traces (Figures 8–10 of the paper), traced in parallel.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>

#include <optional>
#include <vector>

namespace sw::walk {

/// Options of trace_geodesic().
struct TraceOptions {
  double length = 1.0;                         ///< arc length to walk
  WalkOptions walk;                            ///< boundary / non-manifold policies
  FrameMode mode = FrameMode::kFacet;          ///< which plane the view frame keeps in x–y
  NdStrategy strategy = NdStrategy::kZWFirst;  ///< N ≥ 4 frame alternative (§3)
  /// Accumulate the view frame (final frame in the result). Off by default so bulk traces
  /// stay pure 2D arithmetic; the CLI turns it on (its JSON always has "frame").
  bool compute_frame = false;
  bool record_frames = false;  ///< the frame after every crossing (--frames)
  bool record_path = true;     ///< path points and faces
};

/// Everything a trace reports (JSON keys in docs/walk.md).
struct TraceResult {
  int dimension = 0;
  SurfacePoint start, end;
  Vec start_point, end_point;          ///< ambient
  Vec start_direction, end_direction;  ///< ambient unit tangents
  double length = 0, requested_length = 0;
  long long crossings = 0, vertex_hits = 0, reflections = 0, non_manifold_crossings = 0;
  StopReason stopped = StopReason::kLength;
  PointArray path;                ///< start, every crossing / vertex / reflection, end
  std::vector<Index> path_faces;  ///< face of segment k (path[k] → path[k+1])
  /// When the walk ends in its start face: signed angle (radians, in the start face's layout
  /// orientation) from the start direction to the parallel-transported start direction;
  /// by Gauss–Bonnet it is the enclosed angle deficit (mod 2π) for a closed loop.
  std::optional<double> holonomy_angle;
  bool has_frame = false;
  ViewFrame frame;              ///< final view frame (if compute_frame)
  std::vector<Mat> frames;      ///< after every crossing (if record_frames)
  std::vector<VertexHit> hits;  ///< details of the first 1000 vertex hits
};

/// Trace one straightest geodesic.
/// \param wm         precomputed mesh
/// \param start      start point (barycentrics renormalised)
/// \param direction  unit direction in start.face's layout (see WalkMesh::project,
///                   WalkMesh::direction_at_angle)
/// \param opt        options
/// \param tangents   required when opt.mode == smooth
/// \param frames     required when opt.mode == frames (the surface's VertexFrames)
/// \throw ArgumentError on a bad start / direction / length, or a mode without its field
TraceResult trace_geodesic(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                           const TraceOptions& opt, const TangentField* tangents = nullptr,
                           const VertexFrames* frames = nullptr);

/// A family of geodesics from one start (Figures 8–10).
struct FamilyOptions {
  enum class Kind { kFan, kParallel } kind = Kind::kFan;
  int count = 8;            ///< number of geodesics (>= 1)
  double spread_deg = 360;  ///< fan: total angle covered (360: evenly all round)
  double spacing = 0.1;     ///< parallel: geodesic distance between neighbours
  int threads = 0;          ///< 0 = hardware concurrency
  TraceOptions trace;       ///< per geodesic
};

struct FamilyResult {
  std::vector<TraceResult> paths;
  long long crossings = 0;  ///< total over all paths
  double seconds = 0;       ///< wall-clock time of the tracing (reported, never asserted)
  /// CPU time of the tracing summed over the worker threads (CLOCK_THREAD_CPUTIME_ID): equal
  /// to the 1-thread figure when the work itself scales, whatever the machine's load.
  double cpu_seconds = 0;
  int threads = 1;
};

/// Trace a family. Fan: directions start direction + spread·(k/(count−1) − ½) (or k·360/count
/// for a full turn). Parallel: start points at signed geodesic distance (k − (count−1)/2)·spacing
/// along the perpendicular, each continuing parallel to the start direction (the perpendicular
/// walk's end direction turned back by 90°).
/// \param tangents, frames  as trace_geodesic
/// \throw ArgumentError on count < 1, spacing <= 0, bad start
FamilyResult trace_family(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                          const FamilyOptions& opt, const TangentField* tangents = nullptr,
                          const VertexFrames* frames = nullptr);

}  // namespace sw::walk
