// Straightest geodesics on surfaces (walk/surface.hpp, walk/trace.hpp). Mathematics as the
// oracle: developable surfaces unroll to straight lines, billiards in a square fold a line,
// great circles, Clairaut's relation, the Polthier–Schmies vertex rule measured
// independently from the mesh, holonomy = enclosed angle deficit.
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sw;
using namespace sw::walk;

namespace {

/// Affine development: per-vertex 2D coordinates, per-face unwrapping done by the caller.
/// Maps a layout direction of `face` to the development and back.
struct Dev {
  std::vector<Vec2> v;  // per vertex
  std::function<Vec2(const SimplicialComplex&, Index face, int local)> face_vertex;

  Vec2 point(const SimplicialComplex& m, const SurfacePoint& p) const {
    Vec2 x = Vec2::Zero();
    for (int i = 0; i < 3; ++i) x += p.bary[i] * face_vertex(m, p.face, i);
    return x;
  }
  // Linear map layout → development of face f.
  Eigen::Matrix2d layout_to_dev(const WalkMesh& wm, Index f) const {
    Eigen::Matrix2d P, D;
    P.col(0) = wm.layout(f, 1) - wm.layout(f, 0);
    P.col(1) = wm.layout(f, 2) - wm.layout(f, 0);
    D.col(0) = face_vertex(wm.mesh(), f, 1) - face_vertex(wm.mesh(), f, 0);
    D.col(1) = face_vertex(wm.mesh(), f, 2) - face_vertex(wm.mesh(), f, 0);
    return D * P.inverse();
  }
};

double wrap(double x, double period) {
  x = std::fmod(x, period);
  if (x > period / 2) x -= period;
  if (x < -period / 2) x += period;
  return x;
}

/// Ordered angular positions around interior vertex v (independent of the walker): for each
/// incident face, the cumulative angle at which its corner starts, walking the fan.
struct FanGeometry {
  const SimplicialComplex* m;
  Index v;
  std::vector<Index> faces;   // cyclic order
  std::vector<Index> first;   // the rim vertex at which each face's corner starts
  std::vector<double> start;  // cumulative angle
  double total = 0;

  static double angle(const Vec& a, const Vec& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  }

  FanGeometry(const SimplicialComplex& mesh, Index vertex) : m(&mesh), v(vertex) {
    std::vector<Index> inc;
    for (Index f = 0; f < mesh.num_simplices(); ++f)
      for (Index x : mesh.simplex(f))
        if (x == v) inc.push_back(f);
    auto others = [&](Index f, Index& a, Index& b) {
      std::vector<Index> o;
      for (Index x : mesh.simplex(f))
        if (x != v) o.push_back(x);
      a = o[0];
      b = o[1];
    };
    Index f = inc[0], a, b;
    others(f, a, b);
    Index cur_first = a, cur_last = b;
    for (size_t k = 0; k < inc.size(); ++k) {
      faces.push_back(f);
      first.push_back(cur_first);
      start.push_back(total);
      const Vec pv = mesh.position(v);
      total += angle(mesh.position(cur_first) - pv, mesh.position(cur_last) - pv);
      // next face shares edge (v, cur_last)
      Index nf = -1;
      for (Index g : inc) {
        if (g == f) continue;
        Index x, y;
        others(g, x, y);
        if (x == cur_last || y == cur_last) {
          nf = g;
          cur_first = cur_last;
          cur_last = x == cur_last ? y : x;
          break;
        }
      }
      f = nf;
    }
  }
  /// Angular position of an ambient ray r from v lying in face f.
  double position(Index f, const Vec& r) const {
    for (size_t k = 0; k < faces.size(); ++k)
      if (faces[k] == f) return start[k] + angle(m->position(first[k]) - m->position(v), r);
    ADD_FAILURE() << "face not in fan";
    return 0;
  }
};

TraceOptions basic(double length) {
  TraceOptions o;
  o.length = length;
  return o;
}

}  // namespace

TEST(WalkSurface, PlaneIsExact) {
  const auto mesh = walktest::plane(20, 20, 0.1);
  const WalkMesh wm(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec x0 = (Vec(3) << 0.8 + 0.4 * U(rng), 0.8 + 0.4 * U(rng), 0).finished();
    const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
    const double ang = 2 * M_PI * U(rng);
    const Vec d = (Vec(3) << std::cos(ang), std::sin(ang), 0).finished();
    const TraceResult r = trace_geodesic(wm, sp, wm.project(sp.face, d), basic(0.7));
    EXPECT_EQ(r.stopped, StopReason::kLength);
    EXPECT_LT((r.end_point - (x0 + 0.7 * d)).norm(), 1e-13) << trial;
    EXPECT_NEAR(r.length, 0.7, 1e-14);
    EXPECT_GT(r.crossings, 5);
    EXPECT_EQ(r.path.size(), r.path.simplices.size() + 1);
    // All path points are on the straight line.
    for (const auto& p : r.path) {
      const Vec q = p - x0;
      EXPECT_LT(std::abs(q(0) * d(1) - q(1) * d(0)), 1e-13);
    }
    EXPECT_LT((r.end_direction - d).norm(), 1e-13);
  }
}

