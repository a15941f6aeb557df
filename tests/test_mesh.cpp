// Tests of the mesh model: adjacency, boundary / non-manifold detection, welding, validate(),
// and the topology summary, on small complexes whose topology is known by hand.
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace sw;

namespace {

MeshData make(int N, int K, std::vector<double> p, std::vector<Index> s) {
  MeshData d;
  d.N = N, d.K = K, d.positions = std::move(p), d.simplices = std::move(s), d.name = "test";
  return d;
}

// Boundary of a tetrahedron: a sphere, chi = 2.
MeshData tetra_surface() {
  return make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
}

// A flat grid m×n of squares split into triangles, optionally glued into a torus or a
// Klein bottle (seam (1,v) ~ (0,1-v)) purely through indices.
MeshData grid(int m, int n, int glue /*0 none, 1 torus, 2 klein*/) {
  MeshData d;
  d.N = 3, d.K = 2;
  const int cols = glue ? m : m + 1, rows = glue ? n : n + 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      d.positions.insert(d.positions.end(), {double(i), double(j), 0.0});
  auto id = [&](int i, int j) {
    if (glue) {
      if (i == m) {
        i = 0;
        if (glue == 2) j = (n - j) % n;
      }
      j %= n;
    }
    return Index(j * cols + i);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return d;
}

}  // namespace

TEST(Mesh, TetrahedronSurfaceIsASphere) {
  auto c = SimplicialComplex::build(tetra_surface());
  EXPECT_TRUE(validate(c).empty());
  auto t = compute_topology(c);
  EXPECT_EQ(t.vertices, 4);
  EXPECT_EQ(t.edges, 6);
  EXPECT_EQ(t.faces, 4);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.boundary_facets, 0);
  EXPECT_TRUE(t.orientable);
  EXPECT_TRUE(t.manifold);
  ASSERT_TRUE(t.genus.has_value());
  EXPECT_EQ(*t.genus, 0);
  // Gauss–Bonnet holds exactly for polyhedra (Descartes): total deficit 4π.
  EXPECT_NEAR(t.total_angle_deficit, 4 * std::numbers::pi, 1e-12);
}

TEST(Mesh, AdjacencyIsSymmetricAndSharesTheFacet) {
  auto c = SimplicialComplex::build(grid(7, 5, 1));
  ASSERT_TRUE(validate(c).empty());
  for (Index s = 0; s < c.num_simplices(); ++s)
    for (int f = 0; f < 3; ++f) {
      Index n = c.neighbor(s, f);
      ASSERT_GE(n, 0);
      int g = c.neighbor_facet(s, f);
      EXPECT_EQ(c.neighbor(n, g), s);
      EXPECT_EQ(c.neighbor_facet(n, g), f);
      // the opposite vertices differ and the shared ones agree as sets
      auto a = c.simplex(s), b = c.simplex(n);
      EXPECT_EQ(std::count(b.begin(), b.end(), a[f]), 0);
    }
}

TEST(Mesh, TorusKleinAndPlaneTopology) {
  auto torus = compute_topology(SimplicialComplex::build(grid(8, 6, 1)));
  EXPECT_EQ(torus.euler_characteristic, 0);
  EXPECT_TRUE(torus.orientable);
  EXPECT_EQ(*torus.genus, 1);
  auto klein = compute_topology(SimplicialComplex::build(grid(8, 6, 2)));
  EXPECT_EQ(klein.euler_characteristic, 0);
  EXPECT_FALSE(klein.orientable);
  EXPECT_EQ(*klein.genus, 2);  // demigenus
  auto disk = compute_topology(SimplicialComplex::build(grid(4, 3, 0)));
  EXPECT_EQ(disk.euler_characteristic, 1);
  EXPECT_EQ(disk.boundary_components, 1);
  EXPECT_EQ(disk.boundary_facets, 2 * (4 + 3));
  EXPECT_FALSE(disk.genus.has_value());
  // With boundary, Gauss–Bonnet uses the boundary turning π − θ: flat disk, 2π·1.
  EXPECT_NEAR(disk.total_angle_deficit, 2 * std::numbers::pi, 1e-12);
}

