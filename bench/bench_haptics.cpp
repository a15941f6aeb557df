// The haptic tick (§5): walk + proxy search + force, as the servo loop runs it, on the
// 1M-face torus (R^3) and the spun trefoil (R^4), in static and dynamic mode; the 3-manifold
// tick (the line from P to the probe through the tetrahedra + boundary force) on S³ and on a
// field volume in R^4, with its lines answered from the carried development (the default) or
// walked from P each (from_p = 1: the reference); and the paced loop itself (achieved rate and
// period jitter at 1 kHz).
//
// Tick benchmarks: each iteration is one ForceModel::tick, timed by hand; the probe follows
// a Lissajous figure of ±10 mean edge lengths laterally and ±4 in depth (about ten facets
// from P), as a hand exploring the neighbourhood. Counters p50_us / p99_us / max_us are
// percentiles over all ticks; the budget at 1 kHz is 1000 µs (target p99 <= 50 µs).
#include "bench_common.hpp"

#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/haptics/volume_force.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/open.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>

namespace {

const char* const kCases[] = {"torus:R=1,r=0.4,res=1000x500", "spun-trefoil"};

sw::Vec3 lissajous(long long k, double edge) {
  const double t = double(k) * 1e-3;
  return edge *
         sw::Vec3(10 * std::sin(2.1 * t), 10 * std::sin(3.3 * t + 0.5), 4 * std::sin(5.0 * t));
}

void BM_HapticTick(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(kCases[state.range(0)]);
  sw::haptics::ForceOptions o;
  o.mode = state.range(1) ? sw::haptics::Mode::kDynamic : sw::haptics::Mode::kStatic;
  o.constraint = sw::haptics::Constraint::kCage;
  o.gain = 1.0;
  o.radius = 20 * s.mean_edge;
  const auto start = swbench::random_starts(*s.wm, 1, 11).front();
  sw::haptics::ForceModel m(*s.wm, start.at, start.dir, o);
  std::vector<double> us;
  us.reserve(1 << 20);
  long long k = 0;
  for (auto _ : state) {
    const sw::Vec3 p = lissajous(k++, s.mean_edge);
    const auto t0 = std::chrono::steady_clock::now();
    const sw::haptics::Contact& c = m.tick(p, 1e-3);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(c.force);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  state.counters["N"] = s.complex->ambient_dimension();
  state.counters["faces"] = s.complex->num_simplices();
  state.counters["walked"] = m.walker().stats().walked;
  state.counters["p50_us"] = swbench::quantile(us, 0.50);
  state.counters["p99_us"] = swbench::quantile(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0 : us.back();
  state.SetLabel(std::string(o.mode == sw::haptics::Mode::kDynamic ? "dynamic " : "static ") +
                 kCases[state.range(0)]);
}
BENCHMARK(BM_HapticTick)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"case", "dynamic"})
    ->UseManualTime()
    ->Iterations(20'000)
    ->Unit(benchmark::kMicrosecond);

// 3-manifolds: S³ (closed, 6·8·12³ = 82,944 tetrahedra) and the graph of a 48³ volume field
// in R^4 (a 3-ball, 6·47³ = 622,938 tetrahedra, boundary felt). The probe follows the same
// Lissajous figure, scaled to ±10 grid spacings in all three axes (a walk of up to 17
// spacings, some 60 tetrahedra); static radius 20 spacings; the field start is 3 cells from
// the cube's k = 0 face, so its boundary is felt about half the time.
struct VolumeCase {
  std::unique_ptr<sw::SimplicialComplex> mesh;
  std::unique_ptr<sw::walk::VolumeWalker> vw;
  double edge = 0;
  sw::walk::SimplexPoint start;
};

const VolumeCase& volume_case(int which) {
  static VolumeCase cases[2];
  VolumeCase& c = cases[which];
  if (c.mesh) return c;
  if (which == 0) {
    c.mesh = std::make_unique<sw::SimplicialComplex>(sw::open_mesh("s3:res=12"));
  } else {
    sw::io::ScalarField f;
    f.dimension = 3;
    f.size = {48, 48, 48};
    f.values.resize(48 * 48 * 48);
    for (long long k = 0; k < 48; ++k)
      for (long long j = 0; j < 48; ++j)
        for (long long i = 0; i < 48; ++i)
          f.values[size_t(i + 48 * (j + 48 * k))] =
              0.2 * std::sin(0.2 * double(i)) * std::cos(0.15 * double(j + k));
    c.mesh = std::make_unique<sw::SimplicialComplex>(
        sw::SimplicialComplex::build(sw::io::field_mesh(f)));
  }
  c.vw = std::make_unique<sw::walk::VolumeWalker>(*c.mesh);
  // The shortest edge of tetrahedron 0: the grid spacing (the others are cell diagonals).
  auto s = c.mesh->simplex(0);
  c.edge = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      c.edge = std::min(c.edge, (c.mesh->position(s[a]) - c.mesh->position(s[b])).norm());
  // A tetrahedron near the middle of the list: for the field volume, of a cell a few cells
  // inside the cube's k = 0 face, so the Lissajous probe reaches that face.
  c.start.simplex = which == 0 ? c.mesh->num_simplices() / 2 : 6 * (47 * 47 * 3 + 47 * 23 + 23);
  c.start.bary = sw::Vec4(0.25, 0.25, 0.25, 0.25);
  return c;
}

void BM_HapticTickVolume(benchmark::State& state) {
  const VolumeCase& vc = volume_case(int(state.range(0)));
  sw::haptics::ForceOptions o;
  o.mode = state.range(1) ? sw::haptics::Mode::kDynamic : sw::haptics::Mode::kStatic;
  o.gain = 1.0;
  o.radius = 20 * vc.edge;
  sw::haptics::VolumeForceModel m(*vc.vw, vc.start, o);
  m.use_development(state.range(2) == 0);  // 1: every line walked from P (the reference)
  std::vector<double> us;
  us.reserve(1 << 20);
  long long k = 0, touching = 0;
  for (auto _ : state) {
    const sw::Vec3 p = lissajous(k++, vc.edge);
    const sw::Vec3 q(p.x(), p.y(), 2.5 * p.z());  // ±10 edges along the gaze too
    const auto t0 = std::chrono::steady_clock::now();
    const sw::haptics::Contact& c = m.tick(q, 1e-3);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(c.force);
    touching += c.touching;
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  state.counters["N"] = vc.mesh->ambient_dimension();
  state.counters["tets"] = vc.mesh->num_simplices();
  state.counters["walked"] = m.walker().stats().walked;
  state.counters["touching"] = double(touching);
  state.counters["lines_walked"] = double(m.lines().walked);
  state.counters["lines_developed"] = double(m.lines().developed);
  state.counters["p50_us"] = swbench::quantile(us, 0.50);
  state.counters["p99_us"] = swbench::quantile(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0 : us.back();
  state.SetLabel(std::string(o.mode == sw::haptics::Mode::kDynamic ? "dynamic " : "static ") +
                 (state.range(0) == 0 ? "s3:res=12" : "field 48^3") +
                 (state.range(2) ? ", from P" : ", carried"));
}
BENCHMARK(BM_HapticTickVolume)
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->ArgNames({"case", "dynamic", "from_p"})
    ->UseManualTime()
    ->Iterations(20'000)
    ->Unit(benchmark::kMicrosecond);

/// A lateral circle of radius 0.05, pressed 0.01 behind the surface: the hand of the loop run.
class CircleProbe : public sw::haptics::Device {
 public:
  std::string name() const override { return "circle"; }
  sw::Vec3 position(double t, double) override {
    return {0.05 * std::cos(t), 0.05 * std::sin(t), 0.01};
  }
  void apply(const sw::Vec3&) override {}
};

// The paced loop on the 1M-face torus: 2 s at 1 kHz, wall clock (one iteration).
void BM_ServoLoop(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface(kCases[0]);
  const auto start = swbench::random_starts(*s.wm, 1, 11).front();
  sw::haptics::ForceModel m(*s.wm, start.at, start.dir, {});
  CircleProbe probe;
  sw::haptics::LoopStats st;
  for (auto _ : state) {
    sw::haptics::LoopOptions lo;
    lo.rate_hz = double(state.range(0));
    lo.seconds = 2.0;
    sw::haptics::ServoLoop loop(m, probe, lo);
    loop.start();
    loop.wait();
    st = loop.stats();
  }
  state.counters["achieved_hz"] = st.achieved_hz;
  state.counters["jitter_us"] = st.period_jitter_us;
  state.counters["period_max_us"] = st.period_max_us;
  state.counters["late_ticks"] = double(st.late_ticks);
  state.counters["work_p99_us"] = st.work_p99_us;
}
BENCHMARK(BM_ServoLoop)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