TEST(WalkSurface, SquareBilliardFoldsTheLine) {
  const double W = 1.0;
  const auto mesh = walktest::plane(10, 10, 0.1);
  const WalkMesh wm(mesh);
  const Vec x0 = (Vec(3) << 0.33, 0.41, 0).finished();
  const double ang = 0.3;
  const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
  TraceOptions o = basic(7.5);
  o.walk.boundary = BoundaryPolicy::kReflect;
  const TraceResult r =
      trace_geodesic(wm, sp, wm.project(sp.face, Vec3(std::cos(ang), std::sin(ang), 0)), o);
  auto fold = [&](double x) {
    x = std::fmod(x, 2 * W);
    if (x < 0) x += 2 * W;
    return x > W ? 2 * W - x : x;
  };
  EXPECT_EQ(r.stopped, StopReason::kLength);
  EXPECT_GT(r.reflections, 5);
  EXPECT_NEAR(r.end_point(0), fold(0.33 + 7.5 * std::cos(ang)), 1e-12);
  EXPECT_NEAR(r.end_point(1), fold(0.41 + 7.5 * std::sin(ang)), 1e-12);
  // Stop policy: walks exactly to the boundary (x = 1).
  const TraceResult s = trace_geodesic(wm, sp, wm.project(sp.face, Vec3(1, 0, 0)), basic(5));
  EXPECT_EQ(s.stopped, StopReason::kBoundary);
  EXPECT_NEAR(s.length, 1 - 0.33, 1e-13);
  EXPECT_NEAR(s.end_point(0), 1.0, 1e-13);
}

TEST(WalkSurface, GridVertexHitsAndAlongEdge) {
  const double h = 0.1;
  const auto mesh = walktest::plane(30, 30, h);
  const WalkMesh wm(mesh);
  const Vec x0 = (Vec(3) << 1.0, 0.5, 0).finished();  // a grid vertex
  const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
  struct Case {
    Vec2 d;
    double L;
  };
  // (1,0): along edges; (1,1): along the diagonals (also edges); (1,2), (2,-1), (-3,1):
  // through a lattice vertex every |d|·h, crossing edges in between.
  for (const Case& c :
       {Case{{1, 0}, 1.45}, Case{{1, 1}, 1.8}, Case{{1, 2}, 2.0}, Case{{2, -1}, 1.0},
        Case{{-3, 1}, 0.9}, Case{{-1, -1}, 0.6}, Case{{0, -1}, 0.43}}) {
    const Vec d = (Vec(3) << c.d.x(), c.d.y(), 0).finished().normalized();
    const TraceResult r = trace_geodesic(wm, sp, wm.project(sp.face, d), basic(c.L));
    ASSERT_EQ(r.stopped, StopReason::kLength) << c.d.transpose();
    EXPECT_LT((r.end_point - (x0 + c.L * d)).norm(), 1e-12) << c.d.transpose();
    const double step = c.d.norm() * h;  // lattice points on the ray every `step`
    EXPECT_EQ(r.vertex_hits, (long long)std::floor(c.L / step + 1e-9)) << c.d.transpose();
    for (const VertexHit& hit : r.hits) {
      EXPECT_NEAR(hit.total_angle, 2 * M_PI, 1e-12);
      EXPECT_NEAR(hit.left_angle, M_PI, 1e-12);
    }
  }
}

TEST(WalkSurface, StartsOnVerticesAndEdges) {
  const auto mesh = walktest::plane(10, 10, 0.1);
  const WalkMesh wm(mesh);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 2 * M_PI);
  for (Index f : {0, 37, 88, 120}) {
    for (int corner = 0; corner < 3; ++corner) {
      for (int trial = 0; trial < 6; ++trial) {
        SurfacePoint sp{f, Vec3::Zero()};
        sp.bary[corner] = 1;  // a vertex; the direction may point out of f's corner
        const double a = U(rng);
        const Vec d = (Vec(3) << std::cos(a), std::sin(a), 0).finished();
        const Vec x0 = wm.point(sp);
        const double L = 0.25;
        const TraceResult r = trace_geodesic(wm, sp, wm.project(f, d), basic(L));
        const Vec expect = x0 + L * d;
        if (expect(0) < 0 || expect(0) > 1 || expect(1) < 0 || expect(1) > 1) continue;
        EXPECT_EQ(r.stopped, StopReason::kLength);
        EXPECT_LT((r.end_point - expect).norm(), 1e-12) << f << " " << corner << " " << a;
      }
      // On an edge: midpoint of the edge opposite `corner`.
      SurfacePoint se{f, Vec3::Constant(0.5)};
      se.bary[corner] = 0;
      for (int trial = 0; trial < 6; ++trial) {
        const double a = U(rng);
        const Vec d = (Vec(3) << std::cos(a), std::sin(a), 0).finished();
        const Vec x0 = wm.point(se);
        const Vec expect = x0 + 0.2 * d;
        if (expect(0) < 0 || expect(0) > 1 || expect(1) < 0 || expect(1) > 1) continue;
        const TraceResult r = trace_geodesic(wm, se, wm.project(f, d), basic(0.2));
        EXPECT_LT((r.end_point - expect).norm(), 1e-12) << f << " edge " << corner << " " << a;
      }
    }
  }
}

