// Bulk walks (walk_many, trace_many): many independent walks in lockstep on one thread.
#include <spacewalk/walk/bulk.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/walk/detail/lift.hpp>
#include <spacewalk/walk/detail/walk_lanes.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace sw::walk {
using detail::FastLane;
using detail::FastLaneT;
using detail::WalkRun;

namespace {
// Sixteen walks in flight (bench_trace: fewer overlap fewer misses, more add bookkeeping;
// docs/BENCHMARKS.md): each round a lane finishes the crossing it decided last round (its
// record was prefetched then) and decides the next, so up to sixteen misses overlap.
constexpr int kLanes = 16;

/// The lanes' loop: fill(k) puts the next walk into slot k (false: none left), advance(k) runs
/// its general code until it has a plain crossing pending (true) or no walk is left for the
/// slot. The inner loop visits only the lanes in fast mode, each with a crossing pending
/// (decided, its record prefetched a round earlier): it finishes that crossing and decides the
/// next; the rest of a walk (start, vertices, reflections, the end) runs out of line in
/// `advance`.
template <class Lane, class Fill, class Advance>
void drive_lanes(Lane (&lanes)[kLanes], std::optional<WalkRun<true>> (&runs)[kLanes],
                 const long long (&n0)[kLanes], Fill&& fill, Advance&& advance) {
  int fast[kLanes];
  int nfast = 0;
  for (int k = 0; k < kLanes; ++k)
    if (fill(k) && advance(k)) fast[nfast++] = k;
  while (nfast > 0) {
    for (int i = 0; i < nfast;) {
      const int k = fast[i];
      Lane& lane = lanes[k];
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

}  // namespace

void walk_many(const WalkMesh& wm, std::span<WalkState> states, double length,
               const WalkOptions& opt, std::span<WalkStats> stats) {
  if (states.size() != stats.size()) throw ArgumentError("walk_many: one WalkStats per WalkState");
  const WalkMesh::Record* recs = wm.records();
  std::optional<WalkRun<true>> runs[kLanes];
  FastLane lanes[kLanes];
  long long n0[kLanes] = {};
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
  drive_lanes(lanes, runs, n0, fill, advance);
}

namespace {

/// One walk's path after its start, lifted as it is recorded: the point of every segment end
/// in R^N and the face it was reached in. The lanes record plain crossings directly
/// (FastLaneT<PathLog>), the general code through the observer interface; the buffers keep
/// their capacity from walk to walk. kN: N, or 0 for N known only at run time.
///
/// The points are those of WalkMesh::point_into(): a plain crossing's point is the two-term sum
/// over the crossed edge's ends (detail::lift_edge_point), or the three-term one where that
/// cannot tell the sign of a zero. Lifting in the lane, not after the walk: the new
/// face's vertex indices were prefetched with its record, and its vertices are mostly in
/// cache, since the neighbouring lanes (neighbouring members of a family) have just passed
/// the same faces.
template <int kN>
class PathLog final : public WalkObserver {
 public:
  static constexpr bool kRecords = true;

  /// \param cancel  looked at every kCancelEvery points recorded (may be null)
  PathLog(const SimplicialComplex& m, const Cancel* cancel)
      : simp_(m.simplices().data()),
        pos_(m.positions().data()),
        n_(kN > 0 ? kN : m.ambient_dimension()),
        cancel_(cancel),
        until_look_(cancel ? kCancelEvery : std::numeric_limits<long long>::max()) {}

  /// The face of the next crossing (its vertices are read one round later).
  void prefetch(Index g) const { __builtin_prefetch(simp_ + 3 * size_t(g)); }
  /// A plain crossing from face f into g through g's local edge e, at barycentrics b1, b0 of
  /// g's locals (e+1)%3, (e+2)%3 (the point walk() tells an observer as SurfacePoint{f, b}
  /// with b[x] = 0 for the edge x of f it left, over the same two vertices).
  void crossing(Index f, Index g, int e, double b1, double b0) {
    const int n = kN > 0 ? kN : n_;
    double* p = push(f);
    const Index* t = simp_ + 3 * size_t(g);
    const Index v1 = t[detail::kNext3[e]], v0 = t[detail::kPrev3[e]];
    if (!detail::lift_edge_point<kN>(pos_ + size_t(n) * size_t(v1), pos_ + size_t(n) * size_t(v0),
                                     b1, b0, p, n)) [[unlikely]] {  // three terms, in f
      const Index* tf = simp_ + 3 * size_t(f);
      double b[3];
      for (int i = 0; i < 3; ++i) b[i] = tf[i] == v1 ? b1 : tf[i] == v0 ? b0 : 0.0;
      three(p, tf, b);
    }
  }
  void reached(const SurfacePoint& q) override {
    double* p = push(q.face);
    three(p, simp_ + 3 * size_t(q.face), q.bary.data());
  }
  bool wants_crossings() const override { return false; }

  size_t size() const { return size_t(fend_ - faces_.data()); }
  const double* points() const { return points_.data(); }
  const Index* faces() const { return faces_.data(); }
  void clear() {
    fend_ = faces_.data();
    pend_ = points_.data();
  }

 private:
  double* push(Index face) {
    if (--until_look_ == 0) [[unlikely]]
      look();
    if (fend_ == fcap_) grow();
    *fend_++ = face;
    double* p = pend_;
    pend_ += kN > 0 ? kN : n_;
    return p;
  }
  [[gnu::noinline]] void look() {
    until_look_ = kCancelEvery;
    cancel_->check();
  }
  [[gnu::noinline]] void grow() {
    const size_t used = size(), cap = std::max<size_t>(1024, 2 * faces_.size());
    faces_.resize(cap);
    points_.resize(cap * size_t(kN > 0 ? kN : n_));
    fend_ = faces_.data() + used;
    fcap_ = faces_.data() + cap;
    pend_ = points_.data() + used * size_t(kN > 0 ? kN : n_);
  }
  void three(double* p, const Index* t, const double* b) const {
    const int n = kN > 0 ? kN : n_;
    const double *a = pos_ + size_t(n) * size_t(t[0]), *c = pos_ + size_t(n) * size_t(t[1]),
                 *d = pos_ + size_t(n) * size_t(t[2]);
    for (int i = 0; i < n; ++i) p[i] = b[0] * a[i] + b[1] * c[i] + b[2] * d[i];
  }
  const Index* simp_;
  const double* pos_;
  int n_;
  std::vector<double, UninitAllocator<double>> points_;
  std::vector<Index, UninitAllocator<Index>> faces_;
  Index *fend_ = nullptr, *fcap_ = nullptr;
  double* pend_ = nullptr;
  const Cancel* cancel_;
  long long until_look_;  // points to record before the next look at cancel_
};

/// Walks of one chunk of trace_many(): the state each lane advances, the log of its path,
/// and whether it is over (paths are emitted in the order of the starts).
template <int kN>
struct Walk {
  WalkState st;
  WalkStats stats;
  SurfacePoint start;
  PathLog<kN>* log = nullptr;
  bool done = false;
};

// Starts traced per chunk: bounds the per-walk state (~200 bytes each) for a family of a
// million members, at the cost of the lanes draining once per chunk.
constexpr size_t kChunk = 4096;
// Walks after which trace_many() reserves the arrays for all of them at the rate so far.
constexpr size_t kEstimateAfter = 64;

/// trace_many() for N = kN (0: any N), after its checks.
template <int kN>
void trace_many_n(const WalkMesh& wm, std::span<const TraceStart> starts, const WalkOptions& opt,
                  WalkPaths& out, const Cancel* cancel) {
  PathArrays& pa = out.arrays;
  const int n = wm.dimension();
  const SimplicialComplex& m = wm.mesh();
  const size_t total = starts.size();
  out.lengths.reserve(out.lengths.size() + total);
  out.crossings.reserve(out.crossings.size() + total);
  out.stopped.reserve(out.stopped.size() + total);
  pa.offsets.reserve(pa.offsets.size() + total);
  const size_t points0 = pa.num_points();

  std::vector<std::unique_ptr<PathLog<kN>>> logs;
  std::vector<PathLog<kN>*> free_logs;
  auto acquire = [&]() {
    if (free_logs.empty()) {
      logs.push_back(std::make_unique<PathLog<kN>>(m, cancel));
      return logs.back().get();
    }
    PathLog<kN>* l = free_logs.back();
    free_logs.pop_back();
    l->clear();
    return l;
  };
  size_t emitted = 0;
  long long unlooked = 0;  // crossings since the last look at `cancel`
  // The path of a finished walk into `out`: the start point as trace_geodesic() lifts it,
  // the segment ends, their faces and the face it ends in.
  auto emit = [&](const Walk<kN>& w) {
    const size_t m_ends = w.log->size(), p0 = pa.num_points(), np = m_ends + 1;
    if (++emitted == kEstimateAfter && total > kEstimateAfter) {
      const double rate = double(p0 + np - points0) / double(kEstimateAfter);
      const size_t expect = p0 + np + size_t(rate * double(total - kEstimateAfter) * 1.125);
      grow_huge(pa.points, expect * size_t(n));
      grow_huge(pa.faces, expect);
    }
    grow_huge(pa.points, (p0 + np) * size_t(n));
    grow_huge(pa.faces, p0 + np);
    pa.points.resize((p0 + np) * size_t(n));
    pa.faces.resize(p0 + np);
    double* x = pa.points.data() + p0 * size_t(n);
    wm.point_into(w.start, x);
    std::copy_n(w.log->points(), m_ends * size_t(n), x + n);
    std::copy_n(w.log->faces(), m_ends, pa.faces.data() + p0);
    pa.faces[p0 + m_ends] = w.st.at.face;
    pa.offsets.push_back(std::int64_t(p0 + np));
    out.lengths.push_back(w.stats.walked);
    out.crossings.push_back(w.stats.crossings);
    out.stopped.push_back(w.stats.stopped);
  };

  const WalkMesh::Record* recs = wm.records();
  using RecLane = FastLaneT<PathLog<kN>>;
  std::vector<Walk<kN>> walks(std::min(total, kChunk));
  for (size_t base = 0; base < total; base += kChunk) {
    const size_t end = std::min(total, base + kChunk);
    for (size_t i = base; i < end; ++i) {  // as trace_geodesic() prepares its walk
      Walk<kN>& w = walks[i - base];
      const TraceStart& s = starts[i];
      w = Walk<kN>{};
      w.st.at = SurfacePoint{s.at.face, normalized_bary(s.at.bary)};
      w.st.direction = s.direction.normalized();
      w.st.reference = w.st.direction;
      w.start = w.st.at;
    }
    size_t flushed = base;
    auto finish = [&](size_t i) {
      walks[i - base].done = true;
      for (; flushed < end && walks[flushed - base].done; ++flushed) {
        Walk<kN>& w = walks[flushed - base];
        unlooked += w.stats.crossings;
        emit(w);
        free_logs.push_back(w.log);
      }
    };
    std::optional<WalkRun<true>> runs[kLanes];
    RecLane lanes[kLanes];
    size_t cur[kLanes] = {};
    long long n0[kLanes] = {};
    size_t next = base;
    // As walk_many(), each walk with its log as the observer of the general code.
    auto fill = [&](int k) {
      runs[k].reset();
      while (next < end) {
        if (cancel && unlooked >= kCancelEvery) {
          unlooked = 0;
          cancel->check();
        }
        const size_t i = next++;
        Walk<kN>& w = walks[i - base];
        w.log = acquire();
        runs[k].emplace(WalkRun<true>{wm, w.st, opt, w.log, w.stats});
        cur[k] = i;
        if (runs[k]->start(starts[i].length)) return true;
        runs[k].reset();
        finish(i);
      }
      return false;
    };
    auto advance = [&](int k) {
      for (;;) {
        WalkRun<true>& run = *runs[k];
        if (!run.segment()) {
          finish(cur[k]);
          if (!fill(k)) return false;
          continue;
        }
        if (run.entry < 0) continue;
        RecLane& lane = lanes[k];
        lane.load(recs, run.st, run.entry, run.remaining, run.stats, run.crossing_limit);
        lane.log = walks[cur[k] - base].log;
        n0[k] = lane.n;
        if (lane.leave()) return true;
        run.entry = -1;
      }
    };
    drive_lanes(lanes, runs, n0, fill, advance);
  }
}

}  // namespace

void trace_many(const WalkMesh& wm, std::span<const TraceStart> starts, const WalkOptions& opt,
                WalkPaths& out, const Cancel* cancel) {
  for (const TraceStart& s : starts) {  // trace_geodesic()'s checks, before any walk
    if (s.at.face < 0 || s.at.face >= wm.num_faces())
      throw ArgumentError("start face " + std::to_string(s.at.face) + " out of range (mesh has " +
                          std::to_string(wm.num_faces()) + " faces)");
    if (!(s.length >= 0) || !std::isfinite(s.length))
      throw ArgumentError("the length must be finite and >= 0");
    if (!s.direction.allFinite() || s.direction.norm() == 0)
      throw ArgumentError("direction must be finite and nonzero");
    (void)normalized_bary(s.at.bary);
  }
  PathArrays& pa = out.arrays;
  const int n = wm.dimension();
  if (pa.dimension == 0 && pa.num_points() == 0) pa.dimension = n;
  if (pa.dimension != n)
    throw ArgumentError("trace_many: the paths hold points of R^" + std::to_string(pa.dimension) +
                        ", the mesh lives in R^" + std::to_string(n));
  if (n == 3)
    trace_many_n<3>(wm, starts, opt, out, cancel);
  else if (n == 4)
    trace_many_n<4>(wm, starts, opt, out, cancel);
  else
    trace_many_n<0>(wm, starts, opt, out, cancel);
}

}  // namespace sw::walk
