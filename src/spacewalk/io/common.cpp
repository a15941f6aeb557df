#include <spacewalk/core/error.hpp>
#include <spacewalk/io/detail/common.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sw::io::detail {

Rgba palette_color(long long index) {
  // Hue = frac(index * golden ratio), full saturation, value 0.9 (HSV -> RGB).
  double h = std::fmod(static_cast<double>(index < 0 ? -index : index) * 0.6180339887498949, 1.0);
  double v = 0.9, s = 0.8;
  double hh = h * 6.0;
  int i = static_cast<int>(hh) % 6;
  double f = hh - std::floor(hh);
  double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = 0, g = 0, b = 0;
  switch (i) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  return {float(r), float(g), float(b), 1.0f};
}

Rgba parse_color(const Scanner& sc, const std::string_view* toks, int n) {
  Rgba c{0, 0, 0, 1};
  bool all_int = true, above_one = false;
  for (int i = 0; i < n; ++i) {
    double v;
    if (!parse_double(toks[i], v)) sc.fail("bad colour component " + quote(toks[i]));
    if (!std::isfinite(v)) sc.fail("non-finite colour component " + quote(toks[i]));
    if (!is_integer_literal(toks[i])) all_int = false;
    if (v > 1.0) above_one = true;
    c[i] = static_cast<float>(v);
  }
  if (all_int && above_one)
    for (int i = 0; i < n; ++i) c[i] /= 255.0f;
  return c;
}

Index repeated_vertex(const Index* poly, int m) {
  if (m > 32) {  // a long polygon: sorted (O(m log m)); then the smallest repeated index
    std::vector<Index> v(poly, poly + m);
    std::sort(v.begin(), v.end());
    const auto it = std::adjacent_find(v.begin(), v.end());
    return it == v.end() ? -1 : *it;
  }
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      if (poly[i] == poly[j]) return poly[i];
  return -1;
}

void clamp_colors(MeshData& m) {
  for (auto* c : {&m.vertex_colors, &m.simplex_colors})
    for (float& x : *c) x = std::isfinite(x) ? std::clamp(x, 0.0f, 1.0f) : 1.0f;
}

void complete_colors(MeshData& m) {
  auto fill = [](std::vector<float>& c, size_t count) {
    if (c.empty()) return;
    while (c.size() < 4 * count) c.insert(c.end(), kDefaultColor.begin(), kDefaultColor.end());
    c.resize(4 * count);
  };
  fill(m.vertex_colors, static_cast<size_t>(m.num_vertices()));
  fill(m.simplex_colors, static_cast<size_t>(m.num_simplices()));
}

void check_mesh_for_writing(const MeshData& m) {
  if (m.N < 1 || m.N > kMaxDimension)
    throw IoError("cannot write a mesh of ambient dimension " + std::to_string(m.N));
  if (m.K < 0 || m.K > 3)
    throw IoError("cannot write a mesh of simplex dimension " + std::to_string(m.K));
  if (m.positions.size() % m.N != 0)
    throw IoError("mesh positions are not a multiple of N=" + std::to_string(m.N));
  if (m.simplices.size() % (m.K + 1) != 0)
    throw IoError("mesh simplex indices are not a multiple of K+1=" + std::to_string(m.K + 1));
  const Index nv = m.num_vertices();
  for (Index v : m.simplices)
    if (v < 0 || v >= nv)
      throw IoError("mesh has vertex index " + std::to_string(v) + " out of range [0, " +
                    std::to_string(nv) + ")");
  if (!m.vertex_colors.empty() && m.vertex_colors.size() != 4 * size_t(nv))
    throw IoError("mesh vertex colours are not 4 per vertex");
  if (!m.simplex_colors.empty() && m.simplex_colors.size() != 4 * size_t(m.num_simplices()))
    throw IoError("mesh simplex colours are not 4 per simplex");
}

}  // namespace sw::io::detail
