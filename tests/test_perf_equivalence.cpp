// Speed work must change no result: the fast intrinsic engine (walk::walk, the path
// the benchmarks time) against the plain ambient reference (walkref::walk_reference: Eq. (1)
// applied to the R^N direction, barycentrics by least squares) on RANDOM traces like the
// benchmark's (uniform face, uniform point, uniform direction, ~200 mean edge lengths), on
// curved surfaces in R^3, the flat Clifford torus in R^4 and a torus turned into R^6 by a
// random rotation. Agreement: same stop reason, crossings and end face; end point and end
// direction within 1e-12 (relative to the mesh size, which is O(1) here).
//
// The fast path (no observer: one record per face, scaled barycentric derivative, Newton
// renormalisation; walk/surface.cpp fast_run) hands every uncommon segment back to the general
// code, so the cases below also drive those hand-overs: boundaries with billiard reflection,
// non-orientable surfaces (edge maps that are reflections), traces aimed exactly at vertices
// and lattice directions through many vertices of a flat grid. The transported reference
// vector (not computed by walk_reference) is checked against the observer path, which runs the
// general code only.
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/bulk.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include "reference_walker.hpp"
#include "walk_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace sw;
using namespace sw::walk;

namespace {

constexpr double kAgree = 1e-12;

using walktest::rotated;

double mean_edge(const SimplicialComplex& c) {
  double s = 0;
  for (Index f = 0; f < c.num_simplices(); ++f)
    for (int i = 0; i < 3; ++i)
      s += (c.position(c.simplex(f)[i]) - c.position(c.simplex(f)[(i + 1) % 3])).norm();
  return s / (3.0 * c.num_simplices());
}

/// How the starts of check_random_traces are drawn.
enum class Starts {
  kRandom,    ///< uniform face, point, direction (the benchmark's)
  kVertices,  ///< every other trace aimed exactly at a vertex of its start face
  kLattice,   ///< from a vertex along lattice directions of a flat grid (many vertex hits)
};

/// An observer that records nothing: it makes walk() take the general code only.
struct NullObserver : WalkObserver {};

void check_random_traces(const MeshData& data, int traces, unsigned seed,
                         const WalkOptions& opt = {}, Starts starts = Starts::kRandom,
                         double edges = 200) {
  const SimplicialComplex c = SimplicialComplex::build(data);
  const WalkMesh wm(c);
  const double length = edges * mean_edge(c);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Index> face(0, wm.num_faces() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::mt19937_64 rng_ref(seed + 1000);  // own stream: the starts are those of the first version
  long long total = 0, hits = 0, reflections = 0;
  double worst_point = 0, worst_dir = 0, worst_path = 0;
  for (int t = 0; t < traces; ++t) {
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    WalkState s;
    s.at = SurfacePoint{face(rng), Vec3(1 - a - b, a, b)};
    s.direction = WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng));
    if (starts == Starts::kVertices && t % 2 == 1)
      s.direction =
          (wm.layout(s.at.face, t % 3) - wm.layout_point(s.at.face, s.at.bary)).normalized();
    if (starts == Starts::kLattice) {
      // Just off vertex 0 of a face, on the lattice line through it (so the path runs through
      // lattice vertices ahead; the reference has no start-at-vertex rule, hence not on it).
      const double dirs[4][2] = {{2, 1}, {1, 2}, {3, -1}, {-1, 3}};
      Vec amb = Vec::Zero(c.ambient_dimension());
      amb[0] = dirs[t % 4][0];
      amb[1] = dirs[t % 4][1];
      for (int tries = 0; tries < 1000; ++tries) {
        const Index f = face(rng);
        const Vec2 d = wm.project(f, amb).normalized();
        const Vec2 p = 0.1 * wm.layout(f, 1).norm() * d;  // layout(f, 0) = origin
        const Vec2 v1 = wm.layout(f, 1), v2 = wm.layout(f, 2);
        const double b2 = p.y() / v2.y(), b1 = (p.x() - b2 * v2.x()) / v1.x();
        if (std::min({b1, b2, 1 - b1 - b2}) > 1e-3) {
          s.at = SurfacePoint{f, Vec3(1 - b1 - b2, b1, b2)};
          s.direction = d;
          break;
        }
      }
    }
    s.reference = WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng_ref));
    WalkState fast = s, general = s;
    WalkStats fs, rs, gs;
    NullObserver none;
    sw::walk::walk(wm, fast, length, opt, nullptr, fs);
    sw::walk::walk(wm, general, length, opt, &none, gs);
    std::vector<Vec> ref_path;
    const WalkState ref = walkref::walk_reference(wm, s, length, opt, rs, &ref_path);
    SCOPED_TRACE(testing::Message() << data.name << " trace " << t);
    ASSERT_EQ(fs.stopped, rs.stopped);
    ASSERT_EQ(fs.crossings, rs.crossings);
    ASSERT_EQ(fs.vertex_hits, rs.vertex_hits);
    ASSERT_EQ(fs.reflections, rs.reflections);
    ASSERT_EQ(fast.at.face, ref.at.face);
    const double dp = (wm.point(fast.at) - wm.point(ref.at)).norm();
    const double dd =
        (wm.lift(fast.at.face, fast.direction) - wm.lift(ref.at.face, ref.direction)).norm();
    EXPECT_LT(dp, kAgree);
    EXPECT_LT(dd, kAgree);
    EXPECT_NEAR(fs.walked, rs.walked, kAgree * length);
    worst_point = std::max(worst_point, dp);
    worst_dir = std::max(worst_dir, dd);
    total += fs.crossings;
    hits += fs.vertex_hits;
    reflections += fs.reflections;

    // Fast path against the general code (observer present): same walk, same transported
    // reference vector (parallel transport, mirrored by reflecting edge maps), unit length.
    ASSERT_EQ(fs.crossings, gs.crossings);
    ASSERT_EQ(fast.at.face, general.at.face);
    EXPECT_LT((fast.reference - general.reference).norm(), kAgree);
    EXPECT_LT(std::abs(fast.reference.norm() - 1), kAgree);
    EXPECT_LT(std::abs(fast.direction.norm() - 1), kAgree);

    // The one-call API takes the same fast path: same end.
    TraceOptions topt;
    topt.length = length;
    topt.compute_frame = false;
    topt.record_path = false;
    topt.walk = opt;
    const TraceResult r = trace_geodesic(wm, s.at, s.direction, topt);
    EXPECT_EQ(r.crossings, fs.crossings);
    EXPECT_LT((r.end_point - wm.point(fast.at)).norm(), kAgree);

    // A recorded path alone keeps the fast loop (Recorder::wants_crossings() is false); with
    // a frame the general code records it. Same faces, same points, as many as the
    // reference's (each crossing, vertex and reflection).
    topt.record_path = true;
    const TraceResult rp = trace_geodesic(wm, s.at, s.direction, topt);
    topt.compute_frame = true;
    const TraceResult gp = trace_geodesic(wm, s.at, s.direction, topt);
    EXPECT_EQ(rp.crossings, fs.crossings);
    ASSERT_EQ(rp.path.size(), gp.path.size());
    ASSERT_EQ(rp.path.simplices, gp.path.simplices);
    ASSERT_EQ(rp.path.size(), ref_path.size());
    // Along the way (not only at the end) the two engines' last-bit differences are carried
    // by geodesic deviation, which on the curved test surfaces peaks mid-path: the bound is
    // kAgree per unit of distance walked (measured ≤ 3.6e-12 over lengths of ~10).
    const double along = kAgree * std::max(1.0, length);
    double worst_general = 0;
    for (size_t k = 0; k < rp.path.size(); ++k)
      worst_general = std::max(worst_general, (rp.path[k] - gp.path[k]).norm());
    EXPECT_LT(worst_general, along);
    worst_path = std::max(worst_path, worst_general / along);
  }
  // the traces really are long (about 2.5 crossings per mean edge length on these grids)
  EXPECT_GT(total, (starts == Starts::kRandom ? 100LL : 20LL) * traces);
  if (starts != Starts::kRandom) {
    EXPECT_GE(hits, traces / 4);
  }
  if (starts == Starts::kLattice) {
    EXPECT_GE(hits, 5LL * traces);  // many hits per trace
  }
  if (opt.boundary == BoundaryPolicy::kReflect) {
    EXPECT_GT(reflections, traces);
  }
  testing::Test::RecordProperty("worst_point_" + data.name, testing::PrintToString(worst_point));
  testing::Test::RecordProperty("worst_direction_" + data.name, testing::PrintToString(worst_dir));
  testing::Test::RecordProperty("worst_path_fraction_" + data.name,
                                testing::PrintToString(worst_path));
  testing::Test::RecordProperty("vertex_hits_" + data.name, testing::PrintToString(hits));
  testing::Test::RecordProperty("reflections_" + data.name, testing::PrintToString(reflections));
}

