// Tests of the built-in shapes: every shape, at its default and at other resolutions, is a
// valid complex with the topology its mathematics demands (Euler characteristic,
// orientability, boundary), lies on the analytic surface it claims, and bad specs are refused
// with a message naming the shape and the bad key.
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/shapes/projective.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <string>

using namespace sw;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGeomTol = 1e-12;  // analytic equations hold to rounding

struct Expect {
  std::string spec;
  long long euler;
  bool orientable;
  bool closed;
  int boundary_components;  // checked when not closed
  int components = 1;
};

// Mathematics as the oracle: chi(torus) = 0, chi(S^2) = 2, chi(disk) = 1, chi(RP^2) = 1,
// chi(Klein) = chi(Moebius) = chi(annulus) = 0, chi(closed 3-manifold) = 0, chi(circle) = 0,
// chi(arc) = 1, Fermat curve of degree n minus n disks: 2 - 2g - n = 2n - n^2.
const std::vector<Expect>& cases() {
  static const std::vector<Expect> c = {
      {"torus", 0, true, true, 0},
      {"torus:res=3x3", 0, true, true, 0},
      {"torus:R=2,r=0.5,res=64x32", 0, true, true, 0},
      {"sphere", 2, true, true, 0},
      {"sphere:res=3x2", 2, true, true, 0},
      {"icosphere", 2, true, true, 0},
      {"icosphere:subdiv=0", 2, true, true, 0},
      {"icosphere:res=3", 2, true, true, 0},
      {"cylinder", 0, true, false, 2},
      {"cylinder:res=3x1", 0, true, false, 2},
      {"cone", 1, true, false, 1},
      {"cone:res=3x1", 1, true, false, 1},
      {"plane", 1, true, false, 1},
      {"plane:res=1x1", 1, true, false, 1},
      {"saddle", 1, true, false, 1},
      {"saddle:res=7x5", 1, true, false, 1},
      {"klein-figure8", 0, false, true, 0},
      {"klein-figure8:res=3x3", 0, false, true, 0},
      {"boy", 1, false, true, 0},
      {"boy:res=1", 1, false, true, 0},
      {"boy:res=5", 1, false, true, 0},
      {"mobius", 0, false, false, 1},
      {"mobius:res=3x1", 0, false, false, 1},
      {"mobius:res=5x2", 0, false, false, 1},
      {"clifford-torus", 0, true, true, 0},
      {"clifford-torus:res=3x3", 0, true, true, 0},
      {"klein-bottle", 0, false, true, 0},
      {"klein-bottle:res=3x3", 0, false, true, 0},
      {"klein-bottle:res=7x4", 0, false, true, 0},
      {"projective-plane", 1, false, true, 0},
      {"projective-plane:res=1", 1, false, true, 0},
      {"projective-plane:res=2", 1, false, true, 0},
      {"spun-trefoil", 2, true, true, 0},
      {"spun-trefoil:res=3x2", 2, true, true, 0},
      {"fermat", -3, true, false, 3},
      {"fermat:n=2", 0, true, false, 2},
      {"fermat:n=4", -8, true, false, 4},
      {"fermat:n=5", -15, true, false, 5},
      {"fermat:n=6", -24, true, false, 6},
      {"fermat:n=3,res=2x4", -3, true, false, 3},
      {"fermat:n=2,res=2x4", 0, true, false, 2},
      {"trefoil", 0, true, true, 0},
      {"trefoil:res=3", 0, true, true, 0},
      {"torus-knot", 0, true, true, 0},
      {"torus-knot:p=3,q=5,res=100", 0, true, true, 0},
      {"helix", 1, true, false, 2},
      {"helix:res=1", 1, true, false, 2},
      {"s3-curve", 0, true, true, 0},
      {"s3-curve:p=1,q=0,res=3", 0, true, true, 0},
      {"hopf-fiber", 0, true, true, 0},
      {"hopf-fiber:fibers=3,res=50", 0, true, true, 0, 3},
      {"figure8-curve", 0, true, true, 0},
      {"figure8-curve:res=4", 0, true, true, 0},
      {"trochoid", 0, true, true, 0},
      {"trochoid:R=7,r=2,d=3,res=500", 0, true, true, 0},
      {"s3", 0, true, true, 0},
      {"s3:res=1", 0, true, true, 0},
      {"s3:res=2", 0, true, true, 0},
      {"boundary-4-simplex", 0, true, true, 0},
      {"boundary-4-simplex:res=2", 0, true, true, 0},
      {"boundary-4-simplex:res=3,sphere=1", 0, true, true, 0},
      {"16-cell", 0, true, true, 0},
      {"16-cell:res=2", 0, true, true, 0},
      {"600-cell", 0, true, true, 0},
      {"600-cell:res=2,sphere=1", 0, true, true, 0},
      {"flat-3-torus", 0, true, true, 0},
      {"flat-3-torus:res=3x3x3", 0, true, true, 0},
      {"flat-3-torus:res=4x3x5", 0, true, true, 0},
      {"spun-3-torus", 0, true, true, 0},
      {"spun-3-torus:res=3x3x3", 0, true, true, 0},
  };
  return c;
}

