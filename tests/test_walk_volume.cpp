// 3-manifold walker (paper §3 remark, §5): flat 3-torus geodesics are straight lines in the
// parameters, S^3 geodesics close up as refinement grows, the 600-cell walks symmetrically,
// the edge and vertex rules are straight where the complex is flat and symmetric where it is
// symmetric, boundary facets stop the walk, and the frame keeps its invariants.
#include <spacewalk/walk/volume.hpp>

#include <spacewalk/walk/walker.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr double kPi = std::numbers::pi;

/// Kuhn triangulation of an n1×n2×n3 grid of cubes: 6 tetrahedra per cube, one per
/// permutation of the axes. `periodic` glues opposite faces (3-torus).
struct Grid {
  int n[3];
  bool periodic;
  std::vector<std::array<int, 3>> tet_corner;                  // cube corner of each tet
  std::vector<std::array<std::array<int, 3>, 4>> tet_offsets;  // unwrapped vertex offsets
};

MeshData kuhn(Grid& g, int N, const std::function<Vec(double, double, double)>& pos) {
  const int m[3] = {g.periodic ? g.n[0] : g.n[0] + 1, g.periodic ? g.n[1] : g.n[1] + 1,
                    g.periodic ? g.n[2] : g.n[2] + 1};
  MeshData d;
  d.N = N;
  d.K = 3;
  for (int k = 0; k < m[2]; ++k)
    for (int j = 0; j < m[1]; ++j)
      for (int i = 0; i < m[0]; ++i) {
        Vec p = pos(i, j, k);
        for (int c = 0; c < N; ++c) d.positions.push_back(p(c));
      }
  auto id = [&](int i, int j, int k) {
    i %= m[0], j %= m[1], k %= m[2];
    return static_cast<Index>((k * m[1] + j) * m[0] + i);
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<std::array<int, 3>, 4> off{};
          off[0] = {0, 0, 0};
          for (int s = 0; s < 3; ++s) {
            off[s + 1] = off[s];
            off[s + 1][p[s]] += 1;
          }
          for (const auto& o : off) d.simplices.push_back(id(i + o[0], j + o[1], k + o[2]));
          g.tet_corner.push_back(c);
          g.tet_offsets.push_back(off);
        }
  d.name = "kuhn";
  return d;
}

/// Barycentrics of point x in tetrahedron t (least squares in its 3-space).
Vec4 bary_of(const SimplicialComplex& c, Index t, const Vec& x) {
  auto s = c.simplex(t);
  Mat m(c.ambient_dimension(), 3);
  for (int j = 0; j < 3; ++j) m.col(j) = c.position(s[j + 1]) - c.position(s[0]);
  const Vec3 l = m.colPivHouseholderQr().solve(x - c.position(s[0]));
  return Vec4(1 - l.sum(), l(0), l(1), l(2));
}

/// 600-cell: 120 unit vertices, 600 regular tetrahedra (4-cliques at edge length 1/φ).
SimplicialComplex cell600() {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec4> v;
  for (int i = 0; i < 4; ++i)
    for (int s : {-1, 1}) {
      Vec4 x = Vec4::Zero();
      x(i) = s;
      v.push_back(x);
    }
  for (int m = 0; m < 16; ++m)
    v.push_back(
        Vec4(m & 1 ? -0.5 : 0.5, m & 2 ? -0.5 : 0.5, m & 4 ? -0.5 : 0.5, m & 8 ? -0.5 : 0.5));
  const int even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2},
                           {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0},
                           {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
  const double base[4] = {phi / 2, 0.5, 1 / (2 * phi), 0};
  for (const auto& p : even)
    for (int m = 0; m < 8; ++m) {
      const double val[3] = {m & 1 ? -base[0] : base[0], m & 2 ? -base[1] : base[1],
                             m & 4 ? -base[2] : base[2]};
      Vec4 x;
      for (int i = 0; i < 4; ++i) x(p[i]) = i < 3 ? val[i] : 0.0;
      v.push_back(x);
    }
  const int n = static_cast<int>(v.size());
  const double edge = 1 / phi;
  auto adj = [&](int a, int b) { return std::abs((v[a] - v[b]).norm() - edge) < 1e-9; };
  MeshData d;
  d.N = 4;
  d.K = 3;
  for (const auto& x : v)
    for (int i = 0; i < 4; ++i) d.positions.push_back(x(i));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (!adj(a, b)) continue;
      for (int c = b + 1; c < n; ++c) {
        if (!adj(a, c) || !adj(b, c)) continue;
        for (int e = c + 1; e < n; ++e)
          if (adj(a, e) && adj(b, e) && adj(c, e))
            for (int q : {a, b, c, e}) d.simplices.push_back(q);
      }
    }
  d.name = "600-cell";
  return SimplicialComplex::build(std::move(d));
}

