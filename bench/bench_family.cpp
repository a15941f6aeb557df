// Family throughput against thread count: walk::trace_family() on the 1M-face
// torus, a fan of 256 geodesics of 200 mean edge lengths each (paths recorded, frames off,
// like `spacewalk family ... --stats` would trace them), on 1, 2 and all hardware threads;
// BM_FamilySmall the same with 16 geodesics.
// Wall time (threads run in parallel); counter Mcrossings_per_s is the throughput, and the
// speedup is the ratio of two rows (docs/BENCHMARKS.md). Arg 0 = all hardware threads.
// worker_cpu_ms (CPU summed over the workers), trace_wall_ms (trace_family's own clock) and
// free_ms (destroying the result) split the wall time per call.
// BM_FamilyCsv: what `spacewalk family 'torus:R=1,r=0.4,res=1000x500' --start 0:1,1,1 --angle 0
// --fan 2500 --length 1.3 --threads 1 --stats --format csv -o F --max-crossings 2000000` traces:
// the members through walk::trace_family_paths_each (what Walkable::family_paths_each runs on a
// surface: walk_many's lanes, paths recorded) in batches, each batch turned into CSV text;
// counter ns_per_crossing = `--stats`' figure (the tracing alone, wall), cpu_ns_per_crossing the
// same from the workers' thread CPU (`--stats`' worker_cpu), write_ms the rest of each call.
// BM_FamilyNpz: the same family as `-o F.npz`, streamed into the archive the same way;
// BM_FamilyNpzWhole: traced whole, then written. All also on the 10M-face torus (3162×1581).
#include "bench_common.hpp"

#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/bulk.hpp>
#include <spacewalk/walk/trace.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

namespace {

void family(benchmark::State& state, int count) {
  const swbench::Surface& s = swbench::surface("torus:R=1,r=0.4,res=1000x500");
  const auto start = swbench::random_starts(*s.wm, 1, 5).front();
  sw::walk::FamilyOptions opt;
  opt.kind = sw::walk::FamilyOptions::Kind::kFan;
  opt.count = count;
  opt.spread_deg = 360;
  opt.threads = int(state.range(0));
  opt.trace.length = 200 * s.mean_edge;
  opt.trace.compute_frame = false;
  opt.trace.record_path = true;
  long long crossings = 0;
  int threads = 1;
  double cpu = 0, traced = 0, freed = 0;
  for (auto _ : state) {
    auto r = std::make_unique<sw::walk::FamilyResult>(
        sw::walk::trace_family(*s.wm, start.at, start.dir, opt));
    crossings += r->crossings;
    threads = r->threads;
    cpu += r->cpu_seconds;
    traced += r->seconds;
    benchmark::DoNotOptimize(r->paths.data());
    // Freeing the result (a few heap blocks per path since paths are flat) stays timed: it is
    // part of what a caller pays, and it runs on one thread.
    const auto f0 = std::chrono::steady_clock::now();
    r.reset();
    freed += std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
  }
  const double it = double(state.iterations());
  state.counters["threads"] = threads;
  // Sum of the workers' thread CPU time per call: flat across rows when the work divides
  // without overhead (independent of the machine's load, unlike the wall time).
  state.counters["worker_cpu_ms"] = 1e3 * cpu / it;
  state.counters["trace_wall_ms"] = 1e3 * traced / it;  // FamilyResult::seconds (as --stats)
  state.counters["free_ms"] = 1e3 * freed / it;
  state.counters["Mcrossings_per_s"] =
      benchmark::Counter(double(crossings) * 1e-6, benchmark::Counter::kIsRate);
  state.counters["hw_threads"] = std::thread::hardware_concurrency();
}
void BM_Family(benchmark::State& state) {
  family(state, 256);
}
// A fan of 16 (`spacewalk family --fan 16`, or a caller tracing a small family per frame):
// 0.5 ms of tracing, where the cost of starting and stopping threads shows.
void BM_FamilySmall(benchmark::State& state) {
  family(state, 16);
}
/// The CLI's fan of 2500 (length 1.3, one thread) on the 1M torus, or on the 10M one.
sw::walk::FamilyOptions cli_fan() {
  sw::walk::FamilyOptions opt;
  opt.kind = sw::walk::FamilyOptions::Kind::kFan;
  opt.count = 2500;
  opt.threads = 1;
  opt.trace.length = 1.3;
  return opt;
}
const swbench::Surface& fan_surface(int which) {
  return swbench::surface(which == 0 ? swbench::kTorus1M : swbench::kTorus10M);
}

/// One row of the CLI's fan: the surface and the fan, and the totals of the row's iterations.
struct FanRow {
  explicit FanRow(const benchmark::State& state) : s(fan_surface(int(state.range(0)))) {}
  const swbench::Surface& s;
  const sw::walk::FamilyOptions opt = cli_fan();
  const sw::walk::SurfacePoint start{0, sw::Vec3::Constant(1.0 / 3)};
  const sw::Vec2 dir = sw::walk::WalkMesh::direction_at_angle(0);
  long long crossings = 0, bytes = 0;
  double traced = 0, cpu = 0, total = 0;
  sw::io::TextPut count_bytes() {
    return [this](std::string_view t) {
      bytes += (long long)t.size();
      benchmark::DoNotOptimize(t.data());
    };
  }
  void add(const sw::walk::FamilyResult& r) {
    crossings += r.crossings;
    traced += r.seconds;
    cpu += r.cpu_seconds;
  }
  /// ns_per_crossing (`--stats`' wall figure), cpu_ns_per_crossing (the workers' thread CPU),
  /// trace_wall_ms, write_ms (the rest of each call) and the output's megabytes as `mb`.
  void report(benchmark::State& state, const char* mb) const {
    const double it = double(state.iterations());
    state.counters["ns_per_crossing"] = crossings ? 1e9 * traced / double(crossings) : 0.0;
    state.counters["cpu_ns_per_crossing"] = crossings ? 1e9 * cpu / double(crossings) : 0.0;
    state.counters["trace_wall_ms"] = 1e3 * traced / it;
    state.counters["write_ms"] = 1e3 * (total - traced) / it;
    state.counters[mb] = 1e-6 * double(bytes) / it;
    state.SetLabel(state.range(0) == 0 ? "1M torus" : "10M torus");
  }
};
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
void fan_rows(benchmark::internal::Benchmark* b) {
  b->DenseRange(0, 1)->ArgName("10M")->UseRealTime()->Unit(benchmark::kMillisecond);
}

void BM_FamilyCsv(benchmark::State& state) {
  FanRow f(state);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sw::io::CsvPathStream csv(f.s.wm->dimension(), f.count_bytes());
    f.add(sw::walk::trace_family_paths_each(*f.s.wm, f.start, f.dir, f.opt,
                                            [&](int, const sw::walk::WalkPaths& batch) {
                                              for (size_t k = 0; k < batch.size(); ++k)
                                                csv.add(batch.arrays, k);
                                            }));
    csv.finish();
    f.total += seconds_since(t0);
  }
  f.report(state, "MB_text");
}
BENCHMARK(BM_FamilyCsv)->Apply(fan_rows);

