// Interactive step latency of the one library walker the viewer drives: walk::Walker::step()
// of about one mean edge length, including the view-frame update. Surfaces (K = 2) in facet
// and smooth mode, for N = 3 (torus), 4 (Clifford torus) and 6 (the torus embedded in R^6 by
// a random rotation), all about 1M faces; a curve (K = 1, torus knot) and a 3-manifold
// (K = 3, the 3-sphere) with the 3-DOF controller.
//
// Each benchmark iteration is one step, timed by hand (steady_clock around step() only);
// the controller turns by a small random angle between steps, like a hand on a mouse.
// Counters p50_us / p99_us / max_us are percentiles over all steps of the run;
// crossings_per_step says how much work a step did. A 1 kHz haptic loop leaves 1000 µs.
#include "bench_common.hpp"

#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/volume.hpp>
#include <spacewalk/walk/walker.hpp>

#include <benchmark/benchmark.h>

#include <chrono>

namespace {

struct Case {
  const char* spec;
  int rotate_to;  // 0: as generated
};
// ~1M faces each: 1000×500 torus, 708×708 Clifford torus.
const Case kCases[] = {{"torus:R=1,r=0.4,res=1000x500", 0},
                       {"clifford-torus:res=708x708", 0},
                       {"torus:R=1,r=0.4,res=1000x500", 6}};

const sw::walk::TangentField& tangents(const swbench::Surface& s) {
  static std::map<const sw::walk::WalkMesh*, std::unique_ptr<sw::walk::TangentField>> cache;
  auto& t = cache[s.wm.get()];
  if (!t) t = std::make_unique<sw::walk::TangentField>(*s.wm);
  return *t;
}

void BM_Step(benchmark::State& state) {
  const Case& c = kCases[state.range(0)];
  const bool smooth = state.range(1) != 0;
  const swbench::Surface& s = swbench::surface(c.spec, c.rotate_to);
  sw::walk::WalkerOptions opt;
  opt.mode = smooth ? sw::walk::FrameMode::kSmooth : sw::walk::FrameMode::kFacet;
  const auto start = swbench::random_starts(*s.wm, 1, 7).front();
  sw::walk::Walker w(*s.wm, start.at, start.dir, opt, smooth ? &tangents(s) : nullptr);
  std::mt19937 rng(99);
  std::normal_distribution<double> turn(0.0, 0.05);  // radians per step
  double heading = 0;
  std::vector<double> us;
  us.reserve(1 << 20);
  const long long c0 = w.stats().crossings;
  for (auto _ : state) {
    heading += turn(rng);
    const sw::Vec2 dx = s.mean_edge * sw::Vec2(std::cos(heading), std::sin(heading));
    const auto t0 = std::chrono::steady_clock::now();
    const sw::walk::StopReason why = w.step(dx);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(why);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  const double steps = double(us.size());
  state.counters["crossings_per_step"] = double(w.stats().crossings - c0) / steps;
  state.counters["N"] = s.complex->ambient_dimension();
  state.counters["faces"] = s.complex->num_simplices();
  state.counters["p50_us"] = swbench::quantile(us, 0.50);
  state.counters["p99_us"] = swbench::quantile(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0 : us.back();
  state.SetLabel(std::string(smooth ? "smooth " : "facet ") +
                 "N=" + std::to_string(s.complex->ambient_dimension()));
}
BENCHMARK(BM_Step)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"case", "smooth"})
    ->UseManualTime()
    ->Iterations(20'000)
    ->Unit(benchmark::kMicrosecond);

/// Mean length of the first edge of every simplex (any K).
double mean_first_edge(const sw::SimplicialComplex& c) {
  double sum = 0;
  for (sw::Index t = 0; t < c.num_simplices(); ++t)
    sum += (c.position(c.simplex(t)[1]) - c.position(c.simplex(t)[0])).norm();
  return sum / double(c.num_simplices());
}

/// Steps of a curve or 3-manifold walker: the controller turns like a hand on a mouse.
void run_steps(benchmark::State& state, sw::walk::Walker& w, double step, int dof) {
  std::mt19937 rng(99);
  std::normal_distribution<double> turn(0.0, 0.05);
  double heading = M_PI / 2;
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    heading += turn(rng);
    const sw::Vec3 dx = step * sw::Vec3(std::cos(heading), std::sin(heading), 0.3);
    const auto t0 = std::chrono::steady_clock::now();
    const sw::walk::StopReason why = dof == 3 ? w.step3(dx) : w.step(dx.head<2>());
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(why);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  state.counters["crossings_per_step"] = double(w.stats().crossings) / double(us.size());
  state.counters["N"] = w.mesh().ambient_dimension();
  state.counters["simplices"] = w.mesh().num_simplices();
  state.counters["p50_us"] = swbench::quantile(us, 0.50);
  state.counters["p99_us"] = swbench::quantile(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0 : us.back();
}

void BM_StepCurve(benchmark::State& state) {
  static const auto c = sw::SimplicialComplex::build(sw::shapes::make_shape("torus-knot"));
  sw::walk::SimplexPoint p;
  p.bary = sw::Vec2(0.5, 0.5);
  sw::walk::Walker w(c, p);
  run_steps(state, w, mean_first_edge(c), 1);
  state.SetLabel("curve K=1");
}
BENCHMARK(BM_StepCurve)->UseManualTime()->Iterations(20'000)->Unit(benchmark::kMicrosecond);

void BM_StepVolume(benchmark::State& state) {
  static const auto c = sw::SimplicialComplex::build(sw::shapes::make_shape("s3"));
  static const sw::walk::VolumeWalker vw(c);
  sw::walk::SimplexPoint p;
  p.bary = sw::Vec4::Constant(0.25);
  sw::walk::Walker w(vw, p);
  run_steps(state, w, mean_first_edge(c), 3);
  state.SetLabel("3-manifold K=3");
}
BENCHMARK(BM_StepVolume)->UseManualTime()->Iterations(20'000)->Unit(benchmark::kMicrosecond);

}  // namespace
