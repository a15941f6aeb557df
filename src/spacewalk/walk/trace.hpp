#pragma once
/// \file trace.hpp
/// The library entry points for whole geodesics on surfaces: one trace (options in, result
/// out) and families of traces (Figures 8–10 of the paper), traced in parallel.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/walk/bulk.hpp>
#include <spacewalk/walk/cancel.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/vocabulary.hpp>

#include <functional>
#include <optional>
#include <span>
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
  /// Looked at every kCancelEvery crossings (the walk throws Cancelled when it is set).
  const Cancel* cancel = nullptr;
};

/// What a surface trace reports: the walk result of every K (vocabulary.hpp), with
/// simplex_dimension 2, the faces as simplices, `frame` when compute_frame (has_frame),
/// `frames` when record_frames, holonomy_angle, reflections, non_manifold_crossings and the
/// first 1000 vertex hits (JSON keys in README.md).
using TraceResult = WalkResult;

/// Trace one straightest geodesic.
/// \param wm         precomputed mesh
/// \param start      start point (barycentrics renormalised)
/// \param direction  unit direction in start.face's layout (see WalkMesh::project,
///                   WalkMesh::direction_at_angle)
/// \param opt        options
/// \param tangents   required when opt.mode == smooth
/// \param frames     required when opt.mode == frames (the surface's VertexFrames)
/// \throw ArgumentError on a bad start / direction / length, or a mode without its field;
///        Cancelled when opt.cancel is set
/// \return the walk: its end, path, counts, stop reason and (when asked) frames
TraceResult trace_geodesic(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                           const TraceOptions& opt, const TangentField* tangents = nullptr,
                           const VertexFrames* frames = nullptr);
/// The same into `out`, reusing its storage (a caller tracing many geodesics one after
/// another touches no fresh memory for their paths). Every field of `out` is rewritten.
/// \throw ArgumentError as above
/// \param wm         precomputed mesh
/// \param start      start point (barycentrics renormalised)
/// \param direction  unit direction in start.face's layout
/// \param opt        options
/// \param tangents   required when opt.mode == smooth
/// \param frames     required when opt.mode == frames
/// \param out        receives the result
void trace_geodesic(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                    const TraceOptions& opt, const TangentField* tangents,
                    const VertexFrames* frames, TraceResult& out);

/// A family of geodesics from one start (Figures 8–10).
struct FamilyOptions {
  /// The two kinds of family (Figures 8–10).
  enum class Kind {
    kFan /**< directions spread round one start */,
    kParallel               /**< starts along a perpendicular, directions parallel */
  } kind = Kind::kFan;      ///< fan or parallel lines
  int count = 8;            ///< number of geodesics (>= 1)
  double spread_deg = 360;  ///< fan: total angle covered (360: evenly all round)
  double spacing = 0.1;     ///< parallel: geodesic distance between neighbours
  int threads = 0;          ///< 0 = hardware concurrency
  TraceOptions trace;       ///< per geodesic
};

/// What trace_family() reports: every member and the totals.
struct FamilyResult {
  std::vector<TraceResult> paths;  ///< the members, in order k = 0 … count − 1
  long long crossings = 0;         ///< total over all paths
  double seconds = 0;              ///< wall-clock time of the tracing (reported, never asserted)
  /// CPU time of the tracing summed over the worker threads (CLOCK_THREAD_CPUTIME_ID): equal
  /// to the 1-thread figure when the work itself scales, whatever the machine's load.
  double cpu_seconds = 0;
  int threads = 1;  ///< worker threads the tracing used
  /// The mesh walked (set by Walkable; the JSON's "mesh", mesh_record.hpp), or null.
  std::shared_ptr<const MeshRecord> mesh;
};

/// Trace a family. Fan: directions start direction + spread·(k/(count−1) − ½) (or k·360/count
/// for a full turn). Parallel: start points at signed geodesic distance (k − (count−1)/2)·spacing
/// along the perpendicular, each continuing parallel to the start direction (the perpendicular
/// walk's end direction turned back by 90°).
/// \param tangents, frames  as trace_geodesic
/// \throw ArgumentError on count < 1, spacing <= 0, bad start
/// \param wm         precomputed mesh
/// \param start      the start point (fan: every member's; parallel: the middle line's)
/// \param direction  the start direction in start.face's layout (the middle of the fan)
/// \param opt        kind, count, spread or spacing, threads, the options of each trace
/// \return the members in order and the totals
FamilyResult trace_family(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                          const FamilyOptions& opt, const TangentField* tangents = nullptr,
                          const VertexFrames* frames = nullptr);

/// Receives members first, first + 1, … of a family, in order (trace_family_each).
using FamilyBatch = std::function<void(int first, std::span<const TraceResult> members)>;

/// trace_family() for a family that is written, not kept: the members are traced in batches
/// of `batch` (each batch in parallel, as trace_family) into results reused from batch to
/// batch, and each batch is handed to `each` in order, on the calling thread. The members are
/// those of trace_family(), bit for bit; memory stays at one batch.
/// \return the totals (`paths` empty); `seconds` and `cpu_seconds` count the tracing only,
///         not `each`
/// \throw as trace_family, or whatever `each` throws (the batches after it are not traced)
/// \param wm         precomputed mesh
/// \param start      as trace_family()
/// \param direction  as trace_family()
/// \param opt        as trace_family()
/// \param tangents   as trace_geodesic()
/// \param frames     as trace_geodesic()
/// \param each       receives each batch, in order
/// \param batch      members per batch (>= 1)
FamilyResult trace_family_each(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                               const FamilyOptions& opt, const TangentField* tangents,
                               const VertexFrames* frames, const FamilyBatch& each,
                               int batch = 256);

/// The paths of trace_family() (opt.trace.record_path, no view frame: a path does not depend
/// on the frame mode) into flat arrays, traced through trace_many()'s lanes: the same points,
/// faces, lengths, crossings and stop reasons, bit for bit, at the throughput of bulk walks.
/// Members are traced in order on one thread, or in runs of consecutive members on several.
/// \param wm         precomputed mesh
/// \param start      as trace_family()
/// \param direction  as trace_family()
/// \param opt        as trace_family()
/// \param out  the paths, member by member (cleared first)
/// \return the totals (`paths` empty); `seconds` and `cpu_seconds` count the tracing
/// \throw ArgumentError as trace_family()
FamilyResult trace_family_paths(const WalkMesh& wm, const SurfacePoint& start,
                                const Vec2& direction, const FamilyOptions& opt, WalkPaths& out);

/// Receives members first, first + 1, … of a family as flat arrays, in order
/// (trace_family_paths_each).
using FamilyPathsBatch = std::function<void(int first, const WalkPaths& members)>;

/// trace_family_paths() for a family that is written, not kept: the members are traced in
/// batches of `batch` into arrays reused from batch to batch and handed to `each` in order, on
/// the calling thread (one or more calls per batch), so memory stays at one batch.
/// \return the totals; `seconds` and `cpu_seconds` count the tracing only, not `each`
/// \throw as trace_family, or whatever `each` throws (the batches after it are not traced)
/// \param wm         precomputed mesh
/// \param start      as trace_family()
/// \param direction  as trace_family()
/// \param opt        as trace_family()
/// \param each       receives each batch, in order
/// \param batch      members per batch (clamped to [1, opt.count])
FamilyResult trace_family_paths_each(const WalkMesh& wm, const SurfacePoint& start,
                                     const Vec2& direction, const FamilyOptions& opt,
                                     const FamilyPathsBatch& each, int batch = 256);

}  // namespace sw::walk
