// The haptic force model (§5), its servo loop and devices. Oracles: the physics of a spring
// against a plane, the sagitta of a sphere, analytic geodesics of the flat Clifford torus,
// straightest geodesics (trace_geodesic), and the SDL / libspnav conventions.
#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/haptics/sdl_haptic.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/haptics/spacemouse.hpp>
#include <spacewalk/haptics/triple_buffer.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

#include <spnav.h>  // last: it pulls in Xlib's macros

namespace {

using sw::Vec2;
using sw::Vec3;
using sw::haptics::Constraint;
using sw::haptics::ForceModel;
using sw::haptics::ForceOptions;
using sw::haptics::Mode;
using sw::walk::SurfacePoint;
using sw::walk::WalkMesh;

struct Surface {
  explicit Surface(const std::string& spec) : mesh(sw::open_mesh(spec)), wm(mesh) {}
  sw::SimplicialComplex mesh;
  WalkMesh wm;
};

ForceOptions opts(Mode m, Constraint c) {
  ForceOptions o;
  o.mode = m;
  o.constraint = c;
  o.stiffness = 500;
  o.damping = 0;
  o.max_force = 1e6;
  o.radius = 0.6;
  o.dead_zone = 0;
  return o;
}

constexpr double kDt = 1e-3;

// ---- plane --------------------------------------------------------------------------------

TEST(HapticsPlane, ProbeInThePlaneFeelsNothing) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  for (Constraint c : {Constraint::kBarrier, Constraint::kCage}) {
    ForceModel m(s.wm, {1640, {0.2, 0.3, 0.5}}, Vec2(1, 0), opts(Mode::kStatic, c));
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.3, -0.2, 0), Vec3(-0.5, 0.1, 0)}) {
      const auto& k = m.tick(p, kDt);
      EXPECT_TRUE(k.in_range);
      EXPECT_NEAR(k.force.norm(), 0, 1e-9) << to_string(c) << " at " << p.transpose();
      EXPECT_NEAR(k.surface.z(), 0, 1e-12);
    }
  }
}

TEST(HapticsPlane, PressedInByDFeelsKDAlongTheNormal) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  for (Constraint c : {Constraint::kBarrier, Constraint::kCage}) {
    ForceModel m(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, c));
    for (double d : {0.01, 0.05, 0.2}) {
      const auto& k = m.tick(Vec3(0.1, 0.2, d), kDt);  // +z: behind the surface (the gaze)
      EXPECT_TRUE(k.touching);
      EXPECT_NEAR(k.force.x(), 0, 1e-9);
      EXPECT_NEAR(k.force.y(), 0, 1e-9);
      EXPECT_NEAR(k.force.z(), -500 * d, 1e-9) << "pushed back towards the viewer";
      EXPECT_NEAR((k.proxy - Vec3(0.1, 0.2, 0)).norm(), 0, 1e-12) << "proxy on the surface";
    }
  }
}

TEST(HapticsPlane, PulledOutBarrierFreeCageHoldsBack) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  ForceModel barrier(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0),
                     opts(Mode::kStatic, Constraint::kBarrier));
  ForceModel cage(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kCage));
  for (double d : {0.01, 0.1, 0.3}) {
    const Vec3 p(-0.2, 0.1, -d);  // −z: the viewer's side
    EXPECT_EQ(barrier.tick(p, kDt).force.norm(), 0);
    EXPECT_FALSE(barrier.last().touching);
    const auto& k = cage.tick(p, kDt);
    EXPECT_NEAR(k.force.z(), 500 * d, 1e-9) << "cage pulls the probe back to the surface";
    EXPECT_NEAR(k.force.head<2>().norm(), 0, 1e-9);
  }
}

TEST(HapticsPlane, StaticModeFeelsNothingBeyondTheRadius) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  ForceModel m(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kCage));
  EXPECT_GT(m.tick(Vec3(0.59, 0, 0.1), kDt).force.norm(), 0);
  const auto& k = m.tick(Vec3(0.61, 0, 0.1), kDt);
  EXPECT_FALSE(k.in_range);
  EXPECT_EQ(k.force.norm(), 0);
}

