// The walking data of a complex, the budget, and the walks of every K (see walkable.hpp; the
// rules of a request are in walkable_rules.cpp, the families in walkable_family.cpp).
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <cmath>

namespace sw::walk {

/// What is built once, on first use (each behind its own once_flag: several threads may ask).
struct Walkable::Data {
  std::once_flag wm_once, tf_once, vf_once, vol_once, measure_once;
  std::unique_ptr<WalkMesh> wm;
  std::unique_ptr<TangentField> tf;
  std::unique_ptr<VertexFrames> vf;
  std::unique_ptr<VolumeWalker> vol;
  double density = 0;       ///< crossings per unit length (Crofton)
  bool degenerate = false;  ///< some simplex has zero measure
};

std::string plain_spelling(std::string_view word) {
  return std::string(word);
}

Walkable::Walkable(SimplicialComplex mesh, std::string source, Spelling spelling)
    : mesh_(std::move(mesh)),
      record_(std::make_shared<const MeshRecord>(mesh_record(mesh_, source))),
      spelling_(spelling ? spelling : plain_spelling),
      data_(std::make_unique<Data>()) {
  const int k = mesh_.simplex_dimension();
  if (k < 1 || k > 3)
    throw MeshError(fmt::format("{}: walking needs curves, surfaces or 3-manifolds (K = 1, 2, 3)",
                                record_->source));
}

Walkable::~Walkable() = default;

const char* Walkable::kind() const {
  static const char* kKinds[] = {"a point set", "a curve", "a surface", "a 3-manifold"};
  return kKinds[simplex_dimension()];
}

const WalkMesh& Walkable::walk_mesh() const {
  if (simplex_dimension() != 2)
    throw ArgumentError(fmt::format("{} is {}: this needs a surface (simplex dimension 2)",
                                    record_->source, kind()));
  std::call_once(data_->wm_once, [this] { data_->wm = std::make_unique<WalkMesh>(mesh_); });
  return *data_->wm;
}

const TangentField& Walkable::tangents() const {
  const WalkMesh& wm = walk_mesh();
  std::call_once(data_->tf_once, [&] { data_->tf = std::make_unique<TangentField>(wm); });
  return *data_->tf;
}

const VertexFrames& Walkable::vertex_frames() const {
  if (simplex_dimension() > 2)
    throw ArgumentError(fmt::format("{} is {}: vertex frames are for curves and surfaces",
                                    record_->source, kind()));
  std::call_once(data_->vf_once, [this] {
    data_->vf = simplex_dimension() == 2 ? std::make_unique<VertexFrames>(walk_mesh(), tangents())
                                         : std::make_unique<VertexFrames>(mesh_);
  });
  return *data_->vf;
}

const VolumeWalker& Walkable::volume() const {
  if (simplex_dimension() != 3)
    throw ArgumentError(fmt::format("{} is {}: this needs a 3-manifold (simplex dimension 3)",
                                    record_->source, kind()));
  std::call_once(data_->vol_once, [this] { data_->vol = std::make_unique<VolumeWalker>(mesh_); });
  return *data_->vol;
}

// ---- the crossing budget ------------------------------------------------------------------

namespace {

/// Area of the triangle spanned by a and b in R^N.
double area(const Vec& a, const Vec& b) {
  return 0.5 * std::sqrt(std::max(0.0, a.squaredNorm() * b.squaredNorm() - a.dot(b) * a.dot(b)));
}

/// K-measure of simplex s in R^N (length, area, volume; the Gram determinant of its edges),
/// and the (K−1)-measure of its facets, each counted by the share of it a walk crosses from
/// this side: ½ of an interior facet (its other side counts the other half), 1/m of a facet
/// of m simplices, nothing of a boundary facet (where a walk ends).
void simplex_measures(const SimplicialComplex& c, Index s, double& measure, double& facets) {
  const auto v = c.simplex(s);
  const int k = c.simplex_dimension();
  const auto p = [&](int i) { return c.position(v[size_t(i)]); };
  const auto share = [&](int f) {
    const Index nb = c.neighbor(s, f);
    if (SimplicialComplex::is_boundary(nb)) return 0.0;
    if (SimplicialComplex::is_nonmanifold(nb))
      return 1.0 / double(c.fan(kNonManifoldBase - nb).size());
    return 0.5;
  };
  facets = 0;
  if (k == 1) {
    measure = (p(1) - p(0)).norm();
    facets = share(0) + share(1);  // a vertex has measure 1 (counted once per crossing)
    return;
  }
  if (k == 2) {
    measure = area(p(1) - p(0), p(2) - p(0));
    for (int f = 0; f < 3; ++f) facets += share(f) * (p((f + 2) % 3) - p((f + 1) % 3)).norm();
    return;
  }
  Mat e(c.ambient_dimension(), 3);
  for (int i = 0; i < 3; ++i) e.col(i) = p(i + 1) - p(0);
  measure = std::sqrt(std::max(0.0, (e.transpose() * e).determinant())) / 6.0;
  for (int f = 0; f < 4; ++f) {  // the facet opposite local vertex f
    int w[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != f) w[n++] = i;
    facets += share(f) * area(p(w[1]) - p(w[0]), p(w[2]) - p(w[0]));
  }
}

/// Relative size below which a simplex counts as degenerate (of the mean simplex).
constexpr double kDegenerateMeasure = 1e-12;

}  // namespace

double Walkable::crossing_density() const {
  std::call_once(data_->measure_once, [this] {
    const int k = simplex_dimension();
    const Index n = mesh_.num_simplices();
    double total = 0, facet_total = 0, smallest = std::numeric_limits<double>::infinity();
    for (Index s = 0; s < n; ++s) {
      double m = 0, f = 0;
      simplex_measures(mesh_, s, m, f);
      total += m;
      facet_total += f;
      smallest = std::min(smallest, m);
    }
    data_->degenerate = n > 0 && !(smallest > kDegenerateMeasure * total / double(n));
    if (!(total > 0)) return;  // nothing to walk through: walks stop at once
    // Crofton: facets of measure F in a body of measure V meet an isotropic line c·F/V times
    // per unit length: c = 1 for the vertices of a curve, 2/π for the edges of a surface,
    // 1/2 for the triangles of a 3-manifold.
    const double c = k == 1 ? 1.0 : k == 2 ? 2.0 / M_PI : 0.5;
    data_->density = c * facet_total / total;
  });
  return data_->density;
}

bool Walkable::may_stop_early(const WalkSettings& s) const {
  crossing_density();  // computes data_->degenerate
  if (data_->degenerate) return true;
  const int k = simplex_dimension();
  if (mesh_.num_boundary_facets() > 0 &&
      (k != 2 || s.boundary.value_or(BoundaryPolicy::kStop) == BoundaryPolicy::kStop))
    return true;
  if (mesh_.num_nonmanifold_facets() > 0 &&
      (k == 3 || (k == 2 && s.non_manifold.value_or(NonManifoldPolicy::kLeastBend) ==
                                NonManifoldPolicy::kStop)))
    return true;
  return false;
}

std::string Walkable::trace_what(double length) const {
  return fmt::format("this walk of length {:.6g}", length);
}

void Walkable::check_budget(const TraceRequest& t) const {
  check_settings(t.settings);
  check_length(t.length);
  check_budget_at(t, origin(t.start, t.direction, true));
}

void Walkable::check_budget_at(const TraceRequest& t, const Origin& o) const {
  check_budget_value(t.max_crossings, spell("max-crossings"));
  const double estimate = crossing_density() * std::abs(t.length);
  if (!(estimate > double(t.max_crossings))) return;
  if (may_stop_early(t.settings) && dry_run_fits(t, o)) return;
  throw over_budget(estimate, t.max_crossings, trace_what(t.length), spell("max-crossings"));
}

namespace {

/// Looks at a Cancel every kCancelEvery segment ends of a surface walk (and nothing else).
struct CancelLook final : WalkObserver {
  const Cancel* cancel = nullptr;
  long long until = kCancelEvery;
  void reached(const SurfacePoint&) override {
    if (--until == 0) {
      until = kCancelEvery;
      cancel->check();
    }
  }
  bool wants_crossings() const override { return false; }
};

CurveWalkOptions curve_walk_options(const WalkSettings& s, const TraceRequest& t) {
  CurveWalkOptions o;
  o.mode = s.curve_mode.value_or(CurveMode::kTangent3DAdjust3D);
  o.frenet = s.frenet.value_or(false);
  o.nd_choice = s.nd_choice.value_or(1);
  o.record_path = t.path;
  o.record_frames = t.frames;
  o.max_crossings = t.max_crossings;
  o.cancel = t.cancel;
  return o;
}

CurveStart curve_start(const Origin& o) {
  CurveStart st;
  st.segment = o.at.simplex;
  st.t = o.at.bary[1];
  st.up = o.direction;
  return st;
}

VolumeStart volume_start(const Origin& o) {
  VolumeStart st;
  st.tet = o.at.simplex;
  st.barycentric = Vec4(o.at.bary[0], o.at.bary[1], o.at.bary[2], o.at.bary[3]);
  st.direction = o.direction;
  return st;
}

}  // namespace

TraceOptions Walkable::surface_options(const TraceRequest& t) const {
  TraceOptions o;
  o.length = t.length;
  o.mode = t.settings.mode.value_or(FrameMode::kFacet);
  o.strategy = t.settings.strategy.value_or(NdStrategy::kZWFirst);
  o.walk.boundary = t.settings.boundary.value_or(BoundaryPolicy::kStop);
  o.walk.non_manifold = t.settings.non_manifold.value_or(NonManifoldPolicy::kLeastBend);
  o.walk.max_crossings = t.max_crossings;
  o.compute_frame = t.frame || t.frames;
  o.record_frames = t.frames;
  o.record_path = t.path;
  o.cancel = t.cancel;
  return o;
}

bool Walkable::dry_run_fits(const TraceRequest& t, const Origin& o) const {
  switch (simplex_dimension()) {
    case 1: {
      TraceRequest dry = t;
      dry.path = dry.frames = false;
      CurveWalker w(mesh_, curve_walk_options(t.settings, dry));
      w.reset(curve_start(o));
      return w.walk(t.length).stopped != StopReason::kMaxCrossings;
    }
    case 2: {
      const TraceOptions opt = surface_options(t);
      WalkState st;
      st.at = surface_point(o.at);
      st.direction = st.reference = o.layout;
      WalkStats stats;
      CancelLook look;
      look.cancel = t.cancel;
      walk(walk_mesh(), st, t.length, opt.walk, t.cancel ? &look : nullptr, stats);
      return stats.stopped != StopReason::kMaxCrossings;
    }
    default: {
      VolumeWalkOptions vo;
      vo.record_path = false;
      vo.max_crossings = t.max_crossings;
      vo.cancel = t.cancel;
      return volume().walk(volume_start(o), t.length, vo).stopped != StopReason::kMaxCrossings;
    }
  }
}

// ---- walking ------------------------------------------------------------------------------

namespace {

/// Vertex-frame control on a curve (§4): the result's frames become the interpolated vertex
/// frames at the start, at every vertex crossed and at the end, row x along the way walked
/// (the frames the walker shows in frames mode).
void use_vertex_frames(const SimplicialComplex& mesh, const VertexFrames& vf, WalkResult& r) {
  const auto view = [&](Index seg, double u, const Vec& forward, Mat& f) {
    vf.curve_frame_at(seg, u, f);
    if (f.row(0).dot(forward) < 0) {  // a half-turn in x–y: row x along the way walked
      f.row(0) *= -1.0;
      f.row(1) *= -1.0;
    }
  };
  view(r.start.simplex, r.start.bary[1], r.start_direction, r.start_frame.rotation);
  view(r.end.simplex, r.end.bary[1], r.end_direction, r.frame.rotation);
  for (size_t i = 0;
       i < r.frames.size() && i < r.crossed_vertices.size() && i + 1 < r.path.simplices.size();
       ++i) {
    const Index v = r.crossed_vertices[i], seg = r.path.simplices[i + 1];
    const auto s = mesh.simplex(seg);
    const double u = s[0] == v ? 0.0 : 1.0;
    // Leaving v along the new segment: towards its other vertex.
    const Vec forward = (u == 0.0 ? 1.0 : -1.0) * (mesh.position(s[1]) - mesh.position(s[0]));
    view(seg, u, forward, r.frames[i]);
  }
}

}  // namespace

WalkResult Walkable::trace(const TraceRequest& t, std::vector<std::string>* warnings) const {
  check_settings(t.settings);
  check_length(t.length);
  const Origin o = origin(t.start, t.direction, true);
  if (warnings) warnings->insert(warnings->end(), o.warnings.begin(), o.warnings.end());
  check_budget_at(t, o);
  WalkResult r;
  switch (simplex_dimension()) {
    case 1: {
      CurveWalker w(mesh_, curve_walk_options(t.settings, t));
      w.reset(curve_start(o));
      w.walk(t.length, r);
      if (t.settings.mode == FrameMode::kFrames) use_vertex_frames(mesh_, vertex_frames(), r);
      break;
    }
    case 2: {
      const TraceOptions opt = surface_options(t);
      trace_geodesic(walk_mesh(), surface_point(o.at), o.layout, opt,
                     opt.mode != FrameMode::kFacet ? &tangents() : nullptr,
                     opt.mode == FrameMode::kFrames ? &vertex_frames() : nullptr, r);
      break;
    }
    default: {
      VolumeWalkOptions vo;
      vo.record_path = t.path;
      vo.record_frames = t.frames;
      vo.max_crossings = t.max_crossings;
      vo.cancel = t.cancel;
      r = volume().walk(volume_start(o), t.length, vo);
    }
  }
  if (r.stopped == StopReason::kMaxCrossings)
    throw budget_reached(r.crossings, r.length, t.length, t.max_crossings, trace_what(t.length),
                         spell("max-crossings"));
  r.mesh = record_;
  return r;
}

Walker Walkable::walker(const Origin& o, WalkerOptions opt) const {
  if (simplex_dimension() == 1 && o.direction.size() > 0)
    throw ArgumentError(
        fmt::format("{}: a curve walker follows the curve's tangent (a step's x walks along it)",
                    spell("direction")));
  std::optional<Walker> w;
  switch (simplex_dimension()) {
    case 1:
      w.emplace(mesh_, o.at, opt, opt.mode == FrameMode::kFrames ? &vertex_frames() : nullptr);
      break;
    case 2:
      w.emplace(walk_mesh(), surface_point(o.at), o.layout, opt,
                opt.mode != FrameMode::kFacet ? &tangents() : nullptr,
                opt.mode == FrameMode::kFrames ? &vertex_frames() : nullptr);
      break;
    default:
      w.emplace(volume(), o.at, opt);
      if (o.direction.size() > 0) {
        // Head screen up along the direction (its part in the tetrahedron): the minimal
        // rotation of rows x, y, z taking row y onto it.
        const Eigen::Map<const Mat> q = volume().basis(o.at.simplex);
        const Vec d = (q * (q.transpose() * o.direction)).normalized();
        Mat& r = w->s_.volume.frame.rotation;
        const Vec y = r.row(1).transpose();
        const double c = std::clamp(y.dot(d), -1.0, 1.0);
        Vec u = d - c * y;  // in the plane of y and d, orthogonal to y
        if (u.norm() > 1e-15) {
          u.normalize();
          rotate_plane_ambient(r, y, u, sw::math::acos(c));
        } else if (c < 0) {
          rotate_rows(r, 1, 2, M_PI);  // straight down: a half-turn about x
        }
        w->s_.volume.direction = d;
      }
  }
  w->walkable_ = this;
  return std::move(*w);
}

}  // namespace sw::walk