WalkOptions reflecting() {
  WalkOptions o;
  o.boundary = BoundaryPolicy::kReflect;
  return o;
}

}  // namespace

TEST(PerfEquivalence, TorusR3) {
  check_random_traces(shapes::make_shape("torus:R=1,r=0.4,res=100x50"), 60, 1);
}

TEST(PerfEquivalence, SphereR3) {
  check_random_traces(shapes::make_shape("icosphere:subdiv=3"), 40, 2);
}

TEST(PerfEquivalence, CliffordTorusR4) {
  check_random_traces(shapes::make_shape("clifford-torus:res=60x60"), 40, 3);
}

TEST(PerfEquivalence, TorusRotatedIntoR6) {
  check_random_traces(rotated(shapes::make_shape("torus:R=1,r=0.4,res=80x40"), 6, 4), 40, 4);
}

// Paths the fast path hands to the general code (trace engine speed).
TEST(PerfEquivalence, TorusVertexAimed) {
  check_random_traces(shapes::make_shape("torus:R=1,r=0.4,res=100x50"), 40, 5, {},
                      Starts::kVertices);
}

TEST(PerfEquivalence, PlaneBilliardLatticeVertexHits) {
  check_random_traces(shapes::make_shape("plane"), 40, 6, reflecting(), Starts::kLattice);
}

// Billiards amplify round-off at every reflection (the general code and the reference part by
// ~2e-12 after 200 edge lengths on the cone): 100 edge lengths keep the 1e-12 check meaningful.
TEST(PerfEquivalence, ConeBilliard) {
  check_random_traces(shapes::make_shape("cone"), 30, 7, reflecting(), Starts::kVertices, 100);
}

TEST(PerfEquivalence, MobiusBilliard) {
  check_random_traces(shapes::make_shape("mobius"), 40, 8, reflecting(), Starts::kVertices);
}

TEST(PerfEquivalence, KleinBottleR4) {
  check_random_traces(shapes::make_shape("klein-bottle"), 40, 9, {}, Starts::kVertices);
}

TEST(PerfEquivalence, ProjectivePlaneR4) {
  check_random_traces(shapes::make_shape("projective-plane"), 40, 10, {}, Starts::kVertices);
}

TEST(PerfEquivalence, BoyR3) {
  check_random_traces(shapes::make_shape("boy"), 30, 11, {}, Starts::kVertices);
}

// The bulk API (walk_many: sixteen walks in lockstep) is the same computation interleaved: every
// end state and counter equals walk()'s bit for bit, on a closed surface, on a billiard with
// vertex hits and on a non-orientable surface.
TEST(PerfEquivalence, WalkManyEqualsWalk) {
  for (const char* spec : {"torus:R=1,r=0.4,res=100x50", "mobius", "klein-bottle"}) {
    const SimplicialComplex c = SimplicialComplex::build(shapes::make_shape(spec));
    const WalkMesh wm(c);
    WalkOptions opt;
    opt.boundary = BoundaryPolicy::kReflect;
    const double length = 200 * mean_edge(c);
    std::mt19937_64 rng(12);
    std::uniform_int_distribution<Index> face(0, wm.num_faces() - 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<WalkState> many(53);  // not a multiple of the lane count
    for (size_t t = 0; t < many.size(); ++t) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      many[t].at = SurfacePoint{face(rng), Vec3(1 - a - b, a, b)};
      many[t].direction = WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng));
      if (t % 3 == 0)  // aimed at a vertex
        many[t].direction =
            (wm.layout(many[t].at.face, 0) - wm.layout_point(many[t].at.face, many[t].at.bary))
                .normalized();
      many[t].reference = many[t].direction;
    }
    std::vector<WalkState> one = many;
    std::vector<WalkStats> ms(many.size()), os(many.size());
    walk_many(wm, many, length, opt, ms);
    long long total = 0, hits = 0;
    for (size_t t = 0; t < one.size(); ++t) {
      sw::walk::walk(wm, one[t], length, opt, nullptr, os[t]);
      SCOPED_TRACE(testing::Message() << spec << " trace " << t);
      EXPECT_EQ(many[t].at.face, one[t].at.face);
      EXPECT_EQ(many[t].at.bary, one[t].at.bary);
      EXPECT_EQ(many[t].direction, one[t].direction);
      EXPECT_EQ(many[t].reference, one[t].reference);
      EXPECT_EQ(ms[t].crossings, os[t].crossings);
      EXPECT_EQ(ms[t].vertex_hits, os[t].vertex_hits);
      EXPECT_EQ(ms[t].reflections, os[t].reflections);
      EXPECT_EQ(ms[t].walked, os[t].walked);
      EXPECT_EQ(ms[t].stopped, os[t].stopped);
      total += os[t].crossings;
      hits += os[t].vertex_hits;
    }
    EXPECT_GT(total, 100LL * 53);
    EXPECT_GT(hits, 0);
  }
  std::vector<WalkState> two(2);
  std::vector<WalkStats> one_stats(1);
  const SimplicialComplex c = SimplicialComplex::build(shapes::make_shape("torus"));
  EXPECT_THROW(walk_many(WalkMesh(c), two, 1.0, {}, one_stats), ArgumentError);
}

