// Trace throughput: nanoseconds per edge crossing, single thread, on tori of 10k,
// 100k, 1M, 4M and 10M faces (R=1, r=0.4, grids 2:1 like 1000×500), 10,000 traces from random
// starts in random directions, each 200 mean edge lengths long.
//
//  BM_TraceEngine   walk::walk() with no observer: the engine alone.
//  BM_TraceGeodesic walk::trace_geodesic() without path or frame: the public one-call API
//                   (adds the per-trace result set-up).
//  BM_TraceMany     walk::walk_many() on the same 10,000 starts: the bulk API that advances
//                   sixteen walks in lockstep so their cache misses overlap (same results as
//                   BM_TraceEngine's walks, bit for bit; its own row, BM_TraceEngine is
//                   one walk after another).
//  BM_TraceManyPaths, BM_TracePaths: the same with the paths recorded (below).
// Counter ns_per_crossing is thread CPU time / crossings (CPU time, not wall time: the
// machine is shared while the benchmarks run).
#include "bench_common.hpp"

#include <spacewalk/walk/bulk.hpp>
#include <spacewalk/walk/trace.hpp>

#include <benchmark/benchmark.h>

namespace {

constexpr int kTraces = 10'000;
constexpr double kLengthInEdges = 200;

void report(benchmark::State& state, long long crossings, double cpu, const swbench::Surface& s) {
  state.counters["faces"] = double(s.complex->num_simplices());
  state.counters["crossings_per_iter"] = double(crossings) / double(state.iterations());
  state.counters["ns_per_crossing"] = cpu * 1e9 / double(crossings);
}

void BM_TraceEngine(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(swbench::torus_spec(state.range(0)));
  const auto starts = swbench::random_starts(*s.wm, kTraces, 42);
  const double length = kLengthInEdges * s.mean_edge;
  sw::walk::WalkOptions opt;
  long long crossings = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    for (const auto& st0 : starts) {
      sw::walk::WalkState st;
      st.at = st0.at;
      st.direction = st0.dir;
      st.reference = st0.dir;
      sw::walk::WalkStats stats;
      sw::walk::walk(*s.wm, st, length, opt, nullptr, stats);
      crossings += stats.crossings;
      benchmark::DoNotOptimize(st.at.bary.data());
    }
    cpu += swbench::thread_cpu_seconds() - c0;
  }
  report(state, crossings, cpu, s);
}
BENCHMARK(BM_TraceEngine)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Arg(4'000'000)
    ->Unit(benchmark::kMillisecond);

void BM_TraceMany(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(swbench::torus_spec(state.range(0)));
  const auto starts = swbench::random_starts(*s.wm, kTraces, 42);
  const double length = kLengthInEdges * s.mean_edge;
  sw::walk::WalkOptions opt;
  std::vector<sw::walk::WalkState> states(starts.size());
  std::vector<sw::walk::WalkStats> stats(starts.size());
  long long crossings = 0;
  double cpu = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < starts.size(); ++i) {
      states[i].at = starts[i].at;
      states[i].direction = starts[i].dir;
      states[i].reference = starts[i].dir;
      stats[i] = sw::walk::WalkStats{};
    }
    const double c0 = swbench::thread_cpu_seconds();
    sw::walk::walk_many(*s.wm, states, length, opt, stats);
    cpu += swbench::thread_cpu_seconds() - c0;
    for (const auto& st : stats) crossings += st.crossings;
    benchmark::DoNotOptimize(states.data());
  }
  report(state, crossings, cpu, s);
}
BENCHMARK(BM_TraceMany)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Arg(4'000'000)
    ->Arg(10'000'000)
    ->Unit(benchmark::kMillisecond);

void BM_TraceGeodesic(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(swbench::torus_spec(state.range(0)));
  const auto starts = swbench::random_starts(*s.wm, kTraces, 42);
  sw::walk::TraceOptions opt;
  opt.length = kLengthInEdges * s.mean_edge;
  opt.compute_frame = false;
  opt.record_path = false;
  long long crossings = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    for (const auto& st0 : starts) {
      const sw::walk::TraceResult r = sw::walk::trace_geodesic(*s.wm, st0.at, st0.dir, opt);
      crossings += r.crossings;
      benchmark::DoNotOptimize(r.end.bary.data());
    }
    cpu += swbench::thread_cpu_seconds() - c0;
  }
  report(state, crossings, cpu, s);
}
BENCHMARK(BM_TraceGeodesic)->Arg(10'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// The same 10,000 traces with their paths recorded (walk::trace_many: the lanes of walk_many
// recording and lifting every crossing point, into flat arrays kept from iteration to
// iteration), against BM_TraceMany without them and BM_TracePaths, trace_geodesic() one
// after another with its path (the per-trace API the Python module's trace() uses).
void BM_TraceManyPaths(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(swbench::torus_spec(state.range(0)));
  const auto starts = swbench::random_starts(*s.wm, kTraces, 42);
  const double length = kLengthInEdges * s.mean_edge;
  std::vector<sw::walk::TraceStart> ts;
  for (const auto& st : starts) ts.push_back({st.at, st.dir, length});
  sw::walk::WalkPaths paths;
  long long crossings = 0;
  double cpu = 0;
  for (auto _ : state) {
    paths.clear();
    const double c0 = swbench::thread_cpu_seconds();
    sw::walk::trace_many(*s.wm, ts, {}, paths);
    cpu += swbench::thread_cpu_seconds() - c0;
    for (long long c : paths.crossings) crossings += c;
    benchmark::DoNotOptimize(paths.arrays.points.data());
  }
  report(state, crossings, cpu, s);
}
BENCHMARK(BM_TraceManyPaths)
    ->Arg(10'000)
    ->Arg(1'000'000)
    ->Arg(10'000'000)
    ->Unit(benchmark::kMillisecond);

void BM_TracePaths(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(swbench::torus_spec(state.range(0)));
  const auto starts = swbench::random_starts(*s.wm, kTraces, 42);
  sw::walk::TraceOptions opt;
  opt.length = kLengthInEdges * s.mean_edge;
  opt.compute_frame = false;
  sw::walk::TraceResult r;
  long long crossings = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    for (const auto& st0 : starts) {
      sw::walk::trace_geodesic(*s.wm, st0.at, st0.dir, opt, nullptr, nullptr, r);
      crossings += r.crossings;
      benchmark::DoNotOptimize(r.path.points.data());
    }
    cpu += swbench::thread_cpu_seconds() - c0;
  }
  report(state, crossings, cpu, s);
}
BENCHMARK(BM_TracePaths)->Arg(10'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace
