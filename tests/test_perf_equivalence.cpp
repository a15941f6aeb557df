// Speed work must change no result (issue 6): the fast intrinsic engine (walk::walk, the path
// the benchmarks time) against the plain ambient reference (walk::walk_reference: Eq. (1)
// applied to the R^N direction, barycentrics by least squares) on RANDOM traces like the
// benchmark's (uniform face, uniform point, uniform direction, ~200 mean edge lengths), on
// curved surfaces in R^3, the flat Clifford torus in R^4 and a torus turned into R^6 by a
// random rotation. Agreement: same stop reason, crossings and end face; end point and end
// direction within 1e-12 (relative to the mesh size, which is O(1) here).
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include <numbers>
#include <random>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr double kAgree = 1e-12;

// The torus (N=3) embedded in R^n by a random orthogonal map: every coordinate generic.
MeshData rotated(MeshData d, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Mat a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = g(rng);
  const Mat q = Eigen::HouseholderQR<Mat>(a).householderQ();
  std::vector<double> p(size_t(d.num_vertices()) * n);
  for (Index v = 0; v < d.num_vertices(); ++v) {
    Vec x = Vec::Zero(n);
    for (int i = 0; i < d.N; ++i) x[i] = d.positions[size_t(v) * d.N + i];
    Eigen::Map<Vec>(&p[size_t(v) * n], n) = q * x;
  }
  d.positions = std::move(p);
  d.N = n;
  return d;
}

double mean_edge(const SimplicialComplex& c) {
  double s = 0;
  for (Index f = 0; f < c.num_simplices(); ++f)
    for (int i = 0; i < 3; ++i) s += (c.position(c.simplex(f)[i]) - c.position(c.simplex(f)[(i + 1) % 3])).norm();
  return s / (3.0 * c.num_simplices());
}

void check_random_traces(const MeshData& data, int traces, unsigned seed) {
  const SimplicialComplex c = SimplicialComplex::build(data);
  const WalkMesh wm(c);
  const double length = 200 * mean_edge(c);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Index> face(0, wm.num_faces() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  long long total = 0;
  double worst_point = 0, worst_dir = 0;
  for (int t = 0; t < traces; ++t) {
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    WalkState s;
    s.at = SurfacePoint{face(rng), Vec3(1 - a - b, a, b)};
    s.direction = WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng));
    s.reference = s.direction;
    WalkState fast = s;
    WalkStats fs, rs;
    sw::walk::walk(wm, fast, length, {}, nullptr, fs);
    const WalkState ref = walk_reference(wm, s, length, {}, rs);
    SCOPED_TRACE(testing::Message() << data.name << " trace " << t);
    ASSERT_EQ(fs.stopped, rs.stopped);
    ASSERT_EQ(fs.crossings, rs.crossings);
    ASSERT_EQ(fs.vertex_hits, rs.vertex_hits);
    ASSERT_EQ(fast.at.face, ref.at.face);
    const double dp = (wm.point(fast.at) - wm.point(ref.at)).norm();
    const double dd = (wm.lift(fast.at.face, fast.direction) - wm.lift(ref.at.face, ref.direction)).norm();
    EXPECT_LT(dp, kAgree);
    EXPECT_LT(dd, kAgree);
    EXPECT_NEAR(fs.walked, rs.walked, kAgree * length);
    worst_point = std::max(worst_point, dp);
    worst_dir = std::max(worst_dir, dd);
    total += fs.crossings;

    // The one-call API takes the same fast path: same end.
    TraceOptions opt;
    opt.length = length;
    opt.compute_frame = false;
    opt.record_path = false;
    const TraceResult r = trace_geodesic(wm, s.at, s.direction, opt);
    EXPECT_EQ(r.crossings, fs.crossings);
    EXPECT_LT((r.end_point - wm.point(fast.at)).norm(), kAgree);
  }
  // the traces really are long (about 2.5 crossings per mean edge length on these grids)
  EXPECT_GT(total, 100LL * traces);
  testing::Test::RecordProperty("worst_point_" + data.name, testing::PrintToString(worst_point));
  testing::Test::RecordProperty("worst_direction_" + data.name, testing::PrintToString(worst_dir));
}

}  // namespace

TEST(PerfEquivalence, TorusR3) { check_random_traces(shapes::make_shape("torus:R=1,r=0.4,res=100x50"), 60, 1); }

TEST(PerfEquivalence, SphereR3) { check_random_traces(shapes::make_shape("icosphere:subdiv=3"), 40, 2); }

TEST(PerfEquivalence, CliffordTorusR4) {
  check_random_traces(shapes::make_shape("clifford-torus:res=60x60"), 40, 3);
}

TEST(PerfEquivalence, TorusRotatedIntoR6) {
  check_random_traces(rotated(shapes::make_shape("torus:R=1,r=0.4,res=80x40"), 6, 4), 40, 4);
}
