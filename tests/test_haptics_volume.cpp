// The haptic force model on 3-manifolds (§5: "the probe moves in 3 dimensions inside the
// projection volume"). Oracles: a closed 3-manifold (S³) has no boundary, so nothing is ever
// felt; a flat tetrahedralised cube is Euclidean space inside, so the probe's point is P plus
// its offset, a probe beyond a face by d feels k·d along that face's outward normal, and the
// dynamic walk is a straight line at gain · offset up to the analytic ray–box exit.
#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/haptics/volume_force.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/open.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using sw::Mat;
using sw::Vec;
using sw::Vec3;
using sw::haptics::Constraint;
using sw::haptics::ForceOptions;
using sw::haptics::Mode;
using sw::haptics::VolumeForceModel;
using sw::walk::SimplexPoint;
using sw::walk::VolumeWalker;

constexpr double kDt = 1e-3;
constexpr double kK = 500;

ForceOptions opts(Mode m) {
  ForceOptions o;
  o.mode = m;
  o.constraint = Constraint::kBarrier;
  o.stiffness = kK;
  o.damping = 0;
  o.max_force = 1e9;
  o.radius = 2.0;
  o.dead_zone = 0;
  return o;
}

struct Volume {
  explicit Volume(sw::SimplicialComplex c) : mesh(std::move(c)), vw(mesh) {}
  sw::SimplicialComplex mesh;
  VolumeWalker vw;

  /// The tetrahedron containing ambient point x and its barycentrics (least squares in its
  /// 3-space; the point must lie in the complex).
  SimplexPoint locate(const Vec& x) const {
    const int n = mesh.ambient_dimension();
    for (sw::Index t = 0; t < mesh.num_simplices(); ++t) {
      auto s = mesh.simplex(t);
      Mat m(n, 3);
      for (int j = 0; j < 3; ++j) m.col(j) = mesh.position(s[j + 1]) - mesh.position(s[0]);
      const Vec3 l = m.colPivHouseholderQr().solve(x - mesh.position(s[0]));
      const sw::Vec4 b(1 - l.sum(), l(0), l(1), l(2));
      if (b.minCoeff() > 1e-6 && (vw.point(t, b) - x).norm() < 1e-9) {
        SimplexPoint p;
        p.simplex = t;
        p.bary = b;
        return p;
      }
    }
    ADD_FAILURE() << "point in no tetrahedron";
    return {};
  }
};

/// The flat cube [0, 1]³ × {0.3} in R^4: the graph of a constant volume field, 4 cells per
/// axis, 6 Kuhn tetrahedra per cell (a 3-ball with a square boundary).
sw::SimplicialComplex flat_cube() {
  sw::io::ScalarField f;
  f.dimension = 3;
  f.size = {5, 5, 5};
  f.values.assign(125, 0.3);
  f.name = "constant";
  return sw::SimplicialComplex::build(sw::io::field_mesh(f));
}

Vec ambient(double x, double y, double z) {
  Vec v(4);
  v << x, y, z, 0.3;
  return v;
}

// Ambient ↔ view: rows x, y, z of P's frame span the cube's 3-space (the walker's invariant).
Vec3 to_view(const sw::ViewFrame& f, const Vec& q) {
  return f.rotation.topRows(3) * (q - f.origin);
}

TEST(HapticsVolumeCube, TheFieldCubeIsTheUnitCube) {
  const auto c = flat_cube();
  ASSERT_EQ(c.simplex_dimension(), 3);
  ASSERT_EQ(c.ambient_dimension(), 4);
  EXPECT_EQ(c.num_simplices(), 4 * 4 * 4 * 6);
  for (sw::Index v = 0; v < c.num_vertices(); ++v) {
    const Vec p = c.position(v);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(p[i], -1e-12);
      EXPECT_LE(p[i], 1 + 1e-12);
    }
    EXPECT_DOUBLE_EQ(p[3], 0.3);
  }
}

