#pragma once
/// \file fuzz_oracle.hpp
/// The oracle shared by spacewalk's libFuzzer targets (fuzz/fuzz_*.cpp) and by the replay
/// test (tests/test_reliability_replay.cpp), which runs every committed seed and regression
/// input through the same checks with the ordinary g++ build.
///
/// A reader may refuse any input, but only with sw::ParseError ("file:line: problem"). What
/// it accepts must be a consistent MeshData (array sizes, indices in range, finite
/// coordinates — the readers promise all three, see io.hpp), SimplicialComplex::build may
/// refuse it only with sw::MeshError, a built complex must pass validate() and give a
/// self-consistent compute_topology(), and the lossless .swc writer must read back exactly.
/// Anything else — a crash, a sanitizer report, another exception type, an allocation
/// beyond libFuzzer's -malloc_limit_mb — is a finding.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/io/tetgen.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sw::fuzz {

/// Largest complex the oracle builds (keeps one input cheap; a reader may accept more).
inline constexpr Index kMaxSimplicesToBuild = Index(1) << 18;

/// An oracle violation: throws in the replay test, aborts (libFuzzer records the input)
/// in the fuzz build.
struct OracleFailure : std::logic_error {
  using std::logic_error::logic_error;
};

[[noreturn]] inline void fail(const std::string& what) {
#ifdef SW_FUZZ_ABORT
  std::fprintf(stderr, "spacewalk fuzz oracle: %s\n", what.c_str());
  std::abort();
#else
  throw OracleFailure(what);
#endif
}

/// A reader's result must be internally consistent.
inline void check_mesh_data(const MeshData& m, const std::string& who) {
  if (m.K < 1 || m.K > 3) fail(who + ": K = " + std::to_string(m.K) + " out of 1..3");
  if (m.N < 1) fail(who + ": N = " + std::to_string(m.N));
  if (m.positions.size() % size_t(m.N)) fail(who + ": positions not a multiple of N");
  if (m.simplices.size() % size_t(m.K + 1)) fail(who + ": simplices not a multiple of K+1");
  const Index nv = m.num_vertices(), ns = m.num_simplices();
  for (double x : m.positions)
    if (!std::isfinite(x)) fail(who + ": non-finite coordinate accepted");
  for (Index i : m.simplices)
    if (i < 0 || i >= nv) fail(who + ": index " + std::to_string(i) + " out of range accepted");
  if (!m.vertex_colors.empty() && m.vertex_colors.size() != size_t(nv) * 4)
    fail(who + ": vertex colours not 4 per vertex");
  if (!m.simplex_colors.empty() && m.simplex_colors.size() != size_t(ns) * 4)
    fail(who + ": simplex colours not 4 per simplex");
}

/// Topology summary must agree with the complex it describes.
inline void check_topology(const SimplicialComplex& c, const TopologyInfo& t,
                           const std::string& who) {
  if (t.simplices != c.num_simplices()) fail(who + ": topology simplex count differs");
  if (t.dimension != c.ambient_dimension() || t.simplex_dimension != c.simplex_dimension())
    fail(who + ": topology dimensions differ");
  if (t.vertices + t.isolated_vertices != c.num_vertices())
    fail(who + ": used + isolated vertices != vertices");
  long long chi = t.vertices - t.edges;
  if (c.simplex_dimension() >= 2) chi += t.faces;
  if (c.simplex_dimension() == 3) chi -= t.tetrahedra;
  if (chi != t.euler_characteristic) fail(who + ": Euler characteristic != V - E + F - T");
  if (t.boundary_facets != c.num_boundary_facets()) fail(who + ": boundary facet count differs");
  if (t.nonmanifold_facets != c.num_nonmanifold_facets())
    fail(who + ": non-manifold count differs");
  if (t.manifold != (t.nonmanifold_facets == 0 && t.nonmanifold_vertices == 0))
    fail(who + ": manifold flag inconsistent");
  if (t.nonmanifold_vertices < 0 || t.nonmanifold_vertices > t.vertices)
    fail(who + ": non-manifold vertex count out of range");
  if (c.num_simplices() > 0 && t.components < 1)
    fail(who + ": no component in a non-empty complex");
  if (t.boundary_facets == 0 && t.boundary_components != 0)
    fail(who + ": boundary components without boundary");
  // The mean edge length is overflow-safe: never NaN, and finite unless the true mean
  // exceeds DBL_MAX, which needs coordinates beyond DBL_MAX / 4.
  if (!(t.mean_edge_length >= 0)) fail(who + ": mean edge length NaN or negative");
  const bool huge = t.bbox_max.size() && (t.bbox_max.cwiseAbs().maxCoeff() > 0.25 * DBL_MAX ||
                                          t.bbox_min.cwiseAbs().maxCoeff() > 0.25 * DBL_MAX);
  if (!huge && !std::isfinite(t.mean_edge_length)) fail(who + ": bad mean edge length");
}

