// What `spacewalk info MESH` costs against the load of the same file: the 1M- and 10M-face
// tori as binary PLY (written once to a temporary folder: read from the page cache).
//  - BM_ReadBuild: io::read_mesh + SimplicialComplex::build (the load every command pays);
//  - BM_Topology: compute_topology (components, boundary, orientability, genus, edges, angle
//    deficit, pinched vertices; its angle sums on a second thread where there is one);
//  - BM_NearCoincident: io::count_near_coincident (what the default weld would merge);
//  - BM_Info: the command's pipeline, all three, as `spacewalk info` runs it.
// Counters: wall ms (the figure of the target), cpu_ms (thread CPU of the calling thread),
// B_per_face (BM_Info: the peak resident memory the pipeline added, from /proc/self/status
// VmHWM after resetting it), faces.
// Targets (docs/BENCHMARKS.md): topology + near-coincident within 1.5× of read + build at 1M;
// 10M ≤ 10× the 1M time; ≤ 100 B/face.
#include "bench_common.hpp"

#include <spacewalk/io/info_json.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <string>

namespace {

const std::string& spec_of(int which) {
  return which == 0 ? swbench::kTorus1M : swbench::kTorus10M;
}

/// The built complex of a case, loaded once (for the benchmarks of the steps after the load).
const sw::SimplicialComplex& complex_of(int which) {
  static std::unique_ptr<sw::SimplicialComplex> c[2];
  if (!c[which])
    c[which] = std::make_unique<sw::SimplicialComplex>(
        sw::SimplicialComplex::build(sw::io::read_mesh(swbench::mesh_file(spec_of(which), "ply"))));
  return *c[which];
}

/// kB of a /proc/self/status line ("VmHWM:", "VmRSS:").
long status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return 0;
}

/// Reset the peak resident size to the current one (Linux: "5" to /proc/self/clear_refs).
void reset_peak() {
  std::ofstream("/proc/self/clear_refs") << "5";
}

template <class Step>
void run(benchmark::State& state, Step step) {
  const int which = int(state.range(0));
  complex_of(which);  // the file written and the complex built before anything is timed
  double cpu = 0, wall = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    step(which);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += swbench::thread_cpu_seconds() - c0;
  }
  const double it = double(state.iterations());
  state.counters["wall_ms"] = 1e3 * wall / it;
  state.counters["cpu_ms"] = 1e3 * cpu / it;
  state.counters["faces"] = double(complex_of(which).num_simplices());
  state.SetLabel(which == 0 ? "1M torus" : "10M torus");
}

void BM_ReadBuild(benchmark::State& state) {
  run(state, [](int which) {
    auto c =
        sw::SimplicialComplex::build(sw::io::read_mesh(swbench::mesh_file(spec_of(which), "ply")));
    benchmark::DoNotOptimize(c.neighbors().data());
  });
}

void BM_Topology(benchmark::State& state) {
  run(state, [](int which) {
    const sw::TopologyInfo t = sw::compute_topology(complex_of(which));
    benchmark::DoNotOptimize(t.edges);
  });
}

void BM_NearCoincident(benchmark::State& state) {
  run(state, [](int which) {
    benchmark::DoNotOptimize(sw::io::count_near_coincident(complex_of(which)));
  });
}

void BM_Info(benchmark::State& state) {
  const int which = int(state.range(0));
  long peak_kb = 0;
  run(state, [&](int w) {
    reset_peak();
    const long rss0 = status_kb("VmRSS:");
    auto c = sw::SimplicialComplex::build(sw::io::read_mesh(swbench::mesh_file(spec_of(w), "ply")));
    const long long near = sw::io::count_near_coincident(c);
    const sw::TopologyInfo t = sw::compute_topology(c);
    benchmark::DoNotOptimize(near + t.edges);
    peak_kb = std::max(peak_kb, status_kb("VmHWM:") - rss0);
  });
  state.counters["B_per_face"] =
      1024.0 * double(peak_kb) / double(complex_of(which).num_simplices());
}

BENCHMARK(BM_ReadBuild)->DenseRange(0, 1)->ArgName("10M")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Topology)->DenseRange(0, 1)->ArgName("10M")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearCoincident)->DenseRange(0, 1)->ArgName("10M")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Info)->DenseRange(0, 1)->ArgName("10M")->Unit(benchmark::kMillisecond);

}  // namespace
