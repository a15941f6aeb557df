#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/obj.hpp>

#include <spacewalk/core/memory.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sw::io {
namespace {

using detail::quote;
using detail::Scanner;

/// Statements of the OBJ specification that carry nothing spacewalk uses.
bool ignorable(std::string_view t) {
  static constexpr std::string_view kIgnored[] = {
      "vt",       "vn",         "vp",        "o",      "g",     "s",      "mg",
      "usemtl",   "mtllib",     "usemap",    "maplib", "lod",   "bevel",  "c_interp",
      "d_interp", "shadow_obj", "trace_obj", "ctech",  "stech", "cstype", "deg",
      "bmat",     "step",       "curv",      "curv2",  "surf",  "parm",   "trim",
      "hole",     "scrv",       "sp",        "end",    "con",   "p"};
  return std::find(std::begin(kIgnored), std::end(kIgnored), t) != std::end(kIgnored);
}

/// Vertex index of a face/line corner "v", "v/vt", "v/vt/vn" or "v//vn" (1-based or negative).
Index corner_index(const Scanner& sc, std::string_view tok, Index nv) {
  auto slash = tok.find('/');
  std::string_view head = tok.substr(0, slash);
  long long i;
  if (!detail::parse_int(head, i)) sc.fail("bad vertex reference " + quote(tok));
  long long v = i > 0 ? i - 1 : nv + i;
  if (i == 0 || v < 0 || v >= nv)
    sc.fail("vertex reference " + std::to_string(i) + " out of range (" + std::to_string(nv) +
            " vertices defined so far)");
  return Index(v);
}

/// Reservation hint: how many lines start with "v " / "f " (or a tab), found with
/// memchr (~20 ms per 50 MB, less than the page faults of growing the arrays); the parse
/// checks every line. Each count is capped at size / 7 (the shortest valid `v x y z` /
/// `f a b c` line), so a hostile file cannot make the reservation much exceed its own size.
void count_statements(std::string_view text, size_t& nv, size_t& nf) {
  const char* p = text.data();
  const char* const end = p + text.size();
  size_t v = 0, f = 0;
  auto at = [&](const char* q) {
    if (end - q >= 2 && (q[1] == ' ' || q[1] == '\t')) {
      v += q[0] == 'v';
      f += q[0] == 'f';
    }
  };
  at(p);
  for (const char* q = p; (q = static_cast<const char*>(std::memchr(q, '\n', size_t(end - q))));)
    at(++q);
  nv = std::min(v, text.size() / 7);
  nf = std::min(f, text.size() / 7);
}

}  // namespace