/// Build (with and without welding), validate, summarise.
/// \return the unwelded complex was built
inline bool check_build(const MeshData& m, const std::string& who,
                        SimplicialComplex* out = nullptr) {
  if (m.num_simplices() > kMaxSimplicesToBuild) return false;
  bool built = false;
  for (bool weld : {false, true}) {
    SimplicialComplex c;
    try {
      BuildOptions o;
      o.weld = weld;
      c = SimplicialComplex::build(m, o);
    } catch (const MeshError&) {
      continue;
    }
    const std::string w = who + (weld ? " (welded)" : "");
    auto problems = validate(c);
    if (!problems.empty()) fail(w + ": validate: " + problems.front());
    check_topology(c, compute_topology(c), w);
    if (!weld) {
      built = true;
      if (out) *out = std::move(c);
    }
  }
  return built;
}

/// The .swc writer is lossless: write -> read must give back the same complex exactly.
inline void check_swc_round_trip(const SimplicialComplex& c, const std::string& who) {
  MeshData d = c.to_data();
  std::string text;
  try {
    text = io::write_mesh_to_string(d, io::Format::kSimplex);
  } catch (const IoError& e) {
    fail(who + ": .swc writer refused a built complex: " + e.what());
  }
  MeshData back;
  try {
    back = io::read_mesh_from_memory(text, "roundtrip.swc");
  } catch (const ParseError& e) {
    fail(who + ": .swc of a built complex does not read back: " + e.what());
  }
  if (back.N != d.N || back.K != d.K) fail(who + ": .swc round trip changed N or K");
  if (back.positions != d.positions) fail(who + ": .swc round trip changed coordinates");
  if (back.simplices != d.simplices) fail(who + ": .swc round trip changed simplices");
}

/// Whole oracle for one reader call: `read` may refuse only with a ParseError; what it
/// returns must be consistent, build (or be refused by MeshError) and round-trip as .swc.
template <class Read>
inline void check_read(const Read& read, const std::string& name) {
  MeshData m;
  try {
    m = read();
  } catch (const ParseError& e) {
    if (e.message().empty()) fail(name + ": ParseError without a message");
    if (e.line() < 0) fail(name + ": ParseError with a negative line");
    return;
  } catch (const Error& e) {
    fail(name + ": reader threw a non-ParseError sw::Error: " + e.what());
  }
  check_mesh_data(m, name);
  SimplicialComplex c;
  if (check_build(m, name, &c)) check_swc_round_trip(c, name);
}

/// Whole oracle for one reader input.
/// \param name  file name given to the reader (its extension picks OBJ; includes resolve
///              relative to it)
inline void check_reader_input(std::string_view bytes, const std::string& name,
                               const io::ReadOptions& opts = {}) {
  check_read([&] { return io::read_mesh_from_memory(bytes, name, opts); }, name);
}

/// Oracle for TetGen: the input is the .node text, then (after a NUL byte) the .ele text,
/// then (after another NUL) a .face text, each part optional.
inline void check_tetgen_input(std::string_view bytes) {
  std::string_view part[3];
  for (int i = 0; i < 3; ++i) {
    const size_t nul = i < 2 ? bytes.find('\0') : std::string_view::npos;
    part[i] = bytes.substr(0, nul);
    bytes = nul == std::string_view::npos ? std::string_view() : bytes.substr(nul + 1);
  }
  std::vector<std::pair<io::TetgenCells, io::TetgenText>> cells;
  if (!part[1].empty()) cells.push_back({io::TetgenCells::kEle, {"fuzz.ele", part[1]}});
  if (!part[2].empty()) cells.push_back({io::TetgenCells::kFace, {"fuzz.face", part[2]}});
  check_read([&] { return io::read_tetgen_texts({"fuzz.node", part[0]}, cells, {}); }, "fuzz.node");
}

/// Largest field (samples) the oracle turns into a mesh and builds.
inline constexpr long long kMaxFieldSamplesToMesh = 1 << 12;

/// Oracle for one scalar-field input (PGM, PNG, NRRD, VTK): refusal only by ParseError; an
/// accepted field has 2 or 3 axes, positive spacings and as many finite values as samples;
/// small ones must mesh (field_mesh) into a complex that passes check_build.
inline void check_field_input(std::string_view bytes, const std::string& name) {
  io::ScalarField f;
  try {
    f = io::read_field_from_memory(bytes, name);
  } catch (const ParseError& e) {
    if (e.message().empty()) fail(name + ": ParseError without a message");
    if (e.line() < 0) fail(name + ": ParseError with a negative line");
    return;
  } catch (const Error& e) {
    fail(name + ": field reader threw a non-ParseError sw::Error: " + e.what());
  }
  if (f.dimension != 2 && f.dimension != 3) fail(name + ": field dimension not 2 or 3");
  const long long n = f.size[0] * f.size[1] * f.size[2];
  if (n != static_cast<long long>(f.values.size())) fail(name + ": field size/value mismatch");
  for (int a = 0; a < 3; ++a)
    if (f.size[a] < 1 || (a < f.dimension && f.size[a] < 2) || !(f.spacing[a] > 0))
      fail(name + ": bad field axis");
  for (double v : f.values)
    if (!std::isfinite(v)) fail(name + ": non-finite field value");
  if (n > kMaxFieldSamplesToMesh) return;
  MeshData m;
  try {
    m = io::field_mesh(f);
  } catch (const Error& e) {
    fail(name + ": field_mesh refused an accepted field: " + e.what());
  }
  check_mesh_data(m, name);
  SimplicialComplex c;
  if (!check_build(m, name, &c)) fail(name + ": the graph of a field did not build");
}

}  // namespace sw::fuzz
