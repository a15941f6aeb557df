// Edgewise subdivision with exact integer vertex keys (see subdivide.hpp).
#include <spacewalk/shapes/subdivide.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace sw::shapes {
namespace {

// A subdivided point: up to 4 (base vertex << 16 | weight) entries, ascending, padded.
using Key = std::array<std::uint64_t, 4>;
constexpr std::uint64_t kPad = ~std::uint64_t(0);

struct KeyHash {
  size_t operator()(const Key& k) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::uint64_t x : k) {
      h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ull;
    }
    return size_t(h ^ (h >> 31));
  }
};

// Tiny fixed-size sorts (<= 4 items); std::sort trips GCC 12 array-bounds false positives.
template <class T>
void insertion_sort(T* a, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && a[j] < a[j - 1]; --j) std::swap(a[j], a[j - 1]);
}

Key make_key(const Index* verts, const int* weights, int count) {
  Key k{kPad, kPad, kPad, kPad};
  int n = 0;
  for (int i = 0; i < count; ++i)
    if (weights[i] > 0) k[n++] = (std::uint64_t(verts[i]) << 16) | std::uint64_t(weights[i]);
  insertion_sort(k.data(), n);
  return k;
}

// Kuhn simplices of the unit cube: axis permutations for K = 1, 2, 3.
const std::vector<std::array<int, 3>>& permutations(int K) {
  static const std::vector<std::array<int, 3>> p1{{0, 0, 0}};
  static const std::vector<std::array<int, 3>> p2{{0, 1, 0}, {1, 0, 0}};
  static const std::vector<std::array<int, 3>> p3{{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                                  {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  return K == 1 ? p1 : K == 2 ? p2 : p3;
}

// Parity of the permutations above (the Kuhn simplex of π has orientation sign(π)).
bool odd_permutation(int K, int index) {
  static constexpr bool k2[2] = {false, true};
  static constexpr bool k3[6] = {false, true, true, false, false, true};
  return K == 2 ? k2[index] : K == 3 ? k3[index] : false;
}

}  // namespace

MeshData edgewise_subdivide(const SubdivisionInput& in) {
  const int K = in.K, k = in.level, vps = K + 1;
  if (K < 1 || K > 3 || k < 1 || k >= (1 << 16) || in.simplices.size() % vps != 0)
    throw std::logic_error("edgewise_subdivide: bad input");
  MeshData d;
  d.N = in.N, d.K = K;
  const size_t nbase = in.simplices.size() / vps;
  size_t per = 1;
  for (int i = 0; i < K; ++i) per *= size_t(k);
  d.simplices.reserve(nbase * per * vps);
  std::unordered_map<Key, Index, KeyHash> ids;
  ids.reserve(nbase * per / (K == 1 ? 1 : 2) + 16);
  std::vector<std::pair<Index, double>> bary;
  std::vector<double> buf(in.N);

  auto vertex_of = [&](const Index* base, const int* y) -> Index {
    int w[4];
    w[0] = k - y[0];
    for (int m = 1; m < K; ++m) w[m] = y[m - 1] - y[m];
    w[K] = y[K - 1];
    Key key = make_key(base, w, vps);
    if (in.identify) {
      Index img[4];
      for (int i = 0; i < vps; ++i) img[i] = in.identify(base[i]);
      key = std::min(key, make_key(img, w, vps));
    }
    auto [it, fresh] = ids.try_emplace(key, d.num_vertices());
    if (fresh) {
      bary.clear();
      for (std::uint64_t e : key)
        if (e != kPad) bary.emplace_back(Index(e >> 16), double(e & 0xFFFF) / k);
      in.position(bary, buf.data());
      d.positions.insert(d.positions.end(), buf.begin(), buf.end());
    }
    return it->second;
  };

  for (size_t s = 0; s < nbase; ++s) {
    Index base[4];
    std::copy_n(&in.simplices[s * vps], vps, base);
    // Parity of the sort, so the pieces keep the orientation of the base simplex as given.
    bool sort_odd = false;
    for (int i = 0; i < vps; ++i)
      for (int j = i + 1; j < vps; ++j) sort_odd ^= base[i] > base[j];
    insertion_sort(base, vps);  // global order: shared faces subdivide alike
    // Cells c with k > c0 >= c1 >= c2 >= 0 cover the region k >= y0 >= y1 >= y2 >= 0.
    int c[3] = {0, 0, 0};
    const int lim1 = K >= 2 ? 1 : 0, lim2 = K >= 3 ? 1 : 0;
    for (c[0] = 0; c[0] < k; ++c[0])
      for (c[1] = 0; c[1] <= (lim1 ? c[0] : 0); ++c[1])
        for (c[2] = 0; c[2] <= (lim2 ? c[1] : 0); ++c[2])
          for (size_t pi = 0; pi < permutations(K).size(); ++pi) {
            const auto& perm = permutations(K)[pi];
            int y[4][3];
            bool inside = true;
            for (int m = 0; m <= K && inside; ++m) {
              for (int a = 0; a < K; ++a) y[m][a] = c[a];
              for (int step = 0; step < m; ++step) ++y[m][perm[step]];
              for (int a = 0; a + 1 < K; ++a)
                if (y[m][a] < y[m][a + 1]) inside = false;
              if (y[m][0] > k) inside = false;
            }
            if (!inside) continue;
            const size_t first = d.simplices.size();
            for (int m = 0; m <= K; ++m) d.simplices.push_back(vertex_of(base, y[m]));
            if (odd_permutation(K, int(pi)) != sort_odd)
              std::swap(d.simplices[first], d.simplices[first + 1]);
          }
  }
  return d;
}

}  // namespace sw::shapes
