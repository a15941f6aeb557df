// Mesh loading + adjacency build per million faces: ASCII OFF, binary OFF, OBJ and
// binary PLY of the 1M-face torus (1000×500), written once to a temporary folder (and so read
// from the page cache, not the disk). Each iteration is read_mesh() + SimplicialComplex::build;
// `read_only` variants stop after read_mesh. Also: memory per face of the walking structure.
//
// Counters: s_per_Mface (thread CPU seconds per million faces; the machine is shared, so CPU
// time is the comparable figure), minor_faults (first touches of fresh pages, per iteration;
// they dominated before the huge-page work of core/memory.hpp), file_MB.
#include "bench_common.hpp"

#include <spacewalk/io/io.hpp>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

long minor_faults() {
  rusage r{};
  getrusage(RUSAGE_THREAD, &r);
  return r.ru_minflt;
}

// Geomview binary OFF (big-endian int32 counts and indices, float32 coordinates, a colour
// count of 0 per face). The io module reads it but has no writer, so the benchmark writes it.
void write_binary_off(const sw::MeshData& m, const std::string& path) {
  std::string out = "OFF BINARY\n";
  auto put32 = [&out](std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(char((x >> s) & 0xff));
  };
  put32(std::uint32_t(m.num_vertices()));
  put32(std::uint32_t(m.num_simplices()));
  put32(0);
  for (double x : m.positions) {
    const float f = float(x);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put32(u);
  }
  for (sw::Index s = 0; s < m.num_simplices(); ++s) {
    put32(3);
    for (int i = 0; i < 3; ++i) put32(std::uint32_t(m.simplices[size_t(s) * 3 + i]));
    put32(0);
  }
  std::ofstream(path, std::ios::binary).write(out.data(), std::streamsize(out.size()));
}

struct Files {
  fs::path dir;
  std::map<std::string, std::string> path;  // format name -> file
  long faces = 0;
  Files() {
    char tmpl[] = "/tmp/spacewalk-bench-load-XXXXXX";
    dir = mkdtemp(tmpl);
    const sw::MeshData m = sw::shapes::make_shape("torus:R=1,r=0.4,res=1000x500");
    faces = m.num_simplices();
    path["off"] = (dir / "torus.off").string();
    path["off-binary"] = (dir / "torus-binary.off").string();
    path["obj"] = (dir / "torus.obj").string();
    path["ply-binary"] = (dir / "torus.ply").string();
    sw::io::write_mesh(m, path["off"], {sw::io::Format::kOff, true});
    write_binary_off(m, path["off-binary"]);
    sw::io::write_mesh(m, path["obj"], {sw::io::Format::kObj, true});
    sw::io::write_mesh(m, path["ply-binary"], {sw::io::Format::kPlyBinary, true});
  }
  ~Files() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const Files& files() {
  static Files f;
  return f;
}

const char* const kFormats[] = {"off", "off-binary", "obj", "ply-binary"};

void BM_Load(benchmark::State& state) {
  const Files& f = files();
  const std::string fmt = kFormats[state.range(0)];
  const bool build = state.range(1) != 0;
  const std::string& file = f.path.at(fmt);
  double cpu = 0;
  long faults = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    const long f0 = minor_faults();
    sw::MeshData m = sw::io::read_mesh(file);
    if (build) {
      auto c = sw::SimplicialComplex::build(std::move(m));
      benchmark::DoNotOptimize(c.neighbors().data());
      faults += minor_faults() - f0;
      cpu += swbench::thread_cpu_seconds() - c0;
      state.PauseTiming();  // freeing is not loading
      { auto sink = std::move(c); }
      state.ResumeTiming();
    } else {
      benchmark::DoNotOptimize(m.positions.data());
      faults += minor_faults() - f0;
      cpu += swbench::thread_cpu_seconds() - c0;
      state.PauseTiming();
      { auto sink = std::move(m); }
      state.ResumeTiming();
    }
  }
  const double it = double(state.iterations());
  state.counters["s_per_Mface"] = cpu / it / (double(f.faces) / 1e6);
  state.counters["minor_faults"] = double(faults) / it;
  state.counters["file_MB"] = double(fs::file_size(file)) / 1e6;
  state.SetLabel(fmt + (build ? " read+build" : " read only"));
}
BENCHMARK(BM_Load)
    ->ArgsProduct({{0, 1, 2, 3}, {1, 0}})
    ->ArgNames({"format", "build"})
    ->Unit(benchmark::kMillisecond);

// Bytes per face of what a walk reads: the complex (positions, simplices, adjacency) plus the
// walker's per-face layouts (WalkMesh). Reported as counters; the timing is the WalkMesh
// precomputation.
void BM_WalkingStructureMemory(benchmark::State& state) {
  const swbench::Surface& s = swbench::surface("torus:R=1,r=0.4,res=1000x500");
  size_t wm_bytes = 0;
  for (auto _ : state) {
    sw::walk::WalkMesh wm(*s.complex);
    wm_bytes = wm.memory_bytes();
    benchmark::DoNotOptimize(wm_bytes);
  }
  const double faces = double(s.complex->num_simplices());
  state.counters["complex_B_per_face"] = double(s.complex->memory_bytes()) / faces;
  state.counters["walkmesh_B_per_face"] = double(wm_bytes) / faces;
  state.counters["total_B_per_face"] = double(s.complex->memory_bytes() + wm_bytes) / faces;
}
BENCHMARK(BM_WalkingStructureMemory)->Unit(benchmark::kMillisecond);

}  // namespace