TEST(HapticsPlane, NothingIsFeltBeyondTheBoundary) {
  Surface s("plane:size=4,res=40x40");
  ForceModel m(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kCage));
  const sw::Vec p = m.walker().point();
  const sw::Mat& r = m.walker().frame().rotation;
  // The screen direction towards the plane's edge x = +2, and a probe just past it.
  const Vec2 toward(r(0, 0), r(1, 0));
  const double dist = 2.0 - p[0];
  ForceOptions o = opts(Mode::kStatic, Constraint::kCage);
  o.radius = 10;
  m.set_options(o);
  const Vec2 before = (dist - 0.01) * toward, after = (dist + 0.01) * toward;
  EXPECT_TRUE(m.tick(Vec3(before.x(), before.y(), 0.1), kDt).in_range);
  const auto& k = m.tick(Vec3(after.x(), after.y(), 0.1), kDt);
  EXPECT_FALSE(k.in_range);
  EXPECT_EQ(k.force.norm(), 0);
}

TEST(HapticsPlane, DampingOpposesNormalVelocityAndBarrierNeverPulls) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  ForceOptions o = opts(Mode::kStatic, Constraint::kBarrier);
  o.damping = 10;
  ForceModel m(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), o);
  m.tick(Vec3(0, 0, 0.010), kDt);
  // Moving in at 1 unit/s, 0.011 deep: spring 500·0.011 plus damping 10·1, both outwards.
  EXPECT_NEAR(m.tick(Vec3(0, 0, 0.011), kDt).force.z(), -(500 * 0.011 + 10 * 1.0), 1e-9);
  // Leaving fast: damping would pull inwards more than the spring pushes; a barrier gives 0.
  EXPECT_EQ(m.tick(Vec3(0, 0, 0.001), kDt).force.norm(), 0);
}

// A simulated hand (spring k_h towards a target D behind the surface) against the barrier
// (spring k) settles where the two springs balance: penetration k_h·D / (k_h + k).
TEST(HapticsPlane, SimulatedProbeSettlesWhereTheSpringsBalance) {
  Surface s("plane:size=4,res=40x40");  // face 1640: the middle (row 20, column 20)
  ForceOptions o = opts(Mode::kStatic, Constraint::kBarrier);
  o.stiffness = 1200;
  ForceModel m(s.wm, {1640, {1, 1, 1}}, Vec2(1, 0), o);
  sw::haptics::ProbeScript script;
  script.points = {{0, Vec3(0.1, 0, -0.1)}, {0.5, Vec3(0.1, 0, 0.2)}};
  sw::haptics::SimulatedProbe probe(script, {1.0, 400, -1});
  sw::haptics::LoopOptions lo;
  lo.seconds = 4;
  sw::haptics::ServoLoop loop(m, probe, lo);
  loop.run_unpaced(4000);
  ASSERT_TRUE(loop.error().empty()) << loop.error();
  const double expected = 400 * 0.2 / (400 + 1200);
  EXPECT_NEAR(m.last().probe.z(), expected, 1e-6);
  EXPECT_NEAR(m.last().force.z(), -1200 * expected, 1e-3);
}

// ---- sphere -------------------------------------------------------------------------------

TEST(HapticsSphere, StaticHeightIsTheSagitta) {
  const double rho = 2.0;
  Surface s("icosphere:r=2,res=48");
  const double h = sw::compute_topology(s.mesh).mean_edge_length;
  ForceModel m(s.wm, {123, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kBarrier));
  double sign = 0;
  for (double sv : {0.1, 0.25, 0.4, 0.55}) {
    for (double a : {0.0, 1.0, 2.5, 4.0}) {
      const double s_lat = sv * rho * 0.5;
      const Vec2 lat(s_lat * std::cos(a), s_lat * std::sin(a));
      const auto& k = m.tick(Vec3(lat.x(), lat.y(), 0), kDt);
      ASSERT_TRUE(k.in_range);
      const double sagitta = rho - std::sqrt(rho * rho - s_lat * s_lat);
      // To the mesh's resolution: chords sit up to h²/(8ρ) inside the sphere.
      EXPECT_NEAR(std::abs(k.surface.z()), sagitta, h * h / rho) << "s = " << s_lat;
      EXPECT_NEAR((k.surface.head<2>() - lat).norm(), 0, 1e-9) << "surface point under probe";
      if (sign == 0) sign = k.surface.z() > 0 ? 1 : -1;
      EXPECT_EQ(sign, k.surface.z() > 0 ? 1 : -1) << "the sphere curves to one side only";
      // The barrier starts exactly at that height (first contact).
      const double z = k.surface.z();
      EXPECT_EQ(m.tick(Vec3(lat.x(), lat.y(), z - 1e-3), kDt).force.norm(), 0);
      EXPECT_GT(m.tick(Vec3(lat.x(), lat.y(), z + 1e-3), kDt).force.norm(), 0);
    }
  }
}

