// The viewer's state machine (see session.hpp). Every K is walked by the library walker
// (walk/walker.hpp); the view frame is the accumulated hinge rotation of §3 and each
// transition is animated with the walker's own transitions about their pivots (translate
// P_edge to the centre, rotate by θ(t) = tθ, translate to P'; Walker::transition_view), or
// along the SO(N) geodesic between the frames before and after the step (walk/rotation.hpp).
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/mesh/simplex_names.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/fit.hpp>
#include <spacewalk/render/oblique.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/rolling_ball.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/volume.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sw::app {
namespace {

/// The walking view opens at this share of the distance that shows the whole object ...
constexpr double kOpeningShare = 0.85;
/// ... fitted for a window of this shape (width / height) ...
constexpr double kOpeningAspect = 1.6;
/// ... and within these bounds (object radii): never closer than the walking distance a
/// surface seen from close by needs, never so far that the walker is lost.
constexpr double kMinOpeningDistance = 1.2, kMaxOpeningDistance = 6.0;

/// The trail keeps between 3/4 of this and this many of its newest points.
constexpr size_t kMaxTrailPoints = 200000;

}  // namespace

Session::Session(const std::string& spec, const OpenOptions& open) : open_options_(open) {
  this->open(spec);
}
Session::~Session() = default;

void Session::open(const std::string& spec) {
  SimplicialComplex m = open_mesh(spec, open_options_);
  if (m.num_simplices() == 0) throw MeshError(fmt::format("{}: the mesh has no simplices", spec));
  walkable_ = std::make_shared<const walk::Walkable>(std::move(m), spec);
  spec_ = spec;
  ++mesh_version_;
  const int n = mesh().ambient_dimension();
  const BoundingSphere b = bounding_sphere(mesh());
  center_ = b.center;
  radius_ = b.radius;
  static_frame_ = ViewFrame::identity(n);
  static_frame_.origin = center_;
  settings.depth = render::default_depth_color(n);  // the picture policy (render/picture.hpp)
  build_walker();
  undo_.clear();
  redo_.clear();
  family_.clear();
  ++family_version_;
  view4_ = Mat();
  global_turn_ = first_global_turn();
  settings.distance = opening_distance();
  // A 3-manifold fills the projection volume: it opens cut away around the walker.
  settings.volume_view = mesh().simplex_dimension() == 3 ? VolumeView::kCut : VolumeView::kWhole;
  trail_ = {};
  trail_.dimension = n;
  if (walker_) {
    Vec p = walker_->point();
    trail_.points.assign(p.data(), p.data() + n);
  }
  ++trail_version_;
  anim_t_ = 1.0;
}

void Session::build_walker() {
  walker_.reset();
  const SimplicialComplex& c = mesh();
  centroid_ = Vec::Zero(c.ambient_dimension());
  for (Index v = 0; v < c.num_vertices(); ++v) centroid_ += c.position(v);
  centroid_ /= double(std::max<Index>(c.num_vertices(), 1));
  walk::WalkerOptions opt;
  opt.record_path = true;
  opt.record_transitions = true;
  try {
    walker_.emplace(walkable_->walker(walkable_->default_origin(), opt));
    if (walker_) {
      apply_settings();
      place_walker(walker_->where());
    }
  } catch (const Error&) {
    walker_.reset();  // shown, not walked (e.g. a degenerate first simplex)
  }
  if (walker_) start_ = walker_->state();
}

void Session::place_walker(const walk::SimplexPoint& p) {
  walker_->place(p);
  // In R^3 look at a start facet from outside: the gaze z (the camera sits at −z) should
  // point towards the body of the object, else the camera starts inside it. Turning by π
  // about x keeps the frame a rotation; the walk then carries this side along.
  const ViewFrame& f = walker_->frame();
  if (walker_->simplex_dimension() == 2 && f.dimension() == 3 &&
      f.rotation.row(2).dot(centroid_ - f.origin) < 0) {
    Mat r = f.rotation;
    r.row(1) *= -1;
    r.row(2) *= -1;
    walker_->set_rotation(r);
  }
}

void Session::apply_settings() {
  if (!walker_) return;
  walk::WalkerOptions o = walker_->options();
  // Smooth control is for surfaces, vertex frames for surfaces and curves; else facet.
  const int k = walker_->simplex_dimension();
  o.mode = settings.frame_mode;
  if ((o.mode == walk::FrameMode::kSmooth && k != 2) ||
      (o.mode == walk::FrameMode::kFrames && k > 2))
    o.mode = walk::FrameMode::kFacet;
  o.strategy = static_cast<walk::NdStrategy>(std::clamp(settings.strategy, 1, 3));
  o.control = settings.push ? walk::Control::kPush : walk::Control::kWalk;
  o.curve_mode = settings.curve_mode;
  // The fixed plane of 2d-tangent has no Frenet turn (the panel and scripts refuse the pair).
  o.frenet = settings.frenet && settings.curve_mode != walk::CurveMode::kTangent2D;
  o.nd_choice = std::clamp(settings.nd_choice, 1, 3);
  o.max_crossings = settings.max_crossings;
  walker_->set_options(o);  // builds the tangent field or vertex frames a mode first needs
}

