#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/walker.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw::walk {
namespace {

/// Forwards the walk's events to the frame tracker and records the path points in place.
struct TrackAndRecord final : WalkObserver {
  FrameTracker* tracker = nullptr;
  const WalkMesh* wm = nullptr;
  PointArray* path = nullptr;  // null: no path kept
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    tracker->crossed(f, i, g, j, at);
  }
  void reached(const SurfacePoint& p) override {
    tracker->reached(p);
    if (path) wm->point_into(p, path->grow(1));
  }
  void vertex_entered(Index f, const Vec2& in) override { tracker->vertex_entered(f, in); }
  void vertex_left(Index g, const Vec2& out) override { tracker->vertex_left(g, out); }
};

void check_simplex(const SimplicialComplex& c, const SimplexPoint& p) {
  const int k = c.simplex_dimension();
  if (p.simplex < 0 || p.simplex >= c.num_simplices())
    throw ArgumentError(
        fmt::format("simplex {} out of range 0..{}", p.simplex, c.num_simplices() - 1));
  if (p.bary.size() != k + 1)
    throw ArgumentError(fmt::format("a point of a {}-simplex needs {} barycentrics", k, k + 1));
  if (!p.bary.allFinite() || !(p.bary.sum() > 0))
    throw ArgumentError("barycentrics must be finite with a positive sum");
}

/// Path points a walker has room for before its path grows (a step records a few).
constexpr size_t kReservedPath = 64;

CurveWalkOptions curve_options(const WalkerOptions& o) {
  CurveWalkOptions c;
  c.mode = o.curve_mode;
  c.frenet = o.frenet;
  c.nd_choice = o.nd_choice;
  c.record_path = true;
  c.record_transitions = o.record_transitions;
  c.max_crossings = o.max_crossings;
  return c;
}

/// The curve walker already follows these options (Screen2D implies Frenet there).
bool same_curve_options(const CurveWalkOptions& have, const CurveWalkOptions& want) {
  const bool frenet = want.frenet || want.mode == CurveMode::kScreen2D;
  return have.mode == want.mode && have.frenet == frenet && have.nd_choice == want.nd_choice &&
         have.record_transitions == want.record_transitions &&
         have.max_crossings == want.max_crossings;
}

}  // namespace

Walker::Walker(const WalkMesh& wm, const SurfacePoint& start, const Vec2& heading,
               WalkerOptions opt, const TangentField* tangents, const VertexFrames* frames)
    : k_(2), mesh_(&wm.mesh()), wm_(&wm), tangents_(tangents), vframes_(frames), opt_(opt) {
  if (start.face < 0 || start.face >= wm.num_faces())
    throw ArgumentError("walker: start face out of range");
  if (!heading.allFinite() || heading.norm() == 0)
    throw ArgumentError("walker: heading must be nonzero");
  if (opt.mode == FrameMode::kSmooth && !tangents)
    throw ArgumentError("walker: smooth mode needs tangent frames");
  if (opt.mode == FrameMode::kFrames && (!frames || frames->simplex_dimension() != 2))
    throw ArgumentError("walker: vertex-frame mode needs the surface's vertex frames");
  s_.walk.at = SurfacePoint{start.face, normalized_bary(start.bary)};
  s_.walk.direction = heading.normalized();
  s_.walk.reference = Vec2(1, 0);
  s_.frame = ViewFrame{face_frame(wm, start.face), wm.point(s_.walk.at)};
  start_in_mode();
  reset_holonomy();
}

Walker::Walker(const SimplicialComplex& curve, const SimplexPoint& start, WalkerOptions opt,
               const VertexFrames* frames)
    : k_(1), mesh_(&curve), vframes_(frames), opt_(opt) {
  if (curve.simplex_dimension() != 1) throw ArgumentError("walker: the complex is not a curve");
  if (opt.mode == FrameMode::kSmooth)
    throw ArgumentError("walker: smooth mode is for surfaces; curves have facet and frames");
  if (opt.mode == FrameMode::kFrames && (!frames || frames->simplex_dimension() != 1))
    throw ArgumentError("walker: vertex-frame mode needs the curve's vertex frames");
  s_.curve.emplace(curve, curve_options(opt));
  path_ = PointArray(curve.ambient_dimension());
  path_.reserve(kReservedPath);
  place(start);
}