TEST(Mesh, MobiusStripHasOneBoundaryAndIsNonOrientable) {
  // A strip of m squares glued with a half twist: (m, 0) ~ (0, 1), (m, 1) ~ (0, 0).
  const int m = 6;
  MeshData d;
  d.N = 3, d.K = 2;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < m; ++i) d.positions.insert(d.positions.end(), {double(i), double(j), 0.0});
  auto id = [&](int i, int j) { return i == m ? Index((1 - j) * m) : Index(j * m + i); };
  for (int i = 0; i < m; ++i) {
    d.simplices.insert(d.simplices.end(), {id(i, 0), id(i + 1, 0), id(i + 1, 1)});
    d.simplices.insert(d.simplices.end(), {id(i, 0), id(i + 1, 1), id(i, 1)});
  }
  auto t = compute_topology(SimplicialComplex::build(d));
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_FALSE(t.orientable);
  EXPECT_EQ(t.boundary_components, 1);
}

TEST(Mesh, NonManifoldEdgeIsDetectedAndFanned) {
  // Three triangles around edge (0,1) — a "book" with three pages.
  auto c = SimplicialComplex::build(
      make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1}, {0, 1, 2, 0, 1, 3, 1, 0, 4}));
  EXPECT_TRUE(validate(c).empty());
  EXPECT_EQ(c.num_nonmanifold_facets(), 1);
  EXPECT_EQ(c.fan(0).size(), 3u);
  EXPECT_TRUE(SimplicialComplex::is_nonmanifold(c.neighbor(0, 2)));
  auto t = compute_topology(c);
  EXPECT_FALSE(t.manifold);
  EXPECT_EQ(t.nonmanifold_facets, 1);
  EXPECT_EQ(t.boundary_facets, 6);
}

TEST(Mesh, PinchedVerticesMakeTheComplexNonManifold) {
  // The book's edge (0,1) is a non-manifold facet, but its vertices are not pinched: the
  // three pages are joined through that facet.
  {
    auto t = compute_topology(SimplicialComplex::build(
        make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1}, {0, 1, 2, 0, 1, 3, 1, 0, 4})));
    EXPECT_EQ(t.nonmanifold_vertices, 0);
  }
  // Bow-tie: two triangles sharing vertex 0 only. Every edge is manifold (boundary).
  {
    auto t = compute_topology(SimplicialComplex::build(
        make(3, 2, {0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0}, {0, 1, 2, 0, 3, 4})));
    EXPECT_EQ(t.nonmanifold_facets, 0);
    EXPECT_EQ(t.nonmanifold_vertices, 1);
    EXPECT_FALSE(t.manifold);
  }
  // Two tetrahedra surfaces (closed spheres) glued at one vertex: χ = 2 + 2 − 1 = 3, and the
  // shared vertex is pinched.
  {
    auto t = compute_topology(SimplicialComplex::build(
        make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1},
             {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 4, 5, 0, 5, 6, 0, 6, 4, 4, 6, 5})));
    EXPECT_EQ(t.euler_characteristic, 3);
    EXPECT_EQ(t.nonmanifold_vertices, 1);
    EXPECT_FALSE(t.manifold);
    EXPECT_FALSE(t.genus.has_value());
  }
  // K = 3: two tetrahedra sharing only edge (0,1) pinch both of its vertices; sharing a
  // triangle pinches none; sharing one vertex pinches that one.
  const std::vector<double> p{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, -1, 0, 0};
  EXPECT_EQ(compute_topology(SimplicialComplex::build(make(3, 3, p, {0, 1, 2, 3, 0, 1, 4, 5})))
                .nonmanifold_vertices,
            2);
  EXPECT_EQ(compute_topology(SimplicialComplex::build(make(3, 3, p, {0, 1, 2, 3, 0, 1, 2, 5})))
                .nonmanifold_vertices,
            0);
  EXPECT_EQ(compute_topology(SimplicialComplex::build(make(3, 3, p, {0, 1, 2, 3, 0, 4, 5, 6})))
                .nonmanifold_vertices,
            1);
  // Every built-in closed surface of the sweep in test_shapes is free of them (manifold).
  auto torus = compute_topology(SimplicialComplex::build(grid(6, 5, 1)));
  EXPECT_EQ(torus.nonmanifold_vertices, 0);
  EXPECT_TRUE(torus.manifold);
}