std::string Session::inapplicable(Choice c) const {
  const int k = mesh().simplex_dimension(), n = mesh().ambient_dimension();
  const std::string here = fmt::format("this mesh is a {} in R^{}", complex_noun(k), n);
  if (!walker_) return "this mesh is shown, not walked";
  switch (c) {
    case Choice::kFrameMode:
      return k == 1 || k == 2 ? "" : "applies to curves and surfaces (K = 1, 2); " + here;
    case Choice::kStrategy: {
      const std::string what = "applies to facet mode on surfaces in R^N, N >= 4; ";
      if (k != 2) return what + here;
      if (n < 4) return what + fmt::format("in R^{} all three are the hinge rotation (§3)", n);
      if (settings.frame_mode == walk::FrameMode::kSmooth)
        return what + "smooth mode (§4) turns to the tangent plane";
      if (settings.frame_mode == walk::FrameMode::kFrames)
        return what + "vertex-frame mode (§4) interpolates the vertex frames";
      return "";
    }
    case Choice::kCurveMode:
    case Choice::kFrenet:
    case Choice::kNdChoice: {
      const char* what = c == Choice::kCurveMode ? "applies to curves in R^N, N >= 3; "
                         : c == Choice::kFrenet  ? "applies to curves in R^N, N >= 3, in a 3D "
                                                   "tangent mode (not 2d-tangent); "
                                                 : "applies to curves in R^N, N >= 3, with the "
                                                   "Frenet orientation; ";
      if (k != 1) return what + here;
      if (n < 3) return what + std::string("in the plane the tangent alone fixes the frame (§2)");
      if (settings.frame_mode == walk::FrameMode::kFrames)
        return what + std::string("vertex-frame mode (§4) takes the frame from the vertex frames");
      if (c == Choice::kFrenet && settings.curve_mode == walk::CurveMode::kTangent2D)
        return what + std::string("2d-tangent keeps its projection plane fixed (§2)");
      if (c == Choice::kNdChoice && !settings.frenet &&
          settings.curve_mode != walk::CurveMode::kScreen2D)
        return what + std::string("turn frenet on (or curve-mode screen-2d) first");
      return "";
    }
  }
  return "";
}

void Session::restore(const walk::Walker::State& s) {
  walker_->restore(s);
}

void Session::push_history() {
  if (!walker_) return;
  undo_.push_back(walker_->state());
  if (undo_.size() > kMaxHistory) undo_.pop_front();
  redo_.clear();
}