namespace {

/// The path trace_geodesic() records for s (no view frame) equals path k of `p` bit for bit:
/// points, segment faces and end face, length, crossings and stop reason.
void expect_same_path(const WalkMesh& wm, const TraceStart& s, const WalkOptions& opt,
                      const WalkPaths& p, size_t k, StopReason stopped) {
  TraceOptions to;
  to.length = s.length;
  to.walk = opt;
  to.record_path = true;
  to.compute_frame = false;
  const TraceResult r = trace_geodesic(wm, s.at, s.direction, to);
  const PathArrays& a = p.arrays;
  ASSERT_EQ(a.path_size(k), r.path.size());
  const size_t n = size_t(a.dimension);
  for (size_t i = 0; i < r.path.size(); ++i)
    for (size_t j = 0; j < n; ++j) {
      const double x = a.path_points(k)[i * n + j], y = r.path.points.data()[i * n + j];
      // Bit for bit, signed zeros included (the CSV writes "-0").
      ASSERT_EQ(std::signbit(x), std::signbit(y)) << "point " << i << " coordinate " << j;
      ASSERT_EQ(x, y) << "point " << i << " coordinate " << j;
    }
  for (size_t i = 0; i < r.path.simplices.size(); ++i)
    ASSERT_EQ(a.path_faces(k)[i], r.path.simplices[i]) << "segment " << i;
  EXPECT_EQ(a.path_faces(k)[a.path_size(k) - 1], r.end.simplex);
  EXPECT_EQ(p.lengths[k], r.length);
  EXPECT_EQ(p.crossings[k], r.crossings);
  EXPECT_EQ(p.stopped[k], stopped);
}

}  // namespace