SimplicialComplex build(const std::string& spec) {
  return SimplicialComplex::build(shapes::make_shape(spec));
}

// K-volume of a simplex from the Gram determinant of its edge vectors.
double simplex_volume(const SimplicialComplex& c, Index s) {
  const int K = c.simplex_dimension(), N = c.ambient_dimension();
  auto sv = c.simplex(s);
  Mat E(N, K);
  for (int i = 0; i < K; ++i) E.col(i) = c.position(sv[i + 1]) - c.position(sv[0]);
  const double g = (E.transpose() * E).determinant();
  return std::sqrt(std::max(0.0, g));
}

double mean_edge(const SimplicialComplex& c) {
  double sum = 0;
  long n = 0;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto sv = c.simplex(s);
    for (int i = 0; i <= c.simplex_dimension(); ++i)
      for (int j = i + 1; j <= c.simplex_dimension(); ++j, ++n)
        sum += (c.position(sv[i]) - c.position(sv[j])).norm();
  }
  return sum / n;
}

// Orientation that simplex s induces on its facet f, relative to the sorted facet vertices:
// (-1)^f times the parity of sorting them. Coherently oriented neighbours induce opposite ones.
int facet_sign(const SimplicialComplex& c, Index s, int f) {
  auto sv = c.simplex(s);
  std::vector<Index> fv;
  for (int i = 0; i <= c.simplex_dimension(); ++i)
    if (i != f) fv.push_back(sv[i]);
  int parity = 0;
  for (size_t i = 0; i < fv.size(); ++i)
    for (size_t j = i + 1; j < fv.size(); ++j) parity ^= fv[i] > fv[j];
  return ((f & 1) ^ parity) ? -1 : 1;
}

// Number of interior facets across which the two simplices are not coherently oriented.
long incoherent_facets(const SimplicialComplex& c) {
  long bad = 0;
  for (Index s = 0; s < c.num_simplices(); ++s)
    for (int f = 0; f <= c.simplex_dimension(); ++f) {
      const Index n = c.neighbor(s, f);
      if (n >= 0 && facet_sign(c, s, f) != -facet_sign(c, n, c.neighbor_facet(s, f))) ++bad;
    }
  return bad;
}

void PrintTo(const Expect& e, std::ostream* os) {
  *os << e.spec;
}

class ShapeCase : public ::testing::TestWithParam<Expect> {};