Walker::Walker(const VolumeWalker& volume, const SimplexPoint& start, WalkerOptions opt)
    : k_(3), mesh_(&volume.complex()), volume_(&volume), opt_(opt) {
  path_ = PointArray(volume.complex().ambient_dimension());
  path_.reserve(kReservedPath);
  scratch_.setZero(volume.complex().ambient_dimension());
  place(start);
}

void Walker::fetch_fields(FrameMode m) {
  if (!walkable_) return;
  if (k_ == 2 && m != FrameMode::kFacet && !tangents_) tangents_ = &walkable_->tangents();
  if (k_ <= 2 && m == FrameMode::kFrames && !vframes_) vframes_ = &walkable_->vertex_frames();
}

void Walker::set_options(const WalkerOptions& o) {
  fetch_fields(o.mode);
  if (k_ == 2 && o.mode == FrameMode::kSmooth && !tangents_)
    throw ArgumentError("walker: smooth mode needs tangent frames");
  if (k_ == 1 && o.mode == FrameMode::kSmooth)
    throw ArgumentError("walker: smooth mode is for surfaces; curves have facet and frames");
  if (k_ <= 2 && o.mode == FrameMode::kFrames && (!vframes_ || vframes_->simplex_dimension() != k_))
    throw ArgumentError("walker: vertex-frame mode needs this complex's vertex frames");
  if (k_ == 1) {
    const CurveWalkOptions c = curve_options(o);
    if (!same_curve_options(s_.curve->options(), c)) s_.curve->set_options(c);  // P stays
  }
  const bool changed = o.mode != opt_.mode;
  opt_ = o;
  drag_valid_ = false;
  if (k_ == 1) {
    if (o.mode == FrameMode::kFrames)
      curve_vertex_frame();
    else
      sync_curve_frame();
  } else if (k_ == 2 && changed) {
    if (o.mode == FrameMode::kFacet) {
      // Back to the maximal projection of the current face, the heading kept on screen.
      Mat f = face_frame(*wm_, s_.walk.at.face);
      align_view(s_.frame.rotation, f);
      s_.frame.rotation = f;
    } else {
      start_in_mode();
    }
  }
}

void Walker::restore(const State& s) {
  s_ = s;
  drag_valid_ = false;
  // A saved curve walker carries the options of its time; the walk goes on with today's.
  if (k_ == 1 && !same_curve_options(s_.curve->options(), curve_options(opt_)))
    s_.curve->set_options(curve_options(opt_));
}

void Walker::sync_curve_frame() {
  s_.frame.rotation = s_.curve->frame().rotation;
  s_.frame.origin = s_.curve->frame().origin;  // the curve walker keeps P there
}

void Walker::curve_vertex_frame() {
  vframes_->curve_frame_at(s_.curve->segment(), s_.curve->parameter(), s_.frame.rotation);
  // Row x along the forward tangent (curve.hpp's convention): a half-turn in x–y if needed.
  if (s_.frame.rotation.row(0).dot(s_.curve->tangent()) < 0) {
    s_.frame.rotation.row(0) *= -1.0;
    s_.frame.rotation.row(1) *= -1.0;
  }
  s_.frame.origin = s_.curve->point();
}

void Walker::start_in_mode() {
  if (opt_.mode == FrameMode::kSmooth) {  // start in the interpolated tangent plane (§4)
    FrameTracker t(*wm_, s_.frame, opt_.mode, opt_.strategy, tangents_);
    t.reached(s_.walk.at);
    s_.frame = t.frame();
  } else if (opt_.mode == FrameMode::kFrames) {  // the vertex frame, heading kept (§4)
    Mat f;
    vframes_->frame_at(s_.walk.at, f);
    align_view(s_.frame.rotation, f);
    s_.frame.rotation = f;
  }
}

void Walker::place(const SimplexPoint& p) {
  check_simplex(*mesh_, p);
  drag_valid_ = false;
  last_.clear();
  last_curve_.clear();
  path_.clear();
  s_.stats = WalkStats{};
  if (k_ == 1) {
    CurveStart st;
    st.segment = p.simplex;
    st.t = std::clamp(p.bary[1] / p.bary.sum(), 0.0, 1.0);
    s_.curve->reset(st);
    if (opt_.mode == FrameMode::kFrames)
      curve_vertex_frame();
    else
      sync_curve_frame();
    return;
  }
  if (k_ == 3) {
    VolumeStart st;
    st.tet = p.simplex;
    st.barycentric = Vec4(p.bary[0], p.bary[1], p.bary[2], p.bary[3]);
    st.direction = volume_->basis(p.simplex).col(0);
    s_.volume = volume_->start(st);
    // start() puts the direction on row x; the controller walks forward along screen up.
    rotate_rows(s_.volume.frame.rotation, 0, 1, -M_PI / 2);
    return;
  }
  if (wm_->degenerate(p.simplex))
    throw ArgumentError(fmt::format("face {} is degenerate", p.simplex));
  s_.walk.at = SurfacePoint{p.simplex, normalized_bary(Vec3(p.bary[0], p.bary[1], p.bary[2]))};
  s_.frame = ViewFrame{face_frame(*wm_, p.simplex), wm_->point(s_.walk.at)};
  start_in_mode();
  s_.walk.direction = Vec2(0, 1);
  s_.walk.reference = Vec2(0, 1);
  reset_holonomy();
}