TEST(WalkSurface, CylinderUnrolls) {
  const int n = 24, m = 10;
  const double H = 2.0, c = 2 * std::sin(M_PI / n);
  const auto mesh = walktest::cylinder(n, m, H);
  const WalkMesh wm(mesh);
  Dev dev;
  dev.face_vertex = [&](const SimplicialComplex& mm, Index f, int local) {
    const auto s = mm.simplex(f);
    int is[3];
    for (int k = 0; k < 3; ++k) is[k] = s[k] % n;
    const int mx = std::max({is[0], is[1], is[2]});
    int i = is[local];
    if (mx == n - 1 && i == 0) i = n;  // face across the seam
    return Vec2(i * c, (s[local] / n) * H / m);
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const SurfacePoint sp{Index(2 * (n * 4 + trial % n) + trial % 2), Vec3(0.2, 0.3, 0.5)};
    const double a = 0.1 * U(rng) + (trial % 2 ? M_PI : 0.0);
    const Vec2 dd(std::cos(a), std::sin(a));
    const Vec2 dl = dev.layout_to_dev(wm, sp.face).inverse() * dd;
    const double L = 8.0;
    const TraceResult r = trace_geodesic(wm, sp, dl, basic(L));
    ASSERT_EQ(r.stopped, StopReason::kLength) << trial;
    EXPECT_GT(r.crossings, 50);
    const Vec2 p0 = dev.point(mesh, sp), p1 = dev.point(mesh, surface_point(r.end)),
               expect = p0 + L * dd;
    EXPECT_NEAR(wrap(p1.x() - expect.x(), n * c), 0.0, 1e-12) << trial;
    EXPECT_NEAR(p1.y(), expect.y(), 1e-12) << trial;
  }
}

TEST(WalkSurface, ConeUnrolls) {
  const int n = 16, m = 8;
  const double a = 0.5, rho0 = 1.0, drho = 0.25;
  const auto mesh = walktest::cone(n, m, a, rho0, drho);
  const WalkMesh wm(mesh);
  // Adjacent generators g_i, g_{i+1} make the angle γ; the development maps vertex (i, k)
  // to rho_k (cos iγ, sin iγ), total angle Γ = nγ < 2π.
  const double gamma =
      std::acos(std::sin(a) * std::sin(a) * std::cos(2 * M_PI / n) + std::cos(a) * std::cos(a));
  const double Gamma = n * gamma;
  Dev dev;
  dev.face_vertex = [&](const SimplicialComplex& mm, Index f, int local) {
    const auto s = mm.simplex(f);
    int is[3];
    for (int k = 0; k < 3; ++k) is[k] = s[k] % n;
    const int mx = std::max({is[0], is[1], is[2]});
    int i = is[local];
    if (mx == n - 1 && i == 0) i = n;
    const double rho = rho0 + (s[local] / n) * drho;
    return Vec2(rho * std::cos(i * gamma), rho * std::sin(i * gamma));
  };
  for (int trial = 0; trial < 12; ++trial) {
    // Start near slant distance 1.5, heading roughly tangentially (stays within the rings).
    const SurfacePoint sp{Index(2 * (n * 2 + trial) + trial % 2), Vec3(0.3, 0.3, 0.4)};
    const Vec2 p0 = dev.point(mesh, sp);
    const Vec2 tangential = Vec2(-p0.y(), p0.x()).normalized();
    const double tilt = 0.05 * (trial - 6);
    const Vec2 dd =
        (std::cos(tilt) * tangential + std::sin(tilt) * p0.normalized()) * (trial % 2 ? -1.0 : 1.0);
    const double L = 1.9;
    const TraceResult r =
        trace_geodesic(wm, sp, dev.layout_to_dev(wm, sp.face).inverse() * dd, basic(L));
    ASSERT_EQ(r.stopped, StopReason::kLength) << trial;
    EXPECT_GT(r.crossings, 5);
    const Vec2 expect = p0 + L * dd, p1 = dev.point(mesh, surface_point(r.end));
    EXPECT_NEAR(p1.norm(), expect.norm(), 1e-12) << trial;
    const double dphi = std::atan2(p1.y(), p1.x()) - std::atan2(expect.y(), expect.x());
    EXPECT_NEAR(wrap(dphi, Gamma), 0.0, 1e-12) << trial;
  }
}

