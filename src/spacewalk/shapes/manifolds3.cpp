// Built-in 3-manifolds (K = 3) in R^4 and R^6: triangulated 3-spheres (tesseract boundary,
// regular polytopes) and flat / spun 3-tori.
#include <spacewalk/core/math.hpp>
#include <spacewalk/shapes/detail/catalog.hpp>
#include <spacewalk/shapes/grid.hpp>
#include <spacewalk/shapes/subdivide.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace sw::shapes::gen {
namespace {

constexpr double kPi = std::numbers::pi;

// Squared-distance tolerance for recognising edges of the exactly known polytopes.
constexpr double kEdgeMatch = 1e-9;

// Orient every tetrahedron of a triangulated region of S³ (vertices near the unit sphere)
// alike: det[v0, v1, v2, v3] > 0, i.e. (v1-v0, v2-v0, v3-v0) positively oriented with respect
// to the outward normal at v0.
void orient_on_s3(const std::vector<double>& pos, std::vector<Index>& tets) {
  for (size_t t = 0; t < tets.size(); t += 4) {
    Mat4 m;
    for (int i = 0; i < 4; ++i) m.col(i) = Eigen::Map<const Vec4>(&pos[4 * size_t(tets[t + i])]);
    if (m.determinant() < 0) std::swap(tets[t], tets[t + 1]);
  }
}

// A 3-dimensional boundary of a 4-polytope, optionally subdivided edgewise (res = k: k³
// tetrahedra per cell) and optionally pushed radially onto the unit sphere S³.
MeshData polytope(const Params& p, const std::vector<Vec4>& verts, std::vector<Index> tets) {
  const int k = p.res(1, {1})[0];
  const bool to_sphere = p.integer("sphere", 0, 1) == 1;
  p.check_budget(double(tets.size() / 4) * k * k * k);
  std::vector<double> flat;
  for (const Vec4& v : verts) flat.insert(flat.end(), v.data(), v.data() + 4);
  orient_on_s3(flat, tets);  // the pieces inherit the orientation of their cell
  SubdivisionInput in;
  in.K = 3, in.N = 4, in.level = k, in.simplices = std::move(tets);
  in.position = [&](Barycentric b, double* o) {
    Vec4 q = Vec4::Zero();
    for (auto [v, w] : b) q += w * verts[v];
    if (to_sphere) q.normalize();
    for (int i = 0; i < 4; ++i) o[i] = q[i];
  };
  return edgewise_subdivide(in);
}

// All 4-cliques of the graph "squared distance == e2".
std::vector<Index> tetra_cliques(const std::vector<Vec4>& v, double e2) {
  const int n = int(v.size());
  std::vector<std::vector<char>> adj(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      adj[i][j] = i != j && std::abs((v[i] - v[j]).squaredNorm() - e2) < kEdgeMatch;
  std::vector<Index> out;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (adj[a][b])
        for (int c = b + 1; c < n; ++c)
          if (adj[a][c] && adj[b][c])
            for (int d = c + 1; d < n; ++d)
              if (adj[a][d] && adj[b][d] && adj[c][d]) out.insert(out.end(), {a, b, c, d});
  return out;
}

}  // namespace

MeshData s3(const Params& p) {
  const int r = p.res(1, {1})[0];
  p.check_budget(48.0 * r * r * r);
  // Lattice points of the boundary of the tesseract [0, r]^4, numbered densely.
  const int m = r + 1;
  auto lin = [&](const std::array<int, 4>& q) {
    return ((size_t(q[3]) * m + q[2]) * m + q[1]) * m + q[0];
  };
  std::vector<Index> id(size_t(m) * m * m * m, -1);
  MeshData d;
  d.N = 4, d.K = 3;
  std::array<int, 4> q{};
  for (q[3] = 0; q[3] <= r; ++q[3])
    for (q[2] = 0; q[2] <= r; ++q[2])
      for (q[1] = 0; q[1] <= r; ++q[1])
        for (q[0] = 0; q[0] <= r; ++q[0]) {
          bool on = false;
          for (int a = 0; a < 4; ++a) on = on || q[a] == 0 || q[a] == r;
          if (!on) continue;
          id[lin(q)] = d.num_vertices();
          Vec4 x;
          for (int a = 0; a < 4; ++a) x[a] = 2.0 * q[a] / r - 1.0;
          x.normalize();  // radial push from the cube boundary to S³
          d.positions.insert(d.positions.end(), x.data(), x.data() + 4);
        }
  // The 8 cubic facets x_a = 0 or r, each cut into r³ cubes and every cube into the 6 Kuhn
  // tetrahedra (in the facet's remaining axes). Kuhn splits each square face along its
  // (+,+) diagonal whatever the axis order, so facets agree on their shared squares.
  d.simplices.reserve(size_t(48) * r * r * r * 4);
  for (int a = 0; a < 4; ++a)
    for (int side : {0, r}) {
      int ax[3], n = 0;
      for (int b = 0; b < 4; ++b)
        if (b != a) ax[n++] = b;
      int c[3];
      for (c[2] = 0; c[2] < r; ++c[2])
        for (c[1] = 0; c[1] < r; ++c[1])
          for (c[0] = 0; c[0] < r; ++c[0]) {
            Index corner[8];
            for (int bits = 0; bits < 8; ++bits) {
              std::array<int, 4> pt{};
              pt[a] = side;
              for (int i = 0; i < 3; ++i) pt[ax[i]] = c[i] + ((bits >> i) & 1);
              corner[bits] = id[lin(pt)];
            }
            kuhn_tetrahedra(corner, d.simplices);
          }
    }
  orient_on_s3(d.positions, d.simplices);
  return d;
}

MeshData boundary_4_simplex(const Params& p) {
  // The regular 4-simplex on S³: e_i - centroid in R^5, written in an orthonormal basis of
  // the hyperplane Σx = 0, scaled to unit circumradius.
  Eigen::Matrix<double, 5, 5> E = Eigen::Matrix<double, 5, 5>::Identity();
  E.rowwise() -= E.colwise().mean();
  Eigen::Matrix<double, 5, 4> basis;
  {
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Identity();
    A.col(0).setOnes();
    Eigen::HouseholderQR<Eigen::Matrix<double, 5, 5>> qr(A);
    const Eigen::Matrix<double, 5, 5> Q = qr.householderQ();
    basis = Q.rightCols(4);  // orthogonal to (1,1,1,1,1)
  }
  std::vector<Vec4> v(5);
  for (int i = 0; i < 5; ++i) v[i] = (basis.transpose() * E.row(i).transpose()).normalized();
  std::vector<Index> tets;
  for (int skip = 0; skip < 5; ++skip)
    for (int i = 0; i < 5; ++i)
      if (i != skip) tets.push_back(i);
  return polytope(p, v, std::move(tets));
}

MeshData cell16(const Params& p) {
  std::vector<Vec4> v;
  for (int a = 0; a < 4; ++a)
    for (double s : {1.0, -1.0}) {
      Vec4 x = Vec4::Zero();
      x[a] = s;
      v.push_back(x);
    }
  // One of ±e_a for each axis a: 2^4 tetrahedra (the facets of the cross-polytope).
  std::vector<Index> tets;
  for (int signs = 0; signs < 16; ++signs)
    for (int a = 0; a < 4; ++a) tets.push_back(2 * a + ((signs >> a) & 1));
  return polytope(p, v, std::move(tets));
}

MeshData cell600(const Params& p) {
  const double phi = std::numbers::phi;
  std::vector<Vec4> v;
  for (int a = 0; a < 4; ++a)
    for (double s : {1.0, -1.0}) {
      Vec4 x = Vec4::Zero();
      x[a] = s;
      v.push_back(x);
    }
  for (int signs = 0; signs < 16; ++signs) {
    Vec4 x;
    for (int a = 0; a < 4; ++a) x[a] = ((signs >> a) & 1) ? -0.5 : 0.5;
    v.push_back(x);
  }
  // 96 vertices: even permutations of (±φ/2, ±1/2, ±1/(2φ), 0).
  static constexpr int kEven[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2},
                                       {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0},
                                       {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
  const double base[4] = {phi / 2, 0.5, 1 / (2 * phi), 0.0};
  for (const auto& perm : kEven)
    for (int signs = 0; signs < 8; ++signs) {
      double val[4];
      for (int i = 0; i < 4; ++i) val[i] = base[i] * ((i < 3 && ((signs >> i) & 1)) ? -1.0 : 1.0);
      Vec4 x;
      for (int i = 0; i < 4; ++i) x[perm[i]] = val[i];
      v.push_back(x);
    }
  // Tetrahedra: the 4-cliques of the edge graph, edge length 1/φ.
  return polytope(p, v, tetra_cliques(v, 1 / (phi * phi)));
}

MeshData flat_3_torus(const Params& p) {
  auto res = p.res(3, {3, 3, 3});
  p.check_budget(6.0 * res[0] * res[1] * res[2]);
  const double k = 1 / std::sqrt(3.0);
  return periodic_cube_grid(
      res[0], res[1], res[2], 6, [&](double a, double b, double c, double* o) {
        const double u[3] = {2 * kPi * a, 2 * kPi * b, 2 * kPi * c};
        for (int i = 0; i < 3; ++i)
          o[2 * i] = k * sw::math::cos(u[i]), o[2 * i + 1] = k * sw::math::sin(u[i]);
      });
}

MeshData spun_3_torus(const Params& p) {
  const double R = p.num("R"), r = p.num("r"), dd = p.num("d");
  p.require(r > 0, "r", "must be > 0");
  p.require(R > r, "R", "must be > r");
  p.require(dd > R + r, "d", "must be > R + r (the torus must lie in the half-space z > 0)");
  auto res = p.res(3, {3, 3, 3});
  p.check_budget(6.0 * res[0] * res[1] * res[2]);
  return periodic_cube_grid(
      res[0], res[1], res[2], 4, [&](double a, double b, double c, double* o) {
        const double u = 2 * kPi * a, v = 2 * kPi * b, th = 2 * kPi * c;
        const double rho = R + r * sw::math::cos(v);
        const double x = rho * sw::math::cos(u), y = r * sw::math::sin(v),
                     z = dd + rho * sw::math::sin(u);
        o[0] = x, o[1] = y, o[2] = z * sw::math::cos(th), o[3] = z * sw::math::sin(th);
      });
}

}  // namespace sw::shapes::gen