// Inside the flat cube the probe's point (exponential map from P) is P plus its offset, and
// nothing is felt.
TEST(HapticsVolumeCube, InsideFeelsNothingAndThePointIsPPlusTheOffset) {
  Volume v(flat_cube());
  const Vec p0 = ambient(0.43, 0.52, 0.47);
  VolumeForceModel m(v.vw, v.locate(p0), opts(Mode::kStatic));
  const sw::ViewFrame f = m.walker().frame();
  ASSERT_NEAR((f.origin - p0).norm(), 0, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int i = 0; i < 200; ++i) {
    const Vec q = ambient(u(rng), u(rng), u(rng));
    const Vec3 o = to_view(f, q);
    ASSERT_NEAR(o.norm(), (q - p0).norm(), 1e-12) << "the view rows span the cube's 3-space";
    const auto& c = m.tick(o, kDt);
    EXPECT_TRUE(c.in_range);
    EXPECT_FALSE(c.touching) << "probe " << o.transpose();
    EXPECT_EQ(c.force.norm(), 0.0);
    EXPECT_EQ(c.proxy, o);
    EXPECT_NEAR((v.vw.point(c.where.simplex, c.where.bary) - q).norm(), 0, 1e-9);
  }
}

// One-sided barrier: a probe beyond a boundary face by d feels k·d along the face's outward
// normal; the proxy lies on the face's plane, under the probe.
TEST(HapticsVolumeCube, BeyondAFaceByDFeelsKDAlongItsOutwardNormal) {
  Volume v(flat_cube());
  const Vec p0 = ambient(0.43, 0.52, 0.47);
  VolumeForceModel m(v.vw, v.locate(p0), opts(Mode::kStatic));
  const sw::ViewFrame f = m.walker().frame();
  int checked = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (double d : {0.004, 0.03, 0.1, 0.25}) {
        Vec q = ambient(0.3, 0.61, 0.72);
        q[axis] = side == 0 ? -d : 1 + d;
        Vec n_amb = Vec::Zero(4);
        n_amb[axis] = side == 0 ? -1 : 1;
        const Vec3 n = f.rotation.topRows(3) * n_amb;
        const Vec3 o = to_view(f, q);
        const auto& c = m.tick(o, kDt);
        ASSERT_TRUE(c.touching) << "axis " << axis << " side " << side << " d " << d;
        EXPECT_NEAR(c.depth, d, 1e-9);
        EXPECT_NEAR((c.force - (-kK * d) * n).norm(), 0, 1e-7 * kK);
        EXPECT_NEAR((c.normal - n).norm(), 0, 1e-9);
        // The proxy is the probe's foot on the face's plane (x_axis = 0 or 1).
        const Vec proxy = f.origin + f.rotation.topRows(3).transpose() * c.proxy;
        EXPECT_NEAR(proxy[axis], side == 0 ? 0.0 : 1.0, 1e-9);
        EXPECT_NEAR((proxy - q).norm(), d, 1e-9);
        ++checked;
      }
  EXPECT_EQ(checked, 24);
  // Back inside: nothing.
  EXPECT_FALSE(m.tick(to_view(f, ambient(0.5, 0.9, 0.1)), kDt).touching);
}

// Beyond a convex edge or corner of the boundary the proxy slides along the first face it
// meets onto the edge (corner), so it stays in the cube: the force is k times the
// penetration vector, d1·n1 + d2·n2 (+ d3·n3), whichever face the straight line left by.
TEST(HapticsVolumeCube, BeyondAnEdgeOrCornerTheProxyStaysInTheCube) {
  Volume v(flat_cube());
  const Vec p0 = ambient(0.43, 0.52, 0.47);
  VolumeForceModel m(v.vw, v.locate(p0), opts(Mode::kStatic));
  const sw::ViewFrame f = m.walker().frame();
  struct Case {
    Vec q, foot;
  };
  const Case cases[] = {
      {ambient(1.08, 1.03, 0.4), ambient(1, 1, 0.4)},    // edge x = y = 1, left through x
      {ambient(1.02, 1.09, 0.63), ambient(1, 1, 0.63)},  // the same edge, left through y
      {ambient(-0.05, 0.3, -0.1), ambient(0, 0.3, 0)},   // edge x = z = 0
      {ambient(1.05, 1.04, 1.07), ambient(1, 1, 1)},     // the corner (1, 1, 1)
      {ambient(-0.03, -0.06, 1.02), ambient(0, 0, 1)},   // the corner (0, 0, 1)
  };
  for (const Case& k : cases) {
    const auto& c = m.tick(to_view(f, k.q), kDt);
    ASSERT_TRUE(c.touching) << k.q.transpose();
    const Vec proxy = f.origin + f.rotation.topRows(3).transpose() * c.proxy;
    EXPECT_NEAR((proxy - k.foot).norm(), 0, 1e-9) << k.q.transpose();
    const Vec3 expected = -kK * (to_view(f, k.q) - to_view(f, k.foot));
    EXPECT_NEAR((c.force - expected).norm(), 0, 1e-6 * kK) << k.q.transpose();
    EXPECT_NEAR(c.depth, (k.q - k.foot).norm(), 1e-9);
  }
}