TEST(WalkSurface, IcosphereGreatCirclesConverge) {
  // Mean over many starts of the largest distance from the great-circle plane, and of the
  // closing error after length 2π. A correct straightest tracer gains about 3× per halving
  // of the edge length (measured: 3.2, 3.4, 2.1, 2.4, 3.5 from level 1 to 6).
  std::vector<double> plane_err, close_err;
  const int trials = 24;
  for (int level = 2; level <= 6; ++level) {
    const auto mesh = walktest::icosphere(level);
    const WalkMesh wm(mesh);
    double sum_plane = 0, sum_close = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const SurfacePoint sp{Index((trial * 7919) % mesh.num_simplices()), Vec3(0.3, 0.3, 0.4)};
      const Vec p = wm.point(sp);
      const Vec2 d2 = WalkMesh::direction_at_angle(0.4 + trial);
      const Vec d = wm.lift(sp.face, d2);
      const Vec3 nrm = Vec3(p).normalized().cross(Vec3(d)).normalized();
      TraceOptions o = basic(2 * M_PI);
      o.compute_frame = false;
      const TraceResult r = trace_geodesic(wm, sp, d2, o);
      ASSERT_EQ(r.stopped, StopReason::kLength);
      double worst = 0;
      for (const auto& x : r.path) worst = std::max(worst, std::abs(nrm.dot(Vec3(x).normalized())));
      sum_plane += worst;
      sum_close += (r.end_point - p).norm();
    }
    plane_err.push_back(sum_plane / trials);
    close_err.push_back(sum_close / trials);
  }
  for (size_t k = 0; k < plane_err.size(); ++k)
    std::printf("icosphere level %zu: mean max |n·x| = %.3e, mean |end-start| = %.3e\n", k + 2,
                plane_err[k], close_err[k]);
  for (size_t k = 1; k < plane_err.size(); ++k) {
    EXPECT_LT(plane_err[k], plane_err[k - 1] / 1.8) << k;
    EXPECT_LT(close_err[k], close_err[k - 1] / 1.8) << k;
  }
  // Overall rate over four halvings: at least 2.4× per halving on average.
  EXPECT_LT(plane_err.back(), plane_err.front() / std::pow(2.4, 4));
  EXPECT_LT(close_err.back(), close_err.front() / std::pow(2.4, 4));
}

TEST(WalkSurface, TorusClairaut) {
  std::vector<double> dev_err;
  for (int res : {40, 80, 160}) {
    const auto mesh = walktest::torus(2.0, 0.7, 2 * res, res);
    const WalkMesh wm(mesh);
    // Start on the outer equator (v = 0), 40° to the parallel.
    const Vec x0 = (Vec(3) << 2.7, 0.0, 0.0).finished();
    const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
    const Vec d = (Vec(3) << 0, std::cos(0.7), std::sin(0.7)).finished();
    const TraceResult r = trace_geodesic(wm, sp, wm.project(sp.face, d), basic(25));
    ASSERT_EQ(r.stopped, StopReason::kLength);
    auto clairaut = [](const Vec& a, const Vec& b) {
      const Vec3 mid = (Vec3(a) + Vec3(b)) / 2, t = (Vec3(b) - Vec3(a)).normalized();
      const double rho = std::hypot(mid.x(), mid.y());
      const Vec3 ephi = Vec3(-mid.y(), mid.x(), 0) / rho;
      return rho * std::abs(t.dot(ephi));
    };
    double c0 = -1, worst = 0;
    for (size_t k = 0; k + 1 < r.path.size(); ++k) {
      if ((r.path[k + 1] - r.path[k]).norm() < 1e-3 / res) continue;  // tiny segments: no direction
      const double c = clairaut(r.path[k], r.path[k + 1]);
      if (c0 < 0) c0 = c;
      worst = std::max(worst, std::abs(c - c0) / c0);
    }
    dev_err.push_back(worst);
    std::printf("torus res %d: Clairaut relative deviation %.3e over %lld crossings\n", res, worst,
                r.crossings);
  }
  EXPECT_LT(dev_err[1], dev_err[0] * 0.7);
  EXPECT_LT(dev_err[2], dev_err[1] * 0.7);
  EXPECT_LT(dev_err[2], 0.05);
}

