#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/medit.hpp>

#include <algorithm>

namespace sw::io {
namespace {

using detail::quote;
using detail::Scanner;

/// Sections that are skipped: name and integers per entry (a negative value means
/// "Dimension reals per entry").
struct SkipSection {
  std::string_view name;
  int ints;
};
constexpr SkipSection kSkipped[] = {{"Hexahedra", 9},
                                    {"Prisms", 7},
                                    {"Pyramids", 6},
                                    {"Corners", 1},
                                    {"Ridges", 1},
                                    {"RequiredVertices", 1},
                                    {"RequiredEdges", 1},
                                    {"RequiredTriangles", 1},
                                    {"RequiredQuadrilaterals", 1},
                                    {"RequiredTetrahedra", 1},
                                    {"NormalAtVertices", 2},
                                    {"TangentAtVertices", 2},
                                    {"NormalAtTriangleVertices", 3},
                                    {"Normals", -1},
                                    {"Tangents", -1},
                                    {"Identifier", 0},
                                    {"Geometry", 0}};

}  // namespace

MeshData read_medit(std::string_view text, const std::string& name, const ReadOptions& opts) {
  Scanner sc(text, name);
  MeshData m;
  m.name = name;
  m.N = 0;
  std::vector<Index> cells[4];  // by K
  long cell_line[4] = {0, 0, 0, 0};
  bool have_vertices = false, ended = false;
  while (!ended && !sc.at_end()) {
    auto kw = sc.next("section keyword");
    long line = sc.line();
    if (kw == "MeshVersionFormatted") {
      long long v = sc.integer("mesh version");
      if (v < 1 || v > 4) sc.fail("unsupported MeshVersionFormatted " + std::to_string(v));
    } else if (kw == "Dimension") {
      long long d = sc.integer("dimension");
      if (d < 1 || d > detail::kMaxDimension)
        sc.fail("Dimension " + std::to_string(d) + " out of range");
      if (have_vertices) sc.fail("Dimension after Vertices");
      m.N = int(d);
    } else if (kw == "Vertices") {
      if (m.N == 0) sc.fail("Vertices before Dimension");
      if (have_vertices) sc.fail("second Vertices section");
      long long n = sc.count("vertex", 2.0 * (m.N + 1));
      m.positions.reserve(size_t(n) * m.N);
      for (long long i = 0; i < n; ++i) {
        for (int c = 0; c < m.N; ++c) m.positions.push_back(sc.number("vertex coordinate"));
        sc.integer("vertex reference");
      }
      have_vertices = true;
    } else if (kw == "Edges" || kw == "Triangles" || kw == "Quadrilaterals" || kw == "Tetrahedra") {
      const int k = kw == "Edges" ? 1 : kw == "Tetrahedra" ? 3 : 2;
      const int per = kw == "Quadrilaterals" ? 4 : k + 1;
      if (!have_vertices) sc.fail(std::string(kw) + " before Vertices");
      long long n = sc.count(std::string(kw), 2.0 * (per + 1));
      const Index nv = Index(m.positions.size() / m.N);
      if (!cell_line[k]) cell_line[k] = line;
      cells[k].reserve(cells[k].size() + size_t(n) * (per == 4 ? 6 : per));
      Index c[4];
      for (long long i = 0; i < n; ++i) {
        for (int j = 0; j < per; ++j) {
          long long v = sc.integer("vertex index");
          if (v < 1 || v > nv)
            sc.fail("vertex index " + std::to_string(v) + " out of range [1, " +
                    std::to_string(nv) + "] (MEDIT indices are 1-based)");
          c[j] = Index(v - 1);
        }
        sc.integer("reference label");
        if (Index r = detail::repeated_vertex(c, per); r >= 0)
          sc.fail(std::string(kw) + " entry " + std::to_string(i + 1) + " repeats vertex " +
                  std::to_string(r + 1));
        if (per == 4 && k == 2)
          detail::fan_triangulate(c, 4, cells[2]);
        else
          cells[k].insert(cells[k].end(), c, c + per);
      }
    } else if (kw == "End") {
      ended = true;
    } else {
      auto it = std::find_if(std::begin(kSkipped), std::end(kSkipped),
                             [&](const SkipSection& s) { return s.name == kw; });
      if (it == std::end(kSkipped)) sc.fail("unknown MEDIT keyword " + quote(kw));
      if (it->ints == 0) {
        sc.skip_line();
        continue;
      }
      if (m.N == 0 && it->ints < 0) sc.fail(std::string(kw) + " before Dimension");
      const int per = it->ints < 0 ? m.N : it->ints;
      long long n = sc.count(std::string(kw), 2.0 * per);
      for (long long i = 0; i < n * per; ++i) sc.next("value");
      if (opts.warnings && n > 0)
        opts.warnings->push_back(name + ":" + std::to_string(line) + ": skipped " +
                                 std::string(kw));
    }
  }
  if (!have_vertices) sc.fail("no Vertices section");
  if (!ended) sc.fail("missing End");
  if (!sc.at_end()) sc.fail("unexpected " + quote(sc.peek()) + " after End");
  int K = 0;
  for (int k = 3; k >= 1 && !K; --k)
    if (!cells[k].empty()) K = k;
  if (!K) K = 2;
  m.K = K;
  m.simplices = std::move(cells[K]);
  for (int k = 1; k <= 3; ++k)
    if (k != K && !cells[k].empty() && opts.warnings)
      opts.warnings->push_back(name + ":" + std::to_string(cell_line[k]) + ": skipped " +
                               std::to_string(cells[k].size() / (k + 1)) +
                               " simplices of dimension " + std::to_string(k) +
                               " (kept dimension " + std::to_string(K) + ")");
  return m;
}

std::string write_medit(const MeshData& m) {
  detail::check_mesh_for_writing(m);
  if (m.N != 2 && m.N != 3)
    throw IoError("MEDIT holds points of R^2 or R^3, not R^" + std::to_string(m.N) + "; use .swc");
  if (m.K < 1) throw IoError("MEDIT needs K >= 1");
  std::string out = "MeshVersionFormatted 2\nDimension " + std::to_string(m.N) + "\n\nVertices\n";
  out += std::to_string(m.num_vertices()) + "\n";
  for (Index v = 0; v < m.num_vertices(); ++v) {
    for (int i = 0; i < m.N; ++i) {
      detail::append_double(out, m.positions[size_t(v) * m.N + i]);
      out += ' ';
    }
    out += "0\n";
  }
  static const char* kSection[] = {"", "Edges", "Triangles", "Tetrahedra"};
  out += std::string("\n") + kSection[m.K] + "\n" + std::to_string(m.num_simplices()) + "\n";
  const int k1 = m.K + 1;
  for (Index s = 0; s < m.num_simplices(); ++s) {
    for (int i = 0; i < k1; ++i) {
      detail::append_int(out, m.simplices[size_t(s) * k1 + i] + 1LL);
      out += ' ';
    }
    out += "0\n";
  }
  out += "\nEnd\n";
  return out;
}

}  // namespace sw::io