TEST(HapticsVolumeCube, StaticModeFeelsNothingBeyondTheRadius) {
  Volume v(flat_cube());
  const Vec p0 = ambient(0.43, 0.52, 0.47);
  ForceOptions o = opts(Mode::kStatic);
  o.radius = 0.5;
  VolumeForceModel m(v.vw, v.locate(p0), o);
  const sw::ViewFrame f = m.walker().frame();
  // Beyond face x = 1 by 0.1 at distance 0.67 from P: outside the radius.
  const auto& c = m.tick(to_view(f, ambient(1.1, 0.52, 0.47)), kDt);
  EXPECT_FALSE(c.in_range);
  EXPECT_EQ(c.force.norm(), 0.0);
  // Beyond it by 0.02 at 0.59: still outside; at radius 0.7 it is felt.
  o.radius = 0.7;
  m.set_options(o);
  EXPECT_NEAR(m.tick(to_view(f, ambient(1.1, 0.52, 0.47)), kDt).force.norm(), kK * 0.1, 1e-7);
}

// Dynamic mode: a constant offset o drives P along the straight line P0 + gain·(|o| − dz)·t·ô;
// the boundary is felt once it is less than |o| ahead, with depth (|o| − l)·(ô·n); on the face
// P stops and feels k·|o|·(ô·n).
TEST(HapticsVolumeCube, DynamicWalksStraightAtGainTimesOffsetThenFeelsTheFace) {
  Volume v(flat_cube());
  const Vec p0 = ambient(0.43, 0.52, 0.47);
  ForceOptions fo = opts(Mode::kDynamic);
  fo.gain = 2.0;
  fo.dead_zone = 0.01;
  VolumeForceModel m(v.vw, v.locate(p0), fo);
  const sw::ViewFrame f0 = m.walker().frame();
  // Ambient direction towards the face x = 1, leaning in y and z.
  Vec dir = ambient(0.8, 0.25, -0.3) - ambient(0, 0, 0);
  dir[3] = 0;
  dir.normalize();
  const double off = 0.2, speed = fo.gain * (off - fo.dead_zone);  // 0.38 per second
  const double exit = (1 - p0[0]) / dir[0];                        // ray–box: face x = 1
  ASSERT_LT(p0[1] + exit * dir[1], 1);
  ASSERT_GT(p0[2] + exit * dir[2], 0);
  Vec n_amb = Vec::Zero(4);
  n_amb[0] = 1;
  const int ticks = int(std::ceil(exit / (speed * kDt))) + 300;
  int felt_before = 0;
  for (int i = 1; i <= ticks; ++i) {
    // The probe offset in the *current* frame: the frame turns nowhere in a flat cube, so it
    // is the same view vector every tick.
    const sw::ViewFrame& f = m.walker().frame();
    const Vec3 o = off * (f.rotation.topRows(3) * dir);
    const auto& c = m.tick(o, kDt);
    const double s = std::min(i * kDt * speed, exit);
    const Vec expected = p0 + s * dir;
    ASSERT_NEAR((m.walker().point() - expected).norm(), 0, 1e-9) << "tick " << i;
    EXPECT_NEAR(c.speed, speed, 1e-12);
    const double ahead = exit - s;  // the face is this far ahead of P along ô
    if (ahead < off - 1e-9) {
      ASSERT_TRUE(c.touching) << "tick " << i;
      const double depth = (off - ahead) * dir[0];
      const Vec3 n = f.rotation.topRows(3) * n_amb;
      EXPECT_NEAR((c.force + kK * depth * n).norm(), 0, 1e-6) << "tick " << i;
      if (s < exit) ++felt_before;
    } else if (ahead > off + 1e-9) {
      EXPECT_FALSE(c.touching) << "tick " << i;
    }
  }
  EXPECT_GT(felt_before, 100) << "the face was felt ahead, before P reached it";
  EXPECT_NEAR(m.walker().point()[0], 1.0, 1e-12) << "P stopped on the face";
  EXPECT_NEAR(m.last().force.norm(), kK * off * dir[0], 1e-6);
  EXPECT_NEAR((m.walker().frame().rotation - f0.rotation).norm(), 0, 1e-9)
      << "a flat cube turns the frame nowhere";
}