TEST(WalkSurface, IcosahedronVertexRule150) {
  const auto mesh = SimplicialComplex::build(walktest::icosahedron_data());
  const WalkMesh wm(mesh);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.1, 0.8);
  for (int trial = 0; trial < 20; ++trial) {
    const Index f = Index(trial);
    const int lv = trial % 3;
    Vec3 b(U(rng), U(rng), U(rng));
    b /= b.sum();
    const SurfacePoint sp{f, b};
    const Vec2 aim = wm.layout(f, lv) - wm.layout_point(f, b);  // exactly at vertex lv
    const TraceResult r = trace_geodesic(wm, sp, aim, basic(aim.norm() + 0.3));
    ASSERT_GE(r.vertex_hits, 1) << trial;
    ASSERT_FALSE(r.hits.empty());
    EXPECT_NEAR(r.hits[0].total_angle, 5 * M_PI / 3, 1e-12);
    EXPECT_NEAR(r.hits[0].left_angle, 5 * M_PI / 6, 1e-12);
    EXPECT_NEAR(r.hits[0].right_angle, 5 * M_PI / 6, 1e-12);
    // Independent check from the mesh: angles between the incoming and outgoing rays.
    const Index v = mesh.simplex(f)[lv];
    ASSERT_GE(r.path.size(), 3u);
    size_t k = 1;
    while (k < r.path.size() && (r.path[k] - mesh.position(v)).norm() > 1e-12) ++k;
    ASSERT_LT(k + 1, r.path.size());
    const FanGeometry fan(mesh, v);
    EXPECT_NEAR(fan.total, 5 * M_PI / 3, 1e-12);
    const double pin = fan.position(r.path.simplices[k - 1], r.path[k - 1] - mesh.position(v));
    const double pout = fan.position(r.path.simplices[k], r.path[k + 1] - mesh.position(v));
    double left = std::fmod(pout - pin + 2 * fan.total, fan.total);
    EXPECT_NEAR(left, 5 * M_PI / 6, 1e-9) << trial;
  }
}

TEST(WalkSurface, SaddleVertexRule) {
  for (int k : {6, 8}) {
    const auto mesh = walktest::star(k, 0.6);
    const WalkMesh wm(mesh);
    const FanGeometry fan(mesh, 0);
    ASSERT_GT(fan.total, 2 * M_PI + 0.1);  // a saddle
    for (Index f = 0; f < k; ++f) {
      const SurfacePoint sp{f, Vec3(0.1, 0.5, 0.4)};
      const int lv = 0;  // the centre
      const Vec2 aim = wm.layout(f, lv) - wm.layout_point(f, sp.bary);
      const TraceResult r = trace_geodesic(wm, sp, aim, basic(aim.norm() + 0.3));
      ASSERT_EQ(r.vertex_hits, 1);
      EXPECT_NEAR(r.hits[0].total_angle, fan.total, 1e-12);
      ASSERT_GE(r.path.size(), 3u);
      // path: start, centre, ... ; outgoing ray from path[2]
      const double pin = fan.position(r.path.simplices[0], r.path[0]);
      const double pout = fan.position(r.path.simplices[1], r.path[2]);
      const double left = std::fmod(pout - pin + 2 * fan.total, fan.total);
      EXPECT_NEAR(left, fan.total / 2, 1e-9) << k << " " << f;
    }
    // Along an edge into the saddle: from rim vertex 1 to the centre leaves along the edge
    // to the opposite rim vertex 1 + k/2 (symmetry), with θ/2 on each side.
    const SurfacePoint rim{0, Vec3(0, 1, 0)};
    const Vec2 along = wm.layout(0, 0) - wm.layout(0, 1);
    const TraceResult r = trace_geodesic(wm, rim, along, basic(2.5));
    EXPECT_EQ(r.stopped, StopReason::kBoundary);
    EXPECT_LT((r.end_point - mesh.position(Index(1 + k / 2))).norm(), 1e-12) << k;
    EXPECT_NEAR(r.length, (mesh.position(1)).norm() + mesh.position(Index(1 + k / 2)).norm(),
                1e-12);
  }
}

TEST(WalkSurface, HolonomyEqualsEnclosedDeficit) {
  const auto mesh = walktest::icosphere(1);
  const WalkMesh wm(mesh);
  for (Index v : {Index(0), Index(3), Index(15), Index(30)}) {
    // Start in a face around v, circle v closely (distance ~ 0.2 × edge) with short steps,
    // always turning to stay perpendicular to the ray from v: the loop encloses only v.
    const FanGeometry fan(mesh, v);
    const double deficit = 2 * M_PI - fan.total;
    const Index f0 = fan.faces[0];
    int lv = 0;
    while (mesh.simplex(f0)[lv] != v) ++lv;
    WalkState st;
    st.at.face = f0;
    st.at.bary = Vec3::Constant(0.1);
    st.at.bary[lv] = 0.8;
    const Vec2 to_v0 = wm.layout(f0, lv) - wm.layout_point(f0, st.at.bary);
    st.direction = Vec2(-to_v0.y(), to_v0.x()).normalized();
    st.reference = Vec2(1, 0);
    const Vec2 ref0 = st.reference;
    WalkStats stats;
    bool left_start = false;
    for (int step = 0; step < 20000; ++step) {
      const Index f = st.at.face;
      int l = 0;
      while (mesh.simplex(f)[l] != v) ++l;
      const Vec2 tv = wm.layout(f, l) - wm.layout_point(f, st.at.bary);
      Vec2 want(-tv.y(), tv.x());
      want.normalize();
      if (want.dot(st.direction) < 0) want = -want;  // keep circling the same way
      st.direction = want;
      sw::walk::walk(wm, st, 0.002, WalkOptions{}, nullptr, stats);
      ASSERT_EQ(stats.stopped, StopReason::kLength);
      if (st.at.face != f0) left_start = true;
      if (left_start && st.at.face == f0 && stats.crossings >= (long long)fan.faces.size()) break;
    }
    ASSERT_EQ(st.at.face, f0);
    EXPECT_EQ(stats.vertex_hits, 0);
    const double hol = signed_angle(ref0, st.reference);
    // Parallel transport around a loop enclosing only v rotates by the deficit (sign =
    // orientation of the loop in f0's layout).
    EXPECT_NEAR(std::abs(hol), std::abs(deficit), 1e-12) << v;
    EXPECT_GT(std::abs(deficit), 0.01);
  }
}

