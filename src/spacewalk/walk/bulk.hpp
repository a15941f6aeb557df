#pragma once
/// \file bulk.hpp
/// Bulk walks: many independent surface walks advanced together on one thread, for the
/// throughput of large batches of traces (the engine itself is walk() in surface.hpp), with or
/// without their paths recorded.
#include <spacewalk/core/path_arrays.hpp>
#include <spacewalk/walk/cancel.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/vocabulary.hpp>

#include <span>
#include <vector>

namespace sw::walk {

/// Several independent walks without observer, advanced in lockstep (throughput of
/// bulk traces). The result is exactly that of walk(wm, states[i], length, opt, nullptr,
/// stats[i]) for every i (bit for bit: the same arithmetic, interleaved); it is faster on
/// meshes larger than the cache because the walks' cache misses overlap, where one walk's
/// chain face → neighbour → next face is a sequence of dependent loads.
/// \param states  starts; on return the ends (each as in walk())
/// \param stats   one per state, accumulated (not reset)
/// \throw ArgumentError if the spans differ in size, or as walk() for an invalid start (the
///        walks before it are done, the others untouched or partly done)
/// \param wm      the surface
/// \param length  the length each walk goes (as in walk())
/// \param opt     the walking options, the same for every walk
void walk_many(const WalkMesh& wm, std::span<WalkState> states, double length,
               const WalkOptions& opt, std::span<WalkStats> stats);

/// One geodesic of trace_many(): where, which way (a layout direction of at.face, any
/// length) and how far.
struct TraceStart {
  SurfacePoint at;              ///< where the geodesic starts
  Vec2 direction = Vec2(1, 0);  ///< which way, in at.face's layout; any nonzero length
  double length = 0;            ///< how far it goes (finite, >= 0)
};

/// Recorded paths of many walks: their points and faces (path_arrays.hpp) and, per path,
/// the arc length walked, the edges crossed and why the walk stopped.
struct WalkPaths {
  PathArrays arrays;                 ///< the points and faces of every path
  std::vector<double> lengths;       ///< per path, the arc length walked
  std::vector<long long> crossings;  ///< per path, the edges crossed
  std::vector<StopReason> stopped;   ///< per path, why the walk stopped

  /// \return the number of paths
  size_t size() const { return lengths.size(); }
  /// No paths; the storage is kept for the next use.
  void clear() {
    arrays.clear();
    lengths.clear();
    crossings.clear();
    stopped.clear();
  }
};

/// Trace many straightest geodesics on one thread through walk_many()'s lanes and record
/// their paths. For every start the path (start point, every segment end), its faces, the
/// face it ends in, the length walked, the crossings and the stop reason are those of
/// trace_geodesic(wm, s.at, s.direction, o) with o.length = s.length, o.walk = opt, the path
/// recorded and no view frame (trace.hpp), bit for bit; the crossings are recorded by the
/// lanes themselves (no observer call) and lifted to R^N after each walk.
/// \param wm      the surface
/// \param starts  the geodesics; their paths are appended to `out` in this order
/// \param opt     the walking options, the same for every geodesic
/// \param out     paths appended (its dimension is set to wm.dimension() when it has none)
/// \param cancel  looked at every kCancelEvery crossings of a walk, and before a walk starts
///                once kCancelEvery crossings have been made since the last look (may be null)
/// \throw ArgumentError, before any walk, for a start as trace_geodesic() refuses it (face
///        out of range, a direction that is not finite and nonzero, a length that is not
///        finite and >= 0), or when `out` holds paths of another dimension; Cancelled
void trace_many(const WalkMesh& wm, std::span<const TraceStart> starts, const WalkOptions& opt,
                WalkPaths& out, const Cancel* cancel = nullptr);

}  // namespace sw::walk
