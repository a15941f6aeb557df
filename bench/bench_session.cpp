// The step of a front end: app::Session::step (the walker's step, the budget check, the undo
// history and the trail), what the viewer's drag, `spacewalk walk --script` and the web page
// (web/bindings.cpp, bench/web_page.py) call. The 1M-face torus of bench_step, one step of
// 0.006 (about one edge) per iteration, the controller turning as bench/web_page.py turns it,
// transitions not animated, after one step and kWarmSteps more untimed (as bench/web_page.py).
// Counter mean_us: the native figure of the page's step budget.
#include <spacewalk/app/session.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

namespace {

/// Untimed steps before the timed ones (bench/web_page.py takes the same: the browser's
/// WebAssembly reaches its optimised code only after some thousands of steps).
constexpr long long kWarmSteps = 20'000;

/// The controller's k-th step (bench/web_page.py turns the same way).
sw::Vec2 step_of(long long k, double& heading) {
  heading += 0.05 * std::sin(0.7 * double(k));
  return 0.006 * sw::Vec2(std::cos(heading), std::sin(heading));
}

void BM_SessionStep(benchmark::State& state) {
  static sw::app::Session s("torus:R=1,r=0.4,res=1000x500");
  static double heading = 0;
  static long long k = 0;
  static const bool warm = [] {
    s.settings.anim_seconds = 0;
    s.step(sw::Vec2(0.006, 0));  // the first step builds the crossing budget's data
    for (; k < kWarmSteps; ++k) s.step(step_of(k, heading));
    return true;
  }();
  (void)warm;
  double total = 0;
  long long n = 0;
  for (auto _ : state) {
    const sw::Vec2 dx = step_of(k++, heading);
    const auto t0 = std::chrono::steady_clock::now();
    s.step(dx);
    const auto t1 = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    total += dt;
    ++n;
  }
  state.counters["mean_us"] = 1e6 * total / double(std::max<long long>(n, 1));
}
BENCHMARK(BM_SessionStep)->UseManualTime()->Iterations(5'000)->Unit(benchmark::kMicrosecond);

}  // namespace