// ---- clamp and bad input ------------------------------------------------------------------

TEST(HapticsForce, NeverExceedsTheClamp) {
  Surface s("torus:R=1,r=0.4,res=60x30");
  for (Constraint c : {Constraint::kBarrier, Constraint::kCage}) {
    ForceOptions o = opts(Mode::kStatic, c);
    o.max_force = 3;
    o.damping = 5;
    ForceModel m(s.wm, {10, {1, 1, 1}}, Vec2(1, 0), o);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    int clamped = 0;
    for (int i = 0; i < 2000; ++i) {
      const auto& k = m.tick(Vec3(u(rng), u(rng), u(rng)), kDt);
      EXPECT_LE(k.force.norm(), 3 * (1 + 1e-12));
      clamped += k.clamped;
    }
    EXPECT_GT(clamped, 0) << "the random probes did reach the clamp";
  }
}

class ScriptedDevice : public sw::haptics::Device {
 public:
  std::string name() const override { return "test"; }
  Vec3 position(double t, double) override {
    return ++calls_ < 5 ? Vec3(0.1, 0, 0.05) : Vec3(std::nan(""), 0, 0);
  }
  void apply(const Vec3& f) override { last_ = f; }
  int calls_ = 0;
  Vec3 last_ = Vec3::Constant(99);
};

TEST(HapticsForce, NanOrAbsurdProbeIsAClearErrorAndZeroForce) {
  Surface s("plane:size=4,res=20x20");
  ForceModel m(s.wm, {100, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kBarrier));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(m.tick(Vec3(nan, 0, 0), kDt), sw::ArgumentError);
  EXPECT_THROW(m.tick(Vec3(0, 0, std::numeric_limits<double>::infinity()), kDt), sw::ArgumentError);
  EXPECT_THROW(m.tick(Vec3(0, 2e6, 0), kDt), sw::ArgumentError);
  ScriptedDevice dev;
  sw::haptics::LoopOptions lo;
  lo.seconds = 1;
  sw::haptics::ServoLoop loop(m, dev, lo);
  loop.run_unpaced(100);
  EXPECT_NE(loop.error().find("not finite"), std::string::npos) << loop.error();
  EXPECT_EQ(dev.calls_, 5) << "the loop stopped at the bad tick";
  EXPECT_EQ(dev.last_, Vec3::Zero()) << "the device was released";
}

TEST(HapticsForce, BadOptionsAreRejected) {
  Surface s("plane:size=4,res=4x4");
  ForceOptions o;
  o.stiffness = -1;
  EXPECT_THROW(ForceModel(s.wm, {0, {1, 1, 1}}, Vec2(1, 0), o), sw::ArgumentError);
  o = {};
  o.radius = std::nan("");
  EXPECT_THROW(ForceModel(s.wm, {0, {1, 1, 1}}, Vec2(1, 0), o), sw::ArgumentError);
  EXPECT_THROW(sw::haptics::parse_mode("fast"), sw::ArgumentError);
  EXPECT_THROW(sw::haptics::parse_constraint("wall"), sw::ArgumentError);
  sw::haptics::LoopOptions lo;
  lo.rate_hz = 0;
  EXPECT_THROW(sw::haptics::validate(lo), sw::ArgumentError);
  lo.rate_hz = 1000;
  lo.seconds = 1e9;
  EXPECT_THROW(sw::haptics::validate(lo), sw::ArgumentError);
}

// ---- dynamic mode -------------------------------------------------------------------------

