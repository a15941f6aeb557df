// The step of a front end: app::Session::step (the walker's step, the budget check, the undo
// history and the trail), what the viewer's drag, `spacewalk walk --script` and the web page
// (web/bindings.cpp, bench/web_page.py) call. The 1M-face torus of bench_step, one step of
// 0.006 (about one edge) per iteration, the controller turning as bench/web_page.py turns it,
// transitions not animated. Counter mean_us: the native figure of the page's step budget.
#include <spacewalk/app/session.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

namespace {

void BM_SessionStep(benchmark::State& state) {
  static sw::app::Session s("torus:R=1,r=0.4,res=1000x500");
  s.settings.anim_seconds = 0;
  double heading = 0, total = 0;
  long long i = 0;
  for (auto _ : state) {
    heading += 0.05 * std::sin(0.7 * double(i++));  // bench/web_page.py turns the same way
    const sw::Vec2 dx = 0.006 * sw::Vec2(std::cos(heading), std::sin(heading));
    const auto t0 = std::chrono::steady_clock::now();
    s.step(dx);
    const auto t1 = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    total += dt;
  }
  state.counters["mean_us"] = 1e6 * total / double(std::max<long long>(i, 1));
}
BENCHMARK(BM_SessionStep)->UseManualTime()->Iterations(5'000)->Unit(benchmark::kMicrosecond);

}  // namespace
