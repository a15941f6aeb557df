#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/swc.hpp>

#include <cmath>

namespace sw::io {

using detail::quote;
using detail::Scanner;

MeshData read_swc(std::string_view text, const std::string& name, const ReadOptions&) {
  Scanner sc(text, name);
  auto magic = sc.next(std::string(kSwcMagic));
  if (magic != kSwcMagic)
    sc.fail("not a spacewalk complex (expected " + std::string(kSwcMagic) + ")");
  long long version = sc.integer("format version");
  if (version != 1)
    sc.fail("unsupported " + std::string(kSwcMagic) + " version " + std::to_string(version));
  MeshData m;
  m.name = name;
  long long N = sc.integer("dimension N"), K = sc.integer("simplex dimension K");
  if (N < 1 || N > detail::kMaxDimension)
    sc.fail("dimension N=" + std::to_string(N) + " out of range [1, " +
            std::to_string(detail::kMaxDimension) + "]");
  if (K < 1 || K > 3) sc.fail("simplex dimension K=" + std::to_string(K) + " out of range [1, 3]");
  m.N = int(N);
  m.K = int(K);
  long long nv = sc.count("vertex", 2.0 * N);
  long long ns = sc.count("simplex", 2.0 * (K + 1));
  if (double(nv) * 2 * N + double(ns) * 2 * (K + 1) > double(sc.remaining()))
    sc.fail("header announces more vertices and simplices than the file holds (truncated file?)");
  m.positions.reserve(size_t(nv * N));
  for (long long i = 0; i < nv * N; ++i) m.positions.push_back(sc.number("vertex coordinate"));
  m.simplices.reserve(size_t(ns * (K + 1)));
  std::vector<Index> s(size_t(K + 1));
  for (long long i = 0; i < ns; ++i) {
    for (long long j = 0; j <= K; ++j) s[j] = sc.index(Index(nv), "vertex index");
    if (Index r = detail::repeated_vertex(s.data(), int(K + 1)); r >= 0)
      sc.fail("simplex " + std::to_string(i) + " repeats vertex " + std::to_string(r));
    m.simplices.insert(m.simplices.end(), s.begin(), s.end());
  }
  while (!sc.at_end()) {
    auto t = sc.next("section");
    std::vector<float>* dst = nullptr;
    long long count = 0;
    if (t == "VERTEX-COLORS")
      dst = &m.vertex_colors, count = nv;
    else if (t == "SIMPLEX-COLORS")
      dst = &m.simplex_colors, count = ns;
    else
      sc.fail("unknown section " + quote(t) + " (expected VERTEX-COLORS or SIMPLEX-COLORS)");
    if (!dst->empty()) sc.fail("repeated section " + quote(t));
    sc.check_count(count, "colour", 8.0, sc.line());
    dst->reserve(size_t(count) * 4);
    for (long long i = 0; i < count * 4; ++i) {
      // A finite double can still overflow float (1e39): refuse it here, or the writer
      // would emit 'inf' that no reader accepts (found by fuzz_swc).
      const float c = float(sc.number("colour component"));
      if (!std::isfinite(c)) sc.fail("colour component out of float range");
      dst->push_back(c);
    }
  }
  return m;
}

std::string write_swc(const MeshData& m) {
  detail::check_mesh_for_writing(m);
  if (m.K < 1) throw IoError("a spacewalk complex needs K >= 1");
  std::string out = std::string(kSwcMagic) + " 1\n";
  out += std::to_string(m.N) + " " + std::to_string(m.K) + "\n";
  out += std::to_string(m.num_vertices()) + " " + std::to_string(m.num_simplices()) + "\n";
  out.reserve(out.size() + m.positions.size() * 12 + m.simplices.size() * 8);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    for (int i = 0; i < m.N; ++i) {
      if (i) out += ' ';
      detail::append_double(out, m.positions[size_t(v) * m.N + i]);
    }
    out += '\n';
  }
  const int k1 = m.K + 1;
  for (Index s = 0; s < m.num_simplices(); ++s) {
    for (int i = 0; i < k1; ++i) {
      if (i) out += ' ';
      detail::append_int(out, m.simplices[size_t(s) * k1 + i]);
    }
    out += '\n';
  }
  auto colors = [&](const char* title, const std::vector<float>& c) {
    if (c.empty()) return;
    out += title;
    out += '\n';
    for (size_t i = 0; i < c.size(); i += 4) {
      for (int j = 0; j < 4; ++j) {
        if (j) out += ' ';
        detail::append_double(out, c[i + j]);
      }
      out += '\n';
    }
  };
  colors("VERTEX-COLORS", m.vertex_colors);
  colors("SIMPLEX-COLORS", m.simplex_colors);
  return out;
}

}  // namespace sw::io