TEST_P(ShapeCase, ValidWithExpectedTopology) {
  const Expect& e = GetParam();
  const MeshData raw = shapes::make_shape(e.spec);
  EXPECT_EQ(raw.name, e.spec);
  const auto* info = shapes::find_shape(e.spec.substr(0, e.spec.find(':')));
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(raw.N, info->N);
  EXPECT_EQ(raw.K, info->K);
  const SimplicialComplex c = SimplicialComplex::build(raw);
  const auto problems = validate(c);
  EXPECT_TRUE(problems.empty()) << e.spec << ": " << (problems.empty() ? "" : problems.front());
  // A simplicial complex, not just a pseudo-complex: no two simplices on one vertex set.
  std::set<std::vector<Index>> seen;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto sv = c.simplex(s);
    std::vector<Index> key(sv.begin(), sv.end());
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(seen.insert(key).second) << e.spec << ": simplex " << s << " duplicated";
  }
  // No degenerate simplex: volume well above rounding relative to the mean edge.
  const double h = mean_edge(c);
  double min_vol = INFINITY;
  for (Index s = 0; s < c.num_simplices(); ++s) min_vol = std::min(min_vol, simplex_volume(c, s));
  EXPECT_GT(min_vol, 1e-6 * std::pow(h, c.simplex_dimension())) << e.spec;

  const TopologyInfo t = compute_topology(c);
  EXPECT_EQ(t.euler_characteristic, e.euler) << e.spec;
  EXPECT_EQ(t.orientable, e.orientable) << e.spec;
  EXPECT_TRUE(t.manifold) << e.spec;
  EXPECT_EQ(t.isolated_vertices, 0) << e.spec;
  EXPECT_EQ(t.components, e.components) << e.spec;
  if (e.closed) {
    EXPECT_EQ(c.num_boundary_facets(), 0) << e.spec;
  } else {
    EXPECT_GT(c.num_boundary_facets(), 0) << e.spec;
    EXPECT_EQ(t.boundary_components, e.boundary_components) << e.spec;
  }
  EXPECT_EQ(e.closed, info->closed) << e.spec;
  // Orientable shapes come coherently oriented (renderers and walkers may rely on it).
  if (e.orientable) {
    EXPECT_EQ(incoherent_facets(c), 0) << e.spec;
  }
  if (c.simplex_dimension() == 2) {  // Gauss–Bonnet for polyhedral surfaces (Descartes)
    EXPECT_NEAR(t.total_angle_deficit, 2 * kPi * double(e.euler), 1e-6) << e.spec;
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, ShapeCase, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.spec;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(Shapes, EveryShapeIsTestedAtDefaultAndAnotherResolution) {
  for (const auto& s : shapes::list_shapes()) {
    int with_default = 0, other = 0;
    for (const auto& e : cases()) {
      if (e.spec == s.name) {
        ++with_default;
        EXPECT_EQ(e.euler, s.expected_euler)
            << s.name << ": documented chi disagrees with the test";
        EXPECT_EQ(e.orientable, s.orientable) << s.name;
      } else if (e.spec.rfind(s.name + ":", 0) == 0) {
        ++other;
      }
    }
    EXPECT_EQ(with_default, 1) << s.name << " has no default-resolution test case";
    EXPECT_GE(other, 1) << s.name << " has no other-resolution test case";
  }
}

TEST(Shapes, DefaultsAreInteractiveSized) {
  for (const auto& s : shapes::list_shapes()) {
    const MeshData d = shapes::make_shape(s.name);
    const bool polytope =
        s.name == "boundary-4-simplex" || s.name == "16-cell" || s.name == "600-cell";
    if (!polytope) {
      EXPECT_GE(d.num_simplices(), 4000) << s.name;
    }
    EXPECT_LE(d.num_simplices(), 40000) << s.name;
  }
}

TEST(Shapes, SeamsAgreeWithTheGeometry) {
  // Identifications are made in the indices; if one disagreed with the parametrisation
  // (a wrong seam twist, a wrong Fermat patch), the glued edges would span the whole shape.
  std::vector<std::string> specs;
  for (const auto& s : shapes::list_shapes()) specs.push_back(s.name);
  for (int n = 2; n <= 6; ++n) specs.push_back("fermat:n=" + std::to_string(n));
  for (const auto& spec : specs) {
    const SimplicialComplex c = build(spec);
    double longest = 0;
    for (Index s = 0; s < c.num_simplices(); ++s) {
      auto sv = c.simplex(s);
      for (int i = 0; i <= c.simplex_dimension(); ++i)
        for (int j = i + 1; j <= c.simplex_dimension(); ++j)
          longest = std::max(longest, (c.position(sv[i]) - c.position(sv[j])).norm());
    }
    // Fermat patches stretch near the branch points (z ~ ξ^{2/n}): edges there grow like
    // h^{2/n}, so n >= 4 gets a looser bound (a wrong gluing gives ratios above 25).
    const double bound = spec.rfind("fermat", 0) == 0 ? 7.0 : 3.0;
    EXPECT_LT(longest, bound * mean_edge(c)) << spec;
  }
}

TEST(Shapes, ParamsHaveDocsAndEveryShapeTakesRes) {
  std::set<std::string> names;
  for (const auto& s : shapes::list_shapes()) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
    EXPECT_FALSE(s.description.empty()) << s.name;
    bool has_res = false;
    for (const auto& p : s.params) {
      has_res = has_res || p.name == "res";
      EXPECT_FALSE(p.doc.empty()) << s.name << "." << p.name;
      EXPECT_FALSE(p.default_value.empty()) << s.name << "." << p.name;
    }
    EXPECT_TRUE(has_res) << s.name;
  }
}