TEST(HapticsVolume, ForceNeverExceedsTheClamp) {
  Volume v(flat_cube());
  ForceOptions o = opts(Mode::kStatic);
  o.max_force = 3.0;
  o.damping = 5.0;
  VolumeForceModel m(v.vw, v.locate(ambient(0.43, 0.52, 0.47)), o);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int clamped = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto& c = m.tick(Vec3(u(rng), u(rng), u(rng)), kDt);
    EXPECT_LE(c.force.norm(), o.max_force * (1 + 1e-12));
    if (c.clamped) {
      ++clamped;
      EXPECT_NEAR(c.force.norm(), o.max_force, 1e-9);
    }
  }
  EXPECT_GT(clamped, 100) << "the clamp was exercised";
}

// A device that goes bad at tick 5 (NaN or an absurd position).
class BadDevice : public sw::haptics::Device {
 public:
  explicit BadDevice(double bad) : bad_(bad) {}
  std::string name() const override { return "bad"; }
  Vec3 position(double, double) override {
    return ++calls_ <= 5 ? Vec3(1.5, 0, 0) : Vec3(bad_, 0, 0);  // 1.5: outside the cube
  }
  void apply(const Vec3& f) override { last_ = f, ++applied_; }
  Vec3 last_ = Vec3::Constant(1);
  int calls_ = 0, applied_ = 0;

 private:
  double bad_;
};

TEST(HapticsVolume, NanOrAbsurdProbeIsAClearErrorAndZeroForce) {
  Volume v(flat_cube());
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), 1e300}) {
    VolumeForceModel m(v.vw, v.locate(ambient(0.43, 0.52, 0.47)), opts(Mode::kStatic));
    BadDevice d(bad);
    sw::haptics::LoopOptions lo;
    lo.realtime = false;
    sw::haptics::ServoLoop loop(m, d, lo);
    loop.run_unpaced(20);
    EXPECT_NE(loop.error().find(std::isnan(bad) ? "not finite" : "beyond"), std::string::npos)
        << loop.error();
    EXPECT_EQ(d.calls_, 6) << "the loop stopped at the bad tick";
    EXPECT_EQ(d.last_, Vec3::Zero()) << "the device was told zero force";
    EXPECT_GT(m.last().force.norm(), 0) << "before it, the face x = 1 was felt";
  }
}

TEST(HapticsVolume, CageIsRefusedOnAThreeManifold) {
  Volume v(flat_cube());
  ForceOptions o = opts(Mode::kStatic);
  o.constraint = Constraint::kCage;
  try {
    VolumeForceModel m(v.vw, v.locate(ambient(0.43, 0.52, 0.47)), o);
    FAIL() << "cage accepted";
  } catch (const sw::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("cage"), std::string::npos) << e.what();
  }
}

// S³ is closed: no boundary anywhere, so no probe motion within the radius is ever felt, in
// either mode; the walk from P always covers the probe's whole offset.
TEST(HapticsVolumeS3, ClosedManifoldFeelsNothing) {
  Volume v(sw::open_mesh("s3:res=4"));
  SimplexPoint p;
  p.simplex = 17;
  p.bary = sw::Vec4(0.1, 0.2, 0.3, 0.4);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (Mode mode : {Mode::kStatic, Mode::kDynamic}) {
    ForceOptions o = opts(mode);
    o.radius = 0.8;
    o.gain = 3;
    VolumeForceModel m(v.vw, p, o);
    for (int line = 0; line < 20; ++line) {
      const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
      for (int i = 0; i <= 40; ++i) {  // a straight probe motion out to the radius
        const Vec3 probe = (o.radius * i / 41.0) * dir;
        const auto& c = m.tick(probe, kDt);
        ASSERT_TRUE(c.in_range);
        EXPECT_FALSE(c.touching);
        EXPECT_EQ(c.force.norm(), 0.0);
        Vec3 end;
        SimplexPoint at;
        EXPECT_NEAR(m.walk_towards(probe, end, at), probe.norm(), 1e-12);
      }
    }
    if (mode == Mode::kDynamic)
      // Σ gain·|o|·dt over 20 lines of i/41 · 0.8, i = 0..40: 3·20·0.8·20·1e-3 = 0.96.
      EXPECT_NEAR(m.walker().stats().walked, 0.96, 1e-9) << "P walked unhindered through S³";
    else
      EXPECT_EQ(m.walker().stats().walked, 0.0) << "static mode keeps P";
  }
}

}  // namespace

