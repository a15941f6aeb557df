// Family throughput against thread count (issue 6): walk::trace_family() on the 1M-face
// torus, a fan of 256 geodesics of 200 mean edge lengths each (paths recorded, frames off,
// like `spacewalk family ... --stats` would trace them), on 1, 2 and all hardware threads.
// Wall time (threads run in parallel); counter Mcrossings_per_s is the throughput, and the
// speedup is the ratio of two rows (docs/BENCHMARKS.md). Arg 0 = all hardware threads.
#include "bench_common.hpp"

#include <spacewalk/walk/trace.hpp>

#include <benchmark/benchmark.h>

#include <thread>

namespace {

void BM_Family(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface("torus:R=1,r=0.4,res=1000x500");
  const auto start = swbench::random_starts(*s.wm, 1, 5).front();
  sw::walk::FamilyOptions opt;
  opt.kind = sw::walk::FamilyOptions::Kind::fan;
  opt.count = 256;
  opt.spread_deg = 360;
  opt.threads = int(state.range(0));
  opt.trace.length = 200 * s.mean_edge;
  opt.trace.compute_frame = false;
  opt.trace.record_path = true;
  long long crossings = 0;
  int threads = 1;
  for (auto _ : state) {
    const sw::walk::FamilyResult r = sw::walk::trace_family(*s.wm, start.at, start.dir, opt);
    crossings += r.crossings;
    threads = r.threads;
    benchmark::DoNotOptimize(r.paths.data());
  }
  state.counters["threads"] = threads;
  state.counters["Mcrossings_per_s"] = benchmark::Counter(double(crossings) * 1e-6, benchmark::Counter::kIsRate);
  state.counters["hw_threads"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_Family)->Arg(1)->Arg(2)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
