// Topological and metric summary of a complex (what `spacewalk info` reports).
#include <spacewalk/core/math.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <spacewalk/core/memory.hpp>
#include <spacewalk/core/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <thread>

namespace sw {
namespace {

struct UnionFind {
  std::vector<Index> p;
  explicit UnionFind(Index n) : p(make_huge_vector<Index>(size_t(n))) {
    std::iota(p.begin(), p.end(), 0);
  }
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
template <int K>
int facet_sign(const Index* sv, int f) {
  Index t[3];
  int n = 0;
  for (int i = 0; i <= K; ++i)
    if (i != f) t[n++] = sv[i];
  int parity = 0;
  for (int i = 0; i < K; ++i)
    for (int j = i + 1; j < K; ++j)
      if (t[i] > t[j]) parity ^= 1;
  return ((f & 1) ^ parity) ? -1 : 1;
}

/// The interior angle between u and v, atan2(|u × v|, u·v), from |u|², |v|² and u·v.
inline double corner_angle(double uu, double vv, double uv) {
  const double cross = std::sqrt(std::max(0.0, uu * vv - uv * uv));
  return sw::math::atan2(cross, uv);
}

template <int kN>
void angle_sums(const SimplicialComplex& c, std::vector<double>& angle_sum,
                std::vector<char>& on_boundary) {
  const int N = kN > 0 ? kN : c.ambient_dimension();
  const Index* t = c.simplices().data();
  const Index* nb = c.neighbors().data();
  for (Index s = 0; s < c.num_simplices(); ++s, t += 3, nb += 3) {
    // The corners from the three edge vectors: corner 0 is between u = e01 and v = e02, corner
    // 1 between e12 and −e01, corner 2 between −e02 and −e12 (each corner's u = next − it,
    // v = previous − it; a negated difference is exact, so its squares and products are those
    // of the corner's own vectors, term by term).
    const double *a = c.position_ptr(t[0]), *b = c.position_ptr(t[1]), *d = c.position_ptr(t[2]);
    double l01 = 0, l02 = 0, l12 = 0, p0 = 0, p1 = 0, p2 = 0;
    for (int i = 0; i < N; ++i) {
      const double e01 = b[i] - a[i], e02 = d[i] - a[i], e12 = d[i] - b[i];
      l01 += e01 * e01, l02 += e02 * e02, l12 += e12 * e12;
      p0 += e01 * e02, p1 += e12 * -e01, p2 += -e02 * -e12;
    }
    angle_sum[t[0]] += corner_angle(l01, l02, p0);
    angle_sum[t[1]] += corner_angle(l12, l01, p1);
    angle_sum[t[2]] += corner_angle(l02, l12, p2);
    for (int i = 0; i < 3; ++i)
      if (nb[i] == kBoundary) {
        on_boundary[t[i == 2 ? 0 : i + 1]] = 1;
        on_boundary[t[i == 0 ? 2 : i - 1]] = 1;
      }
  }
}

}  // namespace

void vertex_angle_sums(const SimplicialComplex& c, std::vector<double>& angle_sum,
                       std::vector<char>& on_boundary) {
  angle_sum = make_huge_vector<double>(size_t(c.num_vertices()), 0.0);
  on_boundary = make_huge_vector<char>(size_t(c.num_vertices()), 0);
  switch (c.ambient_dimension()) {  // unrolled for the common N (the same sums)
    case 3:
      return angle_sums<3>(c, angle_sum, on_boundary);
    case 4:
      return angle_sums<4>(c, angle_sum, on_boundary);
    default:
      return angle_sums<0>(c, angle_sum, on_boundary);
  }
}

namespace {

/// Local index of vertex v in simplex s (or -1).
inline int local_of(const SimplicialComplex& c, Index s, Index v) {
  const auto sv = c.simplex(s);
  for (int i = 0; i < int(sv.size()); ++i)
    if (sv[i] == v) return i;
  return -1;
}

/// Vertices whose corners (simplex, local vertex) fall into more than one class when corners
/// are joined across every facet containing the vertex (manifold neighbours and the
/// half-facets of a non-manifold fan alike): each class is walked once from its first corner
/// (a graph search over the adjacency), so a vertex whose second class starts is pinched.
/// O(simplices · K²), one byte per corner.
template <int K>
Index pinched_vertices(const SimplicialComplex& c) {
  constexpr int vps = K + 1;
  const Index nV = c.num_vertices(), nS = c.num_simplices();
  const size_t corners = size_t(nS) * vps;
  const Index* simp = c.simplices().data();
  const Index* nbr = c.neighbors().data();
  const std::int8_t* nbf = c.neighbor_facets().data();
  std::vector<char> visited = make_huge_vector<char>(corners, 0),
                    seen = make_huge_vector<char>(size_t(nV), 0),
                    pinched = make_huge_vector<char>(size_t(nV), 0);
  std::vector<size_t> stack, cls;
  // Every facet of corner k's simplex through its vertex v: the corners of v across them.
  auto expand = [&](size_t k, Index v) {
    const size_t s = k / vps;
    const int j = int(k % vps);
    for (int f = 0; f < vps; ++f) {  // all facets but the one opposite v
      if (f == j) continue;
      const Index n = nbr[s * vps + size_t(f)];
      if (n >= 0) {
        // v is in the shared facet: one of the neighbour's locals other than its facet's.
        const int g = nbf[s * vps + size_t(f)];
        const Index* nv = simp + size_t(n) * vps;
        for (int l = 0; l < vps; ++l)
          if (l != g && nv[l] == v) {
            const size_t kn = size_t(n) * vps + size_t(l);
            if (!visited[kn]) visited[kn] = 1, stack.push_back(kn);
          }
      } else if (SimplicialComplex::is_nonmanifold(n)) {
        for (HalfFacet h : c.fan(kNonManifoldBase - n)) {
          const Index m = Index(h / vps);
          const int l = local_of(c, m, v);
          if (l < 0) continue;
          const size_t km = size_t(m) * vps + size_t(l);
          if (!visited[km]) visited[km] = 1, stack.push_back(km);
        }
      }
    }
  };
  for (size_t k0 = 0; k0 < corners; ++k0) {
    if (visited[k0]) continue;
    const Index v = simp[k0];
    if (seen[size_t(v)]) pinched[size_t(v)] = 1;
    seen[size_t(v)] = 1;
    visited[k0] = 1;
    bool general = K != 2;
    if constexpr (K == 2) {
      // A surface's corners at v form a fan of triangles through manifold edges: turn around v
      // both ways from k0 until the fan closes or meets the boundary; a non-manifold edge on
      // the way hands the class to the general search below.
      cls.assign(1, k0);
      for (int way = 1; way <= 2 && !general; ++way) {
        size_t s = k0 / 3;
        int f = (int(k0 % 3) + way) % 3;  // an edge of s through v
        for (;;) {
          const Index n = nbr[s * 3 + size_t(f)];
          if (n < 0) {
            general = SimplicialComplex::is_nonmanifold(n);
            break;
          }
          const int g = nbf[s * 3 + size_t(f)];
          const Index* nv = simp + size_t(n) * 3;
          const int l = nv[(g + 1) % 3] == v ? (g + 1) % 3 : (g + 2) % 3;
          const size_t kn = size_t(n) * 3 + size_t(l);
          if (visited[kn]) break;  // the fan closed
          visited[kn] = 1;
          cls.push_back(kn);
          s = size_t(n);
          f = 3 - l - g;  // n's other edge through v
        }
      }
      if (general) stack = cls;
    } else {
      stack.assign(1, k0);
    }
    if (!general) continue;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      expand(k, v);
    }
  }
  return Index(std::count(pinched.begin(), pinched.end(), 1));
}

Index count_pinched_vertices(const SimplicialComplex& c) {
  if (c.simplex_dimension() < 2 || c.num_simplices() == 0) return 0;
  return c.simplex_dimension() == 2 ? pinched_vertices<2>(c) : pinched_vertices<3>(c);
}

/// The distinct edges of the complex (1-faces of its simplices), grouped by their smaller
/// vertex, each group sorted by the larger one: the order of the sorted (smaller, larger)
/// pairs, without sorting them all (a counting sort on the smaller vertex). `other` holds the
/// larger vertices, group a at [first[a], first[a+1]).
struct EdgeList {
  std::vector<size_t> first;
  std::vector<Index> other;
  size_t size() const { return other.size(); }
};

EdgeList distinct_edges(const SimplicialComplex& c) {
  const int vps = c.verts_per_simplex();
  const Index nV = c.num_vertices(), nS = c.num_simplices();
  EdgeList e;
  e.first = make_huge_vector<size_t>(size_t(nV) + 2, 0);
  const Index* simp = c.simplices().data();
  const Index* nbr = c.neighbors().data();
  // Each edge once or more: every simplex's (K + 1)K/2 of them; on a surface, where edges are
  // the facets, each facet once (from the half-facet on the lower simplex of a manifold pair,
  // a boundary half-facet, the first member of a fan).
  auto each = [&](auto&& put) {
    const Index* sv = simp;
    for (Index s = 0; s < nS; ++s, sv += vps) {
      if (vps == 3) {
        for (int f = 0; f < 3; ++f) {
          const Index n = nbr[size_t(s) * 3 + size_t(f)];
          if (n >= 0 ? n < s
                     : SimplicialComplex::is_nonmanifold(n) &&
                           c.fan(kNonManifoldBase - n)[0] != HalfFacet(s) * 3 + f)
            continue;
          const Index a = sv[f == 0 ? 1 : 0], b = sv[f == 2 ? 1 : 2];
          put(std::min(a, b), std::max(a, b));
        }
        continue;
      }
      for (int i = 0; i < vps; ++i)
        for (int j = i + 1; j < vps; ++j) put(std::min(sv[i], sv[j]), std::max(sv[i], sv[j]));
    }
  };
  each([&](Index a, Index) { ++e.first[size_t(a) + 2]; });
  for (size_t a = 2; a < e.first.size(); ++a) e.first[a] += e.first[a - 1];
  reserve_huge(e.other, e.first.back());
  e.other.resize(e.first.back());
  each([&](Index a, Index b) { e.other[e.first[size_t(a) + 1]++] = b; });
  // Sort and deduplicate each group in place, compacting the array as it goes.
  size_t w = 0;
  for (Index a = 0; a < nV; ++a) {
    Index* b = e.other.data() + e.first[size_t(a)];
    Index* end = e.other.data() + e.first[size_t(a) + 1];
    if (b == end) {  // no edge at a (data() may be null: no pointer arithmetic on it)
      e.first[size_t(a)] = w;
      continue;
    }
    if (end - b <= 16) {  // a few per vertex on a mesh: insertion sort
      for (Index* p = b + 1; p < end; ++p)
        for (Index* q = p; q > b && q[-1] > q[0]; --q) std::swap(q[-1], q[0]);
    } else {
      std::sort(b, end);
    }
    e.first[size_t(a)] = w;
    for (Index* p = b; p < end; ++p)
      if (p == b || p[0] != p[-1]) e.other[w++] = *p;
  }
  e.first[size_t(nV)] = w;
  e.first.resize(size_t(nV) + 1);
  e.other.resize(w);
  return e;
}

/// The stableNorm() of the vector (x0, x1, x2) with Eigen's arithmetic for three coefficients
/// (one block: the largest magnitude as the scale, then (y0² + y1²) + y2² of the scaled
/// vector), without its generic machinery (the mean edge length's loop; tests/test_mesh.cpp
/// holds the two equal bit for bit).
double stable_norm3(double x0, double x1, double x2) {
  const double m = std::max({std::abs(x0), std::abs(x1), std::abs(x2)});
  if (!(m > 0)) return 0;
  double scale = m, inv = 1 / m;
  if (inv > std::numeric_limits<double>::max()) {
    inv = std::numeric_limits<double>::max();
    scale = 1 / inv;
  } else if (m > std::numeric_limits<double>::max()) {
    inv = 1;
  }
  const double y0 = x0 * inv, y1 = x1 * inv, y2 = x2 * inv;
  return scale * std::sqrt((y0 * y0 + y1 * y1) + y2 * y2);
}

/// Whether the simplices can be oriented consistently across every manifold facet: union–find
/// over the simplices with each one's orientation relative to its root, the pairs taken in the
/// order of the simplices (the arrays read in order, not breadth first across the mesh); a
/// pair already joined with the other relative orientation means no.
template <int K>
bool orientable(const SimplicialComplex& c) {
  constexpr int vps = K + 1;
  const Index nS = c.num_simplices();
  const Index* simp = c.simplices().data();
  const Index* nbr = c.neighbors().data();
  const std::int8_t* nbf = c.neighbor_facets().data();
  std::vector<Index> parent = make_huge_vector<Index>(size_t(nS));
  std::vector<signed char> flip = make_huge_vector<signed char>(size_t(nS), 1);  // vs parent
  std::iota(parent.begin(), parent.end(), 0);
  // The root of s, and the orientation of s relative to it (paths halved as they are read).
  auto find = [&](Index s, int& rel) {
    rel = 1;
    while (parent[size_t(s)] != s) {
      const Index p = parent[size_t(s)];
      const Index g = parent[size_t(p)];
      flip[size_t(s)] = static_cast<signed char>(flip[size_t(s)] * flip[size_t(p)]);
      parent[size_t(s)] = g;
      rel *= flip[size_t(s)];
      s = g;
    }
    return s;
  };
  for (Index s = 0; s < nS; ++s)
    for (int f = 0; f < vps; ++f) {
      const Index n = nbr[size_t(s) * vps + f];
      if (n <= s) continue;  // boundary, non-manifold, or the pair already taken
      const int g = nbf[size_t(s) * vps + f];
      // Orientation of n for s's: the two induced on the shared facet must be opposite.
      const int want =
          -facet_sign<K>(simp + size_t(s) * vps, f) * facet_sign<K>(simp + size_t(n) * vps, g);
      int rs, rn;
      const Index a = find(s, rs), b = find(n, rn);
      if (a == b) {
        if (rn != want * rs) return false;
      } else {  // orient(b) = orient(n) / rn = want · rs / rn · orient(a)
        parent[size_t(std::max(a, b))] = std::min(a, b);
        flip[size_t(std::max(a, b))] = static_cast<signed char>(want * rs * rn);
      }
    }
  return true;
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

  // The angle sums of Gauss–Bonnet (a third of the work: an atan2 per corner) on a second
  // thread where there is one, the rest on this one; each writes its own results.
  std::vector<double> angle;
  std::vector<char> onb, used = make_huge_vector<char>(size_t(nV), 0);
  Vec d(N);  // an edge's half difference (N != 3)
  const auto angles = [&] {
    if (K == 2) vertex_angle_sums(c, angle, onb);
  };
  const auto rest = [&] {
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

    // Distinct edges (also gives the mean edge length), in the order of their sorted vertex
    // pairs: the mean is summed in that order.
    {
      const EdgeList edges = distinct_edges(c);
      r.edges = (long long)edges.size();
      // Overflow-safe for any finite coordinates: halve before subtracting (|a/2 − b/2| <=
      // DBL_MAX), stableNorm (no overflowing squares), average the halves; only a true mean
      // above DBL_MAX gives +inf. One vector for every difference (stableNorm of a plain vector:
      // the same arithmetic as of the expression, without a temporary each).
      double half_mean = 0;
      const double inv_e = edges.size() == 0 ? 0.0 : 1.0 / double(edges.size());
      for (Index a = 0; a < nV; ++a)
        for (size_t k = edges.first[size_t(a)]; k < edges.first[size_t(a) + 1]; ++k) {
          if (N == 3) {
            const double *p = c.position_ptr(a), *q = c.position_ptr(edges.other[k]);
            half_mean += stable_norm3(0.5 * p[0] - 0.5 * q[0], 0.5 * p[1] - 0.5 * q[1],
                                      0.5 * p[2] - 0.5 * q[2]) *
                         inv_e;
            continue;
          }
          d.noalias() = 0.5 * c.position(a) - 0.5 * c.position(edges.other[k]);
          half_mean += d.stableNorm() * inv_e;
        }
      r.mean_edge_length = 2 * half_mean;
    }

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
    } else if (r.boundary_facets > 0) {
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
    r.orientable = K == 1 ? orientable<1>(c) : K == 2 ? orientable<2>(c) : orientable<3>(c);

    if (K == 2 && r.boundary_facets == 0 && r.manifold && r.components == 1) {
      r.genus = r.orientable ? (2 - r.euler_characteristic) / 2 : 2 - r.euler_characteristic;
    }
  };
  if (K == 2 && std::thread::hardware_concurrency() > 1) {
    parallel_run(2, [&](int id) { id == 0 ? rest() : angles(); });
  } else {
    rest();
    angles();
  }

  if (K == 2) {
    const double pi = std::numbers::pi;
    for (Index v = 0; v < nV; ++v)
      if (used[v]) r.total_angle_deficit += (onb[v] ? pi : 2 * pi) - angle[v];
    r.gauss_bonnet_expected = 2 * pi * double(r.euler_characteristic);
  }

  // Bounding box of the used vertices (exact: minima and maxima, in any order).
  std::vector<double> lo(size_t(N), 0.0), hi(size_t(N), 0.0);
  bool first = true;
  for (Index v = 0; v < nV; ++v) {
    if (!used[v]) continue;
    const double* x = c.position_ptr(v);
    for (int i = 0; i < N; ++i) {
      lo[size_t(i)] = first ? x[i] : std::min(lo[size_t(i)], x[i]);
      hi[size_t(i)] = first ? x[i] : std::max(hi[size_t(i)], x[i]);
    }
    first = false;
  }
  r.bbox_min = Eigen::Map<const Vec>(lo.data(), N);
  r.bbox_max = Eigen::Map<const Vec>(hi.data(), N);
  return r;
}

}  // namespace sw