TEST(HapticsDynamic, WalksAtGainTimesOffsetOnAPlane) {
  Surface s("plane:size=20,res=20x20");
  ForceOptions o = opts(Mode::kDynamic, Constraint::kBarrier);
  o.gain = 2.0;
  ForceModel m(s.wm, {200, {1, 1, 1}}, Vec2(1, 0), o);
  const sw::Vec p0 = m.walker().point();
  const sw::Mat r0 = m.walker().frame().rotation;
  const Vec2 off(0.3, -0.4);  // |off| = 0.5: speed 1 unit/s
  for (int i = 0; i < 1500; ++i) m.tick(Vec3(off.x(), off.y(), 0), kDt);
  const sw::Vec moved = m.walker().point() - p0;
  const sw::Vec expected = 1.5 * (r0.row(0).transpose() * 0.6 + r0.row(1).transpose() * -0.8);
  EXPECT_NEAR((moved - expected).norm(), 0, 1e-9);
  EXPECT_NEAR(m.last().speed, 1.0, 1e-12);
}

TEST(HapticsDynamic, DeadZoneKeepsPStill) {
  Surface s("plane:size=4,res=20x20");
  ForceOptions o = opts(Mode::kDynamic, Constraint::kCage);
  o.dead_zone = 0.05;
  ForceModel m(s.wm, {200, {1, 1, 1}}, Vec2(1, 0), o);
  const sw::Vec p0 = m.walker().point();
  for (int i = 0; i < 100; ++i) m.tick(Vec3(0.03, 0.03, 0), kDt);
  EXPECT_EQ((m.walker().point() - p0).norm(), 0);
}

TEST(HapticsDynamic, PathIsTheStraightestGeodesic) {
  Surface s("torus:R=1,r=0.4,res=80x40");
  ForceOptions o = opts(Mode::kDynamic, Constraint::kBarrier);
  o.gain = 4.0;
  const SurfacePoint start{37, {0.2, 0.3, 0.5}};
  ForceModel m(s.wm, start, Vec2(1, 0), o);
  const sw::Mat r0 = m.walker().frame().rotation;
  const double theta = 0.7;
  const Vec2 dir(std::cos(theta), std::sin(theta));
  // Layout direction of the screen direction `dir` in the start face.
  const sw::Vec amb = r0.row(0).transpose() * dir.x() + r0.row(1).transpose() * dir.y();
  const Vec2 layout = s.wm.project(start.face, amb).normalized();
  const double off = 0.25;  // speed gain·off = 1 unit/s
  for (int i = 0; i < 2000; ++i) m.tick(Vec3(off * dir.x(), off * dir.y(), 0), kDt);
  sw::walk::TraceOptions to;
  to.length = 2.0;
  const auto tr = sw::walk::trace_geodesic(s.wm, start, layout, to);
  EXPECT_NEAR((m.walker().point() - tr.end_point).norm(), 0, 1e-6);
  EXPECT_GT(tr.crossings, 20) << "the walk did cross many faces";
}

// The Clifford torus (cos u, sin u, cos v, sin v)/√2 is flat: its geodesics are straight lines
// in (u, v). A constant probe offset drives P along one, at gain · offset.
TEST(HapticsDynamic, CliffordTorusWalkIsAStraightLineInUV) {
  Surface s("clifford-torus:res=240x240");
  ForceOptions o = opts(Mode::kDynamic, Constraint::kCage);
  o.gain = 2.0;
  ForceModel m(s.wm, {1000, {1, 1, 1}}, Vec2(1, 0), o);
  const sw::Vec p0 = m.walker().point();
  const sw::Mat r0 = m.walker().frame().rotation;
  const Vec2 dir(std::cos(0.4), std::sin(0.4));
  const sw::Vec d = r0.row(0).transpose() * dir.x() + r0.row(1).transpose() * dir.y();
  const double u0 = std::atan2(p0[1], p0[0]), v0 = std::atan2(p0[3], p0[2]);
  // Unit tangent (−sin u, cos u, 0, 0)/√2 · u' + (0, 0, −sin v, cos v)/√2 · v'.
  const double du = (-std::sin(u0) * d[0] + std::cos(u0) * d[1]) * std::sqrt(2.0);
  const double dv = (-std::sin(v0) * d[2] + std::cos(v0) * d[3]) * std::sqrt(2.0);
  const double off = 0.25;  // 0.5 units/s for 3 s
  for (int i = 0; i < 3000; ++i) m.tick(Vec3(off * dir.x(), off * dir.y(), 0), kDt);
  const double len = 1.5;
  const double u = u0 + len * du, v = v0 + len * dv;
  sw::Vec expected(4);
  expected << std::cos(u), std::sin(u), std::cos(v), std::sin(v);
  expected /= std::sqrt(2.0);
  EXPECT_NEAR(du * du / 2 + dv * dv / 2, 1.0, 1e-3) << "unit speed";
  EXPECT_NEAR((m.walker().point() - expected).norm(), 0, 5e-3);
}

