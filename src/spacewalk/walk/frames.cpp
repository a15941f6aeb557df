#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/frames.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace sw::walk {

namespace {
inline double sgn(double x) { return x >= 0 ? 1.0 : -1.0; }

void append(Rotation& r, const Rotation& s) { r.planes.insert(r.planes.end(), s.planes.begin(), s.planes.end()); }

/// Unit vector along (the z, w, … components of) v; false if they vanish.
bool hidden_part(const Vec& v, Vec& out, double& bz, double& beta) {
  const int n = int(v.size());
  bz = v(2);
  beta = n > 3 ? v.tail(n - 3).norm() : 0.0;
  if (beta <= tol::kParallel) return false;
  out = v;
  out.head(2).setZero();
  out.normalize();
  return true;
}

/// Strategy 3: the new frame from the old and new winged-edge 3-simplices (Figure 7),
/// Q acting in span(x, y, z, ŵ): Q ê = ê, Q B̂ = Â, Q Â = Â cos θ − s ẑ sin θ, and on the
/// orthonormal completion C = (B̂ − Â cos θ)/sin θ, D = (−β ẑ + b_z ŵ)/sin θ: Q C = Â sin θ +
/// s ẑ cos θ, Q D = s ŵ (det +1). s = sign(b_z), the same choice as strategies 1 and 2.
Mat geodesic_target(const Mat& r, const Vec& a, const Vec& b) {
  const int n = int(r.rows());
  const double c = a.dot(b);
  const Vec cw = b - c * a;
  const double s_t = cw.norm();
  if (s_t <= tol::kParallel && c > 0) return r;
  const double bz = b(2), s = sgn(bz);
  const double beta = n > 3 ? b.tail(n - 3).norm() : 0.0;
  const Vec ez = Vec::Unit(n, 2);
  Vec cc = s_t > tol::kParallel ? Vec(cw / s_t) : Vec(s * ez);
  const double sin_t = s_t > tol::kParallel ? s_t : 0.0, cos_t = s_t > tol::kParallel ? c : -1.0;
  Mat q = Mat::Identity(n, n);
  const Vec qa = cos_t * a - s * sin_t * ez, qc = sin_t * a + s * cos_t * ez;
  q += (qa - a) * a.transpose() + (qc - cc) * cc.transpose();
  if (beta > tol::kParallel && s_t > tol::kParallel) {
    Vec w = b;
    w.head(3).setZero();
    w /= beta;
    const Vec d = (-beta * ez + bz * w) / s_t;
    q += (s * w - d) * d.transpose();
  }
  Mat out = q * r;
  orthonormalize_rows(out);
  return out;
}
}  // namespace

Mat FrameTransition::frame_at(double t) const {
  if (t >= 1.0) return after;
  if (t <= 0.0) return before;
  Mat f = before;
  path.apply_left(f, t);
  return f;
}

FrameTransition facet_transition(const WalkMesh& wm, const Mat& frame, Index f, int i, Index g,
                                 int j, NdStrategy strategy, bool with_path) {
  const int n = int(frame.rows());
  FrameTransition t;
  t.before = frame;
  // Â: f's outward edge normal, B̂: g's inward edge normal, both ⟂ the edge (§3, Figure 6).
  const Vec a = frame * wm.lift(f, wm.edge_outward(f, i));
  Vec b = frame * wm.lift(g, -wm.edge_outward(g, j));
  const Vec ez = Vec::Unit(n, 2);
  if (n < 4 || strategy == NdStrategy::z_w_first) {
    Vec zw;
    double bz, beta;
    if (n >= 4 && hidden_part(b, zw, bz, beta)) {
      // (1) rotate B̂ in the z–ŵ plane onto ±ẑ: removes its ŵ component, fixes x–y.
      const Rotation r1 = hinge_rotation(zw, sgn(bz) * ez);
      b = r1.apply(b);
      append(t.path, r1);
    }
    append(t.path, hinge_rotation(b, a, ez));
  } else if (strategy == NdStrategy::hinge_first) {
    const double bz = b(2);
    const Rotation r1 = hinge_rotation(b, a, ez);
    append(t.path, r1);
    const Vec a1 = r1.apply(a);  // where the old facet's direction went
    Vec zw;
    double az, beta;
    if (hidden_part(a1, zw, az, beta)) append(t.path, hinge_rotation(zw, -sgn(bz) * ez));
  } else {
    t.after = geodesic_target(frame, a, b);
    if (with_path) t.path = rotation_between(frame, t.after);
    return t;
  }
  t.after = frame;
  t.path.apply_left(t.after);
  return t;
}

Mat complete_frame(const Mat& plane) {
  const int n = int(plane.rows());
  Mat r(n, n);
  r.row(0) = plane.col(0).transpose();
  r.row(1) = plane.col(1).transpose();
  if (n == 3) {
    r.row(2) = Vec3(plane.col(0)).cross(Vec3(plane.col(1))).transpose();
  } else {
    int row = 2;
    for (int k = 0; k < n && row < n; ++k) {
      Vec e = Vec::Unit(n, k);
      for (int q = 0; q < row; ++q) e -= e.dot(r.row(q).transpose()) * r.row(q).transpose();
      for (int q = 0; q < row; ++q) e -= e.dot(r.row(q).transpose()) * r.row(q).transpose();
      if (e.norm() < 0.5) continue;  // nearly in the span already: a better axis exists
      r.row(row++) = e.normalized().transpose();
    }
    for (int k = 0; row < n; ++k) {  // fallback with a lower threshold
      Vec e = Vec::Unit(n, k % n);
      for (int q = 0; q < row; ++q) e -= e.dot(r.row(q).transpose()) * r.row(q).transpose();
      if (e.norm() < 1e-6) continue;
      r.row(row++) = e.normalized().transpose();
    }
  }
  orthonormalize_rows(r);
  if (r.determinant() < 0) r.row(n - 1) *= -1;
  return r;
}

