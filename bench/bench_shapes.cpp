// Generation cost of the built-in shapes at about 10^6 simplices: parameter grids (torus),
// keyed edgewise subdivision (icosphere, projective plane with antipodal keys), the tesseract
// lattice (s3), and generation + adjacency together (what `spacewalk info torus:...` pays).
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <benchmark/benchmark.h>

namespace {

void generate(benchmark::State& state, const char* spec) {
  long long simplices = 0;
  for (auto _ : state) {
    sw::MeshData d = sw::shapes::make_shape(spec);
    simplices = d.num_simplices();
    benchmark::DoNotOptimize(d.positions.data());
  }
  state.counters["simplices"] = double(simplices);
  state.SetItemsProcessed(state.iterations() * simplices);
}

void generate_and_build(benchmark::State& state, const char* spec) {
  for (auto _ : state) {
    sw::SimplicialComplex c = sw::SimplicialComplex::build(sw::shapes::make_shape(spec));
    benchmark::DoNotOptimize(c.num_simplices());
  }
}

BENCHMARK_CAPTURE(generate, torus_1M, "torus:res=1000x500")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, icosphere_1M, "icosphere:res=224")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, projective_plane_1M, "projective-plane:res=316")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, s3_1M, "s3:res=28")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, flat_3_torus_1M, "flat-3-torus:res=55x55x55")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate_and_build, torus_1M, "torus:res=1000x500")
    ->Unit(benchmark::kMillisecond);

}  // namespace