// In R^4 the surface under the probe is found on the surface itself (walking from P), not on
// its 3D projection: every proxy point lies on the analytic Clifford torus
// x0² + x1² = x2² + x3² = 1/2 (to the mesh's chord error), under the probe laterally.
TEST(HapticsStatic, CliffordTorusProxyLiesOnTheSurfaceInR4) {
  Surface s("clifford-torus:res=200x200");
  ForceModel m(s.wm, {5000, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kCage));
  const sw::ViewFrame f = m.walker().frame();
  const double h = 2 * M_PI / 200 / std::sqrt(2.0);  // grid spacing on the torus
  for (double a = 0; a < 6; a += 0.7) {
    const Vec2 lat = 0.3 * Vec2(std::cos(a), std::sin(a));
    const auto& k = m.tick(Vec3(lat.x(), lat.y(), 0), kDt);
    ASSERT_TRUE(k.in_range);
    const sw::Vec q = s.wm.point(k.at);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1], 0.5, h * h) << "angle " << a;
    EXPECT_NEAR(q[2] * q[2] + q[3] * q[3], 0.5, h * h) << "angle " << a;
    const sw::Vec v = f.to_view(q);
    // Six fixed-point corrections (the default) at an offset of 0.3 on this curved sheet.
    EXPECT_NEAR((v.head<2>() - lat).norm(), 0, 1e-6);
    EXPECT_NEAR(v[2], k.surface.z(), 1e-12) << "depth is the point's gaze coordinate";
  }
}