/// Boundary of the 16-cell refined `levels` times by edge-midpoint subdivision (8 children
/// per tetrahedron), vertices pushed onto S^3.
SimplicialComplex s3(int levels) {
  std::vector<Vec4> v;
  for (int i = 0; i < 4; ++i)
    for (int s : {1, -1}) {
      Vec4 x = Vec4::Zero();
      x(i) = s;
      v.push_back(x);
    }
  std::vector<std::array<int, 4>> tets;
  for (int m = 0; m < 16; ++m)
    tets.push_back({m & 1 ? 1 : 0, m & 2 ? 3 : 2, m & 4 ? 5 : 4, m & 8 ? 7 : 6});
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto M = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 4>> next;
    for (const auto& t : tets) {
      const int x0 = t[0], x1 = t[1], x2 = t[2], x3 = t[3];
      const int m01 = M(x0, x1), m02 = M(x0, x2), m03 = M(x0, x3), m12 = M(x1, x2), m13 = M(x1, x3),
                m23 = M(x2, x3);
      next.push_back({x0, m01, m02, m03});
      next.push_back({m01, x1, m12, m13});
      next.push_back({m02, m12, x2, m23});
      next.push_back({m03, m13, m23, x3});
      next.push_back({m01, m02, m03, m13});
      next.push_back({m01, m02, m12, m13});
      next.push_back({m02, m03, m13, m23});
      next.push_back({m02, m12, m13, m23});
    }
    tets.swap(next);
  }
  MeshData d;
  d.N = 4;
  d.K = 3;
  for (const auto& x : v)
    for (int i = 0; i < 4; ++i) d.positions.push_back(x(i));
  for (const auto& t : tets)
    for (int q : t) d.simplices.push_back(q);
  d.name = "s3";
  return SimplicialComplex::build(std::move(d));
}

/// Frame invariants after every event: orthonormal, rows 0..2 span the current tetrahedron.
void check_frames(const VolumeWalker& w, const VolumeWalkResult& r) {
  ASSERT_EQ(r.frames.size() + 1, r.path.simplices.size());
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const Mat& F = r.frames[k];
    ASSERT_LT(orthonormality_error(F), 1e-12) << k;
    const Mat q = w.basis(r.path.simplices[k + 1]);
    for (int i = 0; i < 3; ++i)
      ASSERT_NEAR((q.transpose() * F.row(i).transpose()).norm(), 1.0, 1e-12) << k;
  }
}

}  // namespace

