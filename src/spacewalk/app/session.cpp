// The viewer's state machine (see session.hpp). Surfaces are walked with the walker engine
// (walk/surface.hpp), curves with the curve walker (walk/curve.hpp) and 3-manifolds with the
// volume walker (walk/volume.hpp); the view frame is
// the accumulated hinge rotation of §3 and each transition is animated along the SO(N)
// geodesic between the frames before and after the step (θ(t) = tθ, walk/rotation.hpp).
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/rolling_ball.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/volume.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace sw::app {
namespace {

using json = nlohmann::json;
constexpr size_t kMaxTrailPoints = 200000;

// ------------------------------------------------------------------ surfaces

// Forwards the walk's events to the walker's FrameTracker (facet_transition per crossing:
// Eq. (1) and the N-D strategies of §3; or the smooth tangent-plane rotation of §4) and
// records the path points for the trail.
struct TrackAndRecord : walk::WalkObserver {
  walk::FrameTracker* tracker;
  const walk::WalkMesh* wm;
  std::vector<Vec>* path;
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override {
    tracker->crossed(f, i, g, j, at);
  }
  void reached(const walk::SurfacePoint& p) override {
    tracker->reached(p);
    if (path) path->push_back(wm->point(p));
  }
};

class SurfaceMover : public Mover {
 public:
  explicit SurfaceMover(std::shared_ptr<const walk::WalkMesh> wm) : wm_(std::move(wm)) {
    const auto& c = wm_->mesh();
    centroid_ = Vec::Zero(c.ambient_dimension());
    for (Index v = 0; v < c.num_vertices(); ++v) centroid_ += c.position(v);
    centroid_ /= std::max<Index>(c.num_vertices(), 1);
    place(0, Vec3::Constant(1.0 / 3));
  }
  void step(const Vec& dx) override {
    last_.clear();
    transitions_.clear();
    const double len = dx.head(2).norm();
    last_.push_back(point());
    if (len <= 0) return;
    // The controller displacement is in screen units: rows x, y of the frame span the
    // current facet (maximal projection), so it maps to a direction on the facet directly.
    Vec amb =
        dx[0] * frame_.rotation.row(0).transpose() + dx[1] * frame_.rotation.row(1).transpose();
    Vec2 d = wm_->project(st_.at.face, amb);
    if (d.norm() <= 0) return;
    st_.direction = d.normalized();
    walk::FrameTracker tracker(*wm_, frame_, mode_, strategy_,
                               mode_ == walk::FrameMode::smooth ? tangents().get() : nullptr);
    tracker.record_transitions(true);
    TrackAndRecord obs;
    obs.tracker = &tracker, obs.wm = wm_.get(), obs.path = &last_;
    walk::WalkStats stats;
    walk::walk(*wm_, st_, len, opt_, &obs, stats);
    frame_ = tracker.frame();
    frame_.origin = point();
    transitions_ = std::move(tracker.transitions());
  }
  const ViewFrame& frame() const override { return frame_; }
  Index face() const override { return st_.at.face; }
  Vec point() const override { return wm_->point(st_.at); }
  Vec bary() const override { return st_.at.bary; }
  void place(Index f, const Vec& b) override {
    if (f < 0 || f >= wm_->num_faces())
      throw ArgumentError(fmt::format("face {} out of range 0..{}", f, wm_->num_faces() - 1));
    if (b.size() != 3) throw ArgumentError("a surface point needs 3 barycentrics");
    st_.at = {f, walk::normalized_bary(Vec3(b[0], b[1], b[2]))};
    frame_.rotation = walk::face_frame(*wm_, f);
    frame_.origin = point();
    // In R^3 look at the start facet from outside: the gaze z (the camera sits at −z) should
    // point towards the body of the object, else the camera starts inside it. Turning by π
    // about x keeps the frame a rotation; the walk then carries this side along.
    if (wm_->dimension() == 3 && frame_.rotation.row(2).dot(centroid_ - frame_.origin) < 0) {
      frame_.rotation.row(1) *= -1;
      frame_.rotation.row(2) *= -1;
    }
    if (mode_ == walk::FrameMode::smooth) {  // start in the interpolated tangent plane (§4)
      const Mat plane = frame_.rotation * tangents()->plane_at(st_.at);
      walk::minimal_rotation(plane, Mat::Identity(wm_->dimension(), 2)).apply_left(frame_.rotation);
    }
    st_.direction = Vec2(0, 1);
    st_.reference = Vec2(0, 1);
  }
  void turn_heading(double a) override { render::rotate_rows(frame_.rotation, 0, 1, a); }
  void set_rotation(const Mat& r) override { frame_.rotation = r; }
  std::unique_ptr<Mover> clone() const override { return std::make_unique<SurfaceMover>(*this); }
  void configure(const Settings& s) override {
    mode_ = s.smooth_mode ? walk::FrameMode::smooth : walk::FrameMode::facet;
    strategy_ = static_cast<walk::NdStrategy>(std::clamp(s.strategy, 1, 3));
  }
  const std::vector<Vec>& last_path() const override { return last_; }
  bool transition_frame(double t, Mat& out) const override {
    if (transitions_.empty()) return false;
    const double m = double(transitions_.size());
    const size_t k = std::min(transitions_.size() - 1, size_t(std::max(0.0, t * m)));
    out = transitions_[k].frame_at(std::clamp(t * m - double(k), 0.0, 1.0));
    return true;
  }

  std::vector<render::Polyline> family(bool fan, int count, double p,
                                       double length) const override {
    std::vector<render::Polyline> out;
    for (int k = 0; k < count; ++k) {
      walk::WalkState s = st_;
      std::vector<Vec> pts;
      const Mat& fr = frame_.rotation;
      walk::WalkStats stats;
      auto dir_of = [&](double screen_angle) {
        Vec amb = std::cos(screen_angle) * fr.row(0).transpose() +
                  std::sin(screen_angle) * fr.row(1).transpose();
        return wm_->project(s.at.face, amb).normalized();
      };
      struct Rec : walk::WalkObserver {
        const walk::WalkMesh* wm;
        std::vector<Vec>* pts;
        void reached(const walk::SurfacePoint& q) override {
          if (pts) pts->push_back(wm->point(q));
        }
      } rec;
      rec.wm = wm_.get(), rec.pts = &pts;
      if (fan) {
        const double spread = p * M_PI / 180.0;
        s.direction =
            dir_of(M_PI / 2 + (count > 1 ? spread * (double(k) / (count - 1) - 0.5) : 0.0));
      } else {
        // Parallel family: walk sideways (screen x) by the offset, carrying "up" along as the
        // transported reference vector, then walk up from there.
        const double off = p * (k - 0.5 * (count - 1));
        s.direction = dir_of(off >= 0 ? 0.0 : M_PI);
        s.reference = dir_of(M_PI / 2);
        rec.pts = nullptr;
        walk::walk(*wm_, s, std::abs(off), opt_, &rec, stats);
        s.direction = s.reference;
        rec.pts = &pts;
      }
      pts.push_back(wm_->point(s.at));
      walk::walk(*wm_, s, length, opt_, &rec, stats);
      render::Polyline pl;
      pl.dimension = wm_->dimension();
      for (auto& q : pts) pl.points.insert(pl.points.end(), q.data(), q.data() + q.size());
      pl.color = render::family_color(size_t(k));
      out.push_back(std::move(pl));
    }
    return out;
  }

 private:
  // Built on first use in smooth mode, shared by copies (undo history).
  const std::shared_ptr<const walk::TangentField>& tangents() {
    if (!tangents_) tangents_ = std::make_shared<const walk::TangentField>(*wm_);
    return tangents_;
  }
  std::shared_ptr<const walk::WalkMesh> wm_;
  std::shared_ptr<const walk::TangentField> tangents_;
  Vec centroid_;
  walk::WalkState st_;
  walk::WalkOptions opt_;
  walk::FrameMode mode_ = walk::FrameMode::facet;
  walk::NdStrategy strategy_ = walk::NdStrategy::z_w_first;
  ViewFrame frame_;
  std::vector<Vec> last_;
  std::vector<walk::FrameTransition> transitions_;
};

// ------------------------------------------------------------------ curves

class CurveMover : public Mover {
 public:
  explicit CurveMover(const SimplicialComplex& c) : w_(c, opts()) { place(0, Vec2(0.5, 0.5)); }
  // The displayed frame's origin is always the interest point P on the curve.
  void sync() {
    frame_ = w_.frame();
    frame_.origin = w_.point();
  }
  static walk::CurveWalkOptions opts() {
    walk::CurveWalkOptions o;
    o.mode = walk::CurveMode::Screen2D;  // §2 1D screen on the x axis, osculating plane on screen
    o.record_path = true;
    return o;
  }
  void step(const Vec& dx) override {
    // The curve's controller is the 1D slider of §2: screen x moves along the tangent.
    auto r = w_.walk(dx[0]);
    last_ = r.path.to_vectors();
    sync();
  }
  const ViewFrame& frame() const override { return frame_; }
  Index face() const override { return w_.segment(); }
  Vec point() const override { return w_.point(); }
  Vec bary() const override { return Vec2(1 - w_.parameter(), w_.parameter()); }
  void place(Index f, const Vec& b) override {
    if (b.size() != 2) throw ArgumentError("a curve point needs 2 barycentrics");
    const double s = b[0] + b[1];
    if (!(s > 0)) throw ArgumentError("barycentrics must have a positive sum");
    walk::CurveStart st;
    st.segment = f;
    st.t = std::clamp(b[1] / s, 0.0, 1.0);
    w_.reset(st);
    sync();
  }
  void turn_heading(double) override {}
  void set_rotation(const Mat&) override {}
  std::unique_ptr<Mover> clone() const override { return std::make_unique<CurveMover>(*this); }
  void configure(const Settings&) override {}
  const std::vector<Vec>& last_path() const override { return last_; }
  std::vector<render::Polyline> family(bool, int, double, double) const override { return {}; }

 private:
  walk::CurveWalker w_;
  ViewFrame frame_;
  std::vector<Vec> last_;
};

// ------------------------------------------------------------------ 3-manifolds

// A 3-DOF controller (§5, "three-manifolds and wands"): the controller displacement dx is in
// view coordinates x, y, z, and rows x, y, z of the volume walker's frame span the current
// tetrahedron, so dx maps straight to a direction in it. The walker itself carries the frame
// across facets (Eq. (1) one dimension up) and keeps the direction's view coordinates.
class VolumeMover : public Mover {
 public:
  explicit VolumeMover(std::shared_ptr<const walk::VolumeWalker> w) : w_(std::move(w)) {
    opt_.record_path = true;
    place(first_good_tet(), Vec4::Constant(0.25));
  }
  Index first_good_tet() const {
    for (Index t = 0; t < w_->complex().num_simplices(); ++t)
      if (!w_->degenerate(t)) return t;
    throw MeshError("every tetrahedron is degenerate");
  }
  void step(const Vec& dx) override {
    last_.clear();
    last_.push_back(point());
    Vec3 d = Vec3::Zero();
    for (int i = 0; i < 3 && i < dx.size(); ++i) d[i] = dx[i];
    const double len = d.norm();
    if (!(len > 0)) return;
    const Mat& r = st_.frame.rotation;
    Vec amb =
        d[0] * r.row(0).transpose() + d[1] * r.row(1).transpose() + d[2] * r.row(2).transpose();
    // Rows 0..2 span the tetrahedron; re-project anyway so round-off never leaves it.
    const Mat q = w_->basis(st_.tet);
    amb = q * (q.transpose() * amb);
    if (!(amb.norm() > 0)) return;
    st_.direction = amb.normalized();
    auto res = w_->advance(st_, len, opt_);
    for (size_t i = 1; i < res.path.size(); ++i) last_.push_back(res.path[i]);
    st_.frame.origin = point();
  }
  const ViewFrame& frame() const override { return st_.frame; }
  Index face() const override { return st_.tet; }
  Vec point() const override { return w_->point(st_.tet, st_.bary); }
  Vec bary() const override { return st_.bary; }
  void place(Index f, const Vec& b) override {
    const auto& c = w_->complex();
    if (f < 0 || f >= c.num_simplices())
      throw ArgumentError(
          fmt::format("tetrahedron {} out of range 0..{}", f, c.num_simplices() - 1));
    if (b.size() != 4) throw ArgumentError("a 3-manifold point needs 4 barycentrics");
    walk::VolumeStart s;
    s.tet = f;
    s.barycentric = Vec4(b[0], b[1], b[2], b[3]);
    s.direction = w_->basis(f).col(0);
    st_ = w_->start(s);
    // start() puts the direction in row x; the viewer walks forward along screen up (row y).
    render::rotate_rows(st_.frame.rotation, 0, 1, -M_PI / 2);
  }
  void turn_heading(double a) override { render::rotate_rows(st_.frame.rotation, 0, 1, a); }
  void set_rotation(const Mat& r) override { st_.frame.rotation = r; }
  std::unique_ptr<Mover> clone() const override { return std::make_unique<VolumeMover>(*this); }
  void configure(const Settings&) override {}
  const std::vector<Vec>& last_path() const override { return last_; }
  std::vector<render::Polyline> family(bool, int, double, double) const override { return {}; }

 private:
  std::shared_ptr<const walk::VolumeWalker> w_;
  walk::VolumeState st_;
  walk::VolumeWalkOptions opt_;
  std::vector<Vec> last_;
};

json mat_json(const Mat& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

Mat json_mat(const json& j, int n, const char* what) {
  if (!j.is_array() || int(j.size()) != n)
    throw ParseError("view state", 0, fmt::format("{} must have {} rows", what, n));
  Mat m(n, n);
  for (int r = 0; r < n; ++r) {
    if (!j[r].is_array() || int(j[r].size()) != n)
      throw ParseError("view state", 0, fmt::format("{} row {} must have {} numbers", what, r, n));
    for (int c = 0; c < n; ++c) {
      if (!j[r][c].is_number())
        throw ParseError("view state", 0, fmt::format("{} has a non-number", what));
      m(r, c) = j[r][c].get<double>();
    }
  }
  if (orthonormality_error(m) > render::kFrameFileOrthonormality)
    throw ParseError("view state", 0, fmt::format("{} is not orthonormal", what));
  orthonormalize_rows(m);
  return m;
}

}  // namespace

Session::Session(const std::string& spec, const OpenOptions& open) : open_options_(open) {
  this->open(spec);
}
Session::~Session() = default;

void Session::open(const std::string& spec) {
  auto m = std::make_unique<SimplicialComplex>(open_mesh(spec, open_options_));
  if (m->num_simplices() == 0) throw MeshError(fmt::format("{}: the mesh has no simplices", spec));
  mesh_ = std::move(m);
  spec_ = spec;
  ++mesh_version_;
  const int n = mesh_->ambient_dimension();
  Vec lo = mesh_->position(0), hi = lo;
  for (Index v = 1; v < mesh_->num_vertices(); ++v)
    lo = lo.cwiseMin(mesh_->position(v)), hi = hi.cwiseMax(mesh_->position(v));
  center_ = 0.5 * (lo + hi);
  radius_ = 0;
  for (Index v = 0; v < mesh_->num_vertices(); ++v)
    radius_ = std::max(radius_, (mesh_->position(v) - center_).norm());
  if (!(radius_ > 0)) radius_ = 1;
  static_frame_ = ViewFrame::identity(n);
  static_frame_.origin = center_;
  build_mover();
  undo_.clear();
  redo_.clear();
  family_.clear();
  ++family_version_;
  view4_ = Mat();
  global_turn_ = Mat3::Identity();
  trail_ = {};
  trail_.dimension = n;
  if (mover_) {
    Vec p = mover_->point();
    trail_.points.assign(p.data(), p.data() + n);
  }
  ++trail_version_;
  anim_t_ = 1.0;
}

void Session::build_mover() {
  mover_.reset();
  const int K = mesh_->simplex_dimension();
  try {
    if (K == 2)
      mover_ = std::make_unique<SurfaceMover>(std::make_shared<const walk::WalkMesh>(*mesh_));
    if (K == 1) mover_ = std::make_unique<CurveMover>(*mesh_);
    if (K == 3)
      mover_ = std::make_unique<VolumeMover>(std::make_shared<const walk::VolumeWalker>(*mesh_));
  } catch (const Error&) {
    mover_.reset();  // shown, not walked (e.g. a degenerate first simplex)
  }
  if (mover_) {
    mover_->configure(settings);
    start_ = mover_->clone();
  } else {
    start_.reset();
  }
}

void Session::apply_settings() {
  if (mover_) mover_->configure(settings);
}

void Session::push_history() {
  if (!mover_) return;
  undo_.push_back(mover_->clone());
  if (undo_.size() > kMaxHistory) undo_.erase(undo_.begin());
  redo_.clear();
}

ViewFrame Session::displayed_frame() const {
  ViewFrame f = mover_ ? mover_->frame() : static_frame_;
  Mat walker_frame;
  if (anim_t_ < 1.0 && anim_walker_ && mover_ && mover_->transition_frame(anim_t_, walker_frame)) {
    f.rotation = walker_frame;  // P' is translated to the centre at once (§3); the rotation eases
  } else if (anim_t_ < 1.0 && anim_from_.dimension() == f.dimension()) {
    try {
      walk::FrameGeodesic g(anim_from_.rotation, f.rotation);
      const double t = anim_t_;
      f.rotation = g.frame_at(t);
    } catch (const Error&) {
    }
  }
  if (view4_.size()) f.rotation = view4_ * f.rotation;
  return f;
}

void Session::restart_animation(const ViewFrame& before) {
  if (settings.anim_seconds <= 0) {
    anim_t_ = 1.0;
    return;
  }
  anim_from_ = before;
  anim_t_ = 0.0;
}

void Session::step(const Vec& dx) {
  if (!mover_) return;
  push_history();
  ViewFrame before = mover_->frame();
  anim_walker_ = anim_t_ >= 1.0;  // mid-animation: ease from what is shown instead
  if (anim_t_ < 1.0) {            // start from what is on screen now
    ViewFrame shown = displayed_frame();
    if (view4_.size()) shown.rotation = view4_.transpose() * shown.rotation;
    before = shown;
  }
  Vec d = settings.push ? Vec(-dx) : dx;
  mover_->step(d);
  const auto& p = mover_->last_path();
  for (size_t i = 1; i < p.size(); ++i)
    trail_.points.insert(trail_.points.end(), p[i].data(), p[i].data() + p[i].size());
  const size_t n = size_t(std::max(trail_.dimension, 1));
  if (trail_.points.size() / n > kMaxTrailPoints)
    trail_.points.erase(trail_.points.begin(),
                        trail_.points.begin() + long(trail_.points.size() - kMaxTrailPoints * n));
  ++trail_version_;
  // Only a transition that rotates is animated; a plain translation follows at once.
  if (walk::FrameGeodesic(before.rotation, mover_->frame().rotation).angle() > 1e-9)
    restart_animation(before);
}

void Session::place(Index face, const Vec& bary) {
  if (!mover_) return;
  push_history();
  mover_->place(face, bary);
  Vec p = mover_->point();
  trail_.points.assign(p.data(), p.data() + p.size());
  ++trail_version_;
  anim_t_ = 1.0;
}

void Session::place_near(const Vec& x) {
  if (!mover_ || mesh_->simplex_dimension() != 2) return;
  walk::WalkMesh wm(*mesh_);
  walk::SurfacePoint p = walk::nearest_point(wm, x);
  place(p.face, p.bary);
}

void Session::aim(const Vec& dir) {
  if (!mover_ || dir.size() != mesh_->ambient_dimension()) return;
  const Mat& r = mover_->frame().rotation;
  const double a = r.row(0).dot(dir), b = r.row(1).dot(dir);
  if (std::hypot(a, b) <= 0) return;
  heading(std::atan2(-a, b) * 180.0 /
          M_PI);  // rotate_rows(0, 1, θ) takes row 1 to -sinθ row0 + cosθ row1
  anim_t_ = 1.0;
}

void Session::heading(double degrees) {
  if (!mover_) return;
  push_history();
  ViewFrame before = mover_->frame();
  anim_walker_ = false;
  mover_->turn_heading(degrees * M_PI / 180.0);
  restart_animation(before);
}

void Session::undo() {
  if (undo_.empty()) return;
  redo_.push_back(std::move(mover_));
  mover_ = std::move(undo_.back());
  undo_.pop_back();
  anim_t_ = 1.0;
}

void Session::redo() {
  if (redo_.empty()) return;
  undo_.push_back(std::move(mover_));
  mover_ = std::move(redo_.back());
  redo_.pop_back();
  anim_t_ = 1.0;
}

void Session::reset() {
  if (start_) {
    push_history();
    mover_ = start_->clone();
    mover_->configure(settings);
    Vec p = mover_->point();
    trail_.points.assign(p.data(), p.data() + p.size());
    ++trail_version_;
  }
  view4_ = Mat();
  global_turn_ = Mat3::Identity();
  anim_t_ = 1.0;
}

void Session::rotate4(int axis, double radians) {
  const int n = mesh_->ambient_dimension();
  if (n < 4 || axis < 0 || axis > 2) return;
  if (!view4_.size()) view4_ = Mat::Identity(n, n);
  // A rotation in the (axis, w) plane of view coordinates: applied on the left of the frame.
  Mat g = Mat::Identity(n, n);
  render::rotate_rows(g, axis, 3, radians);
  view4_ = g * view4_;
  orthonormalize_rows(view4_);
}

void Session::rotate_axes(int a, int b, double radians) {
  const int n = mesh_->ambient_dimension();
  if (n < 4 || a < 0 || b < 0 || a >= n || b >= n || a == b || std::max(a, b) < 3) return;
  if (!view4_.size()) view4_ = Mat::Identity(n, n);
  view4_ = walk::axis_plane_rotation(n, a, b, radians) * view4_;
  orthonormalize_rows(view4_);
}

void Session::roll4(const Vec& drag, double ball_px) {
  const int n = mesh_->ambient_dimension();
  const int h = std::clamp(hidden_axis_, 3, n - 1);
  if (n < 4 || drag.size() < 1 || drag.size() > 3 || ball_px <= 0 || !drag.allFinite()) return;
  if (!view4_.size()) view4_ = Mat::Identity(n, n);
  view4_ = walk::rolling_ball_nd(n, drag, ball_px, h) * view4_;
  orthonormalize_rows(view4_);
}

void Session::turn_global(double dx, double dy, double ball_px) {
  // Hanson's rolling ball; the inset's z is the gaze, into the screen.
  global_turn_ = walk::rolling_ball(dx, dy, ball_px, false) * global_turn_;
  Eigen::JacobiSVD<Mat3> svd(global_turn_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  global_turn_ = svd.matrixU() * svd.matrixV().transpose();  // keep it a rotation
}

void Session::set_family(bool fan, int count, double p, double length) {
  if (!mover_) return;
  family_ = mover_->family(fan, count, p, length);
  ++family_version_;
}

void Session::clear_family() {
  family_.clear();
  ++family_version_;
}

bool Session::update(double dt) {
  if (anim_t_ >= 1.0) return false;
  anim_t_ = settings.anim_seconds > 0 ? std::min(1.0, anim_t_ + dt / settings.anim_seconds) : 1.0;
  return anim_t_ < 1.0;
}

render::SceneState Session::walking_scene() const {
  render::SceneState s;
  s.frame = displayed_frame();
  s.face = mover_ ? mover_->face() : -1;
  s.marker_at_origin = true;
  return s;
}

render::SceneState Session::global_scene() const {
  render::SceneState s;
  s.frame = static_frame_;
  if (view4_.size()) s.frame.rotation = view4_;
  s.face = mover_ ? mover_->face() : -1;
  s.marker_at_origin = false;
  if (mover_) s.marker_point = mover_->point();
  return s;
}

render::ViewOptions Session::walking_view() const {
  render::ViewOptions v;
  v.projection = settings.projection;
  v.eye4d = settings.eye4;
  v.distance = settings.distance;
  v.orientation = settings.orientation;
  return v;
}

render::ViewOptions Session::global_view() const {
  render::ViewOptions v = walking_view();
  v.distance = 2.9;
  v.orientation = render::Orientation::kScreen;
  v.turn = global_turn_;
  return v;
}

render::DrawOptions Session::walking_draw() const {
  render::DrawOptions d;
  d.surface = settings.surface;
  d.trail = settings.trail;
  d.depth_color = settings.depth;
  d.wireframe = settings.wireframe;
  d.tubes = settings.tubes;
  d.shading = settings.shading;
  d.marker = settings.marker;
  d.xray = settings.xray;
  d.opacity = float(settings.opacity);
  d.paths_depth_color = settings.depth && !settings.surface;
  if (!mover_) d.near_radius = 0;  // nothing walks: show the whole 3-manifold
  return d;
}

render::DrawOptions Session::global_draw() const {
  render::DrawOptions d = walking_draw();
  d.color_bar = false;
  d.background = {0.93f, 0.94f, 0.97f, 1.0f};
  d.line_px = 1.5f;
  d.near_radius = 0;  // the overall view shows every tetrahedron
  return d;
}

json Session::state_json() const {
  json j;
  j["spacewalk_view_state"] = 1;
  j["mesh"] = spec_;
  if (mover_) {
    j["face"] = mover_->face();
    Vec b = mover_->bary();
    j["barycentric"] = std::vector<double>(b.data(), b.data() + b.size());
    j["rotation"] = mat_json(mover_->frame().rotation);
    Vec o = mover_->frame().origin;
    j["origin"] = std::vector<double>(o.data(), o.data() + o.size());
  }
  if (view4_.size()) j["rotation4"] = mat_json(view4_);
  j["global_turn"] = mat_json(global_turn_);
  const Settings& s = settings;
  j["settings"] = {
      {"push", s.push},
      {"mode", s.smooth_mode ? "smooth" : "facet"},
      {"strategy", s.strategy},
      {"orientation", s.orientation == render::Orientation::kScreen ? "screen" : "treadmill"},
      {"shading", s.shading == render::Shading::kFlat ? "flat" : "smooth"},
      {"projection",
       s.projection == render::Projection4D::kPerspective ? "perspective" : "orthographic"},
      {"surface", s.surface},
      {"trail", s.trail},
      {"depth", s.depth},
      {"wireframe", s.wireframe},
      {"tubes", s.tubes},
      {"inset", s.inset},
      {"ui", s.ui},
      {"marker", s.marker},
      {"eye4", s.eye4},
      {"distance", s.distance},
      {"anim_seconds", s.anim_seconds},
      {"speed", s.speed},
      {"opacity", s.opacity}};
  return j;
}

void Session::apply_state_json(const json& j) {
  if (!j.is_object() || !j.contains("spacewalk_view_state"))
    throw ParseError("view state", 0,
                     "not a spacewalk view state (no \"spacewalk_view_state\" key)");
  if (j.contains("mesh") && j["mesh"].is_string() && j["mesh"].get<std::string>() != spec_)
    open(j["mesh"].get<std::string>());
  const int n = mesh_->ambient_dimension();
  auto get_bool = [](const json& o, const char* k, bool& v) {
    if (o.contains(k) && o[k].is_boolean()) v = o[k].get<bool>();
  };
  auto get_num = [](const json& o, const char* k, double& v, double lo, double hi) {
    if (o.contains(k) && o[k].is_number()) v = std::clamp(o[k].get<double>(), lo, hi);
  };
  if (j.contains("settings") && j["settings"].is_object()) {
    const json& s = j["settings"];
    Settings& t = settings;
    get_bool(s, "push", t.push);
    if (s.contains("mode") && s["mode"].is_string()) t.smooth_mode = s["mode"] == "smooth";
    if (s.contains("strategy") && s["strategy"].is_number_integer())
      t.strategy = std::clamp(s["strategy"].get<int>(), 1, 3);
    if (s.contains("orientation") && s["orientation"].is_string())
      t.orientation = s["orientation"] == "treadmill" ? render::Orientation::kTreadmill
                                                      : render::Orientation::kScreen;
    if (s.contains("shading") && s["shading"].is_string())
      t.shading = s["shading"] == "smooth" ? render::Shading::kSmooth : render::Shading::kFlat;
    if (s.contains("projection") && s["projection"].is_string())
      t.projection = s["projection"] == "orthographic" ? render::Projection4D::kOrthographic
                                                       : render::Projection4D::kPerspective;
    get_bool(s, "surface", t.surface);
    get_bool(s, "trail", t.trail);
    get_bool(s, "depth", t.depth);
    get_bool(s, "wireframe", t.wireframe);
    get_bool(s, "tubes", t.tubes);
    get_bool(s, "inset", t.inset);
    get_bool(s, "ui", t.ui);
    get_bool(s, "marker", t.marker);
    get_num(s, "eye4", t.eye4, 0.05, 1e6);
    get_num(s, "distance", t.distance, 0.01, 1e6);
    get_num(s, "anim_seconds", t.anim_seconds, 0.0, 60.0);
    get_num(s, "speed", t.speed, 0.0, 1e6);
    get_num(s, "opacity", t.opacity, 0.0, 1.0);
    apply_settings();
  }
  if (mover_ && j.contains("face") && j.contains("barycentric")) {
    if (!j["face"].is_number_integer() || !j["barycentric"].is_array())
      throw ParseError("view state", 0, "face must be an integer and barycentric an array");
    std::vector<double> b;
    for (auto& x : j["barycentric"]) {
      if (!x.is_number()) throw ParseError("view state", 0, "barycentric has a non-number");
      b.push_back(x.get<double>());
    }
    try {
      place(j["face"].get<Index>(), Eigen::Map<Vec>(b.data(), Index(b.size())));
    } catch (const ArgumentError& e) {
      throw ParseError("view state", 0, e.what());
    }
    if (j.contains("rotation")) mover_->set_rotation(json_mat(j["rotation"], n, "rotation"));
  }
  view4_ = j.contains("rotation4") ? json_mat(j["rotation4"], n, "rotation4") : Mat();
  if (j.contains("global_turn")) {
    Mat g = json_mat(j["global_turn"], 3, "global_turn");
    global_turn_ = g;
  }
  anim_t_ = 1.0;
}

std::string Session::state_string() const {
  return state_json().dump(2);
}

void Session::apply_state_string(const std::string& s) {
  json j;
  try {
    j = json::parse(s);
  } catch (const json::parse_error& e) {
    throw ParseError("view state", 0, fmt::format("invalid JSON: {}", e.what()));
  }
  apply_state_json(j);
}

std::string Session::status() const {
  std::string where = "not walkable (shown only)";
  if (mover_) {
    Vec p = mover_->point();
    std::string pt;
    for (int i = 0; i < p.size() && i < 6; ++i) pt += fmt::format("{}{:.3f}", i ? ", " : "", p[i]);
    where = fmt::format("face {} at ({})", mover_->face(), pt);
  }
  return fmt::format("{} | K={} N={} | {} | {} {} strategy {}", spec_, mesh_->simplex_dimension(),
                     mesh_->ambient_dimension(), where, settings.push ? "push" : "walk",
                     settings.smooth_mode ? "smooth" : "facet", settings.strategy);
}

int Session::run(const ScriptCommand& c, const std::string& file,
                 const std::function<void(const std::string&)>& screenshot,
                 const std::function<void()>& frame_done) {
  auto num = [&](size_t i) { return arg_number(c, i, file); };
  auto on = [&](size_t i) { return arg_on_off(c, i, file); };
  auto fail = [&](const std::string& m) {
    return ParseError(file, c.line, fmt::format("{}: {}", c.name, m));
  };
  const std::string& n = c.name;
  auto frame = [&] {
    if (frame_done) frame_done();
  };
  try {
    if (n == "step") {
      Vec d(c.args.size());
      for (size_t i = 0; i < c.args.size(); ++i) d[Index(i)] = num(i);
      step(d);
      frame();
    } else if (n == "walk") {
      const double a = num(0) * M_PI / 180.0, len = num(1);
      const int steps = c.args.size() > 2 ? int(num(2)) : 10;
      if (len < 0) throw fail("LENGTH must be >= 0");
      for (int i = 0; i < steps; ++i) {
        step(Vec2(std::cos(a), std::sin(a)) * (len / steps));
        frame();
      }
    } else if (n == "frames") {
      for (int i = 0, k = int(num(0)); i < k; ++i) frame();
    } else if (n == "start") {
      Vec b(c.args.size() - 1);
      for (size_t i = 1; i < c.args.size(); ++i) b[Index(i - 1)] = num(i);
      place(Index(num(0)), b);
      frame();
    } else if (n == "heading") {
      heading(num(0));
      frame();
    } else if (n == "mode") {
      settings.smooth_mode = c.args[0] == "smooth";
      apply_settings();
    } else if (n == "strategy") {
      settings.strategy = int(num(0));
      apply_settings();
    } else if (n == "orientation") {
      settings.orientation =
          c.args[0] == "treadmill" ? render::Orientation::kTreadmill : render::Orientation::kScreen;
      frame();
    } else if (n == "push") {
      settings.push = on(0);
    } else if (n == "shading") {
      settings.shading = c.args[0] == "smooth" ? render::Shading::kSmooth : render::Shading::kFlat;
      frame();
    } else if (n == "xray") {
      settings.xray = on(0);
      frame();
    } else if (n == "surface" || n == "trail" || n == "depth" || n == "wireframe" || n == "tubes" ||
               n == "inset" || n == "ui" || n == "marker") {
      bool v = on(0);
      Settings& s = settings;
      (n == "surface"     ? s.surface
       : n == "trail"     ? s.trail
       : n == "depth"     ? s.depth
       : n == "wireframe" ? s.wireframe
       : n == "tubes"     ? s.tubes
       : n == "inset"     ? s.inset
       : n == "ui"        ? s.ui
                          : s.marker) = v;
      frame();
    } else if (n == "projection") {
      settings.projection = c.args[0] == "orthographic" ? render::Projection4D::kOrthographic
                                                        : render::Projection4D::kPerspective;
      frame();
    } else if (n == "eye4" || n == "distance") {
      const double v = num(0);
      if (!(v >= 0.01 && v <= 1e6)) throw fail("expected 0.01..1e6");
      (n == "eye4" ? settings.eye4 : settings.distance) = v;
      frame();
    } else if (n == "rotate4") {
      const auto [a, b] = walk::parse_axis_pair(c.args[0]);
      if (std::max(a, b) >= mesh_->ambient_dimension() || std::max(a, b) < 3)
        throw fail("axes must lie below N = " + std::to_string(mesh_->ambient_dimension()) +
                   " and include a hidden one (w, v, u, ...)");
      rotate_axes(a, b, num(1) * M_PI / 180.0);
      frame();
    } else if (n == "turn") {
      turn_global(num(0), num(1), 200.0);
      frame();
    } else if (n == "family") {
      if (c.args[0] == "clear") {
        clear_family();
      } else {
        const double len = num(3);
        if (!(len >= 0 && len <= 1e6 * radius_)) throw fail("LENGTH out of range");
        set_family(c.args[0] == "fan", int(num(1)), num(2), len);
      }
      frame();
    } else if (n == "anim") {
      if (num(0) < 0 || num(0) > 60) throw fail("expected 0..60 seconds");
      settings.anim_seconds = num(0);
    } else if (n == "speed") {
      if (num(0) < 0 || num(0) > 1e6) throw fail("expected 0..1e6");
      settings.speed = num(0);
    } else if (n == "undo") {
      undo();
      frame();
    } else if (n == "redo") {
      redo();
      frame();
    } else if (n == "reset") {
      reset();
      frame();
    } else if (n == "screenshot") {
      if (screenshot) screenshot(c.args.empty() ? std::string() : c.args[0]);
    } else if (n == "window" || n == "iconify" || n == "restore" || n == "gamepad") {
      throw fail("only the interactive viewer (spacewalk view) has a window and input devices");
    } else {
      throw fail("not implemented");
    }
  } catch (const ArgumentError& e) {
    throw fail(e.what());
  } catch (const MeshError& e) {
    throw fail(e.what());
  }
  return 1;
}

}  // namespace sw::app
