// Topological and metric summary of a complex (what `spacewalk info` reports).
#include <spacewalk/mesh/topology.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>

namespace sw {
namespace {

struct UnionFind {
  std::vector<Index> p;
  explicit UnionFind(Index n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  Index find(Index a) {
    while (p[a] != a) a = p[a] = p[p[a]];
    return a;
  }
  void unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

// Orientation sign that simplex s induces on its facet f relative to the sorted facet tuple:
// (-1)^f times the parity of the permutation sorting the facet's vertices.
int facet_sign(std::span<const Index> sv, int K, int f) {
  Index t[3];
  int n = 0;
  for (int i = 0; i <= K; ++i)
    if (i != f) t[n++] = sv[i];
  int parity = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (t[i] > t[j]) parity ^= 1;
  return ((f & 1) ^ parity) ? -1 : 1;
}

double angle_between(const double* a, const double* b, const double* c, int N) {
  // interior angle at a of triangle (a, b, c)
  double uu = 0, vv = 0, uv = 0;
  for (int i = 0; i < N; ++i) {
    const double u = b[i] - a[i], v = c[i] - a[i];
    uu += u * u, vv += v * v, uv += u * v;
  }
  const double cross = std::sqrt(std::max(0.0, uu * vv - uv * uv));
  return std::atan2(cross, uv);
}

}  // namespace

void vertex_angle_sums(const SimplicialComplex& c, std::vector<double>& angle_sum,
                       std::vector<char>& on_boundary) {
  const int N = c.ambient_dimension();
  angle_sum.assign(c.num_vertices(), 0.0);
  on_boundary.assign(c.num_vertices(), 0);
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto t = c.simplex(s);
    for (int i = 0; i < 3; ++i) {
      angle_sum[t[i]] += angle_between(c.position_ptr(t[i]), c.position_ptr(t[(i + 1) % 3]),
                                       c.position_ptr(t[(i + 2) % 3]), N);
      if (c.neighbor(s, i) == kBoundary) {
        on_boundary[t[(i + 1) % 3]] = 1;
        on_boundary[t[(i + 2) % 3]] = 1;
      }
    }
  }
}

namespace {

/// Vertices whose corners (simplex, local vertex) fall into more than one class when corners
/// are joined across every facet containing the vertex (manifold neighbours and the
/// half-facets of a non-manifold fan alike). O(simplices · K²), 4 bytes per corner.
Index count_pinched_vertices(const SimplicialComplex& c) {
  const int K = c.simplex_dimension(), vps = K + 1;
  const Index nV = c.num_vertices(), nS = c.num_simplices();
  if (K < 2 || nS == 0) return 0;
  const size_t corners = size_t(nS) * vps;
  // Corner ids are 32-bit: simplex counts are capped at 2^31 − 1 by the readers, so only a
  // K = 3 complex above 2^30 tetrahedra could exceed them; such a mesh is not checked.
  if (corners > std::numeric_limits<std::uint32_t>::max()) return 0;
  std::vector<std::uint32_t> parent(corners);
  std::iota(parent.begin(), parent.end(), std::uint32_t(0));
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  // Join the corners of simplex s (facet f) with those of simplex n at the same vertices.
  auto join = [&](Index s, int f, Index n) {
    const auto sv = c.simplex(s), nv = c.simplex(n);
    for (int i = 0; i < vps; ++i) {
      if (i == f) continue;
      for (int j = 0; j < vps; ++j)
        if (nv[j] == sv[i])
          unite(std::uint32_t(size_t(s) * vps + i), std::uint32_t(size_t(n) * vps + j));
    }
  };
  for (Index s = 0; s < nS; ++s)
    for (int f = 0; f < vps; ++f) {
      const Index n = c.neighbor(s, f);
      if (n > s) join(s, f, n);
    }
  for (Index fan = 0; fan < c.num_nonmanifold_facets(); ++fan) {
    const auto hf = c.fan(fan);
    for (size_t k = 1; k < hf.size(); ++k)
      join(Index(hf[0] / vps), int(hf[0] % vps), Index(hf[k] / vps));
  }
  constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> root(nV, kUnseen);
  std::vector<char> pinched(nV, 0);
  for (size_t k = 0; k < corners; ++k) {
    const Index v = c.simplices()[k];
    const std::uint32_t r = find(std::uint32_t(k));
    if (root[v] == kUnseen)
      root[v] = r;
    else if (root[v] != r)
      pinched[v] = 1;
  }
  return Index(std::count(pinched.begin(), pinched.end(), 1));
}

}  // namespace

TopologyInfo compute_topology(const SimplicialComplex& c) {
  TopologyInfo r;
  const int K = c.simplex_dimension(), N = c.ambient_dimension(), vps = K + 1;
  const Index nV = c.num_vertices(), nS = c.num_simplices();
  r.dimension = N;
  r.simplex_dimension = K;
  r.simplices = nS;
  r.boundary_facets = c.num_boundary_facets();
  r.nonmanifold_facets = c.num_nonmanifold_facets();

  std::vector<char> used(nV, 0);
  for (Index v : c.simplices()) used[v] = 1;
  r.vertices = Index(std::count(used.begin(), used.end(), 1));
  r.isolated_vertices = nV - r.vertices;

  r.nonmanifold_vertices = count_pinched_vertices(c);
  r.manifold = r.nonmanifold_facets == 0 && r.nonmanifold_vertices == 0;

  // Distinct facets from the adjacency: boundary 1 each, manifold pairs 1/2 each, fans 1 each.
  long long manifold_hf = 0;
  for (Index n : c.neighbors())
    if (n >= 0) ++manifold_hf;
  const long long facets = r.boundary_facets + manifold_hf / 2 + r.nonmanifold_facets;

  // Distinct edges (also gives the mean edge length).
  std::vector<std::uint64_t> edges;
  edges.reserve(size_t(nS) * (vps * (vps - 1) / 2));
  for (Index s = 0; s < nS; ++s) {
    auto sv = c.simplex(s);
    for (int i = 0; i < vps; ++i)
      for (int j = i + 1; j < vps; ++j) {
        std::uint64_t a = std::uint32_t(std::min(sv[i], sv[j])),
                      b = std::uint32_t(std::max(sv[i], sv[j]));
        edges.push_back(a << 32 | b);
      }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  r.edges = (long long)edges.size();
  // Overflow-safe for any finite coordinates: halve before subtracting (|a/2 − b/2| <= DBL_MAX),
  // stableNorm (no overflowing squares), average the halves; only a true mean above DBL_MAX
  // gives +inf.
  double half_mean = 0;
  const double inv_e = edges.empty() ? 0.0 : 1.0 / double(edges.size());
  for (std::uint64_t e : edges)
    half_mean +=
        (0.5 * c.position(Index(e >> 32)) - 0.5 * c.position(Index(e & 0xffffffffu))).stableNorm() *
        inv_e;
  r.mean_edge_length = 2 * half_mean;

  if (K == 2) r.faces = nS;  // the triangles are the simplices
  if (K == 3) {
    r.faces = facets;
    r.tetrahedra = nS;
  }
  r.euler_characteristic = r.vertices - r.edges + r.faces - r.tetrahedra;

  // Connected components of the simplices (through shared vertices).
  UnionFind uf(nV);
  for (Index s = 0; s < nS; ++s) {
    auto sv = c.simplex(s);
    for (int i = 1; i < vps; ++i) uf.unite(sv[0], sv[i]);
  }
  for (Index v = 0; v < nV; ++v)
    if (used[v] && uf.find(v) == v) ++r.components;

  // Boundary components: boundary facets joined through shared vertices (K=1: each free end).
  if (K == 1) {
    r.boundary_components = r.boundary_facets;
  } else {
    UnionFind bf(nV);
    std::vector<char> on_b(nV, 0);
    for (Index s = 0; s < nS; ++s)
      for (int f = 0; f < vps; ++f)
        if (c.neighbor(s, f) == kBoundary) {
          auto sv = c.simplex(s);
          Index first = -1;
          for (int i = 0; i < vps; ++i)
            if (i != f) {
              on_b[sv[i]] = 1;
              if (first < 0)
                first = sv[i];
              else
                bf.unite(first, sv[i]);
            }
        }
    for (Index v = 0; v < nV; ++v)
      if (on_b[v] && bf.find(v) == v) ++r.boundary_components;
  }

  // Orientability: propagate orientations across manifold facets (BFS); a conflict means
  // non-orientable. Non-manifold facets do not constrain it.
  std::vector<signed char> orient(nS, 0);
  std::vector<Index> queue;
  queue.reserve(nS);
  for (Index s0 = 0; s0 < nS && r.orientable; ++s0) {
    if (orient[s0]) continue;
    orient[s0] = 1;
    queue.clear();
    queue.push_back(s0);
    for (size_t qi = 0; qi < queue.size() && r.orientable; ++qi) {
      const Index s = queue[qi];
      for (int f = 0; f < vps; ++f) {
        const Index n = c.neighbor(s, f);
        if (n < 0) continue;
        const int g = c.neighbor_facet(s, f);
        const int want =
            -orient[s] * facet_sign(c.simplex(s), K, f) * facet_sign(c.simplex(n), K, g);
        if (!orient[n]) {
          orient[n] = static_cast<signed char>(want);
          queue.push_back(n);
        } else if (orient[n] != want) {
          r.orientable = false;
          break;
        }
      }
    }
  }

  if (K == 2 && r.boundary_facets == 0 && r.manifold && r.components == 1) {
    r.genus = r.orientable ? (2 - r.euler_characteristic) / 2 : 2 - r.euler_characteristic;
  }

  if (K == 2) {
    std::vector<double> angle;
    std::vector<char> onb;
    vertex_angle_sums(c, angle, onb);
    const double pi = std::numbers::pi;
    for (Index v = 0; v < nV; ++v)
      if (used[v]) r.total_angle_deficit += (onb[v] ? pi : 2 * pi) - angle[v];
    r.gauss_bonnet_expected = 2 * pi * double(r.euler_characteristic);
  }

  r.bbox_min = Vec::Zero(N);
  r.bbox_max = Vec::Zero(N);
  bool first = true;
  for (Index v = 0; v < nV; ++v) {
    if (!used[v]) continue;
    if (first) {
      r.bbox_min = r.bbox_max = c.position(v);
      first = false;
    } else {
      r.bbox_min = r.bbox_min.cwiseMin(c.position(v));
      r.bbox_max = r.bbox_max.cwiseMax(c.position(v));
    }
  }
  return r;
}

}  // namespace sw