TEST(VolumeWalk, FlatThreeTorusInR6GeodesicsAreStraightInParameters) {
  // Flat 3-torus in R^6: each parameter runs around an equilateral 12-gon in its own
  // coordinate plane (edges (5,0), (4,3), (3,4), … of length 5, integer vertices), so every
  // grid cube is exactly a 5×5×5 box and the complex is exactly flat in floating point — the
  // oracle then measures the walker, not the rounding of cos/sin in the vertex positions.
  const int edges[12][2] = {{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                            {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  double poly[12][2];
  poly[0][0] = -4;  // roughly centred: coordinates stay small next to the edge length
  poly[0][1] = -9;
  for (int k = 1; k < 12; ++k)
    for (int a = 0; a < 2; ++a) poly[k][a] = poly[k - 1][a] + edges[k - 1][a];
  Grid g{{12, 12, 12}, true, {}, {}};
  auto data = kuhn(g, 6, [&](double i, double j, double k) {
    Vec p(6);
    const int ii = int(i), jj = int(j), kk = int(k);
    p << poly[ii][0], poly[ii][1], poly[jj][0], poly[jj][1], poly[kk][0], poly[kk][1];
    return p;
  });
  auto c = SimplicialComplex::build(std::move(data));
  ASSERT_EQ(c.num_boundary_facets(), 0);
  VolumeWalker w(c);
  // Parameters (unwrapped, in grid units) of barycentric point b of tet t.
  auto param = [&](Index t, const Vec4& b) {
    Vec3 u = Vec3::Zero();
    for (int j = 0; j < 4; ++j)
      for (int a = 0; a < 3; ++a) u(a) += b(j) * (g.tet_corner[t][a] + g.tet_offsets[t][j][a]);
    return u;
  };
  const Index t0 = 5 * 6 + 3;
  const Vec4 b0(0.31, 0.27, 0.23, 0.19);
  // Direction with irrational parameter slopes (no exact edge or vertex hits).
  const Vec3 wdir(1.0, std::sqrt(2.0), std::sqrt(3.0) - 0.5);
  auto s = c.simplex(t0);
  Vec dir = Vec::Zero(6);  // J wdir: the tetrahedron is affine in the grid parameters
  {
    Mat J(6, 3);
    Mat P(3, 3);
    for (int j = 0; j < 3; ++j) {
      J.col(j) = c.position(s[j + 1]) - c.position(s[0]);
      for (int a = 0; a < 3; ++a) P(a, j) = g.tet_offsets[t0][j + 1][a] - g.tet_offsets[t0][0][a];
    }
    dir = J * P.inverse() * wdir;
  }
  VolumeWalkOptions o;
  o.record_frames = true;
  const double L = 2500;
  auto r = w.walk({t0, b0, dir}, L, o);
  ASSERT_EQ(r.stopped, StopReason::kLength);
  EXPECT_GE(r.crossings, 1000);
  EXPECT_EQ(r.edge_hits + r.vertex_hits, 0);
  check_frames(w, r);
  // Straight line in the parameters: u(s) = u0 + s·wdir/|J wdir| (unit speed in R^6).
  const Vec3 u0 = param(t0, b0);
  const Vec3 rate = wdir / dir.norm();
  auto wrap = [](const Vec3& x, const int* n) {
    Vec3 y;
    for (int a = 0; a < 3; ++a) y(a) = x(a) - n[a] * std::floor(x(a) / n[a]);
    return y;
  };
  double worst = 0, s_acc = 0;
  for (size_t k = 1; k < r.path.size(); ++k) {
    s_acc += (r.path[k] - r.path[k - 1]).norm();
    const Index t = r.path.simplices[k - 1];
    const Vec3 u = wrap(param(t, bary_of(c, t, r.path[k])), g.n);
    Vec3 e = wrap(u0 + s_acc * rate, g.n) - u;
    for (int a = 0; a < 3; ++a) e(a) -= g.n[a] * std::round(e(a) / g.n[a]);
    worst = std::max(worst, e.cwiseAbs().maxCoeff());
  }
  // In the angle parameters u_i ∈ [0, 2π) of the 3-torus (one grid step = 2π/12).
  EXPECT_LT(worst * (2 * kPi / 12), 1e-12) << r.crossings << " crossings";
  EXPECT_NEAR(s_acc, L, 1e-9);
  // Winged facets: at every bending crossing the previous tetrahedron lies in rows 0..3, and
  // the tetrahedron before the previous bending lies in rows 0..4 (fifth axis, N = 6).
  long long bends = 0, fifth = 0;
  long long last_bend = -1;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    ASSERT_EQ(r.path.events[k], VolumeEvent::kFacet);
    const Mat F = r.frames[k];
    const Mat qp = w.basis(r.path.simplices[k]);
    const Mat qn = w.basis(r.path.simplices[k + 1]);
    const double bend = (qp - qn * (qn.transpose() * qp)).norm();
    if (bend < 1e-9) continue;
    ++bends;
    const Mat in4 = F.topRows(4) * qp;
    for (int j = 0; j < 3; ++j) ASSERT_NEAR(in4.col(j).norm(), 1.0, 1e-12) << k;
    if (last_bend >= 0) {
      const Mat qb = w.basis(r.path.simplices[size_t(last_bend)]);
      const Mat in5 = F.topRows(5) * qb;
      for (int j = 0; j < 3; ++j) ASSERT_NEAR(in5.col(j).norm(), 1.0, 1e-12) << k;
      ++fifth;
    }
    last_bend = static_cast<long long>(k);
  }
  EXPECT_GT(bends, 100);
  EXPECT_GT(fifth, 100);
}

TEST(VolumeWalk, BuiltInFlatThreeTorusGeodesicsAreStraightInTheAngles) {
  // The built-in shape itself: vertices (cos u1, sin u1, cos u2, sin u2, cos u3, sin u3)/√3 at
  // u_i = 2π·a_i/n. Each coordinate plane carries a regular n-gon, so the complex is the
  // product of three n-gons: intrinsically a cube grid of side c = 2 sin(π/n)/√3 even in
  // floating point (a vertex's coordinates in plane i depend on a_i alone), and a geodesic is
  // a straight line in u. A point's u_i is read off its projection to plane i, which lies on
  // the chord [P_a, P_a+1]: u_i = 2π (a + |q − P_a| / c) / n.
  //
  // Oracle bounds: on the default grid (16) and every grid from 8 up, the target figure —
  // ≤ 1e-12 in the angles after 1000 crossings. On the coarsest grids (3–6 cubes around,
  // bends of 120°–60° at every cube face, a few hundred tetrahedra whose round-off the path
  // revisits) it is 1–3e-12; what holds on every grid is the floating-point floor: the
  // deviation stays below 32 ε of the distance walked.
  const double k = 1 / std::sqrt(3.0);
  for (int n : {3, 4, 6, 8, 12, 16, 24}) {
    const std::string spec = n == 16 ? std::string("flat-3-torus")  // the default grid
                                     : "flat-3-torus:res=" + std::to_string(n) + "x" +
                                           std::to_string(n) + "x" + std::to_string(n);
    auto c = SimplicialComplex::build(shapes::make_shape(spec));
    ASSERT_EQ(c.num_simplices(), 6 * n * n * n) << spec;
    VolumeWalker w(c);
    auto P = [&](int a) {
      const double u = 2 * kPi * (((a % n) + n) % n) / n;
      return Vec2(k * std::cos(u), k * std::sin(u));
    };
    const double side = (P(1) - P(0)).norm();
    auto chord = [&](const Vec2& q) {  // the n-gon edge the projection q lies on
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int a = 0; a < n; ++a) {
        const Vec2 A = P(a), B = P(a + 1);
        const double t = std::clamp((q - A).dot(B - A) / (B - A).squaredNorm(), 0.0, 1.0);
        const double d = (A + t * (B - A) - q).norm();
        if (d < bd) bd = d, best = a;
      }
      return best;
    };
    auto grid_param = [&](const Vec& x, int i) {  // u_i in grid units (one step = 2π/n)
      const Vec2 q(x(2 * i), x(2 * i + 1));
      const int a = chord(q);
      return a + (q - P(a)).norm() / side;
    };
    const Index t0 = 37;
    const Vec4 b0(0.31, 0.27, 0.23, 0.19);
    const Vec x0 = w.point(t0, b0);
    // Irrational slopes in u: no exact edge or vertex hits.
    const Vec3 slope = Vec3(1.0, std::sqrt(2.0), std::sqrt(3.0) - 0.5).normalized();
    Vec dir(6);
    for (int i = 0; i < 3; ++i) {
      const Vec2 q(x0(2 * i), x0(2 * i + 1));
      const int a = chord(q);
      const Vec2 e = (P(a + 1) - P(a)).normalized();
      dir(2 * i) = slope(i) * e.x(), dir(2 * i + 1) = slope(i) * e.y();
    }
    const double L = 500 * side;  // 500 grid steps, about 1050 crossings
    auto r = w.walk({t0, b0, dir}, L);
    ASSERT_EQ(r.stopped, StopReason::kLength) << spec;
    EXPECT_GE(r.crossings, 1000) << spec;
    EXPECT_EQ(r.edge_hits + r.vertex_hits, 0) << spec;
    double worst = 0, s = 0;
    for (size_t j = 1; j < r.path.size(); ++j) {
      s += (r.path[j] - r.path[j - 1]).norm();
      for (int i = 0; i < 3; ++i) {
        double e = grid_param(x0, i) + s * slope(i) / side - grid_param(r.path[j], i);
        e -= n * std::round(e / n);
        worst = std::max(worst, std::abs(e));
      }
    }
    if (n >= 8) {
      EXPECT_LT(worst * 2 * kPi / n, 1e-12) << spec << ", " << r.crossings << " crossings";
    }
    EXPECT_LT(worst * side / L, 32 * std::numeric_limits<double>::epsilon()) << spec;
    // The speed in each coordinate plane is conserved (rotations act plane by plane).
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(std::hypot(r.end_direction(2 * i), r.end_direction(2 * i + 1)), slope(i), 1e-13)
          << spec << ", plane " << i;
  }
}

TEST(VolumeWalk, S3GeodesicsCloseUpWithShrinkingError) {
  std::vector<double> err;
  for (int level : {2, 3, 4}) {
    auto c = s3(level);
    ASSERT_EQ(c.num_boundary_facets(), 0);
    VolumeWalker w(c);
    const Index t0 = 0;
    const Vec4 b0(0.3, 0.26, 0.24, 0.2);
    Vec dir(4);
    dir << 0.3, -0.7, 0.55, 0.2;
    VolumeWalkOptions o;
    o.record_frames = true;
    auto r = w.walk({t0, b0, dir}, 2 * kPi, o);
    ASSERT_EQ(r.stopped, StopReason::kLength);
    check_frames(w, r);
    err.push_back((r.end_point - r.start_point).norm());
  }
  // Measured 0.33, 0.11, 0.028: about 3-4x per halving of the edge length.
  EXPECT_LT(err[1], err[0] / 2);
  EXPECT_LT(err[2], err[1] / 2);
  EXPECT_LT(err[2], 0.05);
}

TEST(VolumeWalk, Cell600WalksSymmetrically) {
  auto c = cell600();
  ASSERT_EQ(c.num_simplices(), 600);
  ASSERT_EQ(c.num_boundary_facets(), 0);
  VolumeWalker w(c);
  const double a = 2 / (1 + std::sqrt(5.0));  // edge length 1/φ
  const double h = a * std::sqrt(2.0 / 3.0);  // height of the regular tetrahedron
  // From the centre of tetrahedron 0 towards the centre of its facet 0.
  auto s = c.simplex(0);
  const Vec centre =
      (c.position(s[0]) + c.position(s[1]) + c.position(s[2]) + c.position(s[3])) / 4;
  const Vec fc = (c.position(s[1]) + c.position(s[2]) + c.position(s[3])) / 3;
  VolumeWalkOptions o;
  o.record_frames = true;
  const int periods = 12;
  auto r = w.walk({0, Vec4::Constant(0.25), fc - centre}, h / 4 + (2 * periods - 0.5) * h, o);
  ASSERT_EQ(r.stopped, StopReason::kLength);
  EXPECT_EQ(r.edge_hits, 0);
  check_frames(w, r);
  // Events alternate: a facet crossed at its centroid, then a vertex, h apart.
  ASSERT_GE(r.path.events.size(), size_t(2 * periods));
  std::vector<Vec> vertices;
  for (size_t k = 0; k < size_t(2 * periods); ++k) {
    const Vec& p = r.path[k + 1];
    const double expected = k == 0 ? h / 4 : h;
    EXPECT_NEAR((p - r.path[k]).norm(), expected, 1e-9) << k;
    if (k % 2 == 0) {
      ASSERT_EQ(r.path.events[k], VolumeEvent::kFacet) << k;
      const Vec4 b = bary_of(c, r.path.simplices[k], p);
      const Vec4 sorted = [&] {
        Vec4 x = b;
        std::sort(x.data(), x.data() + 4);
        return x;
      }();
      EXPECT_NEAR(sorted(0), 0.0, 1e-9) << k;
      for (int i = 1; i < 4; ++i) EXPECT_NEAR(sorted(i), 1.0 / 3, 1e-9) << k;
    } else {
      ASSERT_EQ(r.path.events[k], VolumeEvent::kVertex) << k;
      double nearest = 1e9;
      for (Index v = 0; v < c.num_vertices(); ++v)
        nearest = std::min(nearest, (c.position(v) - p).norm());
      EXPECT_LT(nearest, 1e-9) << k;
      vertices.push_back(p);
    }
  }
  // The visited vertices are equally spaced (the same angle between consecutive ones).
  for (size_t i = 2; i < vertices.size(); ++i)
    EXPECT_NEAR(vertices[i].dot(vertices[i - 1]), vertices[1].dot(vertices[0]), 1e-9);
}

TEST(VolumeWalk, EdgeRuleSplitsTheDihedralAngleSymmetrically) {
  // Boundary of the 16-cell: four tetrahedra around every edge (Θ = 4 acos(1/3)). A path
  // perpendicular to edge (e0,e1), along the bisector of one wedge, leaves along the
  // bisector of the opposite wedge: Θ/2 on each side.
  MeshData d;
  d.N = 4;
  d.K = 3;
  for (int i = 0; i < 4; ++i)
    for (int s : {1, -1})
      for (int j = 0; j < 4; ++j) d.positions.push_back(i == j ? s : 0);
  for (int m = 0; m < 16; ++m)
    for (int i = 0; i < 4; ++i) d.simplices.push_back(2 * i + ((m >> i) & 1));
  auto c = SimplicialComplex::build(std::move(d));
  ASSERT_EQ(c.num_boundary_facets(), 0);
  VolumeWalker w(c);
  const Vec e0 = Vec4(1, 0, 0, 0), e1 = Vec4(0, 1, 0, 0), e2 = Vec4(0, 0, 1, 0),
            e3 = Vec4(0, 0, 0, 1);
  const Vec M = (e0 + e1) / 2;
  const Vec bis = ((e2 - M).normalized() + (e3 - M).normalized()).normalized();
  const Vec x = M + 0.2 * bis;
  const Index t0 = 0;  // m = 0: vertices +e0, +e1, +e2, +e3
  VolumeWalkOptions o;
  o.record_frames = true;
  auto r = w.walk({t0, bary_of(c, t0, x), -bis}, 0.2 + 0.1, o);
  ASSERT_EQ(r.stopped, StopReason::kLength);
  ASSERT_EQ(r.edge_hits, 1);
  ASSERT_EQ(r.path.events[0], VolumeEvent::kEdge);
  EXPECT_LT((r.path[1] - M).norm(), 1e-12);
  const Vec out = ((-e2 - M).normalized() + (-e3 - M).normalized()).normalized();
  EXPECT_LT((r.end_direction - out).norm(), 1e-12);
  EXPECT_LT((r.end_point - (M + 0.1 * out)).norm(), 1e-12);
  check_frames(w, r);
}

TEST(VolumeWalk, FlatSolidEdgeAndVertexHitsGoStraight) {
  Grid g{{3, 3, 3}, false, {}, {}};
  auto c = SimplicialComplex::build(
      kuhn(g, 3, [](double i, double j, double k) { return Vec3(i, j, k); }));
  VolumeWalker w(c);
  auto locate = [&](const Vec& p) {
    for (Index t = 0; t < c.num_simplices(); ++t) {
      const Vec4 b = bary_of(c, t, p);
      if (b.minCoeff() > 1e-6) return std::make_pair(t, b);
    }
    return std::make_pair(Index(-1), Vec4(Vec4::Zero()));
  };
  struct Case {
    Vec3 start, target;  // aimed exactly at an interior edge point / vertex
    double length;
    bool vertex;
  };
  const std::vector<Case> cases = {{{1.7, 0.6, 1.2}, {1.0, 1.0, 1.5}, 1.0, false},
                                   {{1.6, 0.7, 1.35}, {1.0, 1.0, 1.0}, 1.2, true},
                                   {{1.3, 1.8, 0.6}, {2.0, 2.0, 1.0}, 1.1, true}};
  for (const auto& cs : cases) {
    auto [t, b] = locate(cs.start);
    ASSERT_GE(t, 0);
    const Vec dir = (cs.target - cs.start).normalized();
    VolumeWalkOptions o;
    o.record_frames = true;
    auto r = w.walk({t, b, dir}, cs.length, o);
    ASSERT_EQ(r.stopped, StopReason::kLength);
    EXPECT_GE(cs.vertex ? r.vertex_hits : r.edge_hits, 1);
    EXPECT_LT((r.end_point - (cs.start + cs.length * dir)).norm(), 1e-12);
    EXPECT_LT((r.end_direction - dir).norm(), 1e-12);
    for (const auto& p : r.path) {
      const Vec q = p - Vec(cs.start);
      EXPECT_LT((q - q.dot(dir) * dir).norm(), 1e-12);
    }
    // In R^3 the frame never turns: the view is the solid itself.
    for (const Mat& F : r.frames) EXPECT_LT((F - r.start_frame.rotation).norm(), 1e-12);
  }
  // Leaving the solid: the boundary facet stops the walk on the plane x = 0.
  auto [t, b] = locate(Vec3(0.5, 1.3, 1.7));
  auto r = w.walk({t, b, Vec3(-1, 0.2, 0.1)}, 10.0);
  EXPECT_EQ(r.stopped, StopReason::kBoundary);
  EXPECT_NEAR(r.end_point(0), 0.0, 1e-12);
  EXPECT_NEAR(r.length, 0.5 * std::sqrt(1 + 0.04 + 0.01), 1e-12);
}

TEST(VolumeWalk, OctopusBoundaryStopsTheWalk) {
  const std::string path =
      std::string(SPACEWALK_TEST_DIR) + "/data/libigl-tutorial-data/octopus-low.mesh";
  auto c = open_mesh(path);
  ASSERT_EQ(c.simplex_dimension(), 3);
  VolumeWalker w(c);
  int stopped = 0;
  for (Index t0 : {Index(0), c.num_simplices() / 3, c.num_simplices() / 2}) {
    if (w.degenerate(t0)) continue;
    Vec dir(3);
    dir << 0.3, -0.5, 0.81;
    auto r = w.walk({t0, Vec4::Constant(0.25), dir}, 100.0);
    ASSERT_EQ(r.stopped, StopReason::kBoundary);
    ++stopped;
    // The end is on a boundary triangle of the end tetrahedron; the path is one straight
    // line (the solid is flat).
    int on_boundary = 0;
    for (int f = 0; f < 4; ++f)
      if (c.neighbor(r.end.simplex, f) == kBoundary && r.end.bary[f] < 1e-9) ++on_boundary;
    EXPECT_GE(on_boundary, 1);
    const Vec d = dir.normalized();
    EXPECT_LT((r.end_point - r.start_point - r.length * d).norm(), 1e-9);
    EXPECT_GT(r.length, 0);
  }
  EXPECT_GT(stopped, 0);
}

TEST(VolumeWalk, RejectsBadStarts) {
  Grid g{{1, 1, 1}, false, {}, {}};
  auto c = SimplicialComplex::build(
      kuhn(g, 3, [](double i, double j, double k) { return Vec3(i, j, k); }));
  VolumeWalker w(c);
  EXPECT_THROW(w.walk({6, Vec4::Constant(0.25), Vec3(1, 0, 0)}, 1.0), ArgumentError);
  EXPECT_THROW(w.walk({0, Vec4(-0.5, 0.5, 0.5, 0.5), Vec3(1, 0, 0)}, 1.0), ArgumentError);
  EXPECT_THROW(w.walk({0, Vec4::Constant(0.25), Vec(2)}, 1.0), ArgumentError);
  EXPECT_THROW(w.walk({0, Vec4::Constant(0.25), Vec3(1, 0, 0)}, -1.0), ArgumentError);
}

TEST(VolumeWalk, BuiltInThreeManifoldsKeepTheFrameInvariants) {
  for (const char* spec :
       {"s3", "boundary-4-simplex", "16-cell", "600-cell", "flat-3-torus", "spun-3-torus"}) {
    auto c = SimplicialComplex::build(shapes::make_shape(spec));
    VolumeWalker w(c);
    Index t0 = 0;
    while (t0 < c.num_simplices() && w.degenerate(t0)) ++t0;
    ASSERT_LT(t0, c.num_simplices()) << spec;
    Vec dir = Vec::LinSpaced(c.ambient_dimension(), 0.3, -0.9);
    dir(0) += 0.17;
    VolumeWalkOptions o;
    o.record_frames = true;
    o.max_crossings = 3000;
    auto r = w.walk({t0, Vec4(0.3, 0.25, 0.24, 0.21), dir}, 1e9, o);
    EXPECT_EQ(r.stopped, StopReason::kMaxCrossings) << spec << ": " << to_string(r.stopped);
    EXPECT_TRUE(r.frame.rotation.allFinite()) << spec;
    check_frames(w, r);
  }
}

// §2–§3 drawn one dimension up: each facet crossing is one transition that turns about the
// crossing point of the shared triangle, the hinge first and then the hidden-axis alignments;
// every plane is orthogonal to the triangle, so the triangle stays where it is on screen
// while the rest of the manifold swings.
TEST(VolumeWalk, FacetCrossingAnimationKeepsTheFacetFixed) {
  for (const char* spec : {"s3", "flat-3-torus"}) {
    const auto c = SimplicialComplex::build(shapes::make_shape(spec));
    const VolumeWalker w(c);
    Vec dir = Vec::LinSpaced(c.ambient_dimension(), 0.3, -0.9);
    dir(0) += 0.17;
    VolumeState s = w.start({0, Vec4(0.3, 0.25, 0.24, 0.21), dir});
    VolumeWalkOptions o;
    o.max_crossings = 300;
    VolumeWalkResult r;
    VolumeScratch work;
    std::vector<FrameTransition> tr;
    w.advance(s, 1e9, o, r, work, &tr);
    ASSERT_EQ(r.stopped, StopReason::kMaxCrossings) << spec;
    ASSERT_EQ(tr.size(), size_t(r.crossings + r.edge_hits + r.vertex_hits)) << spec;
    // The transitions chain from the start frame to the end frame.
    EXPECT_EQ(tr.front().before, r.start_frame.rotation);
    EXPECT_EQ(tr.back().after, r.frame.rotation);
    for (size_t k = 0; k + 1 < tr.size(); ++k) EXPECT_EQ(tr[k].after, tr[k + 1].before) << k;
    long long checked = 0, staged = 0;
    double worst_facet = 0, worst_rows = 0, least_swing = 1e9;
    for (size_t k = 0; k < tr.size(); ++k) {
      if (r.path.events[k] != PathEvent::kFacet) continue;
      const FrameTransition& t = tr[k];
      // The shared triangle: the vertices of the tetrahedra before and after event k.
      const auto a = c.simplex(r.path.simplices[k]), b = c.simplex(r.path.simplices[k + 1]);
      std::vector<Index> tri;
      Index far = -1;
      for (Index v : b)
        (std::find(a.begin(), a.end(), v) != a.end() ? tri.push_back(v) : void(far = v));
      ASSERT_EQ(tri.size(), 3u);
      EXPECT_LT((t.pivot - r.path[k + 1]).norm(), 1e-14);  // the crossing point
      const ViewFrame v0{t.before, t.pivot};
      for (double u = 0.05; u <= 1.0; u += 0.05) {
        const ViewFrame vu{t.frame_at(u), t.pivot};
        for (Index v : tri)
          worst_facet =
              std::max(worst_facet, (vu.to_view(c.position(v)) - v0.to_view(c.position(v))).norm());
      }
      if (t.path.is_identity()) continue;
      ++checked;
      least_swing =
          std::min(least_swing, (ViewFrame{t.frame_at(0.5), t.pivot}.to_view(c.position(far)) -
                                 v0.to_view(c.position(far)))
                                    .norm());
      EXPECT_TRUE(t.staged);
      const size_t m = t.path.planes.size();
      if (m < 2) continue;
      // Staged: after the hinge (the first 1/m of t) the hidden alignments leave rows x, y, z.
      ++staged;
      const Mat hinge_done = t.frame_at(1.0 / double(m));
      for (double u = 1.0 / double(m); u <= 1.0; u += 0.1)
        worst_rows = std::max(
            worst_rows, (t.frame_at(u).topRows(3) - hinge_done.topRows(3)).cwiseAbs().maxCoeff());
    }
    std::printf("%s: %lld turning crossings, %lld staged; facet moved %.1e, far vertex >= %.1e\n",
                spec, checked, staged, worst_facet, least_swing);
    EXPECT_GT(checked, 100) << spec;
    // R^4: row w is the one hidden axis, already ⟂ the new tetrahedron; R^6: rows w and v
    // follow each bent facet (volume.hpp), a second and third stage.
    if (c.ambient_dimension() >= 5) {
      EXPECT_GT(staged, 50) << spec;
    }
    EXPECT_LT(worst_facet, 1e-12) << spec;
    EXPECT_LT(worst_rows, 1e-12) << spec;
    EXPECT_GT(least_swing, 1e-4) << spec;  // the rest of the manifold does turn
  }
}

// The viewer's animation of a 3-manifold step (Walker::transition_view): while a crossing's
// rotation runs, the view's origin is on the shared triangle and the triangle stays put.
TEST(VolumeWalk, WalkerAnimatesAFacetCrossingAboutTheFacet) {
  const auto c = SimplicialComplex::build(shapes::make_shape("s3"));
  const VolumeWalker vw(c);
  WalkerOptions o;
  o.record_transitions = o.record_path = true;
  Walker w(vw, SimplexPoint{0, Vec4(0.3, 0.25, 0.24, 0.21)}, o);
  const ViewFrame start = w.frame();
  ASSERT_EQ(w.step3(Vec3(0.05, 0.4, 0.1)), StopReason::kLength);
  const auto& tr = w.last_transitions();
  ASSERT_GE(tr.size(), 2u);
  ASSERT_GE(tr.size(), size_t(w.stats().crossings));
  ViewFrame v;
  ASSERT_TRUE(w.transition_view(0.0, v));
  EXPECT_LT((v.origin - start.origin).norm(), 1e-14);
  EXPECT_EQ(v.rotation, start.rotation);
  ASSERT_TRUE(w.transition_view(1.0, v));
  EXPECT_LT((v.origin - w.frame().origin).norm(), 1e-14);
  EXPECT_EQ(v.rotation, w.frame().rotation);
  // Phase 1 (of 2m + 1) is the first transition's rotation, about its pivot (which the
  // test above shows keeps the crossed triangle fixed); phase 2 the translation to the next.
  const double phases = double(2 * tr.size() + 1);
  const FrameTransition& t = tr.front();
  for (double u : {0.2, 0.5, 0.8}) {
    ASSERT_TRUE(w.transition_view((1.0 + u) / phases, v));
    EXPECT_LT((v.origin - t.pivot).norm(), 1e-14);
    EXPECT_LT((v.rotation - t.frame_at(u)).cwiseAbs().maxCoeff(), 1e-15);
  }
  ASSERT_TRUE(w.transition_view(2.5 / phases, v));
  EXPECT_LT((v.origin - 0.5 * (t.pivot + tr[1].pivot)).norm(), 1e-14);
  EXPECT_EQ(v.rotation, tr[1].before);
  EXPECT_GT((t.after - t.before).norm(), 1e-4);  // s3 bends at every facet
}