TEST(WalkSurface, RejectsBadInput) {
  const auto mesh = walktest::plane(3, 3, 1.0);
  const WalkMesh wm(mesh);
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{99, Vec3(1, 0, 0)}, Vec2(1, 0), basic(1)),
               ArgumentError);
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{0, Vec3(0, 0, 0)}, Vec2(1, 0), basic(1)),
               ArgumentError);
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{0, Vec3(1, 0, 0)}, Vec2(0, 0), basic(1)),
               ArgumentError);
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{0, Vec3(1, 0, 0)}, Vec2(1, 0), basic(-1)),
               ArgumentError);
  EXPECT_THROW(trace_geodesic(wm, SurfacePoint{0, Vec3(1, 0, 0)}, Vec2(NAN, 0), basic(1)),
               ArgumentError);
  EXPECT_THROW(surface_point(locate(wm.mesh(), Vec::Zero(4))), ArgumentError);
}

TEST(WalkSurface, NonManifoldLeastBendOrStop) {
  // Three pages on the edge (0,0,0)–(0,1,0): A (x < 0, flat), B (x > 0, flat, the straight
  // continuation) and C (bent up out of the plane).
  MeshData d;
  d.N = 3;
  d.K = 2;
  d.positions = {0, 0, 0, 0, 1, 0, -1, 0.5, 0, 1, 0.5, 0, 0.5, 0.5, 0.8};
  d.simplices = {0, 1, 2, 0, 1, 4, 0, 1, 3};  // A, C, B (C has the lower index)
  const auto mesh = SimplicialComplex::build(d);
  const WalkMesh wm(mesh);
  const SurfacePoint sp{0, Vec3(0.25, 0.25, 0.5)};
  const Vec x0 = wm.point(sp);
  TraceResult r = trace_geodesic(wm, sp, wm.project(0, Vec3(1, 0, 0)), basic(0.9));
  EXPECT_EQ(r.stopped, StopReason::kLength);
  EXPECT_EQ(r.non_manifold_crossings, 1);
  EXPECT_EQ(r.end.simplex, 2);  // B: no bend
  EXPECT_LT((r.end_point - (x0 + 0.9 * Vec3(1, 0, 0))).norm(), 1e-13);
  TraceOptions o = basic(0.9);
  o.walk.non_manifold = NonManifoldPolicy::kStop;
  r = trace_geodesic(wm, sp, wm.project(0, Vec3(1, 0, 0)), o);
  EXPECT_EQ(r.stopped, StopReason::kNonManifold);
  EXPECT_NEAR(r.end_point(0), 0.0, 1e-14);
}

TEST(WalkSurface, BoundaryCornerAndDegenerateFace) {
  const auto mesh = walktest::plane(4, 4, 0.25);
  const WalkMesh wm(mesh);
  // Aimed exactly at the corner (1, 1): a boundary vertex stops the walk there.
  const Vec x0 = (Vec(3) << 0.6, 0.6, 0).finished();
  const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
  const TraceResult r = trace_geodesic(wm, sp, wm.project(sp.face, Vec3(1, 1, 0)), basic(3));
  EXPECT_EQ(r.stopped, StopReason::kBoundary);
  EXPECT_LT((r.end_point - Vec3(1, 1, 0)).norm(), 1e-12);
  EXPECT_NEAR(r.length, 0.4 * std::sqrt(2.0), 1e-12);
  // A zero-area face next to a good one: entering it stops the walk as degenerate.
  MeshData d;
  d.N = 3;
  d.K = 2;
  d.positions = {0, 0, 0, 1, 0, 0, 0.5, 1, 0, 2, 0, 0};
  d.simplices = {0, 1, 2, 0, 3, 1};
  const auto bad = SimplicialComplex::build(d);
  const WalkMesh wb(bad);
  EXPECT_TRUE(wb.degenerate(1));
  const TraceResult s = trace_geodesic(wb, SurfacePoint{0, Vec3(0.3, 0.3, 0.4)},
                                       wb.project(0, Vec3(0, -1, 0)), basic(2));
  EXPECT_EQ(s.stopped, StopReason::kDegenerate);
  EXPECT_NEAR(s.end_point(1), 0.0, 1e-14);
}

