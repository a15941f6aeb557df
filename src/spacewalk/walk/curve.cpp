// Curve walker (Hanson & Ma §2). See curve.hpp for the frame convention and the modes.
#include <spacewalk/walk/curve.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/tolerances.hpp>

#include <algorithm>
#include <cmath>

namespace sw::walk {

namespace {

/// Rows r ← G r for the ambient plane rotation p (turns p.u towards p.v by t·angle). O(N²).
void rotate_rows(Mat& f, const RotationPlane& p, double t = 1.0) {
  const double th = t * p.angle, c = std::cos(th), s = std::sin(th);
  const Vec cu = f * p.u, cv = f * p.v;
  f.noalias() += ((c - 1.0) * cu - s * cv) * p.u.transpose();
  f.noalias() += ((c - 1.0) * cv + s * cu) * p.v.transpose();
}

/// The point at parameter t of segment s: barycentrics (1 − t, t).
SimplexPoint segment_point(Index s, double t) {
  SimplexPoint p{s, Barycentric(2)};
  p.bary << 1.0 - t, t;
  return p;
}

/// x with its components along the first k rows of f removed (two Gram–Schmidt passes, so the
/// result is orthogonal to round-off even when x is nearly in their span).
Vec perp_to_rows(Vec x, const Mat& f, int k) {
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < k; ++i) x -= x.dot(f.row(i).transpose()) * f.row(i).transpose();
  return x;
}

}  // namespace

CurveMode parse_curve_mode(const std::string& s) {
  if (s == "2d-tangent") return CurveMode::kTangent2D;
  if (s == "3d-2d") return CurveMode::kTangent3DAdjust2D;
  if (s == "3d-3d") return CurveMode::kTangent3DAdjust3D;
  if (s == "screen-2d") return CurveMode::kScreen2D;
  throw ArgumentError("curve mode: expected 2d-tangent, 3d-2d, 3d-3d or screen-2d, got '" + s +
                      "'");
}