TEST(Mesh, MeanEdgeLengthDoesNotOverflowNearDblMax) {
  // Edges 2e308 (beyond DBL_MAX itself), √2·1e308 twice: the mean (2 + 2√2)/3 · 1e308 fits.
  auto t = compute_topology(
      SimplicialComplex::build(make(3, 2, {1e308, 0, 0, -1e308, 0, 0, 0, 1e308, 0}, {0, 1, 2})));
  EXPECT_NEAR(t.mean_edge_length / 1e308, (2 + 2 * std::sqrt(2.0)) / 3, 1e-12);
}
TEST(Mesh, WeldingMergesCoincidentVerticesAndDropsCollapsedSimplices) {
  // Two triangles listed with separate copies of the shared edge, plus a sliver that
  // collapses once welded.
  MeshData d = make(3, 2, {0, 0, 0,     1, 0, 0,      0, 1, 0,   //
                           1, 0, 0,     0, 1, 0,      1, 1, 0,   //
                           1, 0, 1e-13, 1, 0, -1e-13, 2, 0, 0},  // sliver: two copies of (1,0,0)
                    {0, 1, 2, 3, 5, 4, 6, 7, 8});
  auto unwelded = SimplicialComplex::build(d);
  EXPECT_EQ(unwelded.num_boundary_facets(), 9);
  BuildOptions opt;
  opt.weld = true;
  opt.weld_tolerance = 1e-9;
  auto c = SimplicialComplex::build(d, opt);
  EXPECT_TRUE(validate(c).empty());
  EXPECT_EQ(c.num_vertices(), 5);  // 9 − 3 copies of (1,0,0) − 1 copy of (0,1,0)
  EXPECT_EQ(c.num_collapsed_simplices(), 1);
  EXPECT_EQ(c.num_simplices(), 2);
  EXPECT_EQ(c.num_boundary_facets(), 4);
}

TEST(Mesh, CurvesAndTetrahedra) {
  // A closed polygon with 5 segments in R^4: a circle, chi = 0, no boundary.
  MeshData loop;
  loop.N = 4, loop.K = 1;
  for (int i = 0; i < 5; ++i) {
    double a = 2 * std::numbers::pi * i / 5;
    loop.positions.insert(loop.positions.end(), {std::cos(a), std::sin(a), 0, 0});
    loop.simplices.insert(loop.simplices.end(), {Index(i), Index((i + 1) % 5)});
  }
  auto lc = SimplicialComplex::build(loop);
  EXPECT_TRUE(validate(lc).empty());
  auto lt = compute_topology(lc);
  EXPECT_EQ(lt.euler_characteristic, 0);
  EXPECT_EQ(lt.boundary_facets, 0);
  EXPECT_TRUE(lt.orientable);
  // Two tetrahedra sharing a face: a ball, chi = 1, 6 boundary triangles, one boundary sphere.
  auto tc = SimplicialComplex::build(
      make(3, 3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, {0, 1, 2, 3, 1, 2, 3, 4}));
  EXPECT_TRUE(validate(tc).empty());
  auto tt = compute_topology(tc);
  EXPECT_EQ(tt.euler_characteristic, 1);
  EXPECT_EQ(tt.boundary_facets, 6);
  EXPECT_EQ(tt.boundary_components, 1);
  EXPECT_EQ(tt.faces, 7);
}

TEST(Mesh, BadInputIsRejectedWithAReason) {
  EXPECT_THROW(SimplicialComplex::build(make(3, 2, {0, 0, 0}, {0, 0, 0})), MeshError);
  EXPECT_THROW(SimplicialComplex::build(make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 3})),
               MeshError);
  EXPECT_THROW(SimplicialComplex::build(make(3, 2, {0, 0, NAN, 1, 0, 0, 0, 1, 0}, {0, 1, 2})),
               MeshError);
  EXPECT_THROW(SimplicialComplex::build(make(3, 4, {}, {})), MeshError);
  EXPECT_THROW(SimplicialComplex::build(make(1, 2, {0, 1, 2}, {0, 1, 2})), MeshError);
  try {
    SimplicialComplex::build(make(3, 2, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, -5}));
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex -5"), std::string::npos) << e.what();
  }
}

