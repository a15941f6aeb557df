// Curve walker (Hanson & Ma §2). See curve.hpp for the frame convention and the modes.
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/curve.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/walk/words.hpp>

#include <algorithm>
#include <cmath>

namespace sw::walk {

namespace {

/// Rows r ← G r for the ambient plane rotation p (turns p.u towards p.v by t·angle). O(N²).
void rotate_rows(Mat& f, const RotationPlane& p, double t = 1.0) {
  rotate_plane_ambient(f, p.u, p.v, t * p.angle);
}

/// The point at parameter t of segment s: barycentrics (1 − t, t).
SimplexPoint segment_point(Index s, double t) {
  SimplexPoint p{s, Barycentric(2)};
  p.bary << 1.0 - t, t;
  return p;
}

/// out ← x with its components along the first k rows of f removed (two Gram–Schmidt passes,
/// so the result is orthogonal to round-off even when x is nearly in their span).
/// \pre out does not alias x
void perp_to_rows(const Vec& x, const Mat& f, int k, Vec& out) {
  out = x;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < k; ++i) out -= out.dot(f.row(i).transpose()) * f.row(i).transpose();
}

}  // namespace

CurveMode parse_curve_mode(const std::string& s) {
  return parse_word(kCurveModeNames, s, "curve mode");
}

std::string to_string(CurveMode m) {
  return std::string(name_of(kCurveModeNames, m));
}

Mat CurveTransition::frame_at(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  if (geodesic) return FrameGeodesic(before, after).frame_at(t);
  Mat f = before;
  const double m = static_cast<double>(stages.size());
  for (size_t k = 0; k < stages.size(); ++k) {
    const double tk = std::clamp(t * m - static_cast<double>(k), 0.0, 1.0);
    if (tk > 0) rotate_rows(f, stages[k], tk);
  }
  return t >= 1.0 ? after : f;
}

namespace {

/// \throw ArgumentError for an N-D choice outside 1..3 or Frenet with the fixed plane.
void check_curve_options(const CurveWalkOptions& o) {
  if (o.nd_choice < 1 || o.nd_choice > 3)
    throw ArgumentError("N-D choice: expected 1, 2 or 3, got " + std::to_string(o.nd_choice));
  if (o.frenet && o.mode == CurveMode::kTangent2D)
    throw ArgumentError(
        "the Frenet frame needs a 3D tangent mode (3d-2d or 3d-3d): the 2d-tangent "
        "projection plane is fixed");
}

}  // namespace

CurveWalker::CurveWalker(const SimplicialComplex& c, CurveWalkOptions opts)
    : c_(&c), opts_(opts), N_(c.ambient_dimension()) {
  if (c.simplex_dimension() != 1)
    throw ArgumentError(c.name() + ": the curve walker needs a curve (K=1), got K=" +
                        std::to_string(c.simplex_dimension()));
  if (c.num_simplices() == 0) throw ArgumentError(c.name() + ": the curve has no segments");
  if (N_ < 2) throw ArgumentError(c.name() + ": curves need N >= 2");
  check_curve_options(opts_);
  if (opts_.mode == CurveMode::kScreen2D) opts_.frenet = true;
  for (Vec* v : {&w_.a, &w_.b, &w_.e, &w_.r1, &w_.r2, &w_.c, &w_.t, &w_.n, &w_.k, &w_.fa, &w_.fb,
                 &w_.hu, &w_.hv})
    v->setZero(N_);
}

void CurveWalker::set_options(const CurveWalkOptions& opts) {
  check_curve_options(opts);
  const CurveMode old = opts_.mode;
  opts_ = opts;
  if (opts_.mode == CurveMode::kScreen2D) opts_.frenet = true;
  if (frame_.rotation.rows() != N_) return;  // not placed yet: reset() builds the frame
  Mat& f = frame_.rotation;
  if (opts_.mode == CurveMode::kTangent2D && old != CurveMode::kTangent2D) {
    plane_.resize(N_, 2);  // the plane on screen now is the one walked from here (§2)
    plane_.col(0) = f.row(0).transpose();
    plane_.col(1) = f.row(1).transpose();
  } else if (old == CurveMode::kTangent2D && opts_.mode != CurveMode::kTangent2D) {
    // Row 0 was the projected tangent; the 3D modes keep the tangent itself on row 0.
    const Vec r0 = f.row(0).transpose();
    const Vec fallback = f.row(1).transpose();
    hinge_stage(r0, tangent_, fallback, nullptr);
    f.row(0) = tangent_.transpose();
    orthonormalize_rows(f);
  }
}