// ---- geometry: the vertices lie on the analytic object ---------------------------------

TEST(ShapesGeometry, TorusImplicitEquation) {
  for (auto [spec, R, r] :
       {std::tuple{"torus", 1.0, 0.4}, std::tuple{"torus:R=2,r=0.5,res=64x32", 2.0, 0.5}}) {
    const MeshData d = shapes::make_shape(spec);
    for (Index v = 0; v < d.num_vertices(); ++v) {
      const double* p = &d.positions[3 * size_t(v)];
      const double q = std::hypot(p[0], p[1]) - R;
      EXPECT_NEAR(q * q + p[2] * p[2], r * r, kGeomTol) << spec << " vertex " << v;
    }
  }
}

TEST(ShapesGeometry, SpheresHaveTheirRadius) {
  for (auto [spec, r] : {std::pair{"sphere", 1.0}, std::pair{"sphere:r=2.5", 2.5},
                         std::pair{"icosphere:r=3", 3.0}}) {
    const SimplicialComplex c = build(spec);
    for (Index v = 0; v < c.num_vertices(); ++v)
      EXPECT_NEAR(c.position(v).norm(), r, kGeomTol) << spec;
  }
  // Icosphere counts: 10 k^2 + 2 vertices, 20 k^2 triangles.
  const SimplicialComplex ico = build("icosphere:res=7");
  EXPECT_EQ(ico.num_vertices(), 10 * 49 + 2);
  EXPECT_EQ(ico.num_simplices(), 20 * 49);
  EXPECT_EQ(build("icosphere:subdiv=3").num_simplices(), 20 * 64);
}

// Signed volume enclosed by a closed surface in R^3 (divergence theorem).
double signed_volume(const SimplicialComplex& c) {
  double v = 0;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto sv = c.simplex(s);
    Mat3 m;
    for (int i = 0; i < 3; ++i) m.col(i) = c.position(sv[i]);
    v += m.determinant() / 6;
  }
  return v;
}

TEST(ShapesGeometry, ClosedSurfacesFaceOutwards) {
  EXPECT_NEAR(signed_volume(build("sphere")), 4 * kPi / 3, 0.01);
  EXPECT_NEAR(signed_volume(build("icosphere:r=2")), 32 * kPi / 3, 0.05);
  EXPECT_NEAR(signed_volume(build("torus")), 2 * kPi * kPi * 1 * 0.4 * 0.4,
              0.03);  // chordal: -0.3%
  // Open surfaces of revolution: normals point away from the axis.
  for (const char* spec : {"cylinder", "cone"}) {
    const SimplicialComplex c = build(spec);
    for (Index s = 0; s < c.num_simplices(); ++s) {
      auto sv = c.simplex(s);
      const Vec3 a = c.position(sv[0]), b = c.position(sv[1]), d = c.position(sv[2]);
      const Vec3 n = (b - a).cross(d - a), m = (a + b + d) / 3;
      EXPECT_GT(n.x() * m.x() + n.y() * m.y(), 0) << spec << " triangle " << s;
    }
  }
}

TEST(ShapesGeometry, ThreeSpheresAreOrientedOutwards) {
  // det[v0, v1, v2, v3] > 0 for every tetrahedron, also for the pieces of a subdivision.
  for (const char* spec : {"s3", "s3:res=2", "600-cell", "600-cell:res=3", "16-cell:res=2,sphere=1",
                           "boundary-4-simplex:res=4"}) {
    const SimplicialComplex c = build(spec);
    for (Index s = 0; s < c.num_simplices(); ++s) {
      auto sv = c.simplex(s);
      Mat4 m;
      for (int i = 0; i < 4; ++i) m.col(i) = c.position(sv[i]);
      EXPECT_GT(m.determinant(), 0) << spec << " tetrahedron " << s;
    }
  }
}