// The Clifford torus is intrinsically flat but bends in R^4 (docs/user-guide.md, "The Clifford
// torus"): the height the probe feels under a lateral offset is that of the analytic surface
// X(u, v) = a (cos(u/a), sin(u/a), cos(v/a), sin(v/a)), a = 1/√2, in P's view — solved here
// by Newton on (u, v) — and not zero. To second order along a unit tangent at angle θ it is
// −(s²/2a)(γa cos²θ + γb sin²θ), γa, γb the gaze's components on the two circles' normals.
TEST(HapticsStatic, CliffordTorusHeightIsTheAnalyticBendingNotZero) {
  Surface s("clifford-torus:res=240x240");
  ForceModel m(s.wm, {7001, {1, 2, 3}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kCage));
  const sw::ViewFrame f = m.walker().frame();
  const double a = 1 / std::sqrt(2.0);
  const sw::Vec p = f.origin;
  const double u0 = a * std::atan2(p[1], p[0]), v0 = a * std::atan2(p[3], p[2]);
  auto X = [&](double u, double v) {
    sw::Vec x(4);
    x << a * std::cos(u / a), a * std::sin(u / a), a * std::cos(v / a), a * std::sin(v / a);
    return x;
  };
  auto tu = [&](double u) {
    sw::Vec t(4);
    t << -std::sin(u / a), std::cos(u / a), 0, 0;
    return t;
  };
  auto tv = [&](double v) {
    sw::Vec t(4);
    t << 0, 0, -std::sin(v / a), std::cos(v / a);
    return t;
  };
  const sw::Mat r3 = f.rotation.topRows(3);
  // Gaze components on the normals at P (the unit radial vectors of the two circles).
  sw::Vec na = sw::Vec::Zero(4), nb = sw::Vec::Zero(4);
  na.head<2>() = p.head<2>().normalized();
  nb.tail<2>() = p.tail<2>().normalized();
  const double ga = f.rotation.row(2).dot(na), gb = f.rotation.row(2).dot(nb);
  EXPECT_NEAR(ga * ga + gb * gb, 1.0, 1e-3) << "the gaze is normal to the torus";
  const double chord = 2 * M_PI * a / 240;  // grid spacing: heights within a chord's sagitta
  double hmin = 1e9, hmax = -1e9;
  for (double th = 0; th < M_PI; th += M_PI / 12) {
    // A straight probe motion through P along screen angle th, at depth 0.
    double h2 = 0, mean = 0;
    for (double r = -0.3; r <= 0.3001; r += 0.05) {
      const Vec2 lat = r * Vec2(std::cos(th), std::sin(th));
      const auto& c = m.tick(Vec3(lat.x(), lat.y(), 0), 1e-3);
      ASSERT_TRUE(c.in_range);
      // The analytic surface point under lat: Newton on (u, v) for r3·(X − P) = (lat, ·).
      double u = u0, v = v0;
      for (int it = 0; it < 30; ++it) {
        const Vec3 q = r3 * (X(u, v) - p);
        const Vec2 e = lat - q.head<2>();
        Eigen::Matrix2d j;
        j.col(0) = (r3 * tu(u)).head<2>();
        j.col(1) = (r3 * tv(v)).head<2>();
        const Vec2 d = j.inverse() * e;
        u += d.x(), v += d.y();
      }
      const Vec3 q = r3 * (X(u, v) - p);
      ASSERT_NEAR((q.head<2>() - lat).norm(), 0, 1e-12);
      EXPECT_NEAR(c.surface.z(), q.z(), 2 * chord * chord / a) << "th " << th << " r " << r;
      hmin = std::min(hmin, q.z()), hmax = std::max(hmax, q.z());
      // Cage at depth 0: the force is k · the height along the (projected) normal, so it is
      // felt wherever the torus bends away from the tangent plane.
      // (to the proxy search's lateral mismatch, ~1e-6 of the offset after its 6 corrections)
      const double felt = 500 * std::abs(c.surface.z() * c.normal.z());
      EXPECT_NEAR(c.force.norm(), felt, 2e-6 * felt + 1e-9);
      if (std::abs(r) > 0.29) {
        // Second order: −(s²/2a)(γa cos²θ' + γb sin²θ'), θ' the angle in (t_u, t_v); the mean
        // of ±r cancels the first-order term of the facet's tilt against the tangent plane.
        const sw::Vec lamb = r3.transpose() * Vec3(lat.x(), lat.y(), 0);
        const double cu = lamb.dot(tu(u0)) / r, cv = lamb.dot(tv(v0)) / r;
        h2 = -(r * r / (2 * a)) * (ga * cu * cu + gb * cv * cv);
        mean += c.surface.z() / 2;
      }
    }
    // Fourth-order terms: at most s⁴/8a³ ≈ 0.032 s² here.
    EXPECT_NEAR(mean, h2, 0.04 * 0.09) << "th " << th;
  }
  // Not flat in R^4: the heights under a 0.3 offset span tens of chord sagittas.
  EXPECT_GT(hmax - hmin, 0.02);
}

// ---- servo loop and buffers ---------------------------------------------------------------

TEST(HapticsServo, TripleBufferNeverTearsAndOnlyMovesForward) {
  struct Pair {
    long long a = 0, b = 0;
  };
  sw::haptics::TripleBuffer<Pair> tb;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (long long i = 1; i <= 200000; ++i) {
      tb.back() = {i, -i};
      tb.publish();
    }
    done = true;
  });
  long long last = 0, seen = 0;
  while (!done || tb.update()) {
    tb.update();
    const Pair& p = tb.front();
    ASSERT_EQ(p.a, -p.b);
    ASSERT_GE(p.a, last);
    seen += p.a != last;
    last = p.a;
  }
  producer.join();
  EXPECT_EQ(last, 200000) << "the newest value arrives";
  EXPECT_GT(seen, 0);
}

TEST(HapticsServo, PacedLoopRunsTheRequestedTicksAndReports) {
  Surface s("plane:size=4,res=20x20");
  ForceModel m(s.wm, {100, {1, 1, 1}}, Vec2(1, 0), opts(Mode::kStatic, Constraint::kBarrier));
  sw::haptics::ProbeScript script;
  script.points = {{0, Vec3(0, 0, -0.1)}, {0.05, Vec3(0, 0, 0.1)}};
  sw::haptics::SimulatedProbe probe(script);
  sw::haptics::LoopOptions lo;
  lo.rate_hz = 1000;
  lo.seconds = 0.05;
  lo.record = true;
  sw::haptics::ServoLoop loop(m, probe, lo);
  loop.start();
  loop.wait();
  const auto st = loop.stats();
  EXPECT_EQ(st.ticks, 51);
  ASSERT_EQ(loop.records().size(), 51u);
  EXPECT_EQ(loop.record_points().size(), 51u * 3);
  EXPECT_DOUBLE_EQ(loop.records()[50].t, 0.05);
  EXPECT_GT(st.achieved_hz, 0);
  EXPECT_GE(st.work_max_us, st.work_p99_us);
  EXPECT_GE(st.work_p99_us, st.work_p50_us);
  EXPECT_EQ(loop.snapshot().tick, 50);
  EXPECT_EQ(probe.last_force(), Vec3::Zero()) << "released at the end";
}

