// First views and colour-bar labels: the oblique turn of a whole object (render/oblique.hpp),
// camera distances that frame it (render/fit.hpp), the words of K (mesh/simplex_names.hpp)
// and the colour bar's labels (render/bar_labels.hpp). Geometry is the oracle: a square seen
// face-on covers its bounding face, edge-on nothing; a fitted camera sees every vertex.
#include <spacewalk/mesh/simplex_names.hpp>
#include <spacewalk/render/bar_labels.hpp>
#include <spacewalk/render/fit.hpp>
#include <spacewalk/render/oblique.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sw;

namespace {

// The unit square [-0.5, 0.5]^2 × {0} in R^3 as two triangles.
SimplicialComplex square() {
  MeshData d;
  d.N = 3, d.K = 2;
  d.positions = {-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0};
  d.simplices = {0, 1, 2, 0, 2, 3};
  return SimplicialComplex::build(std::move(d));
}

ViewFrame centred(const SimplicialComplex& m) {
  ViewFrame f = ViewFrame::identity(m.ambient_dimension());
  Vec c = Vec::Zero(m.ambient_dimension());
  for (Index v = 0; v < m.num_vertices(); ++v) c += m.position(v);
  f.origin = c / double(m.num_vertices());
  return f;
}

double radius_of(const SimplicialComplex& m, const ViewFrame& f) {
  double r = 0;
  for (Index v = 0; v < m.num_vertices(); ++v) r = std::max(r, (m.position(v) - f.origin).norm());
  return r;
}

// The largest |NDC x|, |NDC y| of any vertex (2 when one is behind the camera).
double ndc_extent(const SimplicialComplex& m, const ViewFrame& f, const render::ViewOptions& v,
                  double radius, double aspect) {
  const render::Camera cam = render::make_camera(v, radius, aspect);
  double e = 0;
  for (Index i = 0; i < m.num_vertices(); ++i) {
    Vec3 ndc;
    if (!render::project_to_ndc(f, cam, m.position(i), ndc)) return 2;
    e = std::max({e, std::abs(ndc.x()), std::abs(ndc.y())});
  }
  return e;
}

}  // namespace

TEST(FirstView, ASquareCoversItsFaceFaceOnAndNothingEdgeOn) {
  const SimplicialComplex m = square();
  const ViewFrame f = centred(m);
  const render::ViewOptions v;
  EXPECT_NEAR(render::coverage(m, f, v, 0.71, Mat3::Identity()), 1.0, 0.03);
  const Mat3 edge_on = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  EXPECT_LT(render::coverage(m, f, v, 0.71, edge_on), 0.02);
  // Tilted by 60° the square's shadow is cos 60° = 1/2 of it.
  const Mat3 tilt = Eigen::AngleAxisd(M_PI / 3, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(render::coverage(m, f, v, 0.71, tilt), 0.5, 0.03);
}

TEST(FirstView, ObliqueTurnShowsAnObjectLyingInTheGazePlane) {
  // The square in the xz-plane: the plain turn sees it nearly edge-on.
  MeshData d;
  d.N = 3, d.K = 2;
  d.positions = {-0.5, 0, -0.5, 0.5, 0, -0.5, 0.5, 0, 0.5, -0.5, 0, 0.5};
  d.simplices = {0, 1, 2, 0, 2, 3};
  const SimplicialComplex m = SimplicialComplex::build(std::move(d));
  const ViewFrame f = centred(m);
  const render::ViewOptions v;
  EXPECT_LT(render::coverage(m, f, v, 0.71, Mat3::Identity()), 0.02);
  const Mat3 t = render::oblique_turn(m, f, v, 0.71);
  EXPECT_NEAR((t * t.transpose() - Mat3::Identity()).norm(), 0, 1e-12) << "a rotation";
  EXPECT_GE(render::coverage(m, f, v, 0.71, t), render::kMinCoverage);
}

TEST(FirstView, ObliqueTurnOfRealShapesCoversAQuarterOfTheBoundingFace) {
  for (const char* spec : {"spun-trefoil", "klein-bottle", "torus-knot", "torus", "s3"}) {
    const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape(spec));
    const ViewFrame f = centred(m);
    const render::ViewOptions v;
    const double r = radius_of(m, f);
    const Mat3 t = render::oblique_turn(m, f, v, r);
    EXPECT_GE(render::coverage(m, f, v, r, t), render::kMinCoverage) << spec;
  }
}

TEST(FirstView, FittedDistanceSeesEveryVertexAndNoMore) {
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("torus:R=1,r=0.4"));
  const ViewFrame f = centred(m);
  const double r = radius_of(m, f);
  render::ViewOptions v;
  v.turn = render::default_turn();
  for (double aspect : {0.6, 1.0, 1.6}) {
    v.distance = render::fit_distance(m, f, v, r, aspect, 0.05);
    const double e = ndc_extent(m, f, v, r, aspect);
    EXPECT_LE(e, 0.95 + 1e-9) << aspect;
    EXPECT_GE(e, 0.94) << "tight: the nearest-to-the-edge vertex is at the margin";
  }
}

