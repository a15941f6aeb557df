#include <spacewalk/haptics/force.hpp>

#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <cmath>

namespace sw::haptics {

const char* to_string(Mode m) {
  return m == Mode::kStatic ? "static" : "dynamic";
}
const char* to_string(Constraint c) {
  return c == Constraint::kBarrier ? "barrier" : "cage";
}

Mode parse_mode(const std::string& s) {
  if (s == "static") return Mode::kStatic;
  if (s == "dynamic") return Mode::kDynamic;
  throw ArgumentError(fmt::format("haptic mode '{}': expected static or dynamic", s));
}

Constraint parse_constraint(const std::string& s) {
  if (s == "barrier") return Constraint::kBarrier;
  if (s == "cage") return Constraint::kCage;
  throw ArgumentError(fmt::format("haptic constraint '{}': expected barrier or cage", s));
}

void validate(const ForceOptions& o) {
  auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0)
      throw ArgumentError(fmt::format("haptic {} must be a positive number (got {})", what, v));
  };
  auto non_negative = [](double v, const char* what) {
    if (!std::isfinite(v) || v < 0)
      throw ArgumentError(fmt::format("haptic {} must be >= 0 (got {})", what, v));
  };
  positive(o.stiffness, "stiffness");
  non_negative(o.damping, "damping");
  positive(o.max_force, "maximum force");
  positive(o.radius, "radius");
  non_negative(o.gain, "gain");
  non_negative(o.dead_zone, "dead zone");
  if (o.proxy_iterations < 1 || o.proxy_iterations > 64)
    throw ArgumentError("haptic proxy iterations must be in 1..64");
}

ForceModel::ForceModel(const walk::WalkMesh& wm, const walk::SurfacePoint& start,
                       const Vec2& heading, const ForceOptions& opt)
    : wm_(&wm), opt_(opt), walker_(wm, start, heading, opt.walker) {
  validate(opt_);
  point_.resize(wm.dimension());
  diff_.resize(wm.dimension());
  stats_.hits.reserve(1024);
  refresh_frame();
}

void ForceModel::set_options(const ForceOptions& o) {
  validate(o);
  walker_.set_options(o.walker);
  opt_ = o;
}

void ForceModel::set_frame(const ViewFrame& f) {
  if (f.dimension() != wm_->dimension() || f.rotation.rows() != wm_->dimension() ||
      f.rotation.cols() != wm_->dimension())
    throw ArgumentError("haptic frame: dimension differs from the mesh's");
  walk::Walker::State st = walker_.state();
  st.frame = f;
  walker_.restore(st);
  refresh_frame();
  have_prev_ = false;
}

void ForceModel::refresh_frame() {
  const ViewFrame& f = walker_.frame();
  view3_ = f.rotation.topRows(3);
  origin_ = f.origin;
  const Index face = walker_.position().face;
  for (int r = 0; r < 2; ++r) {
    diff_ = f.rotation.row(r).transpose();
    to_layout_.col(r) = wm_->project(face, diff_);
  }
}