// ---- probe scripts ------------------------------------------------------------------------

TEST(HapticsScript, ParsesAndInterpolates) {
  const auto s = sw::haptics::parse_probe_script("# t x y z\n0 0 0 0\n\n1 1 2 -2  # ramp\n", "p");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_NEAR((s.at(0.25) - Vec3(0.25, 0.5, -0.5)).norm(), 0, 1e-15);
  EXPECT_EQ(s.at(5), Vec3(1, 2, -2));
}

TEST(HapticsScript, BadLinesNameFileAndLine) {
  auto msg = [](const std::string& text) {
    try {
      sw::haptics::parse_probe_script(text, "probe.txt");
    } catch (const sw::ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg("0 0 0 0\n1 0 0\n"), "probe.txt:2: expected 4 numbers 't x y z', got 3");
  EXPECT_EQ(msg("0 0 0 x\n"), "probe.txt:1: 'x' is not a number");
  EXPECT_EQ(msg("0 0 0 nan\n"), "probe.txt:1: 'nan' is not finite");
  EXPECT_EQ(msg("1 0 0 0\n0.5 0 0 0\n"),
            "probe.txt:2: time 0.5 is not after the previous waypoint's 1");
  EXPECT_EQ(msg("0 0 1e9 0\n"), "probe.txt:1: coordinate 1e+09 is beyond 1e+06 view units");
  EXPECT_EQ(msg("# nothing\n"), "probe.txt: probe script has no waypoints");
}

// ---- devices ------------------------------------------------------------------------------

TEST(HapticsSdl, ConstantForceDirectionIsWhereTheForceComesFrom) {
  using sw::haptics::sdl_constant_force;
  // Pushing the stick right (+x): the force comes from the west, SDL (−1, 0).
  auto c = sdl_constant_force(Vec3(2, 0, 5), 4);
  EXPECT_LT(c.dir_x, 0);
  EXPECT_EQ(c.dir_y, 0);
  EXPECT_EQ(c.level, 16384) << "half of the maximum (the z part has no motor)";
  // Pushing the stick forward (screen up): it comes from the south, SDL (0, +1).
  c = sdl_constant_force(Vec3(0, 1, 0), 1);
  EXPECT_EQ(c.dir_x, 0);
  EXPECT_GT(c.dir_y, 0);
  EXPECT_EQ(c.level, 32767);
  EXPECT_EQ(sdl_constant_force(Vec3(0, 100, 0), 1).level, 32767) << "clamped";
  EXPECT_EQ(sdl_constant_force(Vec3(std::nan(""), 1, 0), 1).level, 0);
  EXPECT_EQ(sdl_constant_force(Vec3(1, 1, 0), 0).level, 0);
  EXPECT_EQ(sdl_constant_force(Vec3::Zero(), 1).level, 0);
}

TEST(HapticsSdl, MissingDeviceIsReportedNotFatal) {
  std::string why;
  auto d = sw::haptics::SdlHapticDevice::open(0.5, 8, &why);
  if (d) GTEST_SKIP() << "a force-feedback device is attached: " << d->name();
  EXPECT_FALSE(why.empty());
}

TEST(HapticsSpaceMouse, MotionEventMapsToViewAxes) {
  spnav_event e{};
  e.motion.type = SPNAV_EVENT_MOTION;
  e.motion.x = 175, e.motion.y = -350, e.motion.z = 700;
  e.motion.rx = 10, e.motion.ry = 35, e.motion.rz = -70;
  const auto c = sw::haptics::map_spnav_event(e);
  EXPECT_EQ(c.kind, sw::haptics::SpaceMouseCommand::Kind::kMotion);
  EXPECT_NEAR((c.translation - Vec3(0.5, -1, 1)).norm(), 0, 1e-15) << "scaled and clamped";
  EXPECT_NEAR((c.rotation - Vec3(0, 0.1, -0.2)).norm(), 0, 1e-15) << "10/350 in the dead zone";
}

TEST(HapticsSpaceMouse, ButtonsToggleControlAndReset) {
  spnav_event e{};
  e.button.type = SPNAV_EVENT_BUTTON;
  e.button.press = 1;
  e.button.bnum = 0;
  EXPECT_TRUE(sw::haptics::map_spnav_event(e).toggle_control);
  e.button.bnum = 1;
  EXPECT_TRUE(sw::haptics::map_spnav_event(e).reset);
  e.button.press = 0;
  EXPECT_EQ(sw::haptics::map_spnav_event(e).kind, sw::haptics::SpaceMouseCommand::Kind::kNone);
}

TEST(HapticsSpaceMouse, NoDaemonIsReportedNotFatal) {
  ::setenv("SPNAV_SOCKET", "/nonexistent/spacewalk-test/spnav.sock", 1);
  std::string why;
  auto m = sw::haptics::SpaceMouse::open(&why);
  ::unsetenv("SPNAV_SOCKET");
  EXPECT_EQ(m, nullptr);
  EXPECT_NE(why.find("spacenavd"), std::string::npos) << why;
}

// spacenavd's socket protocol, as libspnav speaks it: the client sends a 32-bit
// handshake 0x7faa55VV (VV = its protocol version) and the daemon answers with the version it
// speaks; protocol 0 then sends events of 8 ints: type (0 motion, 1 press, 2 release), then
// x y z rx ry rz period (motion) or the button number. A test daemon on a private socket
// ($SPNAV_SOCKET) checks the whole path: libspnav → spnav_event → SpaceMouseCommand.
TEST(HapticsSpaceMouse, EventsFromATestDaemonOnASocket) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sw_spnav_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "spnav.sock").string();
  std::filesystem::remove(path);
  const int srv = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(srv, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
  ASSERT_EQ(::bind(srv, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  ASSERT_EQ(::listen(srv, 1), 0);
  std::thread daemon([srv] {
    const int c = ::accept(srv, nullptr, nullptr);
    if (c < 0) return;
    std::uint32_t hello = 0;
    if (::read(c, &hello, 4) == 4 && (hello & 0xffffff00u) == 0x7faa5500u) {
      const std::uint32_t v0 = 0x7faa5500u;
      [[maybe_unused]] auto w = ::write(c, &v0, 4);
      const int ev[4][8] = {{0, 175, 0, -350, 0, 35, 0, 16},  // motion
                            {1, 0, 0, 0, 0, 0, 0, 0},         // press button 0
                            {2, 0, 0, 0, 0, 0, 0, 0},         // release button 0
                            {1, 1, 0, 0, 0, 0, 0, 0}};        // press button 1
      w = ::write(c, ev, sizeof(ev));
    }
    char buf[64];
    while (::read(c, buf, sizeof(buf)) > 0) {  // until the client closes
    }
    ::close(c);
  });
  ::setenv("SPNAV_SOCKET", path.c_str(), 1);
  std::string why;
  auto m = sw::haptics::SpaceMouse::open(&why);
  ::unsetenv("SPNAV_SOCKET");
  ASSERT_NE(m, nullptr) << why;
  std::vector<sw::haptics::SpaceMouseCommand> got;
  for (int tries = 0; tries < 500 && got.size() < 3; ++tries) {  // a hang guard, not a timing
    sw::haptics::SpaceMouseCommand c;
    while (m->poll(c)) got.push_back(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  m.reset();  // spnav_close: the daemon sees the end
  daemon.join();
  ::close(srv);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(got.size(), 3u) << "motion, press 0, press 1 (the release maps to nothing)";
  EXPECT_EQ(got[0].kind, sw::haptics::SpaceMouseCommand::Kind::kMotion);
  EXPECT_NEAR((got[0].translation - Vec3(0.5, 0, -1)).norm(), 0, 1e-15);
  EXPECT_NEAR((got[0].rotation - Vec3(0, 0.1, 0)).norm(), 0, 1e-15);
  EXPECT_TRUE(got[1].toggle_control);
  EXPECT_TRUE(got[2].reset);
}

}  // namespace