TEST(Mesh, ShuffledSimplexOrderGivesTheSameTopology) {
  // Invariance check: a random permutation of triangles and of vertex order within each
  // triangle must not change any topological number.
  MeshData d = grid(9, 7, 2);
  auto ref = compute_topology(SimplicialComplex::build(d));
  std::mt19937 rng(7);
  const size_t nS = d.simplices.size() / 3;
  std::vector<size_t> perm(nS);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  MeshData e = d;
  for (size_t s = 0; s < nS; ++s) {
    Index t[3] = {d.simplices[perm[s] * 3], d.simplices[perm[s] * 3 + 1],
                  d.simplices[perm[s] * 3 + 2]};
    std::shuffle(t, t + 3, rng);
    std::copy(t, t + 3, &e.simplices[s * 3]);
  }
  auto c = SimplicialComplex::build(e);
  EXPECT_TRUE(validate(c).empty());
  auto got = compute_topology(c);
  EXPECT_EQ(got.euler_characteristic, ref.euler_characteristic);
  EXPECT_EQ(got.orientable, ref.orientable);
  EXPECT_EQ(got.edges, ref.edges);
}

namespace {

/// The distinct edges of c by brute force (a set of sorted pairs), the mean of their lengths
/// summed in sorted order as Eigen's stableNorm of the half difference: the definition
/// compute_topology's counting sort and its three-coordinate norm must reproduce bit for bit.
std::pair<long long, double> edges_by_definition(const SimplicialComplex& c) {
  std::set<std::pair<Index, Index>> e;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    const auto sv = c.simplex(s);
    for (size_t i = 0; i < sv.size(); ++i)
      for (size_t j = i + 1; j < sv.size(); ++j)
        e.insert({std::min(sv[i], sv[j]), std::max(sv[i], sv[j])});
  }
  double half = 0;
  const double inv = e.empty() ? 0.0 : 1.0 / double(e.size());
  for (const auto& [a, b] : e)
    half += (0.5 * c.position(a) - 0.5 * c.position(b)).stableNorm() * inv;
  return {(long long)e.size(), 2 * half};
}

/// Random simplices over nV random vertices (coordinates of every magnitude), some repeated.
MeshData random_complex(int N, int K, int nV, int nS, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> vert(0, nV - 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> mag(-300, 300);
  MeshData d;
  d.N = N, d.K = K, d.name = "random";
  for (int i = 0; i < nV * N; ++i) d.positions.push_back(std::ldexp(u(rng), mag(rng) % 40));
  for (int s = 0; s < nS; ++s) {
    std::vector<Index> t;
    while (int(t.size()) < K + 1) {
      const Index v = vert(rng);
      if (std::find(t.begin(), t.end(), v) == t.end()) t.push_back(v);
    }
    d.simplices.insert(d.simplices.end(), t.begin(), t.end());
    if (s % 5 == 0) d.simplices.insert(d.simplices.end(), t.rbegin(), t.rend());  // again
  }
  return d;
}

/// How many vertices the default weld merges: what build() with weld reports.
Index welded_by_build(const MeshData& d) {
  BuildOptions o;
  o.weld = true;
  return SimplicialComplex::build(d, o).num_welded_vertices();
}

}  // namespace

// The counts a faster algorithm could get wrong, against their definitions: edges (K = 1, 2, 3,
// simplices listed twice, non-manifold fans, random vertices of every magnitude) and the mean
// edge length bit for bit, for N = 3 (the unrolled norm) and N = 5.
TEST(Mesh, EdgesAndMeanEdgeLengthAreTheirDefinitions) {
  for (int K = 1; K <= 3; ++K)
    for (int N : {3, 5}) {
      if (N < K) continue;
      const SimplicialComplex c =
          SimplicialComplex::build(random_complex(N, K, 40, 120, unsigned(10 * K + N)));
      const auto [edges, mean] = edges_by_definition(c);
      const TopologyInfo t = compute_topology(c);
      SCOPED_TRACE(testing::Message() << "K " << K << " N " << N);
      EXPECT_EQ(t.edges, edges);
      EXPECT_EQ(t.mean_edge_length, mean);
      if (K >= 2) {
        EXPECT_GT(t.nonmanifold_facets, 0) << "the random complex has fans";
      }
    }
  // Coordinates whose squares would overflow and ones near the smallest normal doubles.
  for (double scale : {1e300, 1e-300, 1.0}) {
    MeshData d = grid(5, 4, 1);
    for (double& x : d.positions) x = scale * (x + 0.25);
    const SimplicialComplex c = SimplicialComplex::build(d);
    EXPECT_EQ(compute_topology(c).mean_edge_length, edges_by_definition(c).second) << scale;
  }
}

