#pragma once
// Shared fixtures of the benchmarks: meshes built once per process, random walk
// starts, and percentile helpers. Header-only; each bench_*.cpp is its own executable.
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/surface.hpp>

#include "../tests/walk_meshes.hpp"  // rotated(): the same embedding the tests use

#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace swbench {

/// A built mesh with the walker's precomputation (the complex must not move: WalkMesh keeps
/// a pointer to it).
struct Surface {
  std::unique_ptr<sw::SimplicialComplex> complex;
  std::unique_ptr<sw::walk::WalkMesh> wm;
  double mean_edge = 0;  ///< mean edge length over all face edges
};

inline double mean_edge_length(const sw::SimplicialComplex& c) {
  double sum = 0;
  const int n = c.ambient_dimension();
  for (sw::Index f = 0; f < c.num_simplices(); ++f) {
    const auto s = c.simplex(f);
    for (int i = 0; i < 3; ++i) sum += (c.position(s[i]) - c.position(s[(i + 1) % 3])).norm();
  }
  (void)n;
  return sum / (3.0 * c.num_simplices());
}

/// Build (once per process) the surface of a shape spec, optionally rotated into R^n.
inline const Surface& surface(const std::string& spec, int rotate_to_n = 0) {
  static std::map<std::string, Surface> cache;
  const std::string key = spec + "/" + std::to_string(rotate_to_n);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  sw::MeshData d = sw::shapes::make_shape(spec);
  if (rotate_to_n > 0)
    d = walktest::rotated(std::move(d), rotate_to_n, 17);  // no zeros to profit from
  Surface s;
  s.complex = std::make_unique<sw::SimplicialComplex>(sw::SimplicialComplex::build(std::move(d)));
  s.wm = std::make_unique<sw::walk::WalkMesh>(*s.complex);
  s.mean_edge = mean_edge_length(*s.complex);
  return cache.emplace(key, std::move(s)).first->second;
}

/// A random start: uniform face, uniform point in it, uniform direction.
struct Start {
  sw::walk::SurfacePoint at;
  sw::Vec2 dir;
};

inline std::vector<Start> random_starts(const sw::walk::WalkMesh& wm, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<sw::Index> face(0, wm.num_faces() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Start> out;
  out.reserve(size_t(count));
  while (int(out.size()) < count) {
    const sw::Index f = face(rng);
    if (wm.degenerate(f)) continue;
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    // keep off the edges so the start is unambiguous
    a = 0.001 + 0.997 * a, b = 0.001 + 0.997 * b;
    Start s;
    s.at.face = f;
    s.at.bary = sw::Vec3(1 - a - b, a, b);
    s.dir = sw::walk::WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng));
    out.push_back(s);
  }
  return out;
}

/// CPU time of the calling thread in seconds (the machine is shared while benchmarks run, so
/// CPU time is the figure that compares between runs; wall time is reported alongside).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// q-quantile (0..1) of samples (sorted in place).
inline double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  return v[i];
}

/// Torus specs with about the given number of faces (R=1, r=0.4; grids 2:1 like 1000×500).
inline std::string torus_spec(long faces) {
  const long m = std::lround(std::sqrt(double(faces)));  // 2·m·(m/2) = m² faces
  return "torus:R=1,r=0.4,res=" + std::to_string(m) + "x" + std::to_string(m / 2);
}

/// The 1M- and 10M-face tori of the benchmarks (1000×500 as everywhere, and 3162×1581:
/// 9.998 M faces).
inline const std::string kTorus1M = "torus:R=1,r=0.4,res=1000x500";
inline const std::string kTorus10M = torus_spec(10'000'000);

/// A folder of this process's mesh files, removed at exit.
struct MeshFiles {
  std::filesystem::path dir;
  std::map<std::string, std::string> paths;
  MeshFiles() {
    char tmpl[] = "/tmp/spacewalk-bench-XXXXXX";
    dir = mkdtemp(tmpl);
  }
  ~MeshFiles() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

/// The file of a shape spec in a format (write_mesh's extension: "ply" = binary PLY, "off",
/// "obj"), written once per process into a temporary folder, so it is read from the page
/// cache: meshes of 10M faces for the load, info and render benchmarks without a copy in the
/// repository.
inline const std::string& mesh_file(const std::string& spec, const std::string& ext) {
  static MeshFiles files;
  const std::string key = spec + "." + ext;
  auto it = files.paths.find(key);
  if (it != files.paths.end()) return it->second;
  const std::string path =
      (files.dir / ("mesh" + std::to_string(files.paths.size()) + "." + ext)).string();
  sw::io::write_mesh(sw::shapes::make_shape(spec), path);
  return files.paths.emplace(key, path).first->second;
}

}  // namespace swbench