TEST(ShapesGeometry, IcosphereTrianglesAreWellShaped) {
  const SimplicialComplex c = build("icosphere");
  double min_angle = kPi;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    auto sv = c.simplex(s);
    for (int i = 0; i < 3; ++i) {
      const Vec a = c.position(sv[(i + 1) % 3]) - c.position(sv[i]);
      const Vec b = c.position(sv[(i + 2) % 3]) - c.position(sv[i]);
      min_angle = std::min(min_angle, std::acos(a.dot(b) / (a.norm() * b.norm())));
    }
  }
  EXPECT_GT(min_angle, 40 * kPi / 180);
}

TEST(ShapesGeometry, CliffordTorusOnUnitSphereAndFlat) {
  const SimplicialComplex c = build("clifford-torus");
  for (Index v = 0; v < c.num_vertices(); ++v) {
    const auto p = c.position(v);
    EXPECT_NEAR(p.norm(), 1.0, kGeomTol);
    EXPECT_NEAR(p[0] * p[0] + p[1] * p[1], 0.5, kGeomTol);
  }
  // The torus group acts transitively on the vertices of the uniform grid, so each vertex
  // carries deficit 2πχ/V = 0: the discrete surface is flat at every vertex.
  std::vector<double> sums;
  std::vector<char> on_boundary;
  vertex_angle_sums(c, sums, on_boundary);
  for (double s : sums) EXPECT_NEAR(s, 2 * kPi, 1e-9);
}

TEST(ShapesGeometry, KleinBottleImplicitEquation) {
  // sqrt(x^2+y^2) = a + b cos v and z^2 + w^2 = b^2 sin^2 v.
  const MeshData d = shapes::make_shape("klein-bottle:a=3,b=1.5,res=40x20");
  for (Index v = 0; v < d.num_vertices(); ++v) {
    const double* p = &d.positions[4 * size_t(v)];
    const double q = std::hypot(p[0], p[1]) - 3;
    EXPECT_NEAR(q * q + p[2] * p[2] + p[3] * p[3], 2.25, kGeomTol);
  }
}

TEST(ShapesGeometry, ProjectivePlaneProjectsOntoSteinerRomanSurface) {
  // At alpha = 0, (X, Y, Z) = (yz, xy, xz) with x^2+y^2+z^2 = 1 satisfies Steiner's
  // X²Y² + Y²Z² + Z²X² = XYZ.
  const MeshData d = shapes::make_shape("projective-plane");
  for (Index v = 0; v < d.num_vertices(); ++v) {
    const Vec p4 = Eigen::Map<const Vec>(&d.positions[4 * size_t(v)], 4);
    const Vec q = shapes::projective_plane_projection(p4, 0.0);
    const double X = q[0], Y = q[1], Z = q[2];
    EXPECT_NEAR(X * X * Y * Y + Y * Y * Z * Z + Z * Z * X * X, X * Y * Z, kGeomTol);
  }
  // At alpha = π/2 the third coordinate is x² - y².
  const Vec3 p = Vec3(1, 2, 2) / 3;
  const Vec q =
      shapes::projective_plane_projection(Vec(shapes::projective_plane_point(p)), kPi / 2);
  EXPECT_NEAR(q[2], p.x() * p.x() - p.y() * p.y(), kGeomTol);
  EXPECT_NEAR(q[0], p.y() * p.z(), kGeomTol);
  EXPECT_NEAR(q[1], p.x() * p.y(), kGeomTol);
}

TEST(ShapesGeometry, ProjectivePlaneMapIsAnEmbeddingOnVertices) {
  // Distinct antipodal classes must land on distinct points of R^4 (a sanity check that
  // only antipodes were identified).
  const MeshData d = shapes::make_shape("projective-plane:res=12");
  std::set<std::array<long long, 4>> cells;
  for (Index v = 0; v < d.num_vertices(); ++v) {
    std::array<long long, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = std::llround(d.positions[4 * size_t(v) + i] * 1e8);
    EXPECT_TRUE(cells.insert(k).second) << "vertex " << v << " coincides with another";
  }
  EXPECT_EQ(d.num_vertices(), 5 * 144 + 1);  // (10 k² + 2)/2
}