const ViewFrame& Walker::frame() const {
  return k_ == 3 ? s_.volume.frame : s_.frame;
}

SimplexPoint Walker::where() const {
  SimplexPoint p;
  if (k_ == 1) {
    p.simplex = s_.curve->segment();
    p.bary = Vec2(1 - s_.curve->parameter(), s_.curve->parameter());
  } else if (k_ == 3) {
    p.simplex = s_.volume.tet;
    p.bary = s_.volume.bary;
  } else {
    p.simplex = s_.walk.at.face;
    p.bary = s_.walk.at.bary;
  }
  return p;
}

Vec Walker::point() const {
  if (k_ == 1) return s_.curve->point();
  if (k_ == 3) return volume_->point(s_.volume.tet, s_.volume.bary);
  return wm_->point(s_.walk.at);
}

Vec Walker::direction() const {
  if (k_ == 1) return s_.curve->tangent();
  if (k_ == 3) return s_.volume.direction;
  return wm_->lift(s_.walk.at.face, s_.walk.direction);
}

Vec2 Walker::screen_direction() const {
  const Vec v = frame().rotation * direction();
  Vec2 d(v(0), v(1));
  return d.norm() > 0 ? Vec2(d.normalized()) : d;
}

namespace {

/// A face whose layout axes' screen images span less than this (|det| of the 2×2 map, unit
/// axes) is seen edge-on: the heading's screen direction says nothing, and the screen
/// direction is projected onto the face instead.
constexpr double kEdgeOnScreen = 1e-9;

/// Columns: the screen images (frame rows x, y) of face f's layout axes, without allocating.
Eigen::Matrix2d layout_to_screen(const WalkMesh& wm, const Mat& frame, Index f) {
  const auto s = wm.mesh().simplex(f);
  const WalkMesh::Record& l = wm.record(f);
  const int n = wm.dimension();
  Eigen::Matrix2d m;
  for (int r = 0; r < 2; ++r) {
    const double p0 = frame.row(r).dot(Eigen::Map<const Vec>(wm.mesh().position_ptr(s[0]), n));
    const double p1 = frame.row(r).dot(Eigen::Map<const Vec>(wm.mesh().position_ptr(s[1]), n));
    const double p2 = frame.row(r).dot(Eigen::Map<const Vec>(wm.mesh().position_ptr(s[2]), n));
    m(r, 0) = (p1 - p0) / l.l;
    m(r, 1) = (p2 - p0 - l.x2 * m(r, 0)) / l.y2;
  }
  return m;
}

/// The signed angle from unit-ish a to b in the plane (positive counter-clockwise).
double angle_from(const Vec2& a, const Vec2& b) {
  return sw::math::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

void Walker::steer(const Vec2& d) {
  Vec2& h = s_.walk.direction;
  const Eigen::Matrix2d m = layout_to_screen(*wm_, s_.frame.rotation, s_.walk.at.face);
  const double det = m.determinant();
  if (!(std::abs(det) > kEdgeOnScreen)) drag_valid_ = false;
  if (!drag_valid_) {
    // Nothing to turn from: the heading's screen direction in the current frame.
    const Vec2 shown = m * h;
    if (!(std::abs(det) > kEdgeOnScreen) || !(shown.norm() > 0)) {
      const Vec2 p = m.transpose() * d;  // the screen direction projected onto the face
      if (p.norm() > 0) h = p.normalized();
      return;  // the next step starts from the screen direction again
    }
    drag_ = shown.normalized();
    drag_valid_ = true;
  }
  // The heading turns in the surface by the angle the controller turned on screen since the
  // last step (mirrored where the layout is seen mirrored): a straight drag keeps it, so the
  // walk is the straightest geodesic whatever the view frame does between steps.
  const double phi = angle_from(drag_, d);
  drag_ = d;
  if (phi == 0) return;
  const double a = det < 0 ? -phi : phi, c = sw::math::cos(a), sn = sw::math::sin(a);
  h = Vec2(c * h.x() - sn * h.y(), sn * h.x() + c * h.y()).normalized();
}

void Walker::set_direction(const Vec2& screen_dir) {
  if (k_ != 2 || !screen_dir.allFinite() || screen_dir.norm() == 0) return;
  drag_valid_ = false;  // from the heading's screen direction now
  steer(screen_dir.normalized());
}

void Walker::turn_heading(double radians) {
  if (k_ == 1) return;
  rotate_rows(k_ == 3 ? s_.volume.frame.rotation : s_.frame.rotation, 0, 1, radians);
  drag_valid_ = false;
}

void Walker::set_rotation(const Mat& r) {
  const int n = mesh_->ambient_dimension();
  if (r.rows() != n || r.cols() != n)
    throw ArgumentError(fmt::format("rotation must be {}×{}", n, n));
  if (k_ == 1) return;
  (k_ == 3 ? s_.volume.frame.rotation : s_.frame.rotation) = r;
  drag_valid_ = false;
}

StopReason Walker::step(const Vec2& dx) {
  if (k_ == 3) return step3(Vec3(dx.x(), dx.y(), 0));
  if (!dx.allFinite()) throw ArgumentError("walker: step must be finite");
  check_budget(Vec3(dx.x(), dx.y(), 0));
  if (k_ == 2) return step_surface(dx);
  last_.clear();
  last_curve_.clear();
  last_start_ = s_.frame.origin;  // P (assigned in place: no allocation)
  const double len = control_sign(opt_.control) * dx.x();
  if (len == 0) {
    path_.clear();
    if (opt_.record_path) path_.push_back(point());
    return StopReason::kLength;
  }
  CurveWalkResult& r = curve_step_;
  s_.curve->walk(len, r);
  if (opt_.record_path) path_ = r.path.points;  // copied into path_'s storage
  if (opt_.mode == FrameMode::kFrames) {
    curve_vertex_frame();  // continuous: nothing to animate
  } else {
    sync_curve_frame();
    if (opt_.record_transitions) last_curve_ = s_.curve->last_transitions();
  }
  s_.stats.walked += std::abs(r.length);
  s_.stats.crossings += r.crossings;
  s_.stats.stopped = r.stopped;
  return r.stopped;
}

StopReason Walker::step3(const Vec3& dx_in) {
  if (k_ != 3) return step(Vec2(dx_in.x(), dx_in.y()));
  if (!dx_in.allFinite()) throw ArgumentError("walker: step must be finite");
  check_budget(dx_in);
  last_.clear();
  path_.clear();
  volume_->point_into(s_.volume.tet, s_.volume.bary, last_start_);  // P before the step
  if (opt_.record_path) path_.push_back(last_start_);
  const Vec3 dx = control_sign(opt_.control) * dx_in;
  const double len = dx.norm();
  if (!(len > 0)) return StopReason::kLength;
  // Rows x, y, z of the frame span the current tetrahedron, so the controller displacement
  // maps straight to a direction in it; re-projected so round-off never leaves it.
  const Mat& r = s_.volume.frame.rotation;
  Vec& amb = scratch_;
  amb.noalias() =
      dx[0] * r.row(0).transpose() + dx[1] * r.row(1).transpose() + dx[2] * r.row(2).transpose();
  const Eigen::Map<const Mat> q = volume_->basis(s_.volume.tet);
  Vec3 local;
  local.noalias() = q.transpose() * amb;
  amb.noalias() = q * local;
  if (!(amb.norm() > 0)) return StopReason::kLength;
  s_.volume.direction = amb / amb.norm();
  VolumeWalkOptions vo;
  vo.record_path = opt_.record_path;
  vo.max_crossings = opt_.max_crossings;
  VolumeWalkResult& res = volume_step_;
  volume_->advance(s_.volume, len, vo, res, volume_work_,
                   opt_.record_transitions ? &last_ : nullptr);
  if (opt_.record_path)
    for (size_t i = 1; i < res.path.size(); ++i) path_.push_back(res.path[i]);
  s_.stats.walked += res.length;
  s_.stats.crossings += res.crossings;
  s_.stats.vertex_hits += res.vertex_hits;
  s_.stats.stopped = res.stopped;
  return res.stopped;
}

StopReason Walker::step_surface(const Vec2& dx_in) {
  last_.clear();
  path_.clear();
  last_start_.resize(wm_->dimension());
  wm_->point_into(s_.walk.at, last_start_.data());
  const Vec2 dx = control_sign(opt_.control) * dx_in;
  const double len = dx.norm();
  if (opt_.record_path) {
    if (path_.dimension() != wm_->dimension()) path_ = PointArray(wm_->dimension());
    wm_->point_into(s_.walk.at, path_.grow(1));
  }
  if (len == 0) return StopReason::kLength;
  const Vec2 d = dx / len;
  steer(d);
  if (!tracker_ || tracker_->mode() != opt_.mode || tracker_->strategy() != opt_.strategy)
    tracker_.emplace(*wm_, s_.frame, opt_.mode, opt_.strategy, tangents_, vframes_);
  else
    tracker_->restart(s_.frame);
  FrameTracker& tracker = *tracker_;
  tracker.record_transitions(opt_.record_transitions);
  WalkOptions wo;
  wo.boundary = opt_.boundary;
  wo.non_manifold = opt_.non_manifold;
  wo.max_crossings = opt_.max_crossings;
  TrackAndRecord obs;
  obs.tracker = &tracker;
  obs.wm = wm_;
  obs.path = opt_.record_path ? &path_ : nullptr;
  walk(*wm_, s_.walk, len, wo, &obs, s_.stats);
  s_.frame.rotation = tracker.frame().rotation;  // same sizes: copies, no allocation
  // P = the end point (WalkMesh::point's sum, in place).
  s_.frame.origin.resize(wm_->dimension());
  wm_->point_into(s_.walk.at, s_.frame.origin.data());
  if (opt_.record_transitions) last_ = std::move(tracker.transitions());
  return s_.stats.stopped;
}

bool Walker::transition_frame(double t, Mat& out) const {
  if (k_ == 1 && !last_curve_.empty()) {
    const double m = double(last_curve_.size());
    const size_t k = std::min(last_curve_.size() - 1, size_t(std::max(0.0, t * m)));
    out = last_curve_[k].frame_at(std::clamp(t * m - double(k), 0.0, 1.0));
    return true;
  }
  if (last_.empty()) return false;
  const double m = double(last_.size());
  const size_t k = std::min(last_.size() - 1, size_t(std::max(0.0, t * m)));
  out = last_[k].frame_at(std::clamp(t * m - double(k), 0.0, 1.0));
  return true;
}

bool Walker::transition_view(double t, ViewFrame& out) const {
  const size_t m = k_ == 1 ? last_curve_.size() : last_.size();
  if (m == 0) return false;
  // Phases 0, 2, …, 2m: translations (P → pivot_0 → … → pivot_{m−1} → P'); odd phases:
  // the rotations, each about its pivot (§2, §3).
  const double phases = double(2 * m + 1);
  const double x = std::clamp(t, 0.0, 1.0) * phases;
  const size_t ph = std::min(size_t(x), 2 * m);
  const double s = std::clamp(x - double(ph), 0.0, 1.0);
  auto pivot = [&](size_t k) -> Vec {
    return k_ == 1 ? Vec(mesh_->position(last_curve_[k].vertex)) : last_[k].pivot;
  };
  auto before = [&](size_t k) -> const Mat& {
    return k_ == 1 ? last_curve_[k].before : last_[k].before;
  };
  const size_t k = ph / 2;
  if (ph % 2 == 1) {
    out.rotation = k_ == 1 ? last_curve_[k].frame_at(s) : last_[k].frame_at(s);
    out.origin = pivot(k);
    return true;
  }
  const Vec from = k == 0 ? last_start_ : pivot(k - 1);
  const Vec to = k == m ? frame().origin : pivot(k);
  out.rotation = k == m ? frame().rotation : before(k);
  out.origin = from + s * (to - from);
  return true;
}

FamilyResult Walker::family(FamilyOptions opt) const {
  if (k_ != 2) return {};
  // Centred on screen up, the direction a drag upwards walks.
  const Mat& r = s_.frame.rotation;
  const Vec up = r.row(1).transpose();
  const Vec2 d = wm_->project(s_.walk.at.face, up);
  if (!(d.norm() > 0)) return {};
  opt.trace.walk.boundary = opt_.boundary;
  opt.trace.walk.non_manifold = opt_.non_manifold;
  if (walkable_) {  // the whole family is held to the budget, before and after walking
    FamilyRequest f;
    f.trace.start.simplex = s_.walk.at.face;
    f.trace.start.barycentric = {s_.walk.at.bary[0], s_.walk.at.bary[1], s_.walk.at.bary[2]};
    const Vec amb = wm_->lift(s_.walk.at.face, d.normalized());
    f.trace.direction.direction.assign(amb.data(), amb.data() + amb.size());
    f.trace.length = opt.trace.length;
    f.trace.max_crossings = opt_.max_crossings;
    f.trace.settings.boundary = opt_.boundary;
    f.trace.settings.non_manifold = opt_.non_manifold;
    f.kind = opt.kind;
    f.count = opt.count;
    f.spread_deg = opt.spread_deg;
    f.spacing = opt.spacing;
    walkable_->check_budget(f);
    const long long per_member = opt.trace.walk.max_crossings;
    opt.trace.walk.max_crossings = std::min(per_member, opt_.max_crossings);
  }
  FamilyResult fr = trace_family(*wm_, s_.walk.at, d.normalized(), opt, tangents_, vframes_);
  if (walkable_ && fr.crossings >= opt_.max_crossings) {
    double walked = 0;
    for (const TraceResult& p : fr.paths) walked += p.length;
    throw budget_reached(fr.crossings, walked, double(opt.count) * opt.trace.length,
                         opt_.max_crossings, "this family", walkable_->spell("max-crossings"));
  }
  return fr;
}

void Walker::check_budget(const Vec3& dx, const char* what) const {
  if (!walkable_) return;
  const double len = k_ == 1 ? std::abs(dx.x()) : k_ == 2 ? dx.head<2>().norm() : dx.norm();
  const double estimate = walkable_->crossing_density() * len;
  if (!(estimate > double(opt_.max_crossings))) return;
  WalkSettings s;
  if (k_ == 2) s.boundary = opt_.boundary, s.non_manifold = opt_.non_manifold;
  if (walkable_->may_stop_early(s) && step_fits(dx)) return;
  throw over_budget(estimate, opt_.max_crossings, fmt::format("{} of length {:.6g}", what, len),
                    walkable_->spell("max-crossings"));
}

bool Walker::step_fits(const Vec3& dx_in) const {
  const double sign = control_sign(opt_.control);
  const Mat& r = frame().rotation;
  if (k_ == 1) {
    CurveWalker c = *s_.curve;
    CurveWalkOptions o = c.options();
    o.record_path = o.record_frames = o.record_transitions = false;
    o.max_crossings = opt_.max_crossings;
    c.set_options(o);
    CurveWalkResult res;
    c.walk(sign * dx_in.x(), res);
    return res.stopped != StopReason::kMaxCrossings;
  }
  if (k_ == 2) {
    WalkState st = s_.walk;
    const Vec amb = sign * (dx_in.x() * r.row(0).transpose() + dx_in.y() * r.row(1).transpose());
    const Vec2 d = wm_->project(st.at.face, amb);
    if (d.norm() > 1e-14) st.direction = d.normalized();
    WalkOptions wo;
    wo.boundary = opt_.boundary;
    wo.non_manifold = opt_.non_manifold;
    wo.max_crossings = opt_.max_crossings;
    WalkStats stats;
    walk(*wm_, st, dx_in.head<2>().norm(), wo, nullptr, stats);
    return stats.stopped != StopReason::kMaxCrossings;
  }
  VolumeState st = s_.volume;
  const Vec3 dx = sign * dx_in;
  const Eigen::Map<const Mat> q = volume_->basis(st.tet);
  const Vec amb = q * (q.transpose() * (r.topRows(3).transpose() * dx));
  if (!(amb.norm() > 0)) return true;
  st.direction = amb / amb.norm();
  VolumeWalkOptions vo;
  vo.record_path = false;
  vo.max_crossings = opt_.max_crossings;
  return volume_->advance(st, dx.norm(), vo).stopped != StopReason::kMaxCrossings;
}

double Walker::holonomy_angle() const {
  if (k_ != 2 || s_.walk.at.face != s_.loop_face) return std::numeric_limits<double>::quiet_NaN();
  return signed_angle(s_.loop_reference, s_.walk.reference);
}

void Walker::reset_holonomy() {
  s_.loop_face = s_.walk.at.face;
  s_.loop_reference = s_.walk.reference;
}

}  // namespace sw::walk