Vec CurveWalker::edge(Index s) const {
  auto v = c_->simplex(s);
  return c_->position(v[1]) - c_->position(v[0]);
}

Vec CurveWalker::projected(const Vec& v) const {
  return plane_ * (plane_.transpose() * v);
}

double CurveWalker::metric_length(Index s) const {
  auto v = c_->simplex(s);
  const auto e = c_->position(v[1]) - c_->position(v[0]);  // an expression: no temporary
  if (opts_.mode != CurveMode::kTangent2D) return e.norm();
  const double x = plane_.col(0).dot(e), y = plane_.col(1).dot(e);
  return std::sqrt(x * x + y * y);
}

Vec CurveWalker::point() const {
  Vec p;
  point_into(p);
  return p;
}

void CurveWalker::point_into(Vec& out) const {
  auto v = c_->simplex(seg_);
  out.noalias() = (1.0 - u_) * c_->position(v[0]) + u_ * c_->position(v[1]);
}

Vec CurveWalker::tangent() const {
  return tangent_;
}

void CurveWalker::reset(const CurveStart& start) {
  if (start.segment < 0 || start.segment >= c_->num_simplices())
    throw ArgumentError("start segment " + std::to_string(start.segment) + " out of range [0," +
                        std::to_string(c_->num_simplices()) + ")");
  if (!(start.t >= -tol::kBarycentricEps && start.t <= 1.0 + tol::kBarycentricEps))
    throw ArgumentError("start: segment parameter t must be in [0,1], got " +
                        std::to_string(start.t));
  seg_ = start.segment;
  u_ = std::clamp(start.t, 0.0, 1.0);
  orient_ = 1;
  if (!(edge(seg_).norm() > 0))
    throw ArgumentError("start segment " + std::to_string(seg_) + " has zero length");
  tangent_ = edge(seg_).normalized();
  prev_tangent_ = Vec();
  rotations_since_ = 0;
  init_frame(start.up, start.plane);
}

void CurveWalker::init_frame(const Vec& up, const Mat& plane) {
  Vec t = edge(seg_).normalized();
  Vec n;
  if (plane.size() > 0 && opts_.mode == CurveMode::kTangent2D) {
    if (plane.rows() != N_ || plane.cols() != 2)
      throw ArgumentError("curve start: the projection plane must be N x 2");
    Mat q = plane.transpose();
    orthonormalize_rows(q);
    if (!q.allFinite()) throw ArgumentError("curve start: degenerate projection plane");
    Vec tp = q.transpose() * (q * t);
    if (!(tp.norm() > kCollinear))
      throw ArgumentError("curve start: the start segment is orthogonal to the projection plane");
    tp.normalize();
    const Vec2 c = q * tp;  // coordinates of the projected tangent in (col0, col1)
    t = c(0) * q.row(0).transpose() + c(1) * q.row(1).transpose();
    n = -c(1) * q.row(0).transpose() + c(0) * q.row(1).transpose();
  } else if (up.size() > 0) {
    if (up.size() != N_)
      throw ArgumentError("curve start: up vector has " + std::to_string(up.size()) +
                          " components, the curve lives in R^" + std::to_string(N_));
    n = up - up.dot(t) * t;
    if (!(n.norm() > 1e-12 * up.norm()))
      throw ArgumentError("curve start: the up/direction vector is parallel to the tangent");
  } else {
    // Discrete Frenet normal ahead: the first following segment that is not collinear.
    Index s = seg_;
    int lv = 1;  // walking towards local vertex 1 of s
    for (int k = 0; k < 64 && n.size() == 0; ++k) {
      const Index nb = c_->neighbor(s, 1 - lv);
      if (nb < 0) break;  // open end or branch: no unique continuation
      const int nf = c_->neighbor_facet(s, 1 - lv);
      const int entry = 1 - nf;  // local vertex of nb at which we arrive
      Vec b = edge(nb) * (entry == 0 ? 1.0 : -1.0);
      if (b.norm() > 0) {
        b.normalize();
        const Vec perp = b - b.dot(t) * t;
        if (perp.norm() > kCollinear) n = perp;
      }
      s = nb;
      lv = 1 - entry;
      if (s == seg_) break;
    }
    if (n.size() == 0) {
      Mat r(1, N_);
      r.row(0) = t.transpose();
      n = axis_completion(r, 1);
    }
  }
  Mat f(N_, N_);
  f.row(0) = t.transpose();
  f.row(1) = n.normalized().transpose();
  if (N_ == 3) {
    const Vec3 t3 = t.head<3>(), n3 = n.normalized().head<3>();
    f.row(2) = Vec(t3.cross(n3).normalized()).transpose();
  } else {
    for (int k = 2; k < N_; ++k) f.row(k) = axis_completion(f, k).transpose();
  }
  orthonormalize_rows(f);
  // Right-handed frames only (det +1), or the screen shows the mirror image. In R^2 the frame is
  // fixed by T alone, so row 1 becomes the left normal J·T whatever turn or `up` came first.
  if (f.determinant() < 0) f.row(N_ == 2 ? 1 : N_ - 1) *= -1.0;
  frame_.rotation = f;
  frame_.origin = point();
  normal_ = f.row(1).transpose();
  if (opts_.mode == CurveMode::kTangent2D) {
    plane_.resize(N_, 2);
    plane_.col(0) = f.row(0).transpose();
    plane_.col(1) = f.row(1).transpose();
  }
}