// Families (trace_family, paper Figures 8–10) on a plane, where geodesics are straight:
// a fan is rays from the start at the stated angles, a parallel family is evenly spaced
// parallel segments, and a member whose offset walk leaves the plane says so.
TEST(WalkFamily, OnAPlaneFansAreRaysAndParallelsAreEvenlySpaced) {
  const auto mesh = walktest::plane(20, 20, 0.1);  // [0, 2]²
  const WalkMesh wm(mesh);
  const Vec x0 = (Vec(3) << 0.93, 1.07, 0).finished();
  const SurfacePoint sp = surface_point(locate(wm.mesh(), x0));
  const double a0 = 0.3, L = 0.7;
  const Vec2 d0 = wm.project(sp.face, (Vec(3) << std::cos(a0), std::sin(a0), 0).finished());
  FamilyOptions fo;
  fo.trace = basic(L);
  fo.threads = 3;
  struct Fan {
    int count;
    double spread_deg;
    std::function<double(int)> angle;  // of member k, from the start direction
  };
  for (const Fan& fan : {Fan{24, 360, [](int k) { return 2 * M_PI * k / 24; }},
                         Fan{5, 90, [](int k) { return M_PI / 2 * (k / 4.0 - 0.5); }},
                         Fan{1, 90, [](int) { return 0.0; }}}) {
    fo.kind = FamilyOptions::Kind::kFan;
    fo.count = fan.count;
    fo.spread_deg = fan.spread_deg;
    const FamilyResult fr = trace_family(wm, sp, d0, fo);
    ASSERT_EQ(fr.paths.size(), size_t(fan.count));
    for (int k = 0; k < fan.count; ++k) {
      const double a = a0 + fan.angle(k);
      const Vec d = (Vec(3) << std::cos(a), std::sin(a), 0).finished();
      const TraceResult& p = fr.paths[size_t(k)];
      EXPECT_LT((p.start_point - x0).norm(), 1e-14) << k;
      EXPECT_LT((p.end_point - (x0 + L * d)).norm(), 1e-13)
          << "fan of " << fan.count << ", member " << k;
    }
  }
  fo.kind = FamilyOptions::Kind::kParallel;
  fo.count = 7;
  fo.spacing = 0.15;
  const Vec d = (Vec(3) << std::cos(a0), std::sin(a0), 0).finished();
  const Vec left = (Vec(3) << -std::sin(a0), std::cos(a0), 0).finished();
  FamilyResult fr = trace_family(wm, sp, d0, fo);
  ASSERT_EQ(fr.paths.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    const Vec s = x0 + (k - 3) * 0.15 * left;
    EXPECT_LT((fr.paths[size_t(k)].start_point - s).norm(), 1e-13) << k;
    EXPECT_LT((fr.paths[size_t(k)].end_point - (s + L * d)).norm(), 1e-13) << k;
  }
  // Spacing 0.4: the outer members' starts lie outside [0, 2]²; their offset walk meets the
  // edge and they are empty members that say so. Of the others, those whose segment leaves
  // the square stop at its edge.
  fo.spacing = 0.4;
  fr = trace_family(wm, sp, d0, fo);
  const auto inside = [](const Vec& x) { return x(0) > 0 && x(0) < 2 && x(1) > 0 && x(1) < 2; };
  int cut = 0;
  for (int k = 0; k < 7; ++k) {
    const Vec s = x0 + (k - 3) * 0.4 * left;
    const TraceResult& p = fr.paths[size_t(k)];
    if (inside(s)) {
      EXPECT_LT((p.start_point - s).norm(), 1e-13) << k;
      EXPECT_EQ(p.stopped, inside(s + L * d) ? StopReason::kLength : StopReason::kBoundary) << k;
      EXPECT_GT(p.length, 0.0) << k;
    } else {
      ++cut;
      EXPECT_EQ(p.stopped, StopReason::kBoundary) << k;
      EXPECT_EQ(p.length, 0.0) << k;
      EXPECT_EQ(p.requested_length, L) << k;
    }
  }
  EXPECT_GT(cut, 0);
  EXPECT_LT(cut, 7);
}