bool ForceModel::surface_under(const Vec2& lateral, Vec3& surface, Vec3& normal,
                               walk::SurfacePoint& at) {
  // Only the position matters: the direction is set from the screen vector below.
  const walk::WalkState base{walker_.position(), Vec2(1, 0), Vec2(1, 0)};
  walk::WalkOptions wo;
  wo.boundary = walk::BoundaryPolicy::kStop;
  wo.non_manifold = opt_.walker.non_manifold;
  walk::WalkState ws = base;
  Vec2 v = lateral;  // screen vector of the geodesic from P; corrected towards `lateral`
  const double target = lateral.norm();
  bool complete = true;
  surface.setZero();
  for (int it = 0; it < opt_.proxy_iterations; ++it) {
    ws = base;
    const double len = v.norm();
    complete = true;
    if (len > 0) {
      const Vec2 d = to_layout_ * v;
      if (d.norm() == 0) return false;
      ws.direction = d.normalized();
      stats_.hits.clear();
      walk::walk(*wm_, ws, len, wo, nullptr, stats_);
      complete = stats_.stopped == walk::StopReason::kLength;
      stats_.stopped = walk::StopReason::kLength;
    }
    wm_->point_into(ws.at, point_.data());
    diff_ = point_ - origin_;
    surface.noalias() = view3_ * diff_;
    const Vec2 err = lateral - surface.head<2>();
    if (!complete || err.norm() <= kProxyTolerance * std::max(target, 1e-300)) break;
    v += err;  // the projection's Jacobian is the identity at P (maximal projection)
  }
  at = ws.at;
  // Facet normal in the projection volume (x, y, z of P's frame), oriented into the surface.
  const auto s = wm_->mesh().simplex(ws.at.face);
  const int n = wm_->dimension();
  Vec3 a[3];
  for (int i = 0; i < 3; ++i) {
    diff_ = Eigen::Map<const Vec>(wm_->mesh().position_ptr(s[i]), n) - origin_;
    a[i].noalias() = view3_ * diff_;
  }
  const Vec3 e1 = a[1] - a[0], e2 = a[2] - a[0];
  normal = e1.cross(e2);
  const double scale = std::max(e1.squaredNorm(), e2.squaredNorm());
  if (!(normal.norm() > kEdgeOnNormal * scale))
    normal = Vec3::UnitZ();
  else
    normal.normalize();
  if (normal.z() < 0) normal = -normal;
  return complete;
}

void check_tick(const Vec3& probe, double dt) {
  if (!probe.allFinite())
    throw ArgumentError(fmt::format("haptic probe position is not finite: ({}, {}, {})", probe.x(),
                                    probe.y(), probe.z()));
  if (probe.cwiseAbs().maxCoeff() > kMaxProbeCoordinate)
    throw ArgumentError(fmt::format(
        "haptic probe position ({:g}, {:g}, {:g}) is beyond {:g} view units: not a device "
        "position",
        probe.x(), probe.y(), probe.z(), kMaxProbeCoordinate));
  if (!std::isfinite(dt) || dt <= 0) throw ArgumentError("haptic tick length must be > 0");
}

void render_contact_force(const Vec3& probe, const Vec3* prev, double dt, bool barrier,
                          const ForceOptions& o, Contact& c) {
  Vec3 f = o.stiffness * (c.proxy - probe);
  if (prev && o.damping > 0) {
    const double vn = (probe - *prev).dot(c.normal) / dt;
    f -= o.damping * vn * c.normal;
  }
  // A barrier only pushes out (towards −normal): damping must not make it sticky.
  if (barrier && f.dot(c.normal) > 0) f.setZero();
  const double mag = f.norm();
  if (mag > o.max_force) {
    f *= o.max_force / mag;
    c.clamped = true;
  }
  c.force = f;
}

const Contact& ForceModel::tick(const Vec3& probe, double dt) {
  check_tick(probe, dt);
  Contact c;
  c.probe = probe;
  const Vec2 lateral = probe.head<2>();
  if (opt_.mode == Mode::kDynamic) {
    // §5 dynamic mode: displacement from the centre sets the velocity and direction.
    const double off = lateral.norm();
    const double speed = opt_.gain * std::max(0.0, off - opt_.dead_zone);
    if (speed > 0) {
      walker_.step(lateral * (speed * dt / off));
      refresh_frame();
    }
    c.speed = speed;
  }
  const bool within = opt_.mode == Mode::kDynamic || lateral.norm() <= opt_.radius;
  if (within) c.in_range = surface_under(lateral, c.surface, c.normal, c.at);
  if (c.in_range) {
    c.where.simplex = c.at.face;
    c.where.bary = c.at.bary;
    c.depth = (probe - c.surface).dot(c.normal);
    c.touching = opt_.constraint == Constraint::kCage || c.depth > 0;
  }
  c.proxy = probe;
  if (c.touching) {
    c.proxy = probe - c.depth * c.normal;
    render_contact_force(probe, have_prev_ ? &prev_probe_ : nullptr, dt,
                         opt_.constraint == Constraint::kBarrier, opt_, c);
  }
  prev_probe_ = probe;
  have_prev_ = true;
  c_ = c;
  return c_;
}

}  // namespace sw::haptics
