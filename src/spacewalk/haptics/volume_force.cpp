#include <spacewalk/haptics/volume_force.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/detail/development.hpp>

#include <fmt/format.h>

#include <cmath>

namespace sw::haptics {

namespace {
// Alternating projections onto the boundary facets met at an edge or vertex: enough passes to
// land in the corner's cone for the dihedral angles of a tetrahedral mesh (exact after one
// pass for a single facet or perpendicular facets).
constexpr int kCornerPasses = 8;
// Checks of the proxy per tick (each may add a facet: an edge, then a corner).
constexpr int kSlides = 3;
// Normals closer than this (1 − cos) are one constraint (the same plane met twice).
constexpr double kSameNormal = 1e-12;
}  // namespace

void validate_volume(const ForceOptions& o) {
  validate(o);
  if (o.constraint == Constraint::kCage)
    throw ArgumentError(
        "haptic constraint cage: a 3-manifold fills the projection volume, so there is no "
        "surface to hold the probe to; use barrier (its boundary is felt)");
}

VolumeForceModel::VolumeForceModel(const walk::VolumeWalker& vw, const walk::SimplexPoint& start,
                                   const ForceOptions& opt)
    : vw_(&vw),
      opt_(opt),
      walker_(vw, start, opt.walker),
      dev_(std::make_unique<detail::Development>()) {
  validate_volume(opt_);
}

VolumeForceModel::~VolumeForceModel() = default;

void VolumeForceModel::set_options(const ForceOptions& o) {
  validate_volume(o);
  walker_.set_options(o.walker);
  opt_ = o;
}

void VolumeForceModel::set_frame(const ViewFrame& f) {
  const int n = vw_->complex().ambient_dimension();
  if (f.dimension() != n || f.rotation.rows() != n || f.rotation.cols() != n)
    throw ArgumentError("haptic frame: dimension differs from the mesh's");
  walker_.set_rotation(f.rotation);
  have_prev_ = false;
}

double VolumeForceModel::walk_towards(const Vec3& offset, Vec3& point, walk::SimplexPoint& where) {
  faces_ = 0;
  return walk_from_p(offset, point, where);
}

void VolumeForceModel::use_development(bool on) {
  develop_ = on;
  dev_->clear();
}

double VolumeForceModel::walk_from_p(const Vec3& offset, Vec3& point, walk::SimplexPoint& where) {
  stopped_ = walk::StopReason::kLength;
  const walk::SimplexPoint p = walker_.where();
  const double len = offset.norm();
  where = p;
  point.setZero();
  if (!(len > 0)) return 0;
  const ViewFrame& f = walker_.frame();
  const Vec3 u = offset / len;
  const Vec4 pb(p.bary[0], p.bary[1], p.bary[2], p.bary[3]);
  if (develop_) {
    dev_->root(*vw_, p.simplex, pb, f.origin, f.rotation);
    const detail::Development::Line l = dev_->line(u, len);
    if (l.result != detail::Development::Result::kUnsure) {
      ++lines_.developed;
      scratch_.tet = l.tet;
      scratch_.bary = l.bary;
      where.simplex = l.tet;
      where.bary = l.bary;
      point = l.length * u;
      if (l.result == detail::Development::Result::kLength) return len;
      stopped_ = walk::StopReason::kBoundary;
      add_constraint(point, l.normal);
      return l.length;
    }
  }
  ++lines_.walked;
  scratch_.tet = p.simplex;
  scratch_.bary = pb;
  scratch_.frame = f;
  scratch_.prev_w.resize(0);
  scratch_.rotations_since = 0;
  scratch_.direction.noalias() = f.rotation.topRows(3).transpose() * u;
  scratch_.direction.normalize();
  walk::VolumeWalkOptions wo;
  wo.record_path = false;
  wo.align_hidden = false;  // only rows x, y, z are read back
  const walk::VolumeWalkResult r = vw_->advance(scratch_, len, wo);
  stopped_ = r.stopped;
  where.simplex = scratch_.tet;
  where.bary = scratch_.bary;
  point = r.length * u;  // the controller direction keeps its view coordinates (development)
  if (r.stopped == walk::StopReason::kLength) return len;
  if (r.stopped == walk::StopReason::kBoundary) collect(point, u);
  return r.length;
}

void VolumeForceModel::add_constraint(const Vec3& at, const Vec3& n) {
  for (int j = 0; j < faces_; ++j)
    if (1 - normals_[j].dot(n) < kSameNormal && std::abs((at - points_[j]).dot(n)) < kSameNormal)
      return;
  if (faces_ == kMaxConstraints) return;
  normals_[faces_] = n;
  points_[faces_++] = at;
}

void VolumeForceModel::collect(const Vec3& at, const Vec3& approach) {
  const Mat& rot = scratch_.frame.rotation;
  bool found = false;
  for (int i = 0; i < 4; ++i)
    if (scratch_.bary[i] == 0 && vw_->complex().neighbor(scratch_.tet, i) == kBoundary) {
      const Vec3 n = rot.topRows(3) * vw_->outward_normal(scratch_.tet, i);
      if (n.norm() > 0) add_constraint(at, n.normalized()), found = true;
    }
  if (!found)
    add_constraint(at, approach);  // a boundary edge/vertex reached from an inner tetrahedron
}

Vec3 VolumeForceModel::project(const Vec3& probe) const {
  Vec3 proxy = probe;
  for (int pass = 0; pass < (faces_ == 1 ? 1 : kCornerPasses); ++pass)
    for (int i = 0; i < faces_; ++i) {
      const double d = (proxy - points_[i]).dot(normals_[i]);
      if (d > 0) proxy -= d * normals_[i];
    }
  return proxy;
}

const Contact& VolumeForceModel::tick(const Vec3& probe, double dt) {
  check_tick(probe, dt);
  Contact c;
  c.probe = probe;
  c.proxy = probe;
  c.normal = Vec3::Zero();
  const double off = probe.norm();
  if (opt_.mode == Mode::kDynamic) {
    // §5 dynamic mode with the 3-DOF controller: the offset sets velocity and direction.
    const double speed = opt_.gain * std::max(0.0, off - opt_.dead_zone);
    if (speed > 0) walker_.step3(probe * (speed * dt / off));
    c.speed = speed;
  }
  c.in_range = opt_.mode == Mode::kDynamic || off <= opt_.radius;
  if (c.in_range) {
    const double l = walk_towards(probe, c.surface, c.where);
    if (faces_ > 0 && l < off) {
      // God-object: the probe projected back onto the boundary facet met at B. Where that
      // foot is not reachable from P in a straight line (beyond a convex edge or corner of
      // the boundary), the facet met on the way is one more constraint, and so on.
      Vec3 proxy = project(probe);
      for (int pass = 0; pass < kSlides; ++pass) {
        const int before = faces_;
        Vec3 at;
        walk::SimplexPoint w;
        walk_from_p(proxy, at, w);
        if (faces_ == before) break;  // reached, or stopped on a facet already held
        proxy = project(probe);
      }
      c.where.simplex = scratch_.tet;
      c.where.bary = scratch_.bary;
      const Vec3 pen = probe - proxy;
      c.depth = pen.norm();
      if (c.depth > 0) {
        c.touching = true;
        c.proxy = proxy;
        c.normal = pen / c.depth;
      }
    }
  }
  // The boundary is a barrier: it only pushes back inside (against the outward normal).
  if (c.touching)
    render_contact_force(probe, have_prev_ ? &prev_probe_ : nullptr, dt, true, opt_, c);
  prev_probe_ = probe;
  have_prev_ = true;
  c_ = c;
  return c_;
}

}  // namespace sw::haptics