// trace_many (the lanes with the paths recorded and lifted in the lane) is trace_geodesic's
// path bit for bit: closed and bounded surfaces (stop and reflect), non-orientable ones, R^3,
// R^4 and R^6 (the lift for any N), a flat grid in the plane z = 0 of R^3 (every point has a
// zero coordinate, where the two-term lift hands over to the three-term sum) with lattice
// directions through its vertices, zero lengths and starts on a vertex.
TEST(PerfEquivalence, TraceManyEqualsTraceGeodesic) {
  struct Case {
    const char* spec;
    int rotate;
    bool reflect;
  };
  for (const Case& cs : {Case{"torus:R=1,r=0.4,res=100x50", 0, false}, Case{"mobius", 0, true},
                         Case{"mobius", 0, false}, Case{"klein-bottle", 0, false},
                         Case{"clifford-torus:res=40x40", 0, false},
                         Case{"torus:R=1,r=0.4,res=60x30", 6, false}, Case{"plane", 0, true}}) {
    MeshData d = shapes::make_shape(cs.spec);
    if (cs.rotate) d = rotated(std::move(d), cs.rotate, 5);
    const SimplicialComplex c = SimplicialComplex::build(std::move(d));
    const WalkMesh wm(c);
    WalkOptions opt;
    if (cs.reflect) opt.boundary = BoundaryPolicy::kReflect;
    const double length = 150 * mean_edge(c);
    std::mt19937_64 rng(21);
    std::uniform_int_distribution<Index> face(0, wm.num_faces() - 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<TraceStart> starts(71);  // not a multiple of the lane count
    for (size_t t = 0; t < starts.size(); ++t) {
      TraceStart& s = starts[t];
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      s.at = SurfacePoint{face(rng), Vec3(1 - a - b, a, b)};
      s.direction = WalkMesh::direction_at_angle(2 * std::numbers::pi * u(rng));
      s.length = t % 10 == 9 ? 0.0 : length * (0.5 + u(rng));
      if (t % 3 == 0)  // aimed at a vertex
        s.direction =
            (wm.layout(s.at.face, 0) - wm.layout_point(s.at.face, s.at.bary)).normalized();
      if (t % 7 == 0) s.at.bary = Vec3(0, 1, 0);  // on a vertex, leaving it
      if (std::string(cs.spec) == "plane" && t % 2 == 0)
        s.direction = Vec2(1, t % 4 == 0 ? 1 : 0);  // lattice directions (vertex after vertex)
    }
    WalkPaths paths;
    trace_many(wm, starts, opt, paths);
    ASSERT_EQ(paths.size(), starts.size());
    ASSERT_EQ(paths.arrays.dimension, wm.dimension());
    long long crossings = 0;
    for (size_t t = 0; t < starts.size(); ++t) {
      SCOPED_TRACE(testing::Message() << cs.spec << " R^" << wm.dimension() << " trace " << t);
      TraceOptions to;
      to.length = starts[t].length;
      to.walk = opt;
      to.compute_frame = false;
      expect_same_path(wm, starts[t], opt, paths, t,
                       trace_geodesic(wm, starts[t].at, starts[t].direction, to).stopped);
      crossings += paths.crossings[t];
    }
    EXPECT_GT(crossings, 20LL * 71);
    // Appending to arrays that hold paths: the same paths after them.
    WalkPaths twice = paths;
    trace_many(wm, std::span<const TraceStart>(starts).first(5), opt, twice);
    ASSERT_EQ(twice.size(), starts.size() + 5);
    for (size_t t = 0; t < 5; ++t)
      expect_same_path(wm, starts[t], opt, twice, starts.size() + t, paths.stopped[t]);
  }
}

TEST(PerfEquivalence, TraceManyRefusesBadStartsBeforeWalking) {
  const SimplicialComplex c = SimplicialComplex::build(shapes::make_shape("torus"));
  const WalkMesh wm(c);
  WalkPaths p;
  const TraceStart good{SurfacePoint{0, Vec3(1, 1, 1)}, Vec2(1, 0), 1.0};
  for (TraceStart bad : {TraceStart{SurfacePoint{-1, Vec3(1, 1, 1)}, Vec2(1, 0), 1.0},
                         TraceStart{SurfacePoint{0, Vec3(1, 1, 1)}, Vec2(0, 0), 1.0},
                         TraceStart{SurfacePoint{0, Vec3(1, 1, 1)}, Vec2(1, 0), -1.0},
                         TraceStart{SurfacePoint{0, Vec3(1, 1, 1)}, Vec2(1, 0), NAN},
                         TraceStart{SurfacePoint{0, Vec3(0, 0, 0)}, Vec2(1, 0), 1.0}}) {
    const TraceStart both[2] = {good, bad};
    EXPECT_THROW(trace_many(wm, both, {}, p), ArgumentError);
    EXPECT_EQ(p.size(), 0u);
    EXPECT_EQ(p.arrays.num_points(), 0u);
  }
  WalkPaths r4;
  r4.arrays.dimension = 4;
  EXPECT_THROW(trace_many(wm, std::span<const TraceStart>(&good, 1), {}, r4), ArgumentError);
}

// The families' bulk paths equal trace_family's members, fan and parallel (with members whose
// offset walk leaves the surface), on one thread and on two, whole and in batches.
TEST(PerfEquivalence, FamilyPathsEqualTraceFamily) {
  const SimplicialComplex c = SimplicialComplex::build(shapes::make_shape("mobius"));
  const WalkMesh wm(c);
  for (const auto kind : {FamilyOptions::Kind::kFan, FamilyOptions::Kind::kParallel})
    for (int threads : {1, 2}) {
      SCOPED_TRACE(testing::Message() << (kind == FamilyOptions::Kind::kFan ? "fan" : "parallel")
                                      << ", threads " << threads);
      FamilyOptions fo;
      fo.kind = kind;
      fo.count = 150;
      fo.spread_deg = 120;
      fo.spacing = 0.02;  // 150 members across a strip of width 2: some start off it
      fo.threads = threads;
      fo.trace.length = 3;
      fo.trace.compute_frame = false;
      const SurfacePoint start{7, Vec3(0.2, 0.3, 0.5)};
      const Vec2 dir(1, 0.2);
      const FamilyResult whole = trace_family(wm, start, dir, fo);
      WalkPaths paths;
      const FamilyResult bulk = trace_family_paths(wm, start, dir, fo, paths);
      EXPECT_EQ(bulk.crossings, whole.crossings);
      EXPECT_EQ(bulk.threads, threads);
      ASSERT_EQ(paths.size(), size_t(fo.count));
      int off = 0;
      for (int k = 0; k < fo.count; ++k) {
        const TraceResult& m = whole.paths[size_t(k)];
        ASSERT_EQ(paths.arrays.path_size(size_t(k)), m.path.size()) << "member " << k;
        EXPECT_EQ(0, std::memcmp(paths.arrays.path_points(size_t(k)), m.path.points.data(),
                                 m.path.size() * 3 * sizeof(double)))
            << "member " << k;
        EXPECT_TRUE(std::equal(m.path.simplices.begin(), m.path.simplices.end(),
                               paths.arrays.path_faces(size_t(k))))
            << "member " << k;
        EXPECT_EQ(paths.arrays.path_faces(size_t(k))[m.path.size() - 1], m.end.simplex);
        EXPECT_EQ(paths.stopped[size_t(k)], m.stopped);
        EXPECT_EQ(paths.lengths[size_t(k)], m.length);
        off += m.stopped == StopReason::kBoundary && m.crossings == 0;
      }
      if (kind == FamilyOptions::Kind::kParallel) {
        EXPECT_GT(off, 0);
      }
      // In batches of 32: the members in order, each batch's arrays the same as the whole's.
      int next = 0;
      const FamilyResult each = trace_family_paths_each(
          wm, start, dir, fo,
          [&](int first, const WalkPaths& batch) {
            ASSERT_EQ(first, next);
            for (size_t k = 0; k < batch.size(); ++k) {
              const size_t w = size_t(first) + k;
              ASSERT_EQ(batch.arrays.path_size(k), paths.arrays.path_size(w));
              EXPECT_EQ(0, std::memcmp(batch.arrays.path_points(k), paths.arrays.path_points(w),
                                       batch.arrays.path_size(k) * 3 * sizeof(double)));
              EXPECT_EQ(batch.stopped[k], paths.stopped[w]);
            }
            next += int(batch.size());
          },
          32);
      EXPECT_EQ(next, fo.count);
      EXPECT_EQ(each.crossings, whole.crossings);
    }
}