Mat face_frame(const WalkMesh& wm, Index face) { return complete_frame(wm.face_basis(face)); }

TangentField::TangentField(const WalkMesh& wm) : wm_(&wm), n_(wm.dimension()) {
  const SimplicialComplex& m = wm.mesh();
  const Index nv = m.num_vertices();
  basis_.assign(size_t(nv) * 2 * n_, 0.0);
  if (n_ == 3) {
    std::vector<Vec3> normal(size_t(nv), Vec3::Zero());
    for (Index f = 0; f < m.num_simplices(); ++f) {
      if (wm.degenerate(f)) continue;
      const Mat b = wm.face_basis(f);
      const Vec3 nf = Vec3(b.col(0)).cross(Vec3(b.col(1)));
      const auto s = m.simplex(f);
      for (int i = 0; i < 3; ++i) {
        Vec3& acc = normal[size_t(s[i])];
        const double w = wm.corner_angle(f, i);
        acc += (acc.dot(nf) < 0 ? -w : w) * nf;  // sign-aligned: winding does not matter
      }
    }
    for (Index v = 0; v < nv; ++v) {
      Vec3 nn = normal[size_t(v)];
      if (nn.norm() == 0) nn = Vec3::UnitZ();
      nn.normalize();
      // Any orthonormal basis of the plane ⟂ nn (interpolation uses projectors).
      Vec3 t0 = std::abs(nn.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      t0 = (t0 - t0.dot(nn) * nn).normalized();
      const Vec3 t1 = nn.cross(t0);
      double* out = &basis_[size_t(v) * 2 * n_];
      for (int k = 0; k < 3; ++k) {
        out[k] = t0[k];
        out[3 + k] = t1[k];
      }
    }
    return;
  }
  std::vector<Mat> proj(size_t(nv), Mat::Zero(n_, n_));
  for (Index f = 0; f < m.num_simplices(); ++f) {
    if (wm.degenerate(f)) continue;
    const Mat b = wm.face_basis(f);
    const Mat p = b * b.transpose();
    const auto s = m.simplex(f);
    for (int i = 0; i < 3; ++i) proj[size_t(s[i])] += wm.corner_angle(f, i) * p;
  }
  for (Index v = 0; v < nv; ++v) {
    Eigen::SelfAdjointEigenSolver<Mat> es(proj[size_t(v)]);
    double* out = &basis_[size_t(v) * 2 * n_];
    for (int k = 0; k < n_; ++k) {
      out[k] = es.eigenvectors()(k, n_ - 1);
      out[n_ + k] = es.eigenvectors()(k, n_ - 2);
    }
  }
}

Mat TangentField::vertex_plane(Index v) const {
  return Eigen::Map<const Mat>(&basis_[size_t(v) * 2 * n_], n_, 2);
}

Mat TangentField::plane_at(const SurfacePoint& p) const {
  const auto s = wm_->mesh().simplex(p.face);
  Mat acc = Mat::Zero(n_, n_);
  for (int i = 0; i < 3; ++i) {
    const Mat t = vertex_plane(s[i]);
    acc += p.bary[i] * (t * t.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Mat> es(acc);
  Mat out(n_, 2);
  out.col(0) = es.eigenvectors().col(n_ - 1);
  out.col(1) = es.eigenvectors().col(n_ - 2);
  return out;
}

FrameTracker::FrameTracker(const WalkMesh& wm, ViewFrame start, FrameMode mode, NdStrategy strategy,
                           const TangentField* tangents)
    : wm_(&wm), frame_(std::move(start)), mode_(mode), strategy_(strategy), tangents_(tangents) {
  if (mode == FrameMode::smooth && !tangents) throw ArgumentError("smooth mode needs a TangentField");
  if (frame_.rotation.rows() != wm.dimension()) throw ArgumentError("frame dimension does not match the mesh");
}

void FrameTracker::crossed(Index f, int i, Index g, int j, const Vec3& at) {
  if (mode_ == FrameMode::facet) {
    FrameTransition t = facet_transition(*wm_, frame_.rotation, f, i, g, j, strategy_, keep_transitions_);
    frame_.rotation = t.after;
    if (keep_transitions_) transitions_.push_back(std::move(t));
    keep_orthonormal(frame_.rotation, since_);
  }
  // Smooth mode already followed the tangent plane in reached() at this point (the
  // interpolated plane is continuous across the edge, so nothing changes here).
  frame_.origin = wm_->point(SurfacePoint{g, at});
  if (keep_frames_) frames_.push_back(frame_.rotation);
}

void FrameTracker::reached(const SurfacePoint& p) {
  frame_.origin = wm_->point(p);
  if (mode_ != FrameMode::smooth) return;
  const int n = wm_->dimension();
  const Mat plane = frame_.rotation * tangents_->plane_at(p);  // view coordinates
  const Rotation r = minimal_rotation(plane, Mat::Identity(n, 2));
  if (r.is_identity()) return;
  FrameTransition t;
  if (keep_transitions_) t.before = frame_.rotation;
  r.apply_left(frame_.rotation);
  keep_orthonormal(frame_.rotation, since_);
  if (keep_transitions_) {
    t.after = frame_.rotation;
    t.path = r;
    transitions_.push_back(std::move(t));
  }
}

Mat3 projection_volume_basis(Orientation o) {
  if (o == Orientation::screen) return Mat3::Identity();
  Mat3 m = Mat3::Zero();
  m(0, 0) = 1;   // x → x
  m(2, 1) = -1;  // y → −z (ahead)
  m(1, 2) = 1;   // z → y (up)
  return m;
}

}  // namespace sw::walk