void CurveWalker::apply_stage(const Vec& u, const Vec& v, double angle,
                              std::vector<RotationPlane>* stages) {
  if (angle == 0.0) return;
  rotate_plane_ambient(frame_.rotation, u, v, angle);
  if (stages) stages->push_back({u, v, angle});
  keep_orthonormal(frame_.rotation, rotations_since_);
}

void CurveWalker::hinge_stage(const Vec& from, const Vec& to, const Vec& fallback,
                              std::vector<RotationPlane>* stages) {
  double angle = 0;
  if (hinge_plane(from, to, fallback, w_.hu, w_.hv, angle))
    apply_stage(w_.hu, w_.hv, angle, stages);
}

void CurveWalker::roll_normal_into_plane(const Vec& n, bool force_positive,
                                         std::vector<RotationPlane>* stages) {
  if (N_ < 3) return;  // in R^2 the projection plane is everything
  w_.fa = frame_.rotation.row(1).transpose();
  w_.fb = frame_.rotation.row(2).transpose();
  // Exactly ⟂ the screen line, so the roll cannot move row 0.
  perp_to_rows(n, frame_.rotation, 1, w_.c);
  if (!(w_.c.norm() > 0.5)) return;
  w_.c.normalize();
  if (!(force_positive || w_.fa.dot(w_.c) >= 0)) w_.c = -w_.c;
  // Both r1 and target are ⟂ row 0, so the plane of the hinge fixes the tangent.
  hinge_stage(w_.fa, w_.c, w_.fb, stages);
}