namespace {

/// A curved 3-manifold with boundary: the graph of a wavy field over a 14³ grid in R^4 (the
/// bench's field volume, smaller), so lines from P bend at every facet.
sw::SimplicialComplex wavy_volume() {
  sw::io::ScalarField f;
  f.dimension = 3;
  f.size = {14, 14, 14};
  f.values.resize(14 * 14 * 14);
  for (int k = 0; k < 14; ++k)
    for (int j = 0; j < 14; ++j)
      for (int i = 0; i < 14; ++i)
        f.values[size_t(i + 14 * (j + 14 * k))] = 0.6 * std::sin(0.5 * i) * std::cos(0.4 * (j + k));
  f.name = "wavy";
  return sw::SimplicialComplex::build(sw::io::field_mesh(f));
}

}  // namespace

// The carried development answers the lines from P as the walker does: on a curved volume,
// along a path of ticks that sweeps the probe through the boundary and back (a Lissajous
// figure over ±1.2 of the 1-wide volume), in static and dynamic mode, every contact of the
// development model equals the from-P search's (the walker for every line), and most lines
// never reach the walker.
TEST(HapticsVolume, CarriedDevelopmentGivesTheFromPSearchsForces) {
  Volume v(wavy_volume());
  SimplexPoint p = v.locate(v.vw.point(v.mesh.num_simplices() / 2, sw::Vec4::Constant(0.25)));
  for (Mode mode : {Mode::kStatic, Mode::kDynamic}) {
    ForceOptions o = opts(mode);
    o.damping = 2;
    o.gain = 0.5;
    o.dead_zone = 0.3;
    VolumeForceModel dev(v.vw, p, o), ref(v.vw, p, o);
    ref.use_development(false);
    ASSERT_TRUE(dev.uses_development());
    int touching = 0;
    for (int t = 0; t < 4000; ++t) {
      const double s = t * 2e-3;
      const Vec3 probe(0.9 * std::sin(3.1 * s), 0.7 * std::sin(2.3 * s + 0.4),
                       0.8 * std::sin(1.7 * s + 1.1));
      const auto& a = dev.tick(probe, kDt);
      const auto& b = ref.tick(probe, kDt);
      SCOPED_TRACE(testing::Message()
                   << (mode == Mode::kStatic ? "static" : "dynamic") << " tick " << t);
      // A probe within round-off of the boundary may touch it in one and not the other, with
      // a force of round-off either way.
      if (std::max(a.depth, b.depth) > 1e-9) ASSERT_EQ(a.touching, b.touching);
      ASSERT_EQ(a.in_range, b.in_range);
      ASSERT_NEAR((a.force - b.force).norm(), 0, 1e-9 * kK);
      ASSERT_NEAR((a.proxy - b.proxy).norm(), 0, 1e-10);
      ASSERT_NEAR(a.depth, b.depth, 1e-10);
      ASSERT_NEAR((a.surface - b.surface).norm(), 0, 1e-10);
      // The same point (on a shared facet it may be told in either tetrahedron).
      ASSERT_NEAR(
          (v.vw.point(a.where.simplex, a.where.bary) - v.vw.point(b.where.simplex, b.where.bary))
              .norm(),
          0, 1e-10);
      ASSERT_NEAR((dev.walker().point() - ref.walker().point()).norm(), 0, 1e-12);
      touching += a.touching;
    }
    EXPECT_GT(touching, 400);
    EXPECT_LT(touching, 3600);
    EXPECT_EQ(ref.lines().developed, 0);
    EXPECT_GT(dev.lines().developed, 20 * dev.lines().walked)
        << "developed " << dev.lines().developed << ", walked " << dev.lines().walked;
  }
}