MeshData read_obj(std::string_view text, const std::string& name, const ReadOptions& opts) {
  Scanner sc(text, name);
  MeshData m;
  m.name = name;
  m.N = 0;
  int per_line = 0;  // numbers per v line (3, 4 or 6), fixed by the first one
  bool colors = false;
  std::vector<Index> faces, lines;
  std::vector<Index> poly;
  long first_line_stmt = 0;
  // Exact reservations from a counting pass, advised as huge pages before the first touch
  // (core/memory.hpp): growing by push_back touched ~2x the final arrays in fresh 4 KiB pages,
  // whose faults cost more than the parse here (docs/BENCHMARKS.md).
  size_t nv_hint = 0, nf_hint = 0;
  count_statements(text, nv_hint, nf_hint);
  reserve_huge(faces, nf_hint * 3);
  while (!sc.at_end()) {
    auto t = sc.next("statement");
    if (t == "v") {
      double c[7];
      int n = 0;
      while (sc.token_on_line()) {
        if (n == 7) sc.fail("v line has more than 7 values");
        c[n++] = sc.number("vertex coordinate");
      }
      if (per_line == 0) {
        if (n != 3 && n != 4 && n != 6)
          sc.fail("v line has " + std::to_string(n) +
                  " values (expected x y z, x y z w, or x y z r g b)");
        per_line = n;
        m.N = n == 4 ? 4 : 3;
        colors = n == 6;
        reserve_huge(m.positions, nv_hint * size_t(m.N));
        if (colors) reserve_huge(m.vertex_colors, nv_hint * 4);
      } else if (n != per_line) {
        sc.fail("v line has " + std::to_string(n) + " values but the first one had " +
                std::to_string(per_line));
      }
      m.positions.insert(m.positions.end(), c, c + m.N);
      if (colors)
        for (int i = 3; i < 7; ++i) m.vertex_colors.push_back(i < 6 ? float(c[i]) : 1.0f);
    } else if (t == "f" || t == "l") {
      const Index nv = m.N ? Index(m.positions.size() / m.N) : 0;
      poly.clear();
      while (sc.token_on_line()) poly.push_back(corner_index(sc, sc.next("vertex"), nv));
      if (t == "f") {
        if (poly.size() < 3)
          sc.fail("face has " + std::to_string(poly.size()) +
                  " vertices (a polygon needs at least 3)");
        if (Index r = detail::repeated_vertex(poly.data(), int(poly.size())); r >= 0)
          sc.fail("face repeats vertex " + std::to_string(r + 1));
        detail::fan_triangulate(poly.data(), int(poly.size()), faces);
      } else {
        if (poly.size() < 2)
          sc.fail("l line has " + std::to_string(poly.size()) + " vertices (needs at least 2)");
        if (!first_line_stmt) first_line_stmt = sc.line();
        for (size_t j = 0; j + 1 < poly.size(); ++j) {
          if (poly[j] == poly[j + 1])
            sc.fail("l line repeats vertex " + std::to_string(poly[j] + 1));
          lines.push_back(poly[j]);
          lines.push_back(poly[j + 1]);
        }
      }
    } else if (ignorable(t)) {
      sc.skip_line();
      continue;
    } else {
      sc.fail("unknown OBJ statement " + quote(t));
    }
    if (sc.token_on_line()) sc.fail("unexpected " + quote(sc.peek()));
  }
  if (m.N == 0) m.N = 3;
  if (!faces.empty()) {
    m.K = 2;
    m.simplices = std::move(faces);
    if (!lines.empty() && opts.warnings)
      opts.warnings->push_back(name + ":" + std::to_string(first_line_stmt) + ": dropped " +
                               std::to_string(lines.size() / 2) +
                               " segments of `l` lines (the file also has faces)");
  } else if (!lines.empty()) {
    m.K = 1;
    m.simplices = std::move(lines);
  } else {
    m.K = 2;
  }
  return m;
}

std::string write_obj(const MeshData& m) {
  detail::check_mesh_for_writing(m);
  if (m.N != 3 && m.N != 4)
    throw IoError("OBJ holds points of R^3 or R^4, not R^" + std::to_string(m.N) +
                  "; use .swc, .ply or .off");
  if (m.K != 1 && m.K != 2)
    throw IoError("OBJ holds curves or surfaces, not K=" + std::to_string(m.K) + "; use .swc");
  const bool vc = m.N == 3 && !m.vertex_colors.empty();
  std::string out = "# written by spacewalk\n";
  out.reserve(m.positions.size() * 12 + m.simplices.size() * 8);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    out += 'v';
    for (int i = 0; i < m.N; ++i) {
      out += ' ';
      detail::append_double(out, m.positions[size_t(v) * m.N + i]);
    }
    if (vc)
      for (int i = 0; i < 3; ++i) {
        out += ' ';
        detail::append_double(out, m.vertex_colors[size_t(v) * 4 + i]);
      }
    out += '\n';
  }
  const int k1 = m.K + 1;
  for (Index s = 0; s < m.num_simplices(); ++s) {
    out += m.K == 2 ? 'f' : 'l';
    for (int i = 0; i < k1; ++i) {
      out += ' ';
      detail::append_int(out, m.simplices[size_t(s) * k1 + i] + 1LL);
    }
    out += '\n';
  }
  return out;
}

}  // namespace sw::io
