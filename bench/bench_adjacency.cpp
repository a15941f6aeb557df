// Adjacency build of the simplicial complex (SimplicialComplex::build), per million
// simplices, on torus grids of 1M and 10M triangles and a 1M-tetrahedra 3-torus grid.
// Mesh generation is outside the timed region; the MeshData copy handed to build() is made
// with the timer paused, so the figure is validation + adjacency (+ the page faults of the
// neighbour arrays, which a real load pays too).
//
// The counters user_ns_per_simplex, sys_ms and page_faults (per iteration, getrusage around
// the timed build only) tell the algorithm from the page faults of fresh memory, which set the
// cost per simplex of the smaller grid (docs/BENCHMARKS.md, "Adjacency", says by how much on
// the machine measured).
#include <spacewalk/mesh/complex.hpp>

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <map>
#include <numbers>

namespace {

// m×n torus grid (R=1, r=0.4), two triangles per square, seams glued through indices.
sw::MeshData torus_grid(int m, int n) {
  sw::MeshData d;
  d.N = 3, d.K = 2, d.name = "torus-grid";
  d.positions.reserve(size_t(m) * n * 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      const double u = 2 * std::numbers::pi * i / m, v = 2 * std::numbers::pi * j / n;
      d.positions.insert(d.positions.end(),
                         {(1 + 0.4 * std::cos(v)) * std::cos(u),
                          (1 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v)});
    }
  auto id = [&](int i, int j) { return sw::Index((j % n) * m + (i % m)); };
  d.simplices.reserve(size_t(m) * n * 6);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return d;
}

// a×a×a periodic cube grid (a flat 3-torus), each cube cut into 6 tetrahedra (Kuhn).
sw::MeshData cube_torus(int a) {
  sw::MeshData d;
  d.N = 3, d.K = 3, d.name = "cube-torus";
  for (int k = 0; k < a; ++k)
    for (int j = 0; j < a; ++j)
      for (int i = 0; i < a; ++i)
        d.positions.insert(d.positions.end(), {double(i), double(j), double(k)});
  auto id = [&](int i, int j, int k) { return sw::Index(((k % a) * a + (j % a)) * a + (i % a)); };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < a; ++k)
    for (int j = 0; j < a; ++j)
      for (int i = 0; i < a; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          d.simplices.push_back(id(c[0], c[1], c[2]));
          for (int t = 0; t < 3; ++t) {
            ++c[p[t]];
            d.simplices.push_back(id(c[0], c[1], c[2]));
          }
        }
  return d;
}

double seconds(const timeval& t) {
  return double(t.tv_sec) + 1e-6 * double(t.tv_usec);
}

void run_build(benchmark::State& state, const sw::MeshData& base) {
  size_t bytes = 0;
  double user = 0, sys = 0, faults = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sw::MeshData d = base;
    state.ResumeTiming();
    rusage u0, u1;
    getrusage(RUSAGE_SELF, &u0);
    auto c = sw::SimplicialComplex::build(std::move(d));
    getrusage(RUSAGE_SELF, &u1);
    user += seconds(u1.ru_utime) - seconds(u0.ru_utime);
    sys += seconds(u1.ru_stime) - seconds(u0.ru_stime);
    faults += double(u1.ru_minflt - u0.ru_minflt + u1.ru_majflt - u0.ru_majflt);
    benchmark::DoNotOptimize(c.neighbors().data());
    bytes = c.memory_bytes();
    state.PauseTiming();
    { auto sink = std::move(c); }  // free outside the timed region
    state.ResumeTiming();
  }
  const double ns = double(base.num_simplices());
  state.counters["simplices"] = ns;
  state.counters["bytes_per_simplex"] = double(bytes) / ns;
  const double it = double(state.iterations());
  state.counters["user_ns_per_simplex"] = user * 1e9 / (ns * it);
  state.counters["sys_ms"] = sys * 1e3 / it;
  state.counters["page_faults"] = faults / it;  // 4 KiB and 2 MiB alike
  // seconds per million simplices (the target's unit)
  state.counters["s_per_M"] = benchmark::Counter(
      ns / 1e6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BuildTorus(benchmark::State& state) {
  static std::map<int64_t, sw::MeshData> cache;
  const int m = int(state.range(0)), n = m / 2;
  auto it = cache.find(m);
  if (it == cache.end()) it = cache.emplace(m, torus_grid(m, n)).first;
  run_build(state, it->second);
}
// 1000×500 → 1M triangles, 3162×1581 → 10M
BENCHMARK(BM_BuildTorus)->Arg(1000)->Arg(3162)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildCubeTorus(benchmark::State& state) {
  static sw::MeshData base = cube_torus(55);  // 6·55³ ≈ 1.0M tetrahedra
  run_build(state, base);
}
BENCHMARK(BM_BuildCubeTorus)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