double CurveWalker::transition(const Vec& a, const Vec& b, double sigma, Index vertex,
                               CurveTransition* tr) {
  Mat& f = frame_.rotation;
  if (tr) {
    tr->vertex = vertex;
    tr->before = f;
    tr->stages.clear();
    tr->geodesic = false;
  }
  std::vector<RotationPlane>* st = tr ? &tr->stages : nullptr;
  w_.r1 = f.row(1).transpose();

  if (opts_.mode == CurveMode::kTangent2D) {
    // §2 "2D tangent": rotate inside the fixed projection plane by the angle between the
    // projected tangents; a segment seen end-on (zero projection) does not rotate.
    w_.r2 = f.row(0).transpose();
    const double px = plane_.col(0).dot(b), py = plane_.col(1).dot(b);
    w_.t.noalias() = px * plane_.col(0) + py * plane_.col(1);
    double turn = 0;
    if (w_.t.norm() > kCollinear) {
      w_.t.normalize();
      turn = sw::math::atan2(w_.t.dot(w_.r1), w_.t.dot(w_.r2));
      hinge_stage(w_.r2, w_.t, w_.r1, st);
      f.row(0) = w_.t.transpose();  // snap: the projected tangent is on the screen line
    }
    if (tr) tr->after = f;
    return turn;
  }

  // Signed turning angle, measured in the projection plane before the vertex.
  const double sin_t = (b - b.dot(a) * a).norm();
  const double turn =
      sw::math::atan2(sin_t, std::clamp(a.dot(b), -1.0, 1.0)) * (b.dot(w_.r1) < 0 ? -1 : 1);

  auto align_3d = [&] {  // "3D tangent, 3D adjustment": the plane of (P, P_edge, P')
    w_.r2 = f.row(1).transpose();
    hinge_stage(a, b, w_.r2, st);
  };
  auto align_2d = [&] {  // "3D tangent, 2D adjustment" (Figure 3): rock about x2 − x1, then
                         // rotate in the projection plane.
    perp_to_rows(b, f, 1, w_.e);  // b ⟂ the current line (row 0 = a)
    if (w_.e.norm() > kCollinear && N_ >= 3) {
      w_.e.normalize();
      w_.r1 = f.row(1).transpose();
      if (!(w_.r1.dot(w_.e) >= 0)) w_.e = -w_.e;
      w_.r2 = f.row(2).transpose();
      hinge_stage(w_.r1, w_.e, w_.r2, st);
    }
    w_.r1 = f.row(0).transpose();
    w_.r2 = f.row(1).transpose();
    hinge_stage(w_.r1, b, w_.r2, st);
  };

  if (!opts_.frenet) {
    if (opts_.mode == CurveMode::kTangent3DAdjust2D)
      align_2d();
    else
      align_3d();
  } else {
    // Discrete Frenet normal of the new segment: the curvature vector T_after − T_before (in
    // the forward orientation) made orthogonal to b; collinear: keep the previous normal.
    w_.k.noalias() = sigma * (b - a);
    w_.n.noalias() = w_.k - w_.k.dot(b) * b;
    w_.n -= w_.n.dot(b) * b;
    bool have_normal = false;  // the normal, in w_.t
    if (w_.n.norm() > kCollinear) {
      w_.t = w_.n / w_.n.norm();
      have_normal = true;
    } else if (normal_.size() == N_) {
      w_.t.noalias() = normal_ - normal_.dot(b) * b;
      if (w_.t.norm() > kCollinear) {
        w_.t.normalize();
        have_normal = true;
      }
    }
    const bool positive = opts_.mode == CurveMode::kScreen2D;
    if (opts_.nd_choice == 2) {
      align_2d();
    } else if (opts_.mode == CurveMode::kTangent3DAdjust2D) {
      align_2d();
    } else {
      align_3d();
    }
    if (have_normal) {
      roll_normal_into_plane(w_.t, positive, st);
      normal_ = w_.t;
    }
    if (opts_.mode == CurveMode::kScreen2D && N_ >= 4 && prev_tangent_.size() == N_) {
      // Generalised Frenet third vector of the 3-simplex x0..x3: the component of the
      // segment two back (walking order) orthogonal to span(a, b); positive torsion sign.
      perp_to_rows(prev_tangent_, f, 2, w_.e);
      if (w_.e.norm() > kCollinear) {
        w_.e.normalize();
        w_.r1 = f.row(2).transpose();
        w_.r2 = f.row(3).transpose();
        hinge_stage(w_.r1, w_.e, w_.r2, st);
      }
    }
    if (opts_.nd_choice == 3) {
      // Geodesic between the old frame and the target: replace the staged path by the SO(N)
      // geodesic (the relative rotation acts inside S = span(row0, row1, b) only).
      if (tr) {
        tr->stages.clear();
        tr->geodesic = true;
      }
    }
  }
  f.row(0) = b.transpose();  // snap the screen line onto the tangent (round-off only)
  if (tr) tr->after = f;
  return turn;
}

CurveWalkResult CurveWalker::walk(double length) {
  CurveWalkResult res;
  walk(length, res);
  return res;
}

