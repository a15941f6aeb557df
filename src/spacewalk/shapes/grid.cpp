// Parameter-grid triangulations with seams glued through indices (see grid.hpp).
#include <spacewalk/shapes/grid.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sw::shapes {
namespace {

double dist2(const double* a, const double* b, int N) {
  double s = 0;
  for (int i = 0; i < N; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

}  // namespace

MeshData grid_surface(const SurfaceGrid& g, int N, const SurfaceMap& f) {
  const int nu = g.nu, nv = g.nv;
  if (nu < 1 || nv < 1 || (g.u_seam != Seam::kOpen && nu < 3) || (g.v_periodic && nv < 3) ||
      (g.pole_v0 && g.pole_v1 && nv < 2) || ((g.pole_v0 || g.pole_v1) && g.v_periodic) ||
      ((g.pole_v0 || g.pole_v1) && g.u_seam == Seam::kTwisted))
    throw std::logic_error("grid_surface: inconsistent grid");
  const int cols = nu + 1, rows = nv + 1;
  // Canonical representative of grid point (i, j): poles first, then the u seam (which may
  // flip t), then the v seam.
  auto canonical = [&](int i, int j) -> std::pair<int, int> {
    if (g.pole_v0 && j == 0) return {0, 0};
    if (g.pole_v1 && j == nv) return {0, nv};
    if (g.u_seam != Seam::kOpen && i == nu) {
      i = 0;
      if (g.u_seam == Seam::kTwisted) j = nv - j;
    }
    if (g.v_periodic && j == nv) j = 0;
    return {i, j};
  };
  MeshData d;
  d.N = N, d.K = 2;
  std::vector<Index> id(size_t(cols) * rows, -1);
  std::vector<double> buf(N);
  auto vertex = [&](int i, int j) -> Index {
    auto [ci, cj] = canonical(i, j);
    Index& slot = id[size_t(cj) * cols + ci];
    if (slot < 0) {
      slot = d.num_vertices();
      f(double(ci) / nu, double(cj) / nv, buf.data());
      d.positions.insert(d.positions.end(), buf.begin(), buf.end());
    }
    return slot;
  };
  d.simplices.reserve(size_t(nu) * nv * 6);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Index a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                  e = vertex(i, j + 1);
      if (g.pole_v0 && j == 0) {
        d.simplices.insert(d.simplices.end(), {a, c, e});  // fan around the pole a == b
      } else if (g.pole_v1 && j == nv - 1) {
        d.simplices.insert(d.simplices.end(), {a, b, c});  // fan around the pole c == e
      } else {
        const double* P = d.positions.data();
        if (dist2(P + size_t(a) * N, P + size_t(c) * N, N) <=
            dist2(P + size_t(b) * N, P + size_t(e) * N, N))
          d.simplices.insert(d.simplices.end(), {a, b, c, a, c, e});
        else
          d.simplices.insert(d.simplices.end(), {a, b, e, b, c, e});
      }
    }
  if (g.flip)
    for (size_t t = 0; t < d.simplices.size(); t += 3)
      std::swap(d.simplices[t + 1], d.simplices[t + 2]);
  return d;
}

MeshData grid_curve(int n, bool closed, int N,
                    const std::function<void(double s, double* out)>& f) {
  if (n < 1 || (closed && n < 3)) throw std::logic_error("grid_curve: too few segments");
  MeshData d;
  d.N = N, d.K = 1;
  const int nv = closed ? n : n + 1;
  d.positions.resize(size_t(nv) * N);
  for (int i = 0; i < nv; ++i) f(double(i) / n, &d.positions[size_t(i) * N]);
  d.simplices.reserve(size_t(n) * 2);
  for (int i = 0; i < n; ++i)
    d.simplices.insert(d.simplices.end(), {i, closed ? (i + 1) % n : i + 1});
  return d;
}

MeshData periodic_cube_grid(int n0, int n1, int n2, int N,
                            const std::function<void(double, double, double, double*)>& f) {
  if (n0 < 3 || n1 < 3 || n2 < 3) throw std::logic_error("periodic_cube_grid: resolution below 3");
  MeshData d;
  d.N = N, d.K = 3;
  d.positions.resize(size_t(n0) * n1 * n2 * N);
  auto id = [&](int i, int j, int k) -> Index {
    return Index((size_t(k % n2) * n1 + j % n1) * n0 + i % n0);
  };
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i)
        f(double(i) / n0, double(j) / n1, double(k) / n2, &d.positions[size_t(id(i, j, k)) * N]);
  d.simplices.reserve(size_t(n0) * n1 * n2 * 24);
  Index c[8];
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        kuhn_tetrahedra(c, d.simplices);
      }
  return d;
}

std::vector<double> arclength_parameters(double t0, double t1, int n, int N,
                                         const std::function<void(double t, double* out)>& g) {
  // 64 fine samples per output interval: the trapezoid error is far below the spacing.
  const int m = std::max(1024, 64 * n);
  std::vector<double> len(m + 1, 0.0), prev(N), cur(N);
  g(t0, prev.data());
  for (int i = 1; i <= m; ++i) {
    g(t0 + (t1 - t0) * i / m, cur.data());
    len[i] = len[i - 1] + std::sqrt(dist2(prev.data(), cur.data(), N));
    std::swap(prev, cur);
  }
  std::vector<double> out(n + 1);
  out[0] = t0, out[n] = t1;
  int seg = 0;
  for (int k = 1; k < n; ++k) {
    const double target = len[m] * k / n;
    while (seg < m - 1 && len[seg + 1] < target) ++seg;
    const double span = len[seg + 1] - len[seg];
    const double frac = span > 0 ? (target - len[seg]) / span : 0.0;
    out[k] = t0 + (t1 - t0) * (seg + frac) / m;
  }
  return out;
}

}  // namespace sw::shapes
