#pragma once
// Small meshes with exactly known geometry for the walker tests (generated here so the walk
// tests do not depend on the shapes module's parametrisations).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <Eigen/QR>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace walktest {

using sw::Index;
using sw::MeshData;
using sw::SimplicialComplex;

/// Grid of (nu+1)×(nv+1) parameter samples (fewer if periodic), each cell split along its
/// (0,0)–(1,1) diagonal; vertex (i,j) at f(i,j) (N coordinates).
inline MeshData grid(int nu, int nv, bool per_u, bool per_v, int N,
                     const std::function<std::vector<double>(int, int)>& f) {
  MeshData d;
  d.N = N;
  d.K = 2;
  const int cu = per_u ? nu : nu + 1, cv = per_v ? nv : nv + 1;
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      auto p = f(i, j);
      d.positions.insert(d.positions.end(), p.begin(), p.end());
    }
  auto id = [&](int i, int j) { return Index((j % cv) * cu + (i % cu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), e = id(i, j + 1);
      d.simplices.insert(d.simplices.end(), {a, b, c, a, c, e});
    }
  return d;
}

/// Flat square grid [0, nu·h] × [0, nv·h] in the z = 0 plane of R^N.
inline SimplicialComplex plane(int nu, int nv, double h, int N = 3) {
  return SimplicialComplex::build(grid(nu, nv, false, false, N, [&](int i, int j) {
    std::vector<double> p(size_t(N), 0.0);
    p[0] = i * h;
    p[1] = j * h;
    return p;
  }));
}

/// Clifford torus (cos u, sin u, cos v, sin v)/√2 in R^4 with n×m samples: every cell is a
/// planar rectangle with sides cu = √2 sin(π/n) and cv = √2 sin(π/m), so the mesh is flat.
inline SimplicialComplex clifford(int n, int m) {
  return SimplicialComplex::build(grid(n, m, true, true, 4, [&](int i, int j) {
    const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
    return std::vector<double>{std::cos(u) / std::sqrt(2), std::sin(u) / std::sqrt(2),
                               std::cos(v) / std::sqrt(2), std::sin(v) / std::sqrt(2)};
  }));
}

/// Open cylinder: n around (radius 1), m rings over height H.
inline SimplicialComplex cylinder(int n, int m, double H) {
  return SimplicialComplex::build(grid(n, m, true, false, 3, [&](int i, int j) {
    const double u = 2 * M_PI * i / n;
    return std::vector<double>{std::cos(u), std::sin(u), H * j / m};
  }));
}

/// Frustum of the regular n-gonal pyramid with apex at the origin and generators of slope
/// angle: ring k at slant distance rho0 + k·drho. Vertex (i,k) = rho_k (sin a cos u, sin a sin u,
/// cos a), u = 2πi/n.
inline SimplicialComplex cone(int n, int m, double a, double rho0, double drho) {
  return SimplicialComplex::build(grid(n, m, true, false, 3, [&](int i, int k) {
    const double u = 2 * M_PI * i / n, rho = rho0 + k * drho;
    return std::vector<double>{rho * std::sin(a) * std::cos(u), rho * std::sin(a) * std::sin(u),
                               rho * std::cos(a)};
  }));
}

/// Torus of revolution (R + r cos v) (cos u, sin u), r sin v.
inline SimplicialComplex torus(double R, double r, int nu, int nv) {
  return SimplicialComplex::build(grid(nu, nv, true, true, 3, [&](int i, int j) {
    const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
    return std::vector<double>{(R + r * std::cos(v)) * std::cos(u),
                               (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)};
  }));
}

/// Regular icosahedron (vertices on the unit sphere), consistently oriented outward.
inline MeshData icosahedron_data() {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<double> v = {-1, t,  0,  1, t, 0,  -1, -t, 0,  1, -t, 0, 0,  -1, t,  0,  1, t,
                           0,  -1, -t, 0, 1, -t, t,  0,  -1, t, 0,  1, -t, 0,  -1, -t, 0, 1};
  for (size_t i = 0; i < v.size(); i += 3) {
    const double l = std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
    for (int k = 0; k < 3; ++k) v[i + k] /= l;
  }
  MeshData d;
  d.N = 3;
  d.K = 2;
  d.positions = v;
  d.simplices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  return d;
}