// Pinched vertices where the fan around a vertex passes a non-manifold edge: three pages round
// edge (0, 1), each page two triangles round vertex 0, are one star through the fan (not
// pinched); a fourth fan of triangles at 0 that touches the rest only there is pinched. A
// bow-tie's boundary passes through its pinch twice: one boundary component, one component.
TEST(Mesh, PinchesThroughNonManifoldEdgesAndBoundariesThroughVertices) {
  std::vector<double> p = {0, 0, 0, 1, 0, 0};
  std::vector<Index> s;
  for (int page = 0; page < 3; ++page) {
    const double a = 2 * std::numbers::pi * page / 3;
    const Index b = Index(p.size() / 3), e = b + 1;
    p.insert(p.end(), {0.5, std::cos(a), std::sin(a), 0, 1.5 * std::cos(a), 1.5 * std::sin(a)});
    s.insert(s.end(), {0, 1, b, 0, b, e});
  }
  const auto book = compute_topology(SimplicialComplex::build(make(3, 2, p, s)));
  EXPECT_EQ(book.nonmanifold_facets, 1);
  EXPECT_EQ(book.nonmanifold_vertices, 0);
  const Index f = Index(p.size() / 3);
  p.insert(p.end(), {-1, 0, 0, -1, -1, 0, 0, -1, -1});
  s.insert(s.end(), {0, f, f + 1, 0, f + 1, f + 2});
  const auto pinched = compute_topology(SimplicialComplex::build(make(3, 2, p, s)));
  EXPECT_EQ(pinched.nonmanifold_vertices, 1);
  EXPECT_EQ(pinched.components, 1);
  auto bowtie = compute_topology(SimplicialComplex::build(
      make(3, 2, {0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0}, {0, 1, 2, 0, 3, 4})));
  EXPECT_EQ(bowtie.boundary_facets, 6);
  EXPECT_EQ(bowtie.boundary_components, 1);
  EXPECT_EQ(bowtie.components, 1);
  EXPECT_EQ(bowtie.edges, 6);
  EXPECT_FALSE(bowtie.genus.has_value());
  // Non-orientable through a long way round, with a non-manifold edge elsewhere that must not
  // constrain it: a Klein bottle grid with a flap on one of its edges.
  MeshData k = grid(8, 6, 2);
  const Index flap = k.num_vertices();
  k.positions.insert(k.positions.end(), {0.5, 0.5, 3});
  k.simplices.insert(k.simplices.end(), {0, 1, flap});
  const auto kt = compute_topology(SimplicialComplex::build(k));
  EXPECT_FALSE(kt.orientable);
  EXPECT_EQ(kt.nonmanifold_facets, 1);
  EXPECT_EQ(kt.nonmanifold_vertices, 0);
}

