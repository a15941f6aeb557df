// Cut-away and slice surfaces of a 3-manifold (cutaway.hpp).
#include <spacewalk/render/cutaway.hpp>

#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace sw::render {
namespace {

void check(const SimplicialComplex& m, const ViewFrame& f, const char* what) {
  if (m.simplex_dimension() != 3)
    throw ArgumentError(fmt::format("{}: needs a 3-manifold (tetrahedra); this mesh has K = {}",
                                    what, m.simplex_dimension()));
  if (f.dimension() != m.ambient_dimension())
    throw ArgumentError(fmt::format("{}: a view frame of R^{} for a mesh in R^{}", what,
                                    f.dimension(), m.ambient_dimension()));
}

Vec centre(const SimplicialComplex& m, Index t) {
  Vec c = Vec::Zero(m.ambient_dimension());
  for (Index v : m.simplex(t)) c += m.position(v);
  return c / 4.0;
}

// Builds the surface from triangles over the manifold's vertices (used ones kept, renumbered)
// or over new vertices.
struct SurfaceBuilder {
  int n;
  std::vector<double> pos;
  std::vector<Index> tris;
  std::vector<Index> source;
  std::unordered_map<Index, Index> old_to_new;

  Index vertex(const SimplicialComplex& m, Index v) {
    auto [it, fresh] = old_to_new.try_emplace(v, Index(pos.size() / size_t(n)));
    if (fresh) pos.insert(pos.end(), m.position_ptr(v), m.position_ptr(v) + n);
    return it->second;
  }
  Index point(const Vec& p) {
    pos.insert(pos.end(), p.data(), p.data() + n);
    return Index(pos.size() / size_t(n)) - 1;
  }
  CutSurface finish() {
    CutSurface out;
    if (tris.empty()) return out;
    MeshData d;
    d.N = n, d.K = 2;
    d.positions = std::move(pos);
    d.simplices = std::move(tris);
    out.surface = SimplicialComplex::build(std::move(d));
    out.source_tet = std::move(source);
    return out;
  }
};

}  // namespace

bool parse_cut_shape(std::string_view word, CutShape& out) {
  if (word == "ball") return out = CutShape::kBall, true;
  if (word == "geodesic") return out = CutShape::kGeodesic, true;
  if (word == "slab") return out = CutShape::kSlab, true;
  return false;
}

CutSurface cut_away(const SimplicialComplex& m, const ViewFrame& f, CutShape shape, double radius,
                    Index start) {
  check(m, f, "cut-away");
  const Index nt = m.num_simplices();
  std::vector<char> keep(size_t(nt), 0);
  radius = std::max(radius, 0.0);
  if (shape == CutShape::kGeodesic && start >= 0 && start < nt) {
    // Dijkstra over the tetrahedra, centre to centre: a ball of the manifold's own metric.
    std::vector<double> dist(size_t(nt), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    dist[size_t(start)] = 0;
    q.push({0, start});
    while (!q.empty()) {
      const auto [d, t] = q.top();
      q.pop();
      if (d > dist[size_t(t)] || d > radius) continue;
      keep[size_t(t)] = 1;
      const Vec ct = centre(m, t);
      for (int k = 0; k < 4; ++k) {
        const Index u = m.neighbor(t, k);
        if (u < 0) continue;
        const double du = d + (centre(m, u) - ct).norm();
        if (du < dist[size_t(u)] && du <= radius) dist[size_t(u)] = du, q.push({du, u});
      }
    }
  } else {
    // In view coordinates: rows 0..3 of R (the projection's x, y, z, w), or the gaze row.
    const int rows = shape == CutShape::kSlab ? 1 : std::min(4, f.dimension());
    const Mat r = shape == CutShape::kSlab ? Mat(f.rotation.row(2)) : Mat(f.rotation.topRows(rows));
    for (Index t = 0; t < nt; ++t)
      keep[size_t(t)] = (r * (centre(m, t) - f.origin)).norm() <= radius;
  }
  if (start >= 0 && start < nt) keep[size_t(start)] = 1;
  SurfaceBuilder b{m.ambient_dimension(), {}, {}, {}, {}};
  // The face opposite local vertex k of a kept tetrahedron is shown when across it there is
  // no kept tetrahedron (boundary and non-manifold faces included).
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  CutSurface out;
  Index kept = 0;
  for (Index t = 0; t < nt; ++t) {
    if (!keep[size_t(t)]) continue;
    ++kept;
    const auto tv = m.simplex(t);
    for (int k = 0; k < 4; ++k) {
      const Index u = m.neighbor(t, k);
      if (u >= 0 && keep[size_t(u)]) continue;
      for (int j : kFace[k]) b.tris.push_back(b.vertex(m, tv[size_t(j)]));
      b.source.push_back(t);
    }
  }
  out = b.finish();
  out.kept = kept;
  return out;
}

CutSurface slice(const SimplicialComplex& m, const ViewFrame& f) {
  check(m, f, "slice");
  // The signed distance of every vertex from the hyperplane: the gaze row of R (V − P).
  const Eigen::RowVectorXd gaze = f.rotation.row(2);
  std::vector<double> z(size_t(m.num_vertices()));
  for (Index i = 0; i < m.num_vertices(); ++i) z[size_t(i)] = gaze * (m.position(i) - f.origin);
  SurfaceBuilder b{m.ambient_dimension(), {}, {}, {}, {}};
  std::unordered_map<std::uint64_t, Index> on_edge;
  auto corner = [&](Index a, Index c) {
    if (a > c) std::swap(a, c);
    const std::uint64_t key = (std::uint64_t(a) << 32) | std::uint64_t(c);
    if (auto it = on_edge.find(key); it != on_edge.end()) return it->second;
    const double s = z[size_t(a)] / (z[size_t(a)] - z[size_t(c)]);
    const Index p = b.point((1 - s) * m.position(a) + s * m.position(c));
    on_edge.emplace(key, p);
    return p;
  };
  for (Index t = 0; t < m.num_simplices(); ++t) {
    const auto tv = m.simplex(t);
    Index pos[4], neg[4];
    int np = 0, nn = 0;
    for (Index v4 : tv) (z[size_t(v4)] > 0 ? pos[np++] : neg[nn++]) = v4;
    if (np == 0 || nn == 0) continue;
    if (np == 1 || nn == 1) {  // one corner alone on its side: a triangle
      const Index lone = np == 1 ? pos[0] : neg[0];
      const Index* other = np == 1 ? neg : pos;
      for (int j = 0; j < 3; ++j) b.tris.push_back(corner(lone, other[j]));
      b.source.push_back(t);
    } else {  // two and two: the quadrilateral a-c, a-d, b-d, b-c in order around it
      const Index q0 = corner(pos[0], neg[0]), q1 = corner(pos[0], neg[1]),
                  q2 = corner(pos[1], neg[1]), q3 = corner(pos[1], neg[0]);
      b.tris.insert(b.tris.end(), {q0, q1, q2, q0, q2, q3});
      b.source.insert(b.source.end(), {t, t});
    }
  }
  return b.finish();
}

}  // namespace sw::render