ViewFrame Session::displayed_frame() const {
  ViewFrame f = walker_ ? walker_->frame() : static_frame_;
  ViewFrame walker_view;
  if (anim_t_ < 1.0 && anim_walker_ && walker_ && walker_->transition_view(anim_t_, walker_view)) {
    f = walker_view;  // §2, §3: translate P_edge to the centre, rotate about it, translate to P'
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
  if (!walker_) return;
  apply_settings();  // push / mode / strategy as the toggles stand now
  {                  // refused before the history records the step
    const auto at = [&](Index i) { return i < dx.size() ? dx[i] : 0.0; };
    walker_->check_budget(Vec3(at(0), at(1), at(2)));
  }
  push_history();
  ViewFrame before = walker_->frame();
  anim_walker_ = anim_t_ >= 1.0;  // mid-animation: ease from what is shown instead
  if (anim_t_ < 1.0) {            // start from what is on screen now
    ViewFrame shown = displayed_frame();
    if (view4_.size()) shown.rotation = view4_.transpose() * shown.rotation;
    before = shown;
  }
  const auto at = [&](Index i) { return i < dx.size() ? dx[i] : 0.0; };
  if (dx.size() >= 3)
    walker_->step3(Vec3(at(0), at(1), at(2)));
  else
    walker_->step(Vec2(at(0), at(1)));
  const PointArray& p = walker_->last_path();
  for (size_t i = 1; i < p.size(); ++i)
    trail_.points.insert(trail_.points.end(), p[i].data(), p[i].data() + p.dimension());
  const size_t n = size_t(std::max(trail_.dimension, 1));
  // The oldest quarter goes at once, so a step pays O(points added), not O(trail).
  if (trail_.points.size() / n > kMaxTrailPoints)
    trail_.points.erase(
        trail_.points.begin(),
        trail_.points.begin() + long(trail_.points.size() - kMaxTrailPoints / 4 * 3 * n));
  ++trail_version_;
  // Only a transition that rotates is animated; a plain translation follows at once.
  if (walk::FrameGeodesic(before.rotation, walker_->frame().rotation).angle() > 1e-9)
    restart_animation(before);
}

void Session::check_walk(const Vec& dx) const {
  if (!walker_) return;
  const auto at = [&](Index i) { return i < dx.size() ? dx[i] : 0.0; };
  walker_->check_budget(Vec3(at(0), at(1), at(2)), "this walk");
}

void Session::place(Index face, const Vec& bary) {
  if (!walker_) return;
  walk::SimplexPoint sp;
  sp.simplex = face;
  if (bary.size() < 1 || bary.size() > 4)
    throw ArgumentError(
        fmt::format("a point needs {} barycentrics", mesh().simplex_dimension() + 1));
  sp.bary = bary;
  const walk::Walker::State before = walker_->state();
  walker_->place(sp);  // validates (throws before anything is recorded)
  walker_->restore(before);
  push_history();
  place_walker(sp);
  Vec p = walker_->point();
  trail_.points.assign(p.data(), p.data() + p.size());
  ++trail_version_;
  anim_t_ = 1.0;
}

void Session::place_near(const Vec& x) {
  if (!walker_ || mesh().simplex_dimension() != 2) return;
  walk::SurfacePoint p = walk::surface_point(walk::locate(mesh(), x));
  place(p.face, p.bary);
}

void Session::aim(const Vec& dir) {
  if (!walker_ || dir.size() != mesh().ambient_dimension()) return;
  const Mat& r = walker_->frame().rotation;
  const double a = r.row(0).dot(dir), b = r.row(1).dot(dir);
  if (sw::math::hypot(a, b) <= 0) return;
  heading(sw::math::atan2(-a, b) * 180.0 /
          M_PI);  // rotate_rows(0, 1, θ) takes row 1 to -sinθ row0 + cosθ row1
  anim_t_ = 1.0;
}

void Session::heading(double degrees) {
  if (!walker_) return;
  push_history();
  ViewFrame before = walker_->frame();
  anim_walker_ = false;
  walker_->turn_heading(degrees * M_PI / 180.0);
  restart_animation(before);
}

void Session::undo() {
  if (undo_.empty()) return;
  redo_.push_back(walker_->state());
  restore(undo_.back());
  undo_.pop_back();
  anim_t_ = 1.0;
}

void Session::redo() {
  if (redo_.empty()) return;
  undo_.push_back(walker_->state());
  restore(redo_.back());
  redo_.pop_back();
  anim_t_ = 1.0;
}

void Session::reset() {
  if (walker_) {
    push_history();
    restore(start_);
    apply_settings();
    Vec p = walker_->point();
    trail_.points.assign(p.data(), p.data() + p.size());
    ++trail_version_;
  }
  view4_ = Mat();
  global_turn_ = first_global_turn();
  anim_t_ = 1.0;
}

Mat3 Session::first_global_turn() const {
  render::ViewOptions v = walking_view();
  return render::oblique_turn(mesh(), static_frame_, v, radius_);
}

double Session::opening_distance() const {
  if (!walker_) return settings.distance;
  render::ViewOptions v = walking_view();
  v.distance = 1.0;
  const double fit =
      render::fit_distance(mesh(), walking_scene().frame, v, radius_, kOpeningAspect);
  return std::clamp(kOpeningShare * fit, kMinOpeningDistance, kMaxOpeningDistance);
}

void Session::rotate4(int axis, double radians) {
  const int n = mesh().ambient_dimension();
  if (n < 4 || axis < 0 || axis > 2) return;
  if (!view4_.size()) view4_ = Mat::Identity(n, n);
  // A rotation in the (axis, w) plane of view coordinates: applied on the left of the frame.
  Mat g = Mat::Identity(n, n);
  render::rotate_rows(g, axis, 3, radians);
  view4_ = g * view4_;
  orthonormalize_rows(view4_);
}

void Session::rotate_axes(int a, int b, double radians) {
  const int n = mesh().ambient_dimension();
  if (n < 4 || a < 0 || b < 0 || a >= n || b >= n || a == b || std::max(a, b) < 3) return;
  if (!view4_.size()) view4_ = Mat::Identity(n, n);
  view4_ = walk::axis_plane_rotation(n, a, b, radians) * view4_;
  orthonormalize_rows(view4_);
}

void Session::roll4(const Vec& drag, double ball_px) {
  const int n = mesh().ambient_dimension();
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
  if (!walker_) return;
  walk::FamilyOptions o;
  o.kind = fan ? walk::FamilyOptions::Kind::kFan : walk::FamilyOptions::Kind::kParallel;
  o.count = count;
  if (fan)
    o.spread_deg = p;
  else
    o.spacing = p;
  o.trace.length = length;
  family_.clear();
  const walk::FamilyResult r = walker_->family(o);
  for (size_t k = 0; k < r.paths.size(); ++k) {
    render::Polyline pl;
    pl.dimension = mesh().ambient_dimension();
    const PointArray& pts = r.paths[k].path.points;
    pl.points.assign(pts.data(), pts.data() + pts.size() * size_t(pts.dimension()));
    pl.color = render::family_color(k);
    family_.push_back(std::move(pl));
  }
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
  s.face = walker_ ? walker_->where().simplex : -1;
  s.marker_at_origin = true;
  return s;
}

render::SceneState Session::global_scene() const {
  render::SceneState s;
  s.frame = static_frame_;
  if (view4_.size()) s.frame.rotation = view4_;
  s.face = walker_ ? walker_->where().simplex : -1;
  s.marker_at_origin = false;
  if (walker_) s.marker_point = walker_->point();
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
  v.orientation = render::Orientation::kScreen;
  v.turn = global_turn_;
  // The whole object framed under any turn of the inset's rolling ball; computed again only
  // when the 4D view changes.
  const Mat r = global_scene().frame.rotation;
  if (!(inset_fit_.rotation.size() == r.size() && inset_fit_.rotation == r &&
        inset_fit_.eye4 == v.eye4d && inset_fit_.projection == v.projection &&
        inset_fit_.mesh_version == mesh_version_)) {
    inset_fit_ = {r, v.eye4d, v.projection, mesh_version_,
                  render::fit_distance_any_turn(mesh(), global_scene().frame, v, radius_, 1.0)};
  }
  v.distance = inset_fit_.distance;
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
  // Over a blue-to-red depth map the orange trail would read as "far": green is in no map.
  if (settings.depth) d.trail_color = kTrailOnDepthColor;
  if (!walker_) d.near_radius = 0;  // nothing walks: show the whole 3-manifold
  return d;
}

const render::CutSurface* Session::cut_surface() const {
  const VolumeView view = settings.volume_view;
  if (view == VolumeView::kWhole || !walker_ || mesh().simplex_dimension() != 3) return nullptr;
  const ViewFrame f = walking_scene().frame;
  const Index start = walker_->where().simplex;
  const double r = settings.cut_radius * radius_;
  CutCache& c = cut_;
  const bool same =
      c.mesh_version == mesh_version_ && c.view == view && c.start == start &&
      c.origin.size() == f.origin.size() && c.origin == f.origin &&
      c.rotation.size() == f.rotation.size() && c.rotation == f.rotation &&
      (view == VolumeView::kSlice || (c.shape == settings.cut_shape && c.radius == r));
  if (!same) {
    c.surface = view == VolumeView::kSlice
                    ? render::slice(mesh(), f)
                    : render::cut_away(mesh(), f, settings.cut_shape, r, start);
    c.origin = f.origin, c.rotation = f.rotation, c.view = view, c.shape = settings.cut_shape;
    c.radius = r, c.start = start, c.mesh_version = mesh_version_;
    ++c.version;
  }
  return c.surface.surface.num_simplices() > 0 ? &c.surface : nullptr;
}

render::DrawOptions Session::global_draw() const {
  render::DrawOptions d = walking_draw();
  d.color_bar = false;
  d.background = {0.93f, 0.94f, 0.97f, 1.0f};
  d.line_px = 1.5f;
  d.near_radius = 0;  // the overall view shows every tetrahedron
  return d;
}

std::string Session::status() const {
  std::string where = "not walkable (shown only)";
  if (walker_) {
    Vec p = walker_->point();
    std::string pt;
    for (int i = 0; i < p.size() && i < 6; ++i) pt += fmt::format("{}{:.3f}", i ? ", " : "", p[i]);
    where = fmt::format("{} {} at ({})", simplex_noun(mesh().simplex_dimension()),
                        walker_->where().simplex, pt);
  }
  // The positioning choices in force, as far as they apply (inapplicable()).
  std::string choices;
  if (inapplicable(Choice::kFrameMode).empty())
    choices += fmt::format(" {}", name_of(walk::kModeNames, settings.frame_mode));
  if (inapplicable(Choice::kStrategy).empty())
    choices += fmt::format(" strategy {}", settings.strategy);
  if (inapplicable(Choice::kCurveMode).empty())
    choices += fmt::format(" {}", name_of(walk::kCurveModeNames, settings.curve_mode));
  if (inapplicable(Choice::kNdChoice).empty())
    choices += fmt::format(" frenet nd-choice {}", settings.nd_choice);
  return fmt::format("{} | {} in R^{} | {} | {}{}", spec_, complex_noun(mesh().simplex_dimension()),
                     mesh().ambient_dimension(), where, settings.push ? "push" : "walk", choices);
}

}  // namespace sw::app