void CurveWalker::walk(double length, CurveWalkResult& res) {
  if (!std::isfinite(length)) throw ArgumentError("the length must be finite");
  const double sigma = length < 0 ? -1.0 : 1.0;
  // Every field is rewritten; the containers keep their storage (room for a step's crossings
  // from the start, so a longer step than the ones before does not grow them).
  constexpr size_t kReserved = 64;
  if (res.crossed_vertices.capacity() < kReserved) {
    if (res.path.points.dimension() != N_) res.path.points = PointArray(N_);
    res.path.points.reserve(kReserved);
    res.path.simplices.reserve(kReserved);
    res.crossed_vertices.reserve(kReserved);
  }
  res.dimension = N_;
  res.simplex_dimension = 1;
  res.curve_mode = to_string(opts_.mode);
  res.frenet = opts_.frenet;
  res.nd_choice = opts_.nd_choice;
  res.has_frame = true;
  res.stopped = StopReason::kLength;
  res.requested_length = length;
  res.length = 0;
  res.start = segment_point(seg_, u_);
  point_into(res.start_point);
  res.start_direction = sigma * tangent_;
  res.crossings = 0;
  res.branch_choices = 0;
  res.turning_angle = 0;
  res.path.points.clear();
  res.path.simplices.clear();
  res.crossed_vertices.clear();
  res.frames.clear();
  transitions_.clear();
  frame_.origin = res.start_point;
  res.start_frame = frame_;
  if (opts_.record_path) res.path.points.push_back(res.start_point);
  auto edge_into = [&](Index s, Vec& out) {
    auto v = c_->simplex(s);
    out.noalias() = c_->position(v[1]) - c_->position(v[0]);
  };

  double remaining = std::abs(length), travelled = 0;
  Index zero_run = 0;
  while (remaining > 0) {
    const double ell = metric_length(seg_);
    const int delta = orient_ * static_cast<int>(sigma);  // +1: towards local vertex 1
    const double dist = delta > 0 ? (1.0 - u_) * ell : u_ * ell;
    if (ell > 0 && remaining <= dist) {
      u_ = std::clamp(u_ + delta * remaining / ell, 0.0, 1.0);
      travelled += remaining;
      remaining = 0;
      break;
    }
    travelled += dist;
    remaining -= dist;
    const int lv = delta > 0 ? 1 : 0;
    u_ = lv;
    const int f = 1 - lv;  // the facet opposite local vertex f is the end at vertex lv
    const Index vertex = c_->simplex(seg_)[lv];
    const Index nb = c_->neighbor(seg_, f);
    if (nb == kBoundary) {
      res.stopped = StopReason::kEndOfCurve;
      break;
    }
    if (res.crossings >= opts_.max_crossings) {
      res.stopped = StopReason::kMaxCrossings;
      break;
    }
    if (opts_.cancel && res.crossings % kCancelEvery == kCancelEvery - 1) opts_.cancel->check();
    Index ns;
    int nf;
    if (nb >= 0) {
      ns = nb;
      nf = c_->neighbor_facet(seg_, f);
    } else {
      // A branch point (≥ 3 segments at the vertex): local continuity of the tangent (§2
      // remark) — continue into the segment whose outgoing direction is closest to the
      // current travel direction.
      w_.a = sigma * tangent_;
      double best = -2;
      ns = -1;
      nf = 0;
      for (HalfFacet h : c_->fan(kNonManifoldBase - nb)) {
        const Index s2 = static_cast<Index>(h / 2);
        const int f2 = static_cast<int>(h % 2);
        if (s2 == seg_ && f2 == f) continue;
        const int entry = 1 - f2;
        edge_into(s2, w_.e);
        if (entry != 0) w_.e = -w_.e;
        if (w_.e.norm() > 0) w_.e.normalize();
        const double d = w_.e.dot(w_.a);
        if (d > best) best = d, ns = s2, nf = f2;
      }
      if (ns < 0) {
        res.stopped = StopReason::kEndOfCurve;
        break;
      }
      ++res.branch_choices;
    }
    const int entry = 1 - nf;  // local vertex of ns at the shared vertex
    const int new_delta = entry == 0 ? 1 : -1;
    const int new_orient = new_delta * static_cast<int>(sigma);
    w_.a = tangent_;
    edge_into(ns, w_.e);
    w_.b = w_.a;
    if (w_.e.norm() > 0) w_.b = w_.e / w_.e.norm() * static_cast<double>(new_orient);
    const Index old_seg = seg_;
    seg_ = ns;
    tangent_ = w_.b;
    u_ = entry;
    orient_ = new_orient;
    CurveTransition tr;
    const bool rec = opts_.record_transitions;
    if (w_.b != w_.a) {
      res.turning_angle += transition(w_.a, w_.b, sigma, vertex, rec ? &tr : nullptr);
    } else if (rec) {
      tr.vertex = vertex;
      tr.before = tr.after = frame_.rotation;
    }
    prev_tangent_ = w_.a;
    ++res.crossings;
    res.crossed_vertices.push_back(vertex);
    if (opts_.record_path) {
      res.path.simplices.push_back(old_seg);
      res.path.points.push_back(c_->position(vertex));
    }
    if (opts_.record_frames) res.frames.push_back(frame_.rotation);
    if (rec) transitions_.push_back(std::move(tr));
    if (metric_length(seg_) <= 0) {
      if (++zero_run > c_->num_simplices()) {
        res.stopped = StopReason::kDegenerate;
        break;
      }
    } else {
      zero_run = 0;
    }
  }
  res.length = sigma * travelled;
  res.end = segment_point(seg_, u_);
  point_into(res.end_point);
  res.end_direction = sigma * tangent_;
  frame_.origin = res.end_point;
  res.frame = frame_;
  if (opts_.record_path) {
    res.path.simplices.push_back(seg_);
    res.path.points.push_back(res.end_point);
  }
}

CurveWalkResult walk_curve(const SimplicialComplex& c, const CurveStart& start, double length,
                           const CurveWalkOptions& opts) {
  CurveWalker w(c, opts);
  w.reset(start);
  return w.walk(length);
}

}  // namespace sw::walk
