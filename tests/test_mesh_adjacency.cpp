// The bulk adjacency build (counting sort in complex.cpp) against the plain
// definition: a std::map from the sorted facet vertices to the half-facets that use it.
// Random complexes with boundary, non-manifold facets, duplicated simplices and vertices of
// very high valence (buckets past the quadratic-scan limit) in K = 1, 2, 3.
#include <spacewalk/mesh/complex.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace sw;

namespace {

// The reference: every facet maps to its half-facets in increasing order; 1 member is a
// boundary facet, 2 are neighbours, 3+ a fan; fans numbered by their smallest half-facet.
void check_against_reference(const MeshData& d) {
  const int vps = d.K + 1;
  const SimplicialComplex c = SimplicialComplex::build(d);
  ASSERT_TRUE(validate(c).empty());
  std::map<std::vector<Index>, std::vector<HalfFacet>> facets;
  for (Index s = 0; s < d.num_simplices(); ++s)
    for (int f = 0; f < vps; ++f) {
      std::vector<Index> key;
      for (int i = 0; i < vps; ++i)
        if (i != f) key.push_back(d.simplices[size_t(s) * vps + i]);
      std::sort(key.begin(), key.end());
      facets[key].push_back(HalfFacet(s) * vps + f);
    }
  std::vector<std::vector<HalfFacet>> fans;
  Index boundary = 0;
  for (auto& [key, hfs] : facets) {
    if (hfs.size() == 1) {
      ++boundary;
      EXPECT_EQ(c.neighbor(Index(hfs[0] / vps), int(hfs[0] % vps)), kBoundary);
    } else if (hfs.size() == 2) {
      for (int t = 0; t < 2; ++t) {
        const HalfFacet a = hfs[t], b = hfs[1 - t];
        EXPECT_EQ(c.neighbor(Index(a / vps), int(a % vps)), Index(b / vps));
        EXPECT_EQ(c.neighbor_facet(Index(a / vps), int(a % vps)), int(b % vps));
      }
    } else {
      fans.push_back(hfs);
    }
  }
  EXPECT_EQ(c.num_boundary_facets(), boundary);
  std::sort(fans.begin(), fans.end());  // by smallest member (members are increasing)
  ASSERT_EQ(c.num_nonmanifold_facets(), Index(fans.size()));
  for (Index fan = 0; fan < Index(fans.size()); ++fan) {
    auto got = c.fan(fan);
    EXPECT_EQ(std::vector<HalfFacet>(got.begin(), got.end()), fans[fan]);
    for (HalfFacet h : fans[fan])
      EXPECT_EQ(c.neighbor(Index(h / vps), int(h % vps)), kNonManifoldBase - fan);
  }
}

// Random K-simplices on nV vertices (distinct vertices each), a few of them duplicated.
MeshData random_complex(int K, int nV, int nS, std::mt19937& rng) {
  MeshData d;
  d.N = 3, d.K = K, d.name = "random";
  std::uniform_real_distribution<double> x(-1, 1);
  for (int i = 0; i < 3 * nV; ++i) d.positions.push_back(x(rng));
  std::uniform_int_distribution<Index> v(0, nV - 1);
  for (int s = 0; s < nS; ++s) {
    std::vector<Index> sv;
    while (int(sv.size()) < K + 1) {
      const Index a = v(rng);
      if (std::find(sv.begin(), sv.end(), a) == sv.end()) sv.push_back(a);
    }
    d.simplices.insert(d.simplices.end(), sv.begin(), sv.end());
    if (s % 17 == 0) d.simplices.insert(d.simplices.end(), sv.rbegin(), sv.rend());  // duplicate
  }
  return d;
}

}  // namespace

TEST(MeshAdjacency, RandomComplexesMatchTheDefinition) {
  std::mt19937 rng(12345);
  for (int K = 1; K <= 3; ++K)
    for (int nV : {4, 6, 12, 40, 300}) {
      SCOPED_TRACE(testing::Message() << "K=" << K << " nV=" << nV);
      // few vertices: many non-manifold facets; many vertices: mostly boundary
      check_against_reference(random_complex(K, nV, 3 * nV, rng));
    }
}

TEST(MeshAdjacency, HighValenceVertexUsesTheSortedBucket) {
  // A disk fanned around vertex 0 with 200 triangles, plus a closed cone (apex 201 with 50
  // triangles): vertex 0's bucket holds 400 half-facets, far past the quadratic-scan limit.
  MeshData d;
  d.N = 3, d.K = 2, d.name = "fan";
  d.positions.insert(d.positions.end(), {0, 0, 0});
  for (int i = 0; i < 200; ++i)
    d.positions.insert(d.positions.end(), {std::cos(i * 0.0314), std::sin(i * 0.0314), 0});
  d.positions.insert(d.positions.end(), {0, 0, 1});
  for (int i = 0; i < 199; ++i)
    d.simplices.insert(d.simplices.end(), {0, Index(1 + i), Index(2 + i)});
  d.simplices.insert(d.simplices.end(), {0, 200, 1});  // closes the fan around vertex 0
  for (int i = 0; i < 50; ++i)
    d.simplices.insert(d.simplices.end(), {201, Index(1 + 4 * i), Index(1 + (4 * i + 4) % 200)});
  // a third page on edge (0,1); it also gives edge (1,201), already shared by the cone's
  // first and last triangles, a third page
  d.simplices.insert(d.simplices.end(), {0, 1, 201});
  check_against_reference(d);
  const SimplicialComplex c = SimplicialComplex::build(d);
  EXPECT_EQ(c.num_nonmanifold_facets(), 2);
}

TEST(MeshAdjacency, ShuffledInputGivesTheSameNeighbourSets) {
  // A 30×20 torus grid with its triangles permuted: neighbour relations are a property of
  // the complex, not of the order (mapped through the permutation).
  const int m = 30, n = 20;
  MeshData d;
  d.N = 3, d.K = 2, d.name = "torus";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) d.positions.insert(d.positions.end(), {double(i), double(j), 0});
  auto id = [&](int i, int j) { return Index((j % n) * m + i % m); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      d.simplices.insert(d.simplices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  std::mt19937 rng(3);
  std::vector<Index> perm(d.num_simplices());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  MeshData e = d;
  for (size_t s = 0; s < perm.size(); ++s)
    std::copy_n(&d.simplices[size_t(perm[s]) * 3], 3, &e.simplices[s * 3]);
  check_against_reference(e);
  const SimplicialComplex a = SimplicialComplex::build(d), b = SimplicialComplex::build(e);
  EXPECT_EQ(a.num_boundary_facets(), 0);
  std::vector<Index> inv(perm.size());
  for (size_t s = 0; s < perm.size(); ++s) inv[perm[s]] = Index(s);
  for (Index s = 0; s < a.num_simplices(); ++s) {
    std::set<Index> na, nb;
    for (int f = 0; f < 3; ++f) {
      na.insert(a.neighbor(s, f));
      nb.insert(perm[b.neighbor(inv[s], f)]);
    }
    EXPECT_EQ(na, nb);
  }
}
