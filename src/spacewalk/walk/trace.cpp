#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/core/parallel.hpp>
#include <spacewalk/walk/detail/lift.hpp>
#include <spacewalk/walk/trace.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <span>
#include <thread>  // hardware_concurrency

namespace sw::walk {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Records path points and faces, and forwards to the frame tracker.
struct Recorder : WalkObserver {
  const WalkMesh* wm = nullptr;
  TraceResult* out = nullptr;
  FrameTracker* frames = nullptr;
  bool record_path = true;
  const Cancel* cancel = nullptr;
  long long until_look = kCancelEvery;
  /// The path as surface points; lifted to R^N after the walk (finish()). Lifting reads the
  /// face's vertices: done inside the walk, those cache misses would sit on the walk's own
  /// chain of dependent loads; afterwards they are independent and overlap. The buffer is
  /// the thread's own and keeps its capacity from trace to trace (no reallocations while a
  /// path grows), and the path is then allocated once, start point included.
  std::vector<SurfacePoint>& points = scratch();
  static std::vector<SurfacePoint>& scratch() {
    thread_local std::vector<SurfacePoint> buffer;
    return buffer;
  }
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    if (frames) frames->crossed(f, i, g, j, at);
  }
  // A path alone needs only the segment ends: the engine keeps its fast loop.
  bool wants_crossings() const override { return frames != nullptr; }
  void reached(const SurfacePoint& p) override {
    if (cancel && --until_look == 0) {
      until_look = kCancelEvery;
      cancel->check();
    }
    if (record_path) points.push_back(p);
    if (frames) frames->reached(p);
  }
  /// The path: `start`, then the recorded points (wm->point(p), written straight into the
  /// flat path, one allocation), and their faces.
  void finish(const Vec& start) {
    const SimplicialComplex& m = wm->mesh();
    const int n = m.ambient_dimension();
    out->path.points.reserve(points.size() + 1);
    out->path.points.push_back(start);
    double* x = out->path.points.grow(points.size());
    out->path.simplices.reserve(out->path.simplices.size() + points.size());
    // Two-stage prefetch (lifting a point waits on its simplex and then on the vertex rows):
    // the simplex kAhead points ahead, the vertex rows of the one kAhead/2 ahead, whose
    // simplex is in cache by then.
    constexpr size_t kAhead = 16;
    const size_t np = points.size();
    for (size_t q = 0; q < np; ++q) {
      if (q + kAhead < np) __builtin_prefetch(m.simplex(points[q + kAhead].face).data());
      if (q + kAhead / 2 < np)
        for (Index v : m.simplex(points[q + kAhead / 2].face))
          __builtin_prefetch(m.position_ptr(v));
      // A crossing point (one barycentric exactly 0) from its edge's two vertices.
      const SurfacePoint& p = points[q];
      const int z = p.bary[0] == 0 ? 0 : p.bary[1] == 0 ? 1 : p.bary[2] == 0 ? 2 : 3;
      const auto s = m.simplex(p.face);
      if (z == 3 || !detail::lift_edge_point<0>(
                        m.position_ptr(s[z == 0 ? 1 : 0]), m.position_ptr(s[z == 2 ? 1 : 2]),
                        p.bary[z == 0 ? 1 : 0], p.bary[z == 2 ? 1 : 2], x, n))
        wm->point_into(p, x);
      x += n;
      out->path.simplices.push_back(points[q].face);
    }
    // Keep the capacity for the next trace, at most 64 k points (2 MB) per thread.
    if (points.capacity() > (size_t(1) << 16)) std::vector<SurfacePoint>().swap(points);
    points.clear();
  }
};

}  // namespace

TraceResult trace_geodesic(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                           const TraceOptions& opt, const TangentField* tangents,
                           const VertexFrames* frames) {
  TraceResult r;
  trace_geodesic(wm, start, direction, opt, tangents, frames, r);
  return r;
}