TEST(FirstView, DistanceForAnyTurnFramesEveryTurn) {
  const SimplicialComplex m = SimplicialComplex::build(shapes::make_shape("spun-trefoil"));
  const ViewFrame f = centred(m);
  const double r = radius_of(m, f);
  render::ViewOptions v;
  v.distance = render::fit_distance_any_turn(m, f, v, r, 1.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    v.turn = q.normalized().toRotationMatrix();
    EXPECT_LE(ndc_extent(m, f, v, r, 1.0), 1.0) << "turn " << i;
  }
}

TEST(FirstView, WordsOfK) {
  EXPECT_STREQ(simplex_noun(1), "segment");
  EXPECT_STREQ(simplex_noun(2), "triangle");
  EXPECT_STREQ(simplex_noun(3), "tetrahedron");
  EXPECT_STREQ(simplex_plural(3), "tetrahedra");
  EXPECT_STREQ(simplex_plural(7), "simplices");
  EXPECT_STREQ(complex_noun(1), "curve");
  EXPECT_STREQ(complex_noun(3), "3-manifold");
}

TEST(ColorBarLabels, SymmetricRangeReadsWithoutRoundOff) {
  // The crosscap's depth range: its middle is 5.55e-17 in floating point.
  const render::BarLabels b = render::bar_labels(-0.5 + 5.55e-17, 0.5 + 1.1e-16, 1.0);
  EXPECT_FALSE(b.constant);
  EXPECT_EQ(b.high, "+0.50");
  EXPECT_EQ(b.middle, "0.00");
  EXPECT_EQ(b.low, "-0.50");
}

TEST(ColorBarLabels, RangeEndingAtZero) {
  // A walker's frame: the far end at w = 2.22e-16 of an object of radius 1.
  const render::BarLabels b = render::bar_labels(-1.37, 2.22e-16, 1.0);
  EXPECT_EQ(b.high, "0.00");
  EXPECT_EQ(b.low, "-1.37");
  EXPECT_EQ(b.middle.substr(0, 4), "-0.6");  // -0.685 at two decimals
}

TEST(ColorBarLabels, ZeroAndConstantRangesAreOneValue) {
  render::BarLabels z = render::bar_labels(0, 0, 1.0);
  EXPECT_TRUE(z.constant);
  EXPECT_EQ(z.middle, "0.00");
  // A flat w padded by round-off (the renderer's 1e-9 radius).
  z = render::bar_labels(-1e-9, 1e-9, 2.0);
  EXPECT_TRUE(z.constant);
  EXPECT_EQ(z.middle, "0.00");
  const render::BarLabels c = render::bar_labels(0.25 - 1e-12, 0.25 + 1e-12, 1.0);
  EXPECT_TRUE(c.constant);
  EXPECT_EQ(c.middle, "+0.25");
  EXPECT_EQ(c.high, c.low);
  // No scale: the value's own size.
  EXPECT_EQ(render::bar_labels(3.0, 3.0, 0).middle, "+3.00");
  EXPECT_EQ(render::bar_labels(0, 0, 0).middle, "0.00");
}

TEST(ColorBarLabels, TinyRangesOfATinyObjectAndOfALargeOne) {
  // An object of radius 1e-5 has its own scale: fixed labels would need too many decimals.
  const render::BarLabels t = render::bar_labels(-2e-5, 2e-5, 3e-5);
  EXPECT_FALSE(t.constant);
  EXPECT_EQ(t.high, "+2.0e-05");
  EXPECT_EQ(t.middle, "0");
  EXPECT_EQ(t.low, "-2.0e-05");
  // The same range on an object of radius 1 is round-off: constant.
  EXPECT_TRUE(render::bar_labels(-2e-8, 2e-8, 1.0).constant);
  // A narrow range far from zero keeps the digits that tell its ends apart.
  const render::BarLabels n = render::bar_labels(1.0, 1.001, 1.0);
  EXPECT_EQ(n.high, "+1.00100");
  EXPECT_EQ(n.middle, "+1.00050");
  EXPECT_EQ(n.low, "+1.00000");
  const render::BarLabels big = render::bar_labels(0, 4e6, 4e6);
  EXPECT_EQ(big.high, "+4.0e+06");
  EXPECT_EQ(big.middle, "+2.0e+06");
  EXPECT_EQ(big.low, "0");
}

TEST(ColorBarLabels, NotFiniteIsAQuestionMark) {
  EXPECT_EQ(render::bar_labels(NAN, 1, 1).high, "?");
  EXPECT_EQ(render::bar_labels(0, INFINITY, 1).low, "?");
  EXPECT_EQ(render::bar_number(-0.0001, 2), "0.00");
  EXPECT_EQ(render::bar_number(-0.004, 2), "0.00") << "no -0.00";
}