// The threads share the members out in runs (trace_family's guided hand-out on kept
// workers): any thread count must trace every member exactly once, into its own slot, so the
// result is bit-identical to one thread's.
TEST(WalkFamily, EveryThreadCountTracesTheSameMembers) {
  const auto mesh = walktest::torus(1, 0.4, 60, 30);
  const WalkMesh wm(mesh);
  const SurfacePoint sp{17, Vec3(0.2, 0.3, 0.5)};
  FamilyOptions fo;
  fo.count = 37;
  fo.trace = basic(3);
  fo.threads = 1;
  const FamilyResult one = trace_family(wm, sp, Vec2(1, 0.4), fo);
  EXPECT_EQ(one.threads, 1);
  long long sum = 0;
  for (const auto& p : one.paths) {
    EXPECT_GT(p.crossings, 10);
    sum += p.crossings;
  }
  EXPECT_EQ(one.crossings, sum);
  for (int threads : {2, 3, 8, 100}) {
    fo.threads = threads;
    const FamilyResult many = trace_family(wm, sp, Vec2(1, 0.4), fo);
    EXPECT_EQ(many.threads, std::min(threads, 37));
    EXPECT_EQ(many.crossings, one.crossings) << threads;
    ASSERT_EQ(many.paths.size(), one.paths.size());
    for (size_t k = 0; k < one.paths.size(); ++k) {
      const TraceResult &a = one.paths[k], &b = many.paths[k];
      ASSERT_EQ(a.path.size(), b.path.size()) << threads << " threads, member " << k;
      EXPECT_EQ(a.path.simplices, b.path.simplices) << threads << " threads, member " << k;
      EXPECT_EQ(a.end_point, b.end_point) << threads << " threads, member " << k;
      EXPECT_TRUE(std::equal(a.path.points.data(), a.path.points.data() + 3 * a.path.size(),
                             b.path.points.data()));
    }
  }
}

// Each member of a family (traced on two threads, handed out in runs) is exactly the
// trace_geodesic of its start and direction (fan directions: the start direction turned by
// 2πk/count, the formula of trace.hpp), paths and counters bit for bit, through reflections
// and vertex hits as well as plain crossings, with and without paths.
TEST(WalkFamily, EachMemberIsItsOwnTraceExactly) {
  struct Case {
    SimplicialComplex mesh;
    SurfacePoint start;
    double length;
    BoundaryPolicy boundary;
  };
  std::vector<Case> cases;
  cases.push_back({walktest::torus(1, 0.4, 60, 30), SurfacePoint{17, Vec3(0.2, 0.3, 0.5)}, 3,
                   BoundaryPolicy::kStop});
  // A square billiard through lattice vertices: reflections and vertex hits in the lanes.
  cases.push_back(
      {walktest::plane(8, 8, 0.25), SurfacePoint{0, Vec3(1, 0, 0)}, 9, BoundaryPolicy::kReflect});
  cases.push_back({walktest::plane(8, 8, 0.25), SurfacePoint{40, Vec3(0.3, 0.3, 0.4)}, 4,
                   BoundaryPolicy::kStop});
  for (size_t c = 0; c < cases.size(); ++c) {
    const WalkMesh wm(cases[c].mesh);
    for (bool path : {true, false}) {
      FamilyOptions fo;
      fo.count = 150;
      fo.threads = 2;
      fo.trace = basic(cases[c].length);
      fo.trace.record_path = path;
      fo.trace.walk.boundary = cases[c].boundary;
      const Vec2 d0 = Vec2(1, 0.4).normalized();
      const FamilyResult fr = trace_family(wm, cases[c].start, Vec2(1, 0.4), fo);
      long long hits = 0, reflections = 0;
      for (int k = 0; k < fo.count; ++k) {
        const double a = 2 * M_PI * k / fo.count;
        const double co = sw::math::cos(a), si = sw::math::sin(a);  // as trace_family turns
        const Vec2 dir(co * d0.x() - si * d0.y(), si * d0.x() + co * d0.y());
        const TraceResult want = trace_geodesic(wm, cases[c].start, dir, fo.trace);
        const TraceResult& got = fr.paths[size_t(k)];
        const std::string at = "case " + std::to_string(c) + (path ? " path" : " no path") +
                               ", member " + std::to_string(k);
        ASSERT_EQ(got.path.size(), want.path.size()) << at;
        EXPECT_TRUE(std::equal(want.path.points.data(),
                               want.path.points.data() + 3 * want.path.size(),
                               got.path.points.data()))
            << at;
        EXPECT_EQ(got.path.simplices, want.path.simplices) << at;
        EXPECT_EQ(got.end.simplex, want.end.simplex) << at;
        EXPECT_EQ(got.end.bary, want.end.bary) << at;
        EXPECT_EQ(got.end_point, want.end_point) << at;
        EXPECT_EQ(got.end_direction, want.end_direction) << at;
        EXPECT_EQ(got.length, want.length) << at;
        EXPECT_EQ(got.crossings, want.crossings) << at;
        EXPECT_EQ(got.vertex_hits, want.vertex_hits) << at;
        EXPECT_EQ(got.reflections, want.reflections) << at;
        EXPECT_EQ(got.stopped, want.stopped) << at;
        EXPECT_EQ(got.holonomy_angle, want.holonomy_angle) << at;
        hits += got.vertex_hits;
        reflections += got.reflections;
      }
      if (c == 1) {
        EXPECT_GT(hits, 0) << "the billiard case should meet vertices";
        EXPECT_GT(reflections, 100);
      }
    }
  }
}