void trace_geodesic(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                    const TraceOptions& opt, const TangentField* tangents,
                    const VertexFrames* frames, TraceResult& r) {
  if (start.face < 0 || start.face >= wm.num_faces())
    throw ArgumentError("start face " + std::to_string(start.face) + " out of range (mesh has " +
                        std::to_string(wm.num_faces()) + " faces)");
  if (!(opt.length >= 0) || !std::isfinite(opt.length))
    throw ArgumentError("the length must be finite and >= 0");
  if (!direction.allFinite() || direction.norm() == 0)
    throw ArgumentError("direction must be finite and nonzero");
  // Every field is rewritten; the path keeps its storage (a reused result touches no fresh
  // memory).
  r.dimension = wm.dimension();
  r.simplex_dimension = 2;
  if (r.path.points.dimension() == r.dimension)
    r.path.points.clear();
  else
    r.path.points = PointArray(r.dimension);
  r.path.simplices.clear();
  r.path.events.clear();
  r.frames.clear();
  r.hits.clear();
  r.has_frame = false;
  r.holonomy_angle.reset();
  r.requested_length = opt.length;
  WalkState st;
  st.at = SurfacePoint{start.face, normalized_bary(start.bary)};
  st.direction = direction.normalized();
  st.reference = st.direction;
  r.start = simplex_point(st.at);
  r.start_point = wm.point(st.at);
  r.start_direction = wm.lift(st.at.face, st.direction);

  std::optional<FrameTracker> tracker;
  if (opt.compute_frame || opt.record_frames) {
    ViewFrame vf{face_frame(wm, st.at.face), r.start_point};
    tracker.emplace(wm, vf, opt.mode, opt.strategy, tangents, frames);
    tracker->record_frames(opt.record_frames);
    // Start on the tangent plane / in the vertex frame.
    if (opt.mode != FrameMode::kFacet) tracker->reached(st.at);
  }
  Recorder rec;
  rec.wm = &wm;
  rec.out = &r;
  rec.frames = tracker ? &*tracker : nullptr;
  rec.record_path = opt.record_path;
  rec.cancel = opt.cancel;
  rec.points.clear();

  WalkStats stats;
  const Vec2 start_dir = st.direction;
  // Without path or frame there is nothing to observe; a path alone keeps the engine's fast
  // loop too (Recorder::wants_crossings); only frames need every crossed() event.
  const bool observe = opt.record_path || rec.frames || opt.cancel;
  walk(wm, st, opt.length, opt.walk, observe ? &rec : nullptr, stats);
  if (opt.record_path) rec.finish(r.start_point);
  // walk() reports every segment end; keep the arrays consistent if it stopped early.
  if (opt.record_path && r.path.simplices.size() + 1 != r.path.size())
    r.path.simplices.resize(r.path.size() - 1);

  r.end = simplex_point(st.at);
  r.end_point = wm.point(st.at);
  r.end_direction = wm.lift(st.at.face, st.direction);
  r.length = stats.walked;
  r.crossings = stats.crossings;
  r.vertex_hits = stats.vertex_hits;
  r.reflections = stats.reflections;
  r.non_manifold_crossings = stats.non_manifold_crossings;
  r.stopped = stats.stopped;
  r.hits = std::move(stats.hits);
  if (st.at.face == r.start.simplex) r.holonomy_angle = signed_angle(start_dir, st.reference);
  if (tracker) {
    r.has_frame = true;
    r.frame = tracker->frame();
    r.frame.origin = r.end_point;
    r.frames = std::move(tracker->frames());
  }
}

