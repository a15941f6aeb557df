// Bulk walks (walk_many): many independent walks in lockstep on one thread.
#include <spacewalk/walk/bulk.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/detail/walk_lanes.hpp>

#include <optional>

namespace sw::walk {
using detail::FastLane;
using detail::WalkRun;

void walk_many(const WalkMesh& wm, std::span<WalkState> states, double length,
               const WalkOptions& opt, std::span<WalkStats> stats) {
  if (states.size() != stats.size()) throw ArgumentError("walk_many: one WalkStats per WalkState");
  // Sixteen walks in flight (bench_trace: fewer overlap fewer misses, more add bookkeeping;
  // docs/BENCHMARKS.md): each round a lane finishes the crossing it decided last round (its
  // record was prefetched then) and decides the next, so up to sixteen misses overlap.
  constexpr int kLanes = 16;
  const WalkMesh::Record* recs = wm.records();
  std::optional<WalkRun<true>> runs[kLanes];
  FastLane lanes[kLanes];
  long long n0[kLanes] = {};
  // The lanes in fast mode, each with a crossing pending (decided, its record prefetched):
  // the inner loop runs over these only; the rest of a walk (start, vertices, reflections,
  // the end) runs out of line in `advance`.
  int fast[kLanes];
  int nfast = 0;
  size_t next = 0;
  // The next walk into slot k; false when there is none.
  auto fill = [&](int k) {
    runs[k].reset();
    while (next < states.size()) {
      const size_t i = next++;
      runs[k].emplace(WalkRun<true>{wm, states[i], opt, nullptr, stats[i]});
      if (runs[k]->start(length)) return true;
      runs[k].reset();
    }
    return false;
  };
  // General code for slot k until its walk can go on in fast mode (then true: the lane has a
  // pending crossing) or no walk is left for it.
  auto advance = [&](int k) {
    for (;;) {
      WalkRun<true>& run = *runs[k];
      if (!run.segment()) {
        if (!fill(k)) return false;
        continue;
      }
      if (run.entry < 0) continue;
      FastLane& lane = lanes[k];
      lane.load(recs, run.st, run.entry, run.remaining, run.stats, run.crossing_limit);
      n0[k] = lane.n;
      if (lane.leave()) return true;
      run.entry = -1;  // not a plain crossing: the state is untouched, the general code goes on
    }
  };
  for (int k = 0; k < kLanes; ++k)
    if (fill(k) && advance(k)) fast[nfast++] = k;
  while (nfast > 0) {
    for (int i = 0; i < nfast;) {
      const int k = fast[i];
      FastLane& lane = lanes[k];
      lane.enter();
      if (lane.leave()) {
        ++i;
        continue;
      }
      WalkRun<true>& run = *runs[k];
      lane.store(run.st, run.remaining, run.stats);
      if (lane.n > n0[k]) run.zero_run = 0;
      run.entry = -1;
      if (advance(k))
        ++i;
      else
        fast[i] = fast[--nfast];
    }
  }
}

}  // namespace sw::walk