std::string to_string(CurveMode m) {
  switch (m) {
    case CurveMode::kTangent2D:
      return "2d-tangent";
    case CurveMode::kTangent3DAdjust2D:
      return "3d-2d";
    case CurveMode::kTangent3DAdjust3D:
      return "3d-3d";
    case CurveMode::kScreen2D:
      return "screen-2d";
  }
  return "?";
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

CurveWalker::CurveWalker(const SimplicialComplex& c, CurveWalkOptions opts)
    : c_(&c), opts_(opts), N_(c.ambient_dimension()) {
  if (c.simplex_dimension() != 1)
    throw ArgumentError(c.name() + ": the curve walker needs a curve (K=1), got K=" +
                        std::to_string(c.simplex_dimension()));
  if (c.num_simplices() == 0) throw ArgumentError(c.name() + ": the curve has no segments");
  if (N_ < 2) throw ArgumentError(c.name() + ": curves need N >= 2");
  if (opts_.nd_choice < 1 || opts_.nd_choice > 3)
    throw ArgumentError("N-D choice: expected 1, 2 or 3, got " + std::to_string(opts_.nd_choice));
  if (opts_.frenet && opts_.mode == CurveMode::kTangent2D)
    throw ArgumentError(
        "the Frenet frame needs a 3D tangent mode (3d-2d or 3d-3d): the 2d-tangent "
        "projection plane is fixed");
  if (opts_.mode == CurveMode::kScreen2D) opts_.frenet = true;
}

Vec CurveWalker::edge(Index s) const {
  auto v = c_->simplex(s);
  return c_->position(v[1]) - c_->position(v[0]);
}

Vec CurveWalker::projected(const Vec& v) const {
  return plane_ * (plane_.transpose() * v);
}

double CurveWalker::metric_length(Index s) const {
  const Vec e = edge(s);
  return opts_.mode == CurveMode::kTangent2D ? (plane_.transpose() * e).norm() : e.norm();
}

Vec CurveWalker::point() const {
  auto v = c_->simplex(seg_);
  return (1.0 - u_) * c_->position(v[0]) + u_ * c_->position(v[1]);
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

void CurveWalker::apply_stage(const RotationPlane& p, std::vector<RotationPlane>* stages) {
  if (p.angle == 0.0) return;
  rotate_rows(frame_.rotation, p);
  if (stages) stages->push_back(p);
  keep_orthonormal(frame_.rotation, rotations_since_);
}

void CurveWalker::roll_normal_into_plane(const Vec& n, bool force_positive,
                                         std::vector<RotationPlane>* stages) {
  if (N_ < 3) return;  // in R^2 the projection plane is everything
  const Vec r1 = frame_.rotation.row(1).transpose();
  const Vec r2 = frame_.rotation.row(2).transpose();
  // Exactly ⟂ the screen line, so the roll cannot move row 0.
  Vec np = perp_to_rows(n, frame_.rotation, 1);
  if (!(np.norm() > 0.5)) return;
  np.normalize();
  const Vec target = (force_positive || r1.dot(np) >= 0) ? np : Vec(-np);
  // Both r1 and target are ⟂ row 0, so the plane of the hinge fixes the tangent.
  Rotation g = hinge_rotation(r1, target, r2);
  for (const auto& p : g.planes) apply_stage(p, stages);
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
  const Vec r1 = f.row(1).transpose();

  if (opts_.mode == CurveMode::kTangent2D) {
    // §2 "2D tangent": rotate inside the fixed projection plane by the angle between the
    // projected tangents; a segment seen end-on (zero projection) does not rotate.
    const Vec ap = f.row(0).transpose();
    Vec bp = projected(b);
    double turn = 0;
    if (bp.norm() > kCollinear) {
      bp.normalize();
      turn = std::atan2(bp.dot(r1), bp.dot(ap));
      Rotation g = hinge_rotation(ap, bp, r1);
      for (const auto& p : g.planes) apply_stage(p, st);
      f.row(0) = bp.transpose();  // snap: the projected tangent is on the screen line
    }
    if (tr) tr->after = f;
    return turn;
  }

  // Signed turning angle, measured in the projection plane before the vertex.
  const double sin_t = (b - b.dot(a) * a).norm();
  const double turn = std::atan2(sin_t, std::clamp(a.dot(b), -1.0, 1.0)) * (b.dot(r1) < 0 ? -1 : 1);

  auto align_3d = [&] {  // "3D tangent, 3D adjustment": the plane of (P, P_edge, P')
    Rotation g = hinge_rotation(a, b, Vec(f.row(1).transpose()));
    for (const auto& p : g.planes) apply_stage(p, st);
  };
  auto align_2d = [&] {  // "3D tangent, 2D adjustment" (Figure 3): rock about x2 − x1, then
                         // rotate in the projection plane.
    Vec c = perp_to_rows(b, f, 1);  // b ⟂ the current line (row 0 = a)
    if (c.norm() > kCollinear && N_ >= 3) {
      c.normalize();
      const Vec row1 = f.row(1).transpose();
      const Vec target = row1.dot(c) >= 0 ? c : Vec(-c);
      Rotation rock = hinge_rotation(row1, target, Vec(f.row(2).transpose()));
      for (const auto& p : rock.planes) apply_stage(p, st);
    }
    Rotation g = hinge_rotation(Vec(f.row(0).transpose()), b, Vec(f.row(1).transpose()));
    for (const auto& p : g.planes) apply_stage(p, st);
  };

  if (!opts_.frenet) {
    if (opts_.mode == CurveMode::kTangent3DAdjust2D)
      align_2d();
    else
      align_3d();
  } else {
    // Discrete Frenet normal of the new segment: the curvature vector T_after − T_before (in
    // the forward orientation) made orthogonal to b; collinear: keep the previous normal.
    const Vec kv = sigma * (b - a);
    Vec nvec = kv - kv.dot(b) * b;
    nvec -= nvec.dot(b) * b;
    Vec normal;
    if (nvec.norm() > kCollinear) {
      normal = nvec.normalized();
    } else if (normal_.size() == N_) {
      Vec keep = normal_ - normal_.dot(b) * b;
      if (keep.norm() > kCollinear) normal = keep.normalized();
    }
    const bool positive = opts_.mode == CurveMode::kScreen2D;
    if (opts_.nd_choice == 2) {
      align_2d();
    } else if (opts_.mode == CurveMode::kTangent3DAdjust2D) {
      align_2d();
    } else {
      align_3d();
    }
    if (normal.size() == N_) {
      roll_normal_into_plane(normal, positive, st);
      normal_ = normal;
    }
    if (opts_.mode == CurveMode::kScreen2D && N_ >= 4 && prev_tangent_.size() == N_) {
      // Generalised Frenet third vector of the 3-simplex x0..x3: the component of the
      // segment two back (walking order) orthogonal to span(a, b); positive torsion sign.
      Vec bg = perp_to_rows(prev_tangent_, f, 2);
      if (bg.norm() > kCollinear) {
        bg.normalize();
        Rotation g = hinge_rotation(Vec(f.row(2).transpose()), bg, Vec(f.row(3).transpose()));
        for (const auto& p : g.planes) apply_stage(p, st);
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
  if (!std::isfinite(length)) throw ArgumentError("the length must be finite");
  const double sigma = length < 0 ? -1.0 : 1.0;
  res.dimension = N_;
  res.simplex_dimension = 1;
  res.curve_mode = to_string(opts_.mode);
  res.frenet = opts_.frenet;
  res.nd_choice = opts_.nd_choice;
  res.has_frame = true;
  res.requested_length = length;
  res.start = segment_point(seg_, u_);
  res.start_point = point();
  res.start_direction = sigma * tangent();
  frame_.origin = res.start_point;
  res.start_frame = frame_;
  if (opts_.record_path) res.path.points.push_back(res.start_point);
  transitions_.clear();

  double remaining = std::abs(length), travelled = 0;
  Index zero_run = 0;
  res.stopped = StopReason::kLength;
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
    Index ns;
    int nf;
    if (nb >= 0) {
      ns = nb;
      nf = c_->neighbor_facet(seg_, f);
    } else {
      // A branch point (≥ 3 segments at the vertex): local continuity of the tangent (§2
      // remark) — continue into the segment whose outgoing direction is closest to the
      // current travel direction.
      const Vec travel = sigma * tangent();
      double best = -2;
      ns = -1;
      nf = 0;
      for (HalfFacet h : c_->fan(kNonManifoldBase - nb)) {
        const Index s2 = static_cast<Index>(h / 2);
        const int f2 = static_cast<int>(h % 2);
        if (s2 == seg_ && f2 == f) continue;
        const int entry = 1 - f2;
        Vec out = edge(s2) * (entry == 0 ? 1.0 : -1.0);
        if (out.norm() > 0) out.normalize();
        const double d = out.dot(travel);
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
    const Vec a = tangent();
    Vec e = edge(ns);
    Vec b = a;
    if (e.norm() > 0) b = e.normalized() * static_cast<double>(new_orient);
    const Index old_seg = seg_;
    seg_ = ns;
    tangent_ = b;
    u_ = entry;
    orient_ = new_orient;
    CurveTransition tr;
    const bool rec = opts_.record_transitions;
    if (b != a) {
      res.turning_angle += transition(a, b, sigma, vertex, rec ? &tr : nullptr);
    } else if (rec) {
      tr.vertex = vertex;
      tr.before = tr.after = frame_.rotation;
    }
    prev_tangent_ = a;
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
  res.end_point = point();
  res.end_direction = sigma * tangent();
  frame_.origin = res.end_point;
  res.frame = frame_;
  if (opts_.record_path) {
    res.path.simplices.push_back(seg_);
    res.path.points.push_back(res.end_point);
  }
  return res;
}

CurveWalkResult walk_curve(const SimplicialComplex& c, const CurveStart& start, double length,
                           const CurveWalkOptions& opts) {
  CurveWalker w(c, opts);
  w.reset(start);
  return w.walk(length);
}

}  // namespace sw::walk