namespace {

/// Where each member of a family starts (trace_family's rule), and whether it exists: a
/// parallel member whose offset walk met the boundary is an empty walk that says so.
struct Seed {
  SurfacePoint at;
  Vec2 dir;
  bool ok = true;
};

std::vector<Seed> family_seeds(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                               const FamilyOptions& opt) {
  if (opt.count < 1) throw ArgumentError("family: COUNT must be >= 1");
  if (opt.kind == FamilyOptions::Kind::kParallel && !(opt.spacing > 0))
    throw ArgumentError("family: the spacing must be > 0");
  if (!direction.allFinite() || direction.norm() == 0)
    throw ArgumentError("family: direction must be nonzero");
  const Vec2 d0 = direction.normalized();
  std::vector<Seed> seeds(size_t(opt.count));
  const int n = opt.count;
  for (int k = 0; k < n; ++k) {
    if (opt.kind == FamilyOptions::Kind::kFan) {
      const bool full = std::abs(opt.spread_deg) >= 360.0 - 1e-9;
      const double a =
          full ? 2 * M_PI * k / n
               : (n == 1 ? 0.0 : opt.spread_deg * M_PI / 180.0 * (double(k) / (n - 1) - 0.5));
      const double c = sw::math::cos(a), s = sw::math::sin(a);
      seeds[size_t(k)] = {start, Vec2(c * d0.x() - s * d0.y(), s * d0.x() + c * d0.y())};
    } else {
      const double off = (k - (n - 1) / 2.0) * opt.spacing;
      WalkState st;
      st.at = SurfacePoint{start.face, normalized_bary(start.bary)};
      // Perpendicular (left of d0), walked for |off|; the family direction is the end
      // direction turned back by 90° (parallel transport of d0 along the perpendicular).
      const Vec2 perp(-d0.y(), d0.x());
      st.direction = off >= 0 ? perp : Vec2(-perp);
      st.reference = d0;
      WalkStats ws;
      walk(wm, st, std::abs(off), opt.trace.walk, nullptr, ws);
      seeds[size_t(k)] = {st.at, st.reference, ws.stopped == StopReason::kLength};
    }
  }
  return seeds;
}

int family_threads(const FamilyOptions& opt) {
  const int threads =
      opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(threads, 1, opt.count);
}

/// The threads, clocks and totals of a family being traced (both entry points).
class FamilyClock {
 public:
  explicit FamilyClock(const FamilyOptions& opt) : cpu_(size_t(family_threads(opt))) {
    fr_.threads = int(cpu_.size());
  }
  int threads() const { return fr_.threads; }
  /// job(id) for id < workers on parallel_run's threads: the wall time into the result's
  /// seconds, each worker's thread CPU time into its own slot.
  template <class Job>
  void run(int workers, Job&& job) {
    const auto t0 = std::chrono::steady_clock::now();
    parallel_run(workers, [&](int id) {
      const double c0 = thread_cpu_seconds();
      job(id);
      cpu_[size_t(id)].seconds += thread_cpu_seconds() - c0;
    });
    fr_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void add_crossings(long long c) { fr_.crossings += c; }
  FamilyResult result() {
    for (const Cpu& c : cpu_) fr_.cpu_seconds += c.seconds;
    return fr_;
  }

 private:
  // Per-worker CPU time, each in its own cache line (no false sharing with the neighbour).
  struct alignas(64) Cpu {
    double seconds = 0;
  };
  std::vector<Cpu> cpu_;
  FamilyResult fr_;
};

/// Both family entry points: the members in batches of batch_size, traced in parallel into
/// slot(k); done(b0, b1) after each batch, on the calling thread.
template <class Slot, class Done>
FamilyResult family_impl(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                         const FamilyOptions& opt, const TangentField* tangents,
                         const VertexFrames* frames, int batch_size, Slot slot, Done done) {
  const std::vector<Seed> seeds = family_seeds(wm, start, direction, opt);
  const int n = opt.count;
  FamilyClock clock(opt);
  const int threads = clock.threads();
  const int batch = std::max(1, batch_size);
  for (int b0 = 0; b0 < n; b0 += batch) {
    const int b1 = std::min(n, b0 + batch);
    std::atomic<int> next{b0};
    // Neighbouring members of a family start at (or near) one point and run close together,
    // so each reuses cache lines the previous one loaded: hand them out in runs of
    // consecutive members, shrinking as the batch is used up ("guided": a quarter of what is
    // left per thread, down to one member), so no thread idles at the end while the other
    // finishes a long run.
    const auto grab = [&](int& k0, int& k1) {
      int k = next.load(std::memory_order_relaxed);
      for (;;) {
        if (k >= b1) return false;
        const int run = std::max(1, (b1 - k) / (4 * threads));
        if (next.compare_exchange_weak(k, k + run, std::memory_order_relaxed)) {
          k0 = k;
          k1 = k + run;
          return true;
        }
      }
    };
    clock.run(std::min(threads, b1 - b0), [&](int) {
      for (int k0, k1; grab(k0, k1);)
        for (int k = k0; k < k1; ++k) {
          const Seed& s = seeds[size_t(k)];
          TraceResult& out = slot(k);
          if (s.ok) {
            trace_geodesic(wm, s.at, s.dir, opt.trace, tangents, frames, out);
          } else {  // the offset walk hit the boundary: an empty member that says so
            TraceOptions zero = opt.trace;
            zero.length = 0;
            trace_geodesic(wm, s.at, s.dir, zero, tangents, frames, out);
            out.requested_length = opt.trace.length;
            out.stopped = StopReason::kBoundary;
          }
        }
    });
    for (int k = b0; k < b1; ++k) clock.add_crossings(slot(k).crossings);
    done(b0, b1);
  }
  return clock.result();
}

}  // namespace

FamilyResult trace_family(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                          const FamilyOptions& opt, const TangentField* tangents,
                          const VertexFrames* frames) {
  std::vector<TraceResult> paths(size_t(std::max(opt.count, 0)));
  FamilyResult fr = family_impl(
      wm, start, direction, opt, tangents, frames, opt.count,
      [&](int k) -> TraceResult& { return paths[size_t(k)]; }, [](int, int) {});
  fr.paths = std::move(paths);
  return fr;
}

FamilyResult trace_family_each(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                               const FamilyOptions& opt, const TangentField* tangents,
                               const VertexFrames* frames, const FamilyBatch& each, int batch) {
  batch = std::clamp(batch, 1, std::max(opt.count, 1));
  std::vector<TraceResult> pool(static_cast<size_t>(batch));
  return family_impl(
      wm, start, direction, opt, tangents, frames, batch,
      [&](int k) -> TraceResult& { return pool[size_t(k % batch)]; },
      [&](int b0, int b1) {
        each(b0, std::span<const TraceResult>(pool.data(), size_t(b1 - b0)));
      });
}

namespace {

/// The members [k0, k1) of a family through trace_many() into `out` (appended).
void trace_members(const WalkMesh& wm, const std::vector<Seed>& seeds, const FamilyOptions& opt,
                   int k0, int k1, std::vector<TraceStart>& starts, WalkPaths& out) {
  starts.clear();
  for (int k = k0; k < k1; ++k) {
    const Seed& s = seeds[size_t(k)];
    starts.push_back({s.at, s.dir, s.ok ? opt.trace.length : 0.0});
  }
  const size_t first = out.size();
  trace_many(wm, starts, opt.trace.walk, out, opt.trace.cancel);
  for (int k = k0; k < k1; ++k)
    if (!seeds[size_t(k)].ok) out.stopped[first + size_t(k - k0)] = StopReason::kBoundary;
}

/// Append the paths of `src` to `dst`.
void append_paths(WalkPaths& dst, const WalkPaths& src) {
  PathArrays& d = dst.arrays;
  const PathArrays& s = src.arrays;
  if (d.dimension == 0 && d.num_points() == 0) d.dimension = s.dimension;
  const std::int64_t base = std::int64_t(d.num_points());
  grow_huge(d.points, d.points.size() + s.points.size());
  grow_huge(d.faces, d.faces.size() + s.faces.size());
  d.points.insert(d.points.end(), s.points.begin(), s.points.end());
  d.faces.insert(d.faces.end(), s.faces.begin(), s.faces.end());
  for (size_t k = 1; k < s.offsets.size(); ++k) d.offsets.push_back(base + s.offsets[k]);
  dst.lengths.insert(dst.lengths.end(), src.lengths.begin(), src.lengths.end());
  dst.crossings.insert(dst.crossings.end(), src.crossings.begin(), src.crossings.end());
  dst.stopped.insert(dst.stopped.end(), src.stopped.begin(), src.stopped.end());
}

/// The members in batches of batch_size; each batch in runs of consecutive members (one run on
/// one thread: the lanes stay full and nothing is copied; on several, runs handed out in
/// order, at least a full set of lanes each), then done(b0, runs, run size) on the calling
/// thread with the runs' paths in member order.
template <class Done>
FamilyResult family_paths_impl(const WalkMesh& wm, const SurfacePoint& start, const Vec2& direction,
                               const FamilyOptions& opt, int batch_size,
                               std::vector<WalkPaths>& runs, Done done) {
  const std::vector<Seed> seeds = family_seeds(wm, start, direction, opt);
  const int n = opt.count;
  FamilyClock clock(opt);
  const int threads = clock.threads();
  const int batch = std::max(1, batch_size);
  for (int b0 = 0; b0 < n; b0 += batch) {
    const int b1 = std::min(n, b0 + batch);
    const int run = threads == 1 ? b1 - b0 : std::max(16, (b1 - b0) / (8 * threads));
    const int nruns = (b1 - b0 + run - 1) / run;
    if (runs.size() < size_t(nruns)) runs.resize(size_t(nruns));
    std::atomic<int> next{0};
    clock.run(std::min(threads, nruns), [&](int) {
      std::vector<TraceStart> starts;
      for (int r; (r = next.fetch_add(1, std::memory_order_relaxed)) < nruns;) {
        const int k0 = b0 + r * run;
        runs[size_t(r)].clear();
        trace_members(wm, seeds, opt, k0, std::min(b1, k0 + run), starts, runs[size_t(r)]);
      }
    });
    for (int r = 0; r < nruns; ++r)
      for (long long c : runs[size_t(r)].crossings) clock.add_crossings(c);
    done(b0, nruns, run);
  }
  return clock.result();
}

}  // namespace

FamilyResult trace_family_paths(const WalkMesh& wm, const SurfacePoint& start,
                                const Vec2& direction, const FamilyOptions& opt, WalkPaths& out) {
  out.clear();
  std::vector<WalkPaths> runs;
  FamilyResult fr =
      family_paths_impl(wm, start, direction, opt, opt.count, runs, [&](int, int nruns, int) {
        if (nruns == 1) {
          std::swap(out, runs[0]);
          return;
        }
        for (int r = 0; r < nruns; ++r) append_paths(out, runs[size_t(r)]);
      });
  if (out.arrays.dimension == 0) out.arrays.dimension = wm.dimension();
  return fr;
}

FamilyResult trace_family_paths_each(const WalkMesh& wm, const SurfacePoint& start,
                                     const Vec2& direction, const FamilyOptions& opt,
                                     const FamilyPathsBatch& each, int batch) {
  std::vector<WalkPaths> runs;
  return family_paths_impl(wm, start, direction, opt, std::clamp(batch, 1, std::max(opt.count, 1)),
                           runs, [&](int b0, int nruns, int run) {
                             for (int r = 0; r < nruns; ++r) each(b0 + r * run, runs[size_t(r)]);
                           });
}

}  // namespace sw::walk