TEST(ShapesGeometry, BoyMapIsAntipodallySymmetricOnTheEquator) {
  // The gluing of the hemisphere's boundary needs Boy(p) = Boy(-p) for p_z = 0.
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * kPi * i / 360 + 0.001;
    const Vec3 p(std::cos(a), std::sin(a), 0.0);
    const Vec3 b1 = shapes::boy_point(p), b2 = shapes::boy_point(-p);
    EXPECT_LT((b1 - b2).norm(), 1e-12) << "angle " << a;
    EXPECT_TRUE(b1.allFinite());
  }
}

TEST(ShapesGeometry, SpunTrefoilArcEndsOnTheSpinPlane) {
  // c(±2.2) = 4.0656 - (2.2⁴ - 4·2.2²) = 0, so the spun ends are points (poles), and c > 0
  // strictly inside: the spun surface is an embedded 2-sphere.
  auto c = [](double t) { return 4.0656 - (t * t * t * t - 4 * t * t); };
  EXPECT_NEAR(c(2.2), 0.0, 1e-12);
  EXPECT_NEAR(c(-2.2), 0.0, 1e-12);
  for (int i = 1; i < 1000; ++i) EXPECT_GT(c(-2.2 + 4.4 * i / 1000), 0.0);
  // Exactly two vertices (the poles) lie on the spin plane x3 = x4 = 0, and every other
  // vertex lies on a spun circle: rows of equal (x1, x2) = (a, b) have one radius c(t), with
  // a = t³ - 3t giving t back on the arc (checked through b and c).
  const MeshData d = shapes::make_shape("spun-trefoil:res=32x80");
  int on_plane = 0;
  std::map<std::pair<double, double>, std::vector<double>> rings;
  for (Index v = 0; v < d.num_vertices(); ++v) {
    const double* p = &d.positions[4 * size_t(v)];
    if (p[2] == 0.0 && p[3] == 0.0) ++on_plane;
    rings[{p[0], p[1]}].push_back(std::hypot(p[2], p[3]));
  }
  EXPECT_EQ(on_plane, 2);
  EXPECT_EQ(rings.size(), 81u);  // 79 circles and 2 poles
  for (const auto& [ab, radii] : rings) {
    EXPECT_TRUE(radii.size() == 32 || radii.size() == 1);
    for (double r : radii) EXPECT_NEAR(r, radii[0], kGeomTol);
    // Recover t: the real root of t³ - 3t - a nearest to satisfying b(t) = b.
    double best = INFINITY, tb = 0;
    for (int i = 0; i <= 44000; ++i) {
      const double t = -2.2 + 4.4 * i / 44000;
      const double err = std::abs(t * t * t - 3 * t - ab.first) +
                         std::abs((std::pow(t, 5) - 10 * t) / 5 - ab.second);
      if (err < best) best = err, tb = t;
    }
    EXPECT_LT(best, 1e-2);
    EXPECT_NEAR(radii[0], c(tb), 2e-2);
  }
}

TEST(ShapesGeometry, FermatVerticesSolveTheEquation) {
  for (int n = 2; n <= 6; ++n) {
    const MeshData d = shapes::make_shape("fermat:n=" + std::to_string(n));
    for (Index v = 0; v < d.num_vertices(); ++v) {
      const double* p = &d.positions[4 * size_t(v)];
      const std::complex<double> z1(p[0], p[1]), z2(p[2], p[3]);
      const std::complex<double> f = std::pow(z1, n) + std::pow(z2, n);
      EXPECT_NEAR(std::abs(f - 1.0), 0.0, 1e-9) << "n=" << n << " vertex " << v;
    }
  }
}

TEST(ShapesGeometry, ThreeSphereVerticesHaveUnitNorm) {
  for (const char* spec :
       {"s3", "s3:res=3", "600-cell", "16-cell", "boundary-4-simplex", "600-cell:res=2,sphere=1"}) {
    const SimplicialComplex c = build(spec);
    for (Index v = 0; v < c.num_vertices(); ++v)
      EXPECT_NEAR(c.position(v).norm(), 1.0, kGeomTol) << spec;
  }
}

