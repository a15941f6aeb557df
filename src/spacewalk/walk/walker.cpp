#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/walker.hpp>

#include <cmath>
#include <limits>

namespace sw::walk {

Walker::Walker(const WalkMesh& wm, const SurfacePoint& start, const Vec2& heading,
               WalkerOptions opt, const TangentField* tangents)
    : wm_(&wm), tangents_(tangents), opt_(opt) {
  if (start.face < 0 || start.face >= wm.num_faces())
    throw ArgumentError("walker: start face out of range");
  if (!heading.allFinite() || heading.norm() == 0)
    throw ArgumentError("walker: heading must be nonzero");
  if (opt.mode == FrameMode::smooth && !tangents)
    throw ArgumentError("walker: smooth mode needs tangent frames");
  s_.walk.at = SurfacePoint{start.face, normalized_bary(start.bary)};
  s_.walk.direction = heading.normalized();
  s_.walk.reference = Vec2(1, 0);
  s_.frame = ViewFrame{face_frame(wm, start.face), wm.point(s_.walk.at)};
  if (opt.mode == FrameMode::smooth) {
    FrameTracker t(wm, s_.frame, opt.mode, opt.strategy, tangents);
    t.reached(s_.walk.at);
    s_.frame = t.frame();
  }
  reset_holonomy();
}

void Walker::set_options(const WalkerOptions& o) {
  if (o.mode == FrameMode::smooth && !tangents_)
    throw ArgumentError("walker: smooth mode needs tangent frames");
  opt_ = o;
}

Vec2 Walker::screen_direction() const {
  const Vec v = s_.frame.rotation * direction();
  Vec2 d(v(0), v(1));
  return d.norm() > 0 ? Vec2(d.normalized()) : d;
}

void Walker::set_direction(const Vec2& screen_dir) {
  if (!screen_dir.allFinite() || screen_dir.norm() == 0) return;
  // Ambient direction Rᵀ (dx, dy, 0, …): the first two frame rows (scratch_ is reused).
  const Mat& r = s_.frame.rotation;
  scratch_.resize(r.cols());
  scratch_.noalias() =
      screen_dir.x() * r.row(0).transpose() + screen_dir.y() * r.row(1).transpose();
  const Vec2 d = wm_->project(s_.walk.at.face, scratch_);
  if (d.norm() > 1e-14) s_.walk.direction = d.normalized();
}

StopReason Walker::step(const Vec2& dx_in) {
  last_.clear();
  const Vec2 dx = control_sign(opt_.control) * dx_in;
  const double len = dx.norm();
  if (!std::isfinite(len)) throw ArgumentError("walker: step must be finite");
  if (len == 0) return StopReason::length;
  set_direction(dx);
  if (!tracker_ || tracker_->mode() != opt_.mode || tracker_->strategy() != opt_.strategy)
    tracker_.emplace(*wm_, s_.frame, opt_.mode, opt_.strategy, tangents_);
  else
    tracker_->restart(s_.frame);
  FrameTracker& tracker = *tracker_;
  tracker.record_transitions(opt_.record_transitions);
  WalkOptions wo;
  wo.boundary = opt_.boundary;
  wo.non_manifold = opt_.non_manifold;
  walk(*wm_, s_.walk, len, wo, &tracker, s_.stats);
  s_.frame.rotation = tracker.frame().rotation;  // same sizes: copies, no allocation
  // P = the end point (WalkMesh::point's sum, in place).
  const auto sx = wm_->mesh().simplex(s_.walk.at.face);
  s_.frame.origin.setZero(wm_->dimension());
  for (int i = 0; i < 3; ++i) s_.frame.origin += s_.walk.at.bary[i] * wm_->mesh().position(sx[i]);
  if (opt_.record_transitions) last_ = std::move(tracker.transitions());
  return s_.stats.stopped;
}

double Walker::holonomy_angle() const {
  if (s_.walk.at.face != s_.loop_face) return std::numeric_limits<double>::quiet_NaN();
  return signed_angle(s_.loop_reference, s_.walk.reference);
}

void Walker::reset_holonomy() {
  s_.loop_face = s_.walk.at.face;
  s_.loop_reference = s_.walk.reference;
}

}  // namespace sw::walk