// The near-coincident count (no second build) is what the weld merges: seams jittered within
// the weld distance, a chain of points each within it of the next (merged transitively), all
// vertices at one point, a lattice aligned with the axes, and seams far from the origin.
TEST(Mesh, NearCoincidentVerticesAreWhatTheWeldMerges) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1, 1);
  auto check = [&](const MeshData& d, Index expect, const char* what) {
    const SimplicialComplex c = SimplicialComplex::build(d);
    EXPECT_EQ(count_weld_merges(c, default_weld_tolerance(c)), expect) << what;
    EXPECT_EQ(welded_by_build(d), expect) << what;
  };
  // A 12×9 grid whose seam column is listed twice, the copy moved by 1e-5 of an edge.
  MeshData seam = grid(12, 9, 0);
  const Index nv = seam.num_vertices();
  for (int j = 0; j <= 9; ++j) {
    seam.positions.insert(seam.positions.end(),
                          {12 + 1e-5 * jitter(rng), double(j) + 1e-5 * jitter(rng), 0});
  }
  seam.simplices.insert(seam.simplices.end(), {nv, nv + 1, 0});
  check(seam, 10, "seam");
  for (double offset : {1e6, -3e7}) {
    MeshData far = seam;
    for (size_t i = 0; i < far.positions.size(); i += 3) far.positions[i] += offset;
    check(far, 10, "seam far from the origin");
  }
  // A chain: 30 points 0.4 weld distances apart along a diagonal (each within the distance of
  // the next, the ends 12 apart) in a mesh of unit edges: one cluster of 30.
  MeshData chain = grid(6, 6, 0);
  const double tol = default_weld_tolerance(chain);
  for (int i = 0; i < 30; ++i)
    chain.positions.insert(chain.positions.end(),
                           {3.5 + 0.4 * tol * i / std::sqrt(3.0),
                            3.5 + 0.4 * tol * i / std::sqrt(3.0), 0.4 * tol * i / std::sqrt(3.0)});
  ASSERT_NEAR(default_weld_tolerance(chain), tol, 1e-12 * tol);  // unused vertices: no edges
  check(chain, 29, "chain");
  // Every vertex at one point (a degenerate file): all but one merge, in linear time.
  MeshData one = make(3, 1, std::vector<double>(3 * 20000, 2.5), {0, 1});
  check(one, 19999, "one point");
  // An axis-aligned lattice: nothing merges.
  check(grid(40, 30, 0), 0, "lattice");
}

// The near-coincident count against its definition, pair by pair: clusters of the pairs whose
// distance over all N coordinates is at most tol and whose cells of size tol on the first
// min(N, 3) coordinates are neighbours, by brute force over every pair. Points in pairs and
// triples at about tol (half of them within it) among scattered ones, in R^2, R^3 and R^4.
TEST(Mesh, NearCoincidentCountIsItsDefinitionPairByPair) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1), around(0.5, 1.5);
  std::normal_distribution<double> normal;
  const double tol = 0.01;
  for (int n : {2, 3, 4}) {
    std::vector<double> pos;
    for (int k = 0; k < 600; ++k) {
      std::vector<double> x(static_cast<size_t>(n));
      for (double& xi : x) xi = unit(rng);
      pos.insert(pos.end(), x.begin(), x.end());
      for (int c = 0; c < k % 3; ++c) {  // companions at about tol, in a random direction
        std::vector<double> d(static_cast<size_t>(n));
        double len = 0;
        for (double& di : d) di = normal(rng), len += di * di;
        const double r = tol * around(rng) / std::sqrt(len);
        for (int i = 0; i < n; ++i) pos.push_back(x[size_t(i)] + r * d[size_t(i)]);
      }
    }
    const Index nv = Index(pos.size() / size_t(n));
    std::vector<Index> parent(static_cast<size_t>(nv));
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](Index a) {
      while (parent[size_t(a)] != a) a = parent[size_t(a)];
      return a;
    };
    const int g = std::min(n, 3);
    Index pairs = 0;
    for (Index a = 0; a < nv; ++a)
      for (Index b = a + 1; b < nv; ++b) {
        double d2 = 0;
        bool near_cells = true;
        for (int i = 0; i < n; ++i) {
          const double p = pos[size_t(a) * n + i], q = pos[size_t(b) * n + i];
          d2 += (q - p) * (q - p);
          if (i < g && std::abs(std::floor(p / tol) - std::floor(q / tol)) > 1) near_cells = false;
        }
        if (d2 <= tol * tol && near_cells) {
          ++pairs;
          const Index ra = find(a), rb = find(b);
          if (ra != rb) parent[size_t(std::max(ra, rb))] = std::min(ra, rb);
        }
      }
    Index merged = 0;
    for (Index v = 0; v < nv; ++v) merged += find(v) != v;
    ASSERT_GT(pairs, 100) << n;  // the case is not vacuous
    const SimplicialComplex c = SimplicialComplex::build(make(n, 1, pos, {0, 1}));
    EXPECT_EQ(count_weld_merges(c, tol), merged) << "N = " << n;
  }
}