TEST(ShapesGeometry, RegularPolytopesHaveEqualEdges) {
  struct P {
    const char* spec;
    int V, E, F, T;
    double edge;
  };
  const double phi = std::numbers::phi;
  for (const P& p :
       {P{"600-cell", 120, 720, 1200, 600, 1 / phi}, P{"16-cell", 8, 24, 32, 16, std::sqrt(2.0)},
        P{"boundary-4-simplex", 5, 10, 10, 5, std::sqrt(2.5)}}) {
    const SimplicialComplex c = build(p.spec);
    const TopologyInfo t = compute_topology(c);
    EXPECT_EQ(t.vertices, p.V) << p.spec;
    EXPECT_EQ(t.edges, p.E) << p.spec;
    EXPECT_EQ(t.faces, p.F) << p.spec;
    EXPECT_EQ(t.tetrahedra, p.T) << p.spec;
    for (Index s = 0; s < c.num_simplices(); ++s) {
      auto sv = c.simplex(s);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          EXPECT_NEAR((c.position(sv[i]) - c.position(sv[j])).norm(), p.edge, 1e-12) << p.spec;
    }
  }
  // Edgewise subdivision: k³ tetrahedra per cell.
  EXPECT_EQ(build("600-cell:res=3").num_simplices(), 600 * 27);
}

TEST(ShapesGeometry, ThreeToriLieOnTheirTori) {
  const MeshData f = shapes::make_shape("flat-3-torus:res=5x6x7");
  for (Index v = 0; v < f.num_vertices(); ++v)
    for (int i = 0; i < 3; ++i) {
      const double* p = &f.positions[6 * size_t(v) + 2 * i];
      EXPECT_NEAR(p[0] * p[0] + p[1] * p[1], 1.0 / 3, kGeomTol);
    }
  // Spun torus: undo the spin (ρ = |(x3, x4)|) and check the R^3 torus equation.
  const MeshData s = shapes::make_shape("spun-3-torus");
  const double R = 1, r = 0.4, dd = 2;
  for (Index v = 0; v < s.num_vertices(); ++v) {
    const double* p = &s.positions[4 * size_t(v)];
    const double rho = std::hypot(p[2], p[3]);
    const double q = std::hypot(p[0], rho - dd) - R;
    EXPECT_NEAR(q * q + p[1] * p[1], r * r, kGeomTol);
  }
}

