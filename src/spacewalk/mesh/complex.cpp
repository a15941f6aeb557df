// Building the simplicial complex and its facet adjacency (the generalised winged structure
// of the paper, §3). The adjacency is built in bulk by a counting sort of the half-facets on
// the smallest vertex of their facet: no hashing, no allocation per facet, linear time.
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sw {
namespace {

constexpr int kMaxAmbientDimension = 1024;

struct FacetKey {
  Index v[3];
  bool operator==(const FacetKey& o) const {
    return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2];
  }
};

inline FacetKey make_key(const Index* simplex, int K, int f) {
  FacetKey k{{-1, -1, -1}};
  int j = 0;
  for (int i = 0; i <= K; ++i)
    if (i != f) k.v[j++] = simplex[i];
  // sorting network for the <= 3 facet vertices (padding -1 stays last: j counts real ones)
  auto cswap = [&](int a, int b) {
    if (k.v[a] > k.v[b]) std::swap(k.v[a], k.v[b]);
  };
  if (j >= 2) cswap(0, 1);
  if (j == 3) cswap(1, 2), cswap(0, 1);
  return k;
}

/// Vertex clusters under "closer than tol" (union–find; a cluster is represented by its
/// smallest index).
struct Clusters {
  std::vector<Index> parent;
  explicit Clusters(Index n) : parent(make_huge_vector<Index>(size_t(n))) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  Index find(Index a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

/// Join every two vertices closer than `tol` (full N-D distance, d² <= tol²) whose cells of
/// size tol on the first min(N, 3) coordinates are neighbours (the grid that defines welding:
/// a pair within tol always is, up to the rounding of the cell index). The pairs are found
/// on a coarser grid of the projections onto two generic directions u and w of those
/// coordinates (|Δ(u·x)|, |Δ(w·x)| <= |Δx| <= tol for every pair, so a pair lies in the same
/// or neighbouring cells of size tol): rows along u bucket-sorted, each row sorted by its
/// column along w and swept together with the next row. A vertex meets the few vertices of
/// its 3 × 2 cells, not every vertex within tol along one direction (on a surface, O(√V) of
/// them): linear time for vertices spread over space, O(V) memory. Runs of identical points
/// sweep once.
void join_close_vertices(const double* pos, Index nV, int N, double tol, Clusters& cl) {
  if (nV < 2) return;
  const int G = std::min(N, 3);
  // Irrational weights, u and w orthonormal: no axis-aligned row or plane of vertices
  // projects onto one point.
  static constexpr double kU[3] = {0.7745966692414834, 0.5163977794943222, 0.3651483716701107};
  static constexpr double kW[3] = {0.08846151249326571, -0.660136362391501, 0.745918590635681};
  std::vector<double> key = make_huge_vector<double>(size_t(nV));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, lo_w = lo, hi_w = -lo, big = 0;
  for (Index v = 0; v < nV; ++v) {
    const double* x = pos + size_t(v) * N;
    double k = 0, kw = 0, a = 0, aw = 0;
    for (int i = 0; i < G; ++i) {
      k += kU[i] * x[i], a += std::abs(kU[i] * x[i]);
      kw += kW[i] * x[i], aw += std::abs(kW[i] * x[i]);
    }
    key[size_t(v)] = k;
    lo = std::min(lo, k), hi = std::max(hi, k), big = std::max({big, a, aw});
    lo_w = std::min(lo_w, kw), hi_w = std::max(hi_w, kw);
  }
  // The window: tol, plus the rounding of the projections (a few ulps of their magnitude);
  // cells wider by the rounding of their index, so a pair's indices differ by at most one.
  const double ulps = 8 * std::numeric_limits<double>::epsilon() * big;
  const double window = tol * (1 + 1e-12) + ulps;
  const double cell = window * (1 + 1e-6) + ulps;
  // Rows: V buckets along u of at least a cell's width; the records carry the first
  // coordinates and the column, so the sweep reads them in order, not the positions at random.
  struct Rec {
    double x[3];
    long long column;
    Index v, bucket;
  };
  const double width = std::max(cell, (hi - lo) / double(nV));
  // The indices as truncations (floor for the quotients >= 0 they are, one instruction),
  // clamped before the cast.
  const auto bucket_of = [&](double k) {
    const double b = width > 0 ? (k - lo) / width : 0.0;
    return b >= double(nV - 1) ? nV - 1 : b > 0 ? Index(b) : 0;
  };
  const auto column_of = [&](const double* x) {
    double kw = 0;
    for (int i = 0; i < G; ++i) kw += kW[i] * x[i];
    const double c = cell > 0 ? (kw - lo_w) / cell : 0.0;
    return c >= 0x1p62 ? (1LL << 62) : c > 0 ? (long long)c : 0LL;
  };
  std::vector<Rec, UninitAllocator<Rec>> rec;  // every record written below
  reserve_huge(rec, size_t(nV));
  rec.resize(size_t(nV));
  std::vector<Index> end = make_huge_vector<Index>(size_t(nV) + 1, 0);  // of each row
  {
    std::vector<Index>& start = end;
    for (Index v = 0; v < nV; ++v) ++start[size_t(bucket_of(key[size_t(v)])) + 1];
    for (size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    // Two passes, each writing where the cache holds it: first into runs of 2^shift rows (at
    // most kRuns runs, so each run's next record is a cache line already loaded), then each
    // run on its own (a few hundred kB) into its rows. Scattering straight into the rows of a
    // large mesh missed the cache at almost every record (neighbouring vertices land far
    // apart).
    constexpr Index kRuns = 2048;
    int shift = 0;
    while ((nV >> shift) > kRuns) ++shift;
    const Index runs = ((nV - 1) >> shift) + 1;
    std::vector<Index> fill(static_cast<size_t>(runs));
    for (Index g = 0; g < runs; ++g) fill[size_t(g)] = start[size_t(g) << shift];
    for (Index v = 0; v < nV; ++v) {
      const Index b = bucket_of(key[size_t(v)]);
      Rec& r = rec[size_t(fill[size_t(b >> shift)]++)];
      const double* x = pos + size_t(v) * N;
      r.v = v;
      r.bucket = b;
      r.column = column_of(x);
      for (int i = 0; i < 3; ++i) r.x[i] = i < G ? x[i] : 0.0;
    }
    std::vector<Rec, UninitAllocator<Rec>> run;
    for (Index g = 0; g < runs; ++g) {  // run g's rows' starts are moved only here
      const Index r0 = start[size_t(g) << shift],
                  r1 = start[std::min(size_t(nV), size_t(g + 1) << shift)];
      if (r1 - r0 == 1) {
        ++start[size_t(rec[size_t(r0)].bucket)];
        continue;
      }
      run.assign(rec.begin() + r0, rec.begin() + r1);
      for (const Rec& r : run) rec[size_t(start[size_t(r.bucket)]++)] = r;
    }
    // start[b] is now the end of row b: sort each row of more than one by column, then by
    // the coordinates (identical points next to each other).
    Index b0 = 0;
    for (Index b = 0; b < nV; ++b) {
      const Index b1 = start[size_t(b)];
      if (b1 - b0 > 1)
        std::sort(rec.begin() + b0, rec.begin() + b1, [](const Rec& p, const Rec& q) {
          if (p.column != q.column) return p.column < q.column;
          for (int i = 0; i < 3; ++i)
            if (p.x[i] != q.x[i]) return p.x[i] < q.x[i];
          return p.v < q.v;
        });
      b0 = b1;
    }
  }
  std::vector<double>().swap(key);

  struct Cell {
    long long c[3];
  };
  auto cell_of = [&](Index v) {
    Cell c{{0, 0, 0}};
    for (int i = 0; i < G; ++i) {
      // Clamped: a huge coordinate over a tiny tol (or tol = 0 when all vertices coincide)
      // would overflow the cast (UB, found by fuzz_build); clamping only joins cells, the
      // distance still decides.
      const double q = std::floor(pos[size_t(v) * N + i] / tol);
      c.c[i] = q >= 0x1p62 ? (1LL << 62) : q <= -0x1p62 ? -(1LL << 62) : q == q ? (long long)q : 0;
    }
    return c;
  };
  auto neighbours = [&](const Cell& a, const Cell& b) {
    // Not a - b > 1: the difference of cells clamped at both ends overflows (fuzz_build).
    for (int i = 0; i < G; ++i)
      if (a.c[i] > b.c[i] + 1 || b.c[i] > a.c[i] + 1) return false;
    return true;
  };
  auto same_point = [&](const Rec& p, const Rec& q) {
    for (int i = 0; i < G; ++i)
      if (p.x[i] != q.x[i]) return false;
    for (int i = G; i < N; ++i)
      if (pos[size_t(p.v) * N + i] != pos[size_t(q.v) * N + i]) return false;
    return true;
  };
  const double tol2 = tol * tol;
  // A candidate pair: d² over all N coordinates in order, as the weld defines it; its first G
  // terms, from the records, already decide most (a sum of squares only grows).
  const auto pair = [&](const Rec& p, const Rec& q) {
    double d2 = 0;
    for (int k = 0; k < G; ++k) {
      const double t = q.x[k] - p.x[k];
      d2 += t * t;
    }
    if (d2 > tol2) return;
    for (int k = G; k < N; ++k) {
      const double t = pos[size_t(q.v) * N + k] - pos[size_t(p.v) * N + k];
      d2 += t * t;
    }
    if (d2 <= tol2 && neighbours(cell_of(p.v), cell_of(q.v))) cl.unite(q.v, p.v);
  };
  // Each vertex against the rest of its row in its column and the next, and the next row in
  // the three columns around its own: every pair of neighbouring cells once.
  Index b0 = 0;
  for (Index b = 0; b < nV; ++b) {
    const Index b1 = end[size_t(b)];
    const Index n1 = b + 1 < nV ? end[size_t(b) + 1] : b1;  // the next row: [b1, n1)
    Index below = b1;  // its first record in a column >= the current one's − 1
    for (Index i = b0; i < b1; ++i) {
      const Rec& p = rec[size_t(i)];
      if (i + 1 < b1 && same_point(p, rec[size_t(i) + 1])) {
        cl.unite(p.v, rec[size_t(i) + 1].v);  // the next one finds the same pairs
        continue;
      }
      for (Index j = i + 1; j < b1 && rec[size_t(j)].column <= p.column + 1; ++j)
        pair(p, rec[size_t(j)]);
      while (below < n1 && rec[size_t(below)].column < p.column - 1) ++below;
      for (Index j = below; j < n1 && rec[size_t(j)].column <= p.column + 1; ++j)
        pair(p, rec[size_t(j)]);
    }
    b0 = b1;
  }
}

// Welding: vertices closer than `tol` are merged (join_close_vertices). Returns the new index
// of every old vertex and the number of kept vertices.
std::vector<Index> weld_map(const MeshData& d, double tol, Index& kept) {
  const Index nV = d.num_vertices();
  Clusters cl(nV);
  join_close_vertices(d.positions.data(), nV, d.N, tol, cl);
  // Representatives keep their relative order; the smallest index of a cluster represents it.
  std::vector<Index> newidx(nV, -1);
  kept = 0;
  for (Index v = 0; v < nV; ++v)
    if (cl.find(v) == v) newidx[v] = kept++;
  for (Index v = 0; v < nV; ++v) newidx[v] = newidx[cl.find(v)];
  return newidx;
}

/// The sum of the lengths of every simplex's edges (an edge as often as simplices have it), in
/// the order of the simplices and of their vertex pairs (a < b). kN, kVps: N and K + 1, or 0
/// for values known at run time only.
template <int kN, int kVps>
void edge_length_sum(const std::vector<double>& positions, const std::vector<Index>& simplices,
                     double& sum, long long& edges, int n_rt = 0, int vps_rt = 0) {
  const int N = kN > 0 ? kN : n_rt, vps = kVps > 0 ? kVps : vps_rt;
  for (size_t s = 0; s + size_t(vps) <= simplices.size(); s += size_t(vps))
    for (int a = 0; a < vps; ++a)
      for (int b = a + 1; b < vps; ++b) {
        const double* p = &positions[size_t(simplices[s + size_t(a)]) * size_t(N)];
        const double* q = &positions[size_t(simplices[s + size_t(b)]) * size_t(N)];
        double d2 = 0;
        for (int i = 0; i < N; ++i) d2 += (p[i] - q[i]) * (p[i] - q[i]);
        sum += std::sqrt(d2);
        ++edges;
      }
}

/// The mean of the simplices' edge lengths (each simplex's edges counted) and the bounding-box
/// diagonal of all vertices: what default_weld_tolerance() is made of.
double weld_tolerance(int N, int K, const std::vector<double>& positions,
                      const std::vector<Index>& simplices) {
  const Index nV = Index(positions.size() / size_t(N));
  if (nV == 0) return 0;
  std::vector<double> lo(size_t(N), std::numeric_limits<double>::infinity()),
      hi(size_t(N), -std::numeric_limits<double>::infinity());
  for (Index v = 0; v < nV; ++v)
    for (int i = 0; i < N; ++i) {
      lo[size_t(i)] = std::min(lo[size_t(i)], positions[size_t(v) * N + i]);
      hi[size_t(i)] = std::max(hi[size_t(i)], positions[size_t(v) * N + i]);
    }
  Vec extent(N);
  for (int i = 0; i < N; ++i) extent[i] = hi[size_t(i)] - lo[size_t(i)];
  double sum = 0;
  long long edges = 0;
  switch (N * 4 + K) {  // the common cases unrolled (the same sums in the same order)
    case 3 * 4 + 2:
      edge_length_sum<3, 3>(positions, simplices, sum, edges);
      break;
    case 4 * 4 + 2:
      edge_length_sum<4, 3>(positions, simplices, sum, edges);
      break;
    case 4 * 4 + 3:
      edge_length_sum<4, 4>(positions, simplices, sum, edges);
      break;
    default:
      edge_length_sum<0, 0>(positions, simplices, sum, edges, N, K + 1);
  }
  const double floor = tol::kWeldRelative * std::max(extent.norm(), 1e-300);
  return edges ? std::max(floor, tol::kWeldEdgeRelative * sum / double(edges)) : floor;
}

}  // namespace

double default_weld_tolerance(const MeshData& d) {
  return weld_tolerance(d.N, d.K, d.positions, d.simplices);
}

double default_weld_tolerance(const SimplicialComplex& c) {
  return weld_tolerance(c.ambient_dimension(), c.simplex_dimension(), c.positions(), c.simplices());
}

Index count_weld_merges(const SimplicialComplex& c, double tol) {
  const Index nV = c.num_vertices();
  Clusters cl(nV);
  join_close_vertices(c.positions().data(), nV, c.ambient_dimension(), tol, cl);
  Index kept = 0;
  for (Index v = 0; v < nV; ++v) kept += cl.find(v) == v;
  return nV - kept;
}

SimplicialComplex SimplicialComplex::build(MeshData d, const BuildOptions& opts) {
  const std::string& nm = d.name.empty() ? std::string("<mesh>") : d.name;
  if (d.K < 1 || d.K > 3)
    throw MeshError(
        fmt::format("{}: simplex dimension K={} is not supported (1, 2 or 3)", nm, d.K));
  if (d.N < d.K || d.N > kMaxAmbientDimension)
    throw MeshError(fmt::format("{}: ambient dimension N={} is out of range [{}, {}]", nm, d.N, d.K,
                                kMaxAmbientDimension));
  if (d.positions.size() % size_t(d.N) != 0)
    throw MeshError(
        fmt::format("{}: {} coordinates is not a multiple of N={}", nm, d.positions.size(), d.N));
  const int vps = d.K + 1;
  if (d.simplices.size() % size_t(vps) != 0)
    throw MeshError(
        fmt::format("{}: {} indices is not a multiple of K+1={}", nm, d.simplices.size(), vps));
  if (d.num_vertices() == std::numeric_limits<Index>::max() ||
      d.simplices.size() / vps >= size_t(std::numeric_limits<Index>::max() / vps))
    throw MeshError(fmt::format("{}: too many elements", nm));
  const Index nV = d.num_vertices();
  for (size_t i = 0; i < d.positions.size(); ++i)
    if (!std::isfinite(d.positions[i]))
      throw MeshError(fmt::format("{}: vertex {} has a non-finite coordinate", nm, i / d.N));
  for (size_t i = 0; i < d.simplices.size(); ++i)
    if (d.simplices[i] < 0 || d.simplices[i] >= nV)
      throw MeshError(fmt::format("{}: simplex {} refers to vertex {} (the mesh has {} vertices)",
                                  nm, i / vps, d.simplices[i], nV));
  if (!d.vertex_colors.empty() && d.vertex_colors.size() != size_t(nV) * 4)
    throw MeshError(fmt::format("{}: vertex colour count does not match vertex count", nm));
  if (!d.simplex_colors.empty() && d.simplex_colors.size() != d.simplices.size() / vps * 4)
    throw MeshError(fmt::format("{}: simplex colour count does not match simplex count", nm));

  auto repeats = [vps](const Index* s) {
    for (int i = 0; i < vps; ++i)
      for (int j = i + 1; j < vps; ++j)
        if (s[i] == s[j]) return true;
    return false;
  };
  for (size_t s = 0; s < d.simplices.size() / vps; ++s)
    if (repeats(&d.simplices[s * vps]))
      throw MeshError(fmt::format("{}: simplex {} repeats a vertex (degenerate)", nm, s));

  SimplicialComplex c;
  c.N_ = d.N;
  c.K_ = d.K;
  c.name_ = d.name;

  if (opts.weld && nV > 0) {
    const double tol = opts.weld_tolerance > 0 ? opts.weld_tolerance : default_weld_tolerance(d);
    Index kept = 0;
    std::vector<Index> map = weld_map(d, tol, kept);
    std::vector<double> pos(size_t(kept) * d.N);
    std::vector<float> vcol(d.vertex_colors.empty() ? 0 : size_t(kept) * 4);
    std::vector<char> seen(kept, 0);
    for (Index v = 0; v < nV; ++v) {
      Index n = map[v];
      if (seen[n]) continue;
      seen[n] = 1;
      std::copy_n(&d.positions[size_t(v) * d.N], d.N, &pos[size_t(n) * d.N]);
      if (!vcol.empty()) std::copy_n(&d.vertex_colors[size_t(v) * 4], 4, &vcol[size_t(n) * 4]);
    }
    std::vector<Index> simp;
    std::vector<float> scol;
    simp.reserve(d.simplices.size());
    const size_t nS0 = d.simplices.size() / vps;
    for (size_t s = 0; s < nS0; ++s) {
      Index tmp[4];
      for (int i = 0; i < vps; ++i) tmp[i] = map[d.simplices[s * vps + i]];
      if (repeats(tmp)) {
        ++c.nCollapsed_;
        continue;
      }
      simp.insert(simp.end(), tmp, tmp + vps);
      if (!d.simplex_colors.empty())
        scol.insert(scol.end(), &d.simplex_colors[s * 4], &d.simplex_colors[s * 4] + 4);
    }
    c.nWelded_ = nV - kept;
    d.positions = std::move(pos);
    d.vertex_colors = std::move(vcol);
    d.simplices = std::move(simp);
    d.simplex_colors = std::move(scol);
  }

  c.positions_ = std::move(d.positions);
  c.simplices_ = std::move(d.simplices);
  c.vertex_colors_ = std::move(d.vertex_colors);
  c.simplex_colors_ = std::move(d.simplex_colors);
  c.nV_ = static_cast<Index>(c.positions_.size() / c.N_);
  c.nS_ = static_cast<Index>(c.simplices_.size() / vps);
  c.build_adjacency();
  return c;
}

namespace {

// Half-facets grouped by the smallest vertex of their facet: the rest of the sorted facet
// key (K-1 vertices) and the half-facet number.
template <int K>
struct BucketEntry {
  Index rest[K > 1 ? K - 1 : 1];
  Index hf;
  bool same_facet(const BucketEntry& o) const {
    for (int i = 0; i < K - 1; ++i)
      if (rest[i] != o.rest[i]) return false;
    return true;
  }
  bool operator<(const BucketEntry& o) const {
    for (int i = 0; i < K - 1; ++i)
      if (rest[i] != o.rest[i]) return rest[i] < o.rest[i];
    return hf < o.hf;
  }
};

// Buckets up to this size are grouped by a quadratic scan (a vertex of a surface carries
// ~6 half-facets in its bucket); larger ones are sorted.
constexpr int kQuadraticBucket = 32;

}  // namespace

// Bulk facet adjacency by a counting sort of the half-facets on the smallest vertex of their
// facet (linear time, two sequential passes over the simplices, no hashing): a facet's
// half-facets all land in one small bucket, and on meshes whose vertices are numbered
// coherently (every generator and most files) the buckets touched by consecutive simplices
// are close in memory, so the passes stream through the cache. All large arrays are placed
// on huge pages (core/memory.hpp) because first-touch page faults dominated the old
// hash-table build (0.34 s per million triangles, of which ~0.2 s were faults).
template <int K>
void SimplicialComplex::build_adjacency_k() {
  constexpr int vps = K + 1;
  const size_t nHF = size_t(nS_) * vps;
  neighbor_ = make_huge_vector<Index>(nHF, kBoundary);
  neighbor_facet_ = make_huge_vector<std::int8_t>(nHF, -1);
  fan_offsets_.clear();
  fan_half_facets_.clear();
  nBoundary_ = 0;
  if (nHF == 0) return;

  // Pass 1: bucket sizes. start[a + 1] counts the half-facets whose smallest vertex is a.
  std::vector<Index> start = make_huge_vector<Index>(size_t(nV_) + 2, 0);
  const Index* sv = simplices_.data();
  for (Index s = 0; s < nS_; ++s, sv += vps)
    for (int f = 0; f < vps; ++f) ++start[size_t(make_key(sv, K, f).v[0]) + 2];
  for (size_t a = 2; a < start.size(); ++a) start[a] += start[a - 1];

  // Pass 2: scatter; afterwards bucket a is [start[a], start[a+1]), in increasing half-facet
  // order (simplices are visited in order).
  std::vector<BucketEntry<K>> entries;
  reserve_huge(entries, nHF);
  entries.resize(nHF);
  sv = simplices_.data();
  Index hf = 0;
  for (Index s = 0; s < nS_; ++s, sv += vps)
    for (int f = 0; f < vps; ++f, ++hf) {
      const FacetKey key = make_key(sv, K, f);
      BucketEntry<K>& e = entries[size_t(start[size_t(key.v[0]) + 1]++)];
      for (int i = 0; i < K - 1; ++i) e.rest[i] = key.v[i + 1];
      e.hf = hf;
    }

  // Pass 3: group equal facets inside each bucket. Pairs become neighbours; singletons stay
  // boundary; groups of 3+ are non-manifold fans, collected and numbered afterwards.
  std::vector<HalfFacet> fan_members;  // members of every fan, fan by fan, each sorted
  std::vector<Index> fan_starts;       // where each fan begins in fan_members
  Index boundary = 0;
  auto pair = [&](Index h1, Index h2) {
    neighbor_[h1] = h2 / vps;
    neighbor_facet_[h1] = std::int8_t(h2 % vps);
    neighbor_[h2] = h1 / vps;
    neighbor_facet_[h2] = std::int8_t(h1 % vps);
  };
  for (Index a = 0; a < nV_; ++a) {
    BucketEntry<K>* b = entries.data() + start[a];
    const int m = int(start[size_t(a) + 1] - start[a]);
    if (m == 0) continue;
    if (m <= kQuadraticBucket) {
      std::uint32_t used = 0;
      for (int i = 0; i < m; ++i) {
        if (used >> i & 1u) continue;
        int j = i + 1;
        while (j < m && ((used >> j & 1u) || !b[j].same_facet(b[i]))) ++j;
        if (j == m) {
          ++boundary;  // neighbor_ already says kBoundary
          continue;
        }
        used |= 1u << j;
        int k = j + 1;
        while (k < m && ((used >> k & 1u) || !b[k].same_facet(b[i]))) ++k;
        if (k == m) {
          pair(b[i].hf, b[j].hf);
          continue;
        }
        fan_starts.push_back(Index(fan_members.size()));
        fan_members.insert(fan_members.end(), {b[i].hf, b[j].hf});
        for (; k < m; ++k)
          if (!(used >> k & 1u) && b[k].same_facet(b[i])) {
            used |= 1u << k;
            fan_members.push_back(b[k].hf);
          }
      }
    } else {
      std::sort(b, b + m);  // by facet, then half-facet
      for (int i = 0; i < m;) {
        int j = i + 1;
        while (j < m && b[j].same_facet(b[i])) ++j;
        if (j - i == 1) {
          ++boundary;
        } else if (j - i == 2) {
          pair(b[i].hf, b[i + 1].hf);
        } else {
          fan_starts.push_back(Index(fan_members.size()));
          for (int k = i; k < j; ++k) fan_members.push_back(b[k].hf);
        }
        i = j;
      }
    }
  }
  nBoundary_ = boundary;

  // Fans are numbered in increasing order of their smallest half-facet (members are already
  // in increasing order), independent of the bucket layout.
  if (!fan_starts.empty()) {
    fan_starts.push_back(Index(fan_members.size()));
    std::vector<Index> order(fan_starts.size() - 1);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Index x, Index y) {
      return fan_members[fan_starts[x]] < fan_members[fan_starts[y]];
    });
    fan_offsets_.reserve(order.size() + 1);
    fan_half_facets_.reserve(fan_members.size());
    fan_offsets_.push_back(0);
    for (Index g : order) {
      const Index fan = Index(fan_offsets_.size() - 1);
      for (Index i = fan_starts[g]; i < fan_starts[g + 1]; ++i) {
        const HalfFacet h = fan_members[i];
        fan_half_facets_.push_back(h);
        neighbor_[h] = kNonManifoldBase - fan;
        neighbor_facet_[h] = -1;
      }
      fan_offsets_.push_back(Index(fan_half_facets_.size()));
    }
  }
}

void SimplicialComplex::build_adjacency() {
  switch (K_) {
    case 1:
      return build_adjacency_k<1>();
    case 2:
      return build_adjacency_k<2>();
    default:
      return build_adjacency_k<3>();
  }
}

MeshData SimplicialComplex::to_data() const {
  MeshData d;
  d.N = N_;
  d.K = K_;
  d.positions = positions_;
  d.simplices = simplices_;
  d.vertex_colors = vertex_colors_;
  d.simplex_colors = simplex_colors_;
  d.name = name_;
  return d;
}

size_t SimplicialComplex::memory_bytes() const {
  return positions_.capacity() * sizeof(double) + simplices_.capacity() * sizeof(Index) +
         neighbor_.capacity() * sizeof(Index) + neighbor_facet_.capacity() +
         fan_offsets_.capacity() * sizeof(Index) + fan_half_facets_.capacity() * sizeof(HalfFacet);
}

std::vector<std::string> validate(const SimplicialComplex& c) {
  std::vector<std::string> problems;
  auto report = [&](std::string s) {
    if (problems.size() < 50) problems.push_back(std::move(s));
  };
  const int K = c.simplex_dimension(), N = c.ambient_dimension(), vps = K + 1;
  if (K < 1 || K > 3) report(fmt::format("simplex dimension {} out of range", K));
  if (N < K) report(fmt::format("ambient dimension {} below simplex dimension {}", N, K));
  if (c.positions().size() != size_t(c.num_vertices()) * N) report("positions size mismatch");
  if (c.simplices().size() != size_t(c.num_simplices()) * vps) report("simplices size mismatch");
  if (!problems.empty()) return problems;
  for (double x : c.positions())
    if (!std::isfinite(x)) {
      report("non-finite coordinate");
      break;
    }
  Index boundary = 0;
  std::vector<char> fan_seen(c.num_nonmanifold_facets(), 0);
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto sv = c.simplex(s);
    for (int i = 0; i < vps; ++i) {
      if (sv[i] < 0 || sv[i] >= c.num_vertices())
        report(fmt::format("simplex {} index out of range", s));
      for (int j = i + 1; j < vps; ++j)
        if (sv[i] == sv[j]) report(fmt::format("simplex {} repeats vertex {}", s, sv[i]));
    }
    for (int f = 0; f < vps; ++f) {
      const FacetKey key = make_key(sv.data(), K, f);
      const Index n = c.neighbor(s, f);
      if (n == kBoundary) {
        ++boundary;
      } else if (n >= 0) {
        if (n >= c.num_simplices()) {
          report(fmt::format("simplex {} facet {}: neighbour {} out of range", s, f, n));
          continue;
        }
        const int g = c.neighbor_facet(s, f);
        if (g < 0 || g > K) {
          report(fmt::format("simplex {} facet {}: bad neighbour facet {}", s, f, g));
          continue;
        }
        if (c.neighbor(n, g) != s || c.neighbor_facet(n, g) != f)
          report(fmt::format("simplex {} facet {}: adjacency not symmetric", s, f));
        if (!(make_key(c.simplex(n).data(), K, g) == key))
          report(
              fmt::format("simplex {} facet {}: neighbour {} does not share the facet", s, f, n));
        if (n == s) report(fmt::format("simplex {} is its own neighbour", s));
      } else {
        const Index fan = kNonManifoldBase - n;
        if (fan < 0 || fan >= c.num_nonmanifold_facets()) {
          report(fmt::format("simplex {} facet {}: bad fan {}", s, f, fan));
          continue;
        }
        auto members = c.fan(fan);
        if (members.size() < 3)
          report(fmt::format("non-manifold fan {} has {} members", fan, members.size()));
        bool self = false;
        for (HalfFacet h : members) {
          const Index ms = Index(h / vps);
          const int mf = int(h % vps);
          if (ms == s && mf == f) self = true;
          if (!(make_key(c.simplex(ms).data(), K, mf) == key))
            report(fmt::format("non-manifold fan {}: member {} has another facet", fan, ms));
        }
        if (!self) report(fmt::format("simplex {} facet {}: not listed in its fan {}", s, f, fan));
        fan_seen[fan] = 1;
      }
    }
  }
  if (boundary != c.num_boundary_facets())
    report(fmt::format("boundary count {} != stored {}", boundary, c.num_boundary_facets()));
  for (size_t i = 0; i < fan_seen.size(); ++i)
    if (!fan_seen[i]) report(fmt::format("non-manifold fan {} is referenced by no facet", i));
  return problems;
}

}  // namespace sw