/// Icosphere: icosahedron subdivided `level` times (each triangle into 4), projected to the
/// unit sphere.
inline SimplicialComplex icosphere(int level) {
  MeshData d = icosahedron_data();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      double p[3], s = 0;
      for (int k = 0; k < 3; ++k) {
        p[k] = d.positions[size_t(a) * 3 + k] + d.positions[size_t(b) * 3 + k];
        s += p[k] * p[k];
      }
      for (int k = 0; k < 3; ++k) d.positions.push_back(p[k] / std::sqrt(s));
      const Index id = Index(d.positions.size() / 3 - 1);
      mid[key] = id;
      return id;
    };
    std::vector<Index> out;
    for (size_t t = 0; t < d.simplices.size(); t += 3) {
      const Index a = d.simplices[t], b = d.simplices[t + 1], c = d.simplices[t + 2];
      const Index ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      out.insert(out.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    d.simplices = out;
  }
  return SimplicialComplex::build(d);
}

/// Vertex star: centre (0,0,0) and k rim vertices at angle 2πi/k, radius 1, height
/// z_i = h·(−1)^i (k even: a saddle of total angle > 2π), plus the k triangles (centre, i, i+1).
inline SimplicialComplex star(int k, double h) {
  MeshData d;
  d.N = 3;
  d.K = 2;
  d.positions = {0, 0, 0};
  for (int i = 0; i < k; ++i) {
    const double u = 2 * M_PI * i / k;
    d.positions.insert(d.positions.end(), {std::cos(u), std::sin(u), (i % 2 ? -h : h)});
  }
  for (int i = 0; i < k; ++i)
    d.simplices.insert(d.simplices.end(), {0, Index(1 + i), Index(1 + (i + 1) % k)});
  return SimplicialComplex::build(d);
}

/// Klein bottle in R^4: ((a + b cos v) cos u, (a + b cos v) sin u, b sin v cos(u/2),
/// b sin v sin(u/2)), seam (2π, v) ~ (0, −v) glued in the index structure (non-orientable).
inline SimplicialComplex klein(double a, double b, int nu, int nv) {
  MeshData d;
  d.N = 4;
  d.K = 2;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      d.positions.insert(d.positions.end(),
                         {(a + b * std::cos(v)) * std::cos(u), (a + b * std::cos(v)) * std::sin(u),
                          b * std::sin(v) * std::cos(u / 2), b * std::sin(v) * std::sin(u / 2)});
    }
  auto id = [&](int i, int j) {
    if (i == nu) return Index(((nv - j % nv) % nv) * nu);
    return Index((j % nv) * nu + i);
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Index p = id(i, j), q = id(i + 1, j), r = id(i + 1, j + 1), e = id(i, j + 1);
      d.simplices.insert(d.simplices.end(), {p, q, r, p, r, e});
    }
  return SimplicialComplex::build(d);
}

/// A mesh embedded in R^n (n >= d.N) by a random orthogonal map (seeded): every coordinate
/// generic, the intrinsic geometry unchanged.
inline MeshData rotated(MeshData d, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  sw::Mat a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = g(rng);
  const sw::Mat q = Eigen::HouseholderQR<sw::Mat>(a).householderQ();
  std::vector<double> p(size_t(d.num_vertices()) * n);
  for (Index v = 0; v < d.num_vertices(); ++v) {
    sw::Vec x = sw::Vec::Zero(n);
    for (int i = 0; i < d.N; ++i) x[i] = d.positions[size_t(v) * d.N + i];
    Eigen::Map<sw::Vec>(&p[size_t(v) * n], n) = q * x;
  }
  d.positions = std::move(p);
  d.N = n;
  return d;
}

}  // namespace walktest