TEST(ShapesGeometry, CurvesOnTheirSurfaces) {
  const SimplicialComplex s3c = build("s3-curve");
  for (Index v = 0; v < s3c.num_vertices(); ++v) EXPECT_NEAR(s3c.position(v).norm(), 1.0, kGeomTol);
  // Hopf fibre over the base point b: the Hopf map (2 z1 conj(z2), |z1|²-|z2|²) gives b.
  const double th = 1.1, ph = 0.7;
  const SimplicialComplex h = build("hopf-fiber:theta=1.1,phi=0.7,res=64");
  const Vec3 b(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  for (Index v = 0; v < h.num_vertices(); ++v) {
    const auto p = h.position(v);
    const std::complex<double> z1(p[0], p[1]), z2(p[2], p[3]);
    const std::complex<double> w = 2.0 * z1 * std::conj(z2);
    EXPECT_NEAR(w.real(), b.x(), kGeomTol);
    EXPECT_NEAR(w.imag(), b.y(), kGeomTol);
    EXPECT_NEAR(std::norm(z1) - std::norm(z2), b.z(), kGeomTol);
  }
  // Helix: open, its end points turns·pitch apart in z.
  const MeshData hx = shapes::make_shape("helix:turns=3,pitch=2,res=300");
  EXPECT_EQ(hx.num_vertices(), 301);
  EXPECT_NEAR(hx.positions.back() - hx.positions[2], 6.0, kGeomTol);
  // Planar curves live in R^2.
  EXPECT_EQ(shapes::make_shape("figure8-curve").N, 2);
  EXPECT_EQ(shapes::make_shape("trochoid").N, 2);
}

TEST(ShapesGeometry, SingleResNumberScalesTheOtherAxes) {
  // torus default 120x48: res=60 gives 60x24 cells, 2 triangles each.
  EXPECT_EQ(shapes::make_shape("torus:res=60").num_simplices(), 2 * 60 * 24);
  EXPECT_EQ(shapes::make_shape("torus:res=10x5").num_simplices(), 100);
}

// ---- bad specs ---------------------------------------------------------------------------

void expect_rejected(const std::string& spec, const std::vector<std::string>& fragments) {
  try {
    shapes::make_shape(spec);
    ADD_FAILURE() << spec << " was accepted";
  } catch (const ArgumentError& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << spec << ": '" << msg << "' lacks '" << f << "'";
  }
}

TEST(ShapesSpec, BadSpecsAreRejectedClearly) {
  expect_rejected("nosuch", {"unknown shape 'nosuch'", "torus"});
  expect_rejected("torus:R=abc", {"torus", "R=abc", "not a finite number"});
  expect_rejected("torus:R=nan", {"torus", "R=nan"});
  expect_rejected("torus:R=inf", {"torus", "R=inf"});
  expect_rejected("torus:Q=1", {"torus", "unknown parameter 'Q'", "R, r, res"});
  expect_rejected("torus:R=1,R=2", {"torus", "'R' given twice"});
  expect_rejected("torus:R", {"torus", "key=value"});
  expect_rejected("torus:R=", {"torus", "no value"});
  expect_rejected("torus:R=2,", {"torus", "empty parameter"});
  expect_rejected("torus:r=-1", {"torus", "r=-1", "> 0"});
  expect_rejected("torus:R=0.3", {"torus", "R=0.3", "> r"});
  expect_rejected("torus:res=2x10", {"torus", "res=2x10", "at least 3"});
  expect_rejected("torus:res=12x", {"torus", "res=12x", "not a positive integer"});
  expect_rejected("torus:res=1x2x3", {"torus", "needs 2 numbers"});
  expect_rejected("torus:res=-5", {"torus", "res=-5"});
  expect_rejected("torus:res=100000x100000", {"torus", "limit"});
  expect_rejected("torus:res=1000000000x1000000000", {"torus", "res="});
  expect_rejected("s3:res=1000", {"s3", "limit"});
  expect_rejected("600-cell:res=100", {"600-cell", "limit"});
  expect_rejected("fermat:n=7", {"fermat", "n=7", "out of range"});
  expect_rejected("fermat:n=2.5", {"fermat", "not an integer"});
  expect_rejected("fermat:res=10x11", {"fermat", "even"});
  expect_rejected("torus-knot:p=2,q=4", {"torus-knot", "coprime"});
  expect_rejected("icosphere:subdiv=3,res=5", {"icosphere", "subdiv"});
  expect_rejected("icosphere:subdiv=20", {"icosphere", "subdiv=20"});
  expect_rejected("klein-figure8:r=1", {"klein-figure8", "1.25"});
  expect_rejected("mobius:w=2", {"mobius", "w=2"});
  expect_rejected("spun-3-torus:d=1", {"spun-3-torus", "R + r"});
  expect_rejected("hopf-fiber:theta=0,fibers=2", {"hopf-fiber", "fibers"});
  expect_rejected("600-cell:sphere=2", {"600-cell", "sphere=2"});
}

TEST(ShapesSpec, IsShapeSpec) {
  EXPECT_TRUE(shapes::is_shape_spec("torus"));
  EXPECT_TRUE(shapes::is_shape_spec("torus:R=2,r=0.5,res=64x32"));
  EXPECT_TRUE(shapes::is_shape_spec("600-cell"));
  EXPECT_FALSE(shapes::is_shape_spec("torus.off"));
  EXPECT_FALSE(shapes::is_shape_spec(""));
  EXPECT_FALSE(shapes::is_shape_spec("/tmp/torus"));
  // Whitespace around items is tolerated; '+' signs too.
  EXPECT_EQ(shapes::make_shape("torus: R = 2 , r=+0.5, res=10x5").num_simplices(), 100);
}

TEST(ShapesCli, ShapesJsonListsEveryShape) {
  const std::string cmd = std::string(SPACEWALK_BIN) + " shapes --json";
  FILE* f = popen(cmd.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  EXPECT_EQ(pclose(f), 0);
  for (const auto& s : shapes::list_shapes()) {
    EXPECT_NE(out.find("\"name\": \"" + s.name + "\""), std::string::npos) << s.name;
  }
  EXPECT_NE(out.find("\"simplex_dimension\""), std::string::npos);
  EXPECT_NE(out.find("\"default\": \"120x48\""), std::string::npos);
}

}  // namespace
