#pragma once
/// \file bulk.hpp
/// Bulk walks: many independent surface walks advanced together on one thread, for the
/// throughput of large batches of traces (the engine itself is walk() in surface.hpp).
#include <spacewalk/walk/surface.hpp>

#include <span>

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

}  // namespace sw::walk