// `spacewalk family … -o F.npz`: the members traced in batches into reused arrays and streamed
// into the archive (io::NpzPathStream: the points put as they come, CRC-32 included; the index
// and faces kept and put at the end; ns_per_crossing = `--stats`' figure, the tracing alone;
// write_ms = the rest, into memory: the file system is not timed). BM_FamilyNpzWhole: the
// family traced whole into fresh arrays (walk::trace_family_paths, what `-o -` and Python's
// Mesh.family_arrays run), then written as .npz (write_ms).
void BM_FamilyNpz(benchmark::State& state) {
  FanRow f(state);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sw::io::NpzPathStream npz(
        f.s.wm->dimension(), f.count_bytes(),
        [](std::uint64_t, std::string_view t) { benchmark::DoNotOptimize(t.data()); });
    f.add(sw::walk::trace_family_paths_each(
        *f.s.wm, f.start, f.dir, f.opt,
        [&](int, const sw::walk::WalkPaths& batch) { npz.add(batch.arrays); }));
    npz.finish();
    f.total += seconds_since(t0);
  }
  f.report(state, "MB");
}
BENCHMARK(BM_FamilyNpz)->Apply(fan_rows);

void BM_FamilyNpzWhole(benchmark::State& state) {
  FanRow f(state);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sw::walk::WalkPaths paths;
    f.add(sw::walk::trace_family_paths(*f.s.wm, f.start, f.dir, f.opt, paths));
    sw::io::write_paths_npz(paths.arrays, f.count_bytes());
    f.total += seconds_since(t0);
  }
  f.report(state, "MB");
}
BENCHMARK(BM_FamilyNpzWhole)->Apply(fan_rows);

BENCHMARK(BM_Family)->Arg(1)->Arg(2)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK(BM_FamilySmall)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
