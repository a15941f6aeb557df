#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sw::walk {

namespace {
inline double sgn(double x) {
  return x >= 0 ? 1.0 : -1.0;
}

void append(Rotation& r, const Rotation& s) {
  r.planes.insert(r.planes.end(), s.planes.begin(), s.planes.end());
}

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
  if (n < 4 || strategy == NdStrategy::kZWFirst) {
    Vec zw;
    double bz, beta;
    if (n >= 4 && hidden_part(b, zw, bz, beta)) {
      // (1) rotate B̂ in the z–ŵ plane onto ±ẑ: removes its ŵ component, fixes x–y.
      const Rotation r1 = hinge_rotation(zw, sgn(bz) * ez);
      b = r1.apply(b);
      append(t.path, r1);
    }
    append(t.path, hinge_rotation(b, a, ez));
  } else if (strategy == NdStrategy::kHingeFirst) {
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

Mat face_frame(const WalkMesh& wm, Index face) {
  return complete_frame(wm.face_basis(face));
}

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
  Mat out(n_, 2);
  plane_at(p, out);
  return out;
}

namespace {

/// Subspace iteration for the top-2 eigenspace of A = Σ b_i T_i T_iᵀ (applied as
/// Σ b_i T_i (T_iᵀ X): O(N) per sweep, no N×N matrix), from the plane of the heaviest vertex.
/// On a fine mesh the vertex planes differ by small angles, so λ_3/λ_2 is tiny and 2–4 sweeps
/// converge. Accepted only when the Davis–Kahan bound ‖AX − XH‖_F / δ on the sine of the angle
/// to the true eigenspace is ≤ kPlaneIterationTol, with H = XᵀAX and the separation
/// δ ≥ λ_min(H) − (tr A − tr H) (Ky Fan: λ_1 + λ_2 ≥ tr H, and A ⪰ 0 so λ_3 ≤ tr A − λ_1 − λ_2);
/// otherwise (coarse meshes, nearly equal λ_2, λ_3) the caller solves the eigenproblem.
template <int MaxN>
bool plane_by_iteration(const double* const t[3], const Vec3& b, int n, Eigen::Ref<Mat> out) {
  using Cols2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::ColMajor, MaxN, 2>;
  using Map2 = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2>>;
  if (!(b[0] >= 0 && b[1] >= 0 && b[2] >= 0)) return false;  // A ⪰ 0 is needed below
  int heavy = 0;
  for (int i = 1; i < 3; ++i)
    if (b[i] > b[heavy]) heavy = i;
  Cols2 x = Map2(t[heavy], n, 2), ax(n, 2);
  const double tr_a = 2.0 * (b[0] + b[1] + b[2]);
  for (int sweep = 0; sweep < kPlaneIterationSweeps; ++sweep) {
    ax.setZero();
    for (int i = 0; i < 3; ++i) {
      if (b[i] == 0) continue;
      const Map2 ti(t[i], n, 2);
      const Eigen::Matrix2d c = b[i] * (ti.transpose() * x);
      ax.noalias() += ti * c;
    }
    const Eigen::Matrix2d h = x.transpose() * ax;
    const double tr_h = h(0, 0) + h(1, 1);
    const double disc = std::hypot(h(0, 0) - h(1, 1), h(0, 1) + h(1, 0));
    const double sep = 0.5 * (tr_h - disc) - (tr_a - tr_h);
    const double resid = (ax - x * h).norm();
    if (sep > 0 && resid <= kPlaneIterationTol * sep) {
      out = x;
      return true;
    }
    // X ← orthonormal basis of AX (Gram–Schmidt, the second column twice).
    x = ax;
    x.col(0).normalize();
    for (int pass = 0; pass < 2; ++pass) x.col(1) -= x.col(1).dot(x.col(0)) * x.col(0);
    x.col(1).normalize();
    if (!x.allFinite()) return false;
  }
  return false;
}

}  // namespace

void TangentField::plane_at(const SurfacePoint& p, Eigen::Ref<Mat> out) const {
  const auto s = wm_->mesh().simplex(p.face);
  const int n = n_;
  const double* t[3];  // vertex planes, N×2 column-major each
  for (int i = 0; i < 3; ++i) t[i] = &basis_[size_t(s[i]) * 2 * n];
  if (n > 3 && (n <= kStackDimension ? plane_by_iteration<kStackDimension>(t, p.bary, n, out)
                                     : plane_by_iteration<Eigen::Dynamic>(t, p.bary, n, out)))
    return;
  if (n <= 6) {
    // Σ b_i T_i T_iᵀ itself, in fixed-capacity storage (N = 3: fully fixed-size).
    auto solve = [&](auto& acc) {
      acc.setZero(n, n);
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < n; ++c)
          for (int r = 0; r < n; ++r)
            acc(r, c) += p.bary[i] * (t[i][r] * t[i][c] + t[i][n + r] * t[i][n + c]);
      using M = std::decay_t<decltype(acc)>;
      const Eigen::SelfAdjointEigenSolver<M> es(acc);
      out.col(0) = es.eigenvectors().col(n - 1);
      out.col(1) = es.eigenvectors().col(n - 2);
    };
    if (n == 3) {
      Mat3 acc;
      solve(acc);
    } else {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6> acc;
      solve(acc);
    }
    return;
  }
  // N > 6: the 6×6 Gram matrix G = BᵀB of B = [√b_0 T_0, √b_1 T_1, √b_2 T_2]; B Bᵀ has the
  // same nonzero eigenvalues, with eigenvectors B y / |B y|.
  double sb[3];
  for (int i = 0; i < 3; ++i) sb[i] = std::sqrt(std::max(p.bary[i], 0.0));
  auto col = [&](int i, int k) { return Eigen::Map<const Vec>(t[i] + k * n, n); };
  Eigen::Matrix<double, 6, 6> g;
  for (int a = 0; a < 6; ++a)
    for (int b = a; b < 6; ++b)
      g(a, b) = g(b, a) = sb[a / 2] * sb[b / 2] * col(a / 2, a % 2).dot(col(b / 2, b % 2));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(g);
  for (int k = 0; k < 2; ++k) {
    const auto y = es.eigenvectors().col(5 - k);
    out.col(k).setZero();
    for (int a = 0; a < 6; ++a) out.col(k) += (sb[a / 2] * y(a)) * col(a / 2, a % 2);
    if (k == 1) out.col(1) -= out.col(1).dot(out.col(0)) * out.col(0);  // ⟂ up to round-off
    out.col(k).normalize();
  }
}

FrameTracker::FrameTracker(const WalkMesh& wm, ViewFrame start, FrameMode mode, NdStrategy strategy,
                           const TangentField* tangents, const VertexFrames* frames)
    : wm_(&wm),
      frame_(std::move(start)),
      mode_(mode),
      strategy_(strategy),
      tangents_(tangents),
      vframes_(frames) {
  if (mode == FrameMode::kSmooth && !tangents)
    throw ArgumentError("smooth mode needs a TangentField");
  if (mode == FrameMode::kFrames && (!frames || frames->simplex_dimension() != 2))
    throw ArgumentError("vertex-frame mode needs the surface's VertexFrames");
  if (frame_.rotation.rows() != wm.dimension())
    throw ArgumentError("frame dimension does not match the mesh");
}

namespace {

/// out ← the ambient point of barycentrics b in face f, in place (WalkMesh::point's sum).
void set_point(const WalkMesh& wm, Index f, const Vec3& b, Vec& out) {
  out.resize(wm.dimension());
  wm.point_into(SurfacePoint{f, b}, out.data());
}

/// Ambient (R^3) vector of layout vector v of face f: WalkMesh::lift with fixed-size storage.
Vec3 lift3(const WalkMesh& wm, Index f, const Vec2& v) {
  const auto s = wm.mesh().simplex(f);
  const Eigen::Map<const Vec3> v0(wm.mesh().position_ptr(s[0])), v1(wm.mesh().position_ptr(s[1])),
      v2(wm.mesh().position_ptr(s[2]));
  const WalkMesh::Record& l = wm.record(f);
  const Vec3 ex = (v1 - v0) / l.l;
  const Vec3 ey = (v2 - v0 - l.x2 * ex) / l.y2;
  return ex * v.x() + ey * v.y();
}

/// The facet transition of §3 in R^3 (facet_transition for N = 3: the hinge rotation taking
/// g's inward edge normal B̂ onto f's outward one Â, Eq. (1)) applied to `frame` in place,
/// with no heap temporaries: `trace` and `family` run it at every crossing when the output
/// holds a view frame. \return false for the anti-parallel case (hinge folded
/// flat), which the general code handles.
bool facet_transition3(const WalkMesh& wm, Mat& frame, Index f, int i, Index g, int j) {
  const Eigen::Map<const Mat3> r(frame.data());
  const Vec3 a = r * lift3(wm, f, wm.edge_outward(f, i));
  const Vec3 b = r * lift3(wm, g, -wm.edge_outward(g, j));
  const double cos_t = b.dot(a);
  const Vec3 w = b - cos_t * a;
  const double sin_t = w.norm();
  if (sin_t <= tol::kParallel) return cos_t > 0;  // parallel: no rotation (hinge_rotation)
  const Vec3 u = w / sin_t;  // named: an expression would be copied to the heap for the Ref
  rotate_plane_left(frame, u, a, std::atan2(sin_t, cos_t));
  return true;
}

/// Smooth mode (§4): rotate `frame` so the interpolated tangent plane at p lies in x–y, with
/// the N×2 temporaries in stack storage of capacity MaxN (Eigen::Dynamic: heap).
template <int MaxN>
bool follow_tangent_plane(const TangentField& tf, const SurfacePoint& p, Mat& frame,
                          Rotation* record) {
  using Cols2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::ColMajor, MaxN, 2>;
  const Eigen::Index n = frame.rows();
  Cols2 ambient(n, 2), view(n, 2);
  tf.plane_at(p, ambient);
  for (int k = 0; k < 2; ++k)  // view = frame · ambient (view coordinates)
    for (Eigen::Index r = 0; r < n; ++r) view(r, k) = frame.row(r).dot(ambient.col(k));
  return rotate_plane_to_xy(frame, view, record);
}

}  // namespace

void FrameTracker::restart(const ViewFrame& start) {
  if (start.rotation.rows() != wm_->dimension())
    throw ArgumentError("frame dimension does not match the mesh");
  frame_.rotation = start.rotation;  // same size: no reallocation
  frame_.origin = start.origin;
  transitions_.clear();
  frames_.clear();
}

void FrameTracker::view_of_lift(Index f, const Vec2& v, Vec& out) {
  // WalkMesh::face_basis and ::lift, into kept storage.
  const int n = wm_->dimension();
  const auto s = wm_->mesh().simplex(f);
  const Eigen::Map<const Vec> v0(wm_->mesh().position_ptr(s[0]), n),
      v1(wm_->mesh().position_ptr(s[1]), n), v2(wm_->mesh().position_ptr(s[2]), n);
  const WalkMesh::Record& l = wm_->record(f);
  Mat& b = w_.basis;
  b.resize(n, 2);
  b.col(0) = (v1 - v0) / l.l;
  b.col(1) = (v2 - v0 - l.x2 * b.col(0)) / l.y2;
  w_.lifted.noalias() = b.col(0) * v.x() + b.col(1) * v.y();
  out.noalias() = frame_.rotation * w_.lifted;
}

void FrameTracker::transition_in_place(Index f, int i, Index g, int j) {
  const int n = wm_->dimension();
  Mat& r = frame_.rotation;
  Vec &a = w_.a, &b = w_.b, &ez = w_.ez;
  view_of_lift(f, wm_->edge_outward(f, i), a);
  view_of_lift(g, -wm_->edge_outward(g, j), b);
  ez.setZero(n);
  ez(2) = 1.0;
  // hidden_part(v): the unit vector along v's z, w, … components (x, y removed).
  auto hidden = [&](const Vec& v, double& vz) {
    vz = v(2);
    if (!(v.tail(n - 3).norm() > tol::kParallel)) return false;
    w_.zw = v;
    w_.zw.head(2).setZero();
    w_.zw.normalize();
    return true;
  };
  auto rotate_vector = [](Vec& x, const Vec& u, const Vec& v, double angle) {  // Rotation::apply
    const double c = std::cos(angle), s = std::sin(angle);
    const double xu = u.dot(x), xv = v.dot(x);
    x += ((c - 1.0) * xu - s * xv) * u + ((c - 1.0) * xv + s * xu) * v;
  };
  double ang1 = 0, ang2 = 0;
  bool p1 = false, p2 = false;
  if (strategy_ == NdStrategy::kZWFirst) {
    double bz = 0;
    if (hidden(b, bz)) {
      // (1) rotate B̂ in the z–ŵ plane onto ±ẑ: removes its ŵ component, fixes x–y.
      w_.t = sgn(bz) * ez;
      p1 = hinge_plane(w_.zw, w_.t, w_.empty, w_.u1, w_.v1, ang1);
      if (p1) rotate_vector(b, w_.u1, w_.v1, ang1);
    }
    p2 = hinge_plane(b, a, ez, w_.u2, w_.v2, ang2);
  } else if (strategy_ == NdStrategy::kHingeFirst) {
    const double bz = b(2);
    p1 = hinge_plane(b, a, ez, w_.u1, w_.v1, ang1);
    if (p1) rotate_vector(a, w_.u1, w_.v1, ang1);  // where the old facet's direction went
    double az = 0;
    if (hidden(a, az)) {
      w_.t = -sgn(bz) * ez;
      p2 = hinge_plane(w_.zw, w_.t, w_.empty, w_.u2, w_.v2, ang2);
    }
  } else {
    // geodesic_target(r, a, b), into kept storage.
    const double c = a.dot(b);
    w_.cw.noalias() = b - c * a;
    const double s_t = w_.cw.norm();
    if (s_t <= tol::kParallel && c > 0) return;
    const double bz = b(2), s = sgn(bz);
    const double beta = b.tail(n - 3).norm();
    if (s_t > tol::kParallel)
      w_.cc = w_.cw / s_t;
    else
      w_.cc = s * ez;
    const double sin_t = s_t > tol::kParallel ? s_t : 0.0, cos_t = s_t > tol::kParallel ? c : -1.0;
    w_.q.setIdentity(n, n);
    w_.qa.noalias() = cos_t * a - s * sin_t * ez;
    w_.qc.noalias() = sin_t * a + s * cos_t * ez;
    w_.t.noalias() = w_.qa - a;
    w_.p.noalias() = w_.t * a.transpose();
    w_.t.noalias() = w_.qc - w_.cc;
    w_.p.noalias() += w_.t * w_.cc.transpose();
    w_.q += w_.p;
    if (beta > tol::kParallel && s_t > tol::kParallel) {
      w_.w = b;
      w_.w.head(3).setZero();
      w_.w /= beta;
      w_.d.noalias() = (-beta * ez + bz * w_.w) / s_t;
      w_.t.noalias() = s * w_.w - w_.d;
      w_.q.noalias() += w_.t * w_.d.transpose();
    }
    w_.out.noalias() = w_.q * r;
    orthonormalize_rows(w_.out);
    r = w_.out;
    return;
  }
  if (p1) rotate_plane_left(r, w_.u1, w_.v1, ang1);
  if (p2) rotate_plane_left(r, w_.u2, w_.v2, ang2);
}

void FrameTracker::crossed(Index f, int i, Index g, int j, const Vec3& at) {
  if (mode_ == FrameMode::kFacet && !keep_transitions_ && wm_->dimension() == 3 &&
      facet_transition3(*wm_, frame_.rotation, f, i, g, j)) {
    keep_orthonormal(frame_.rotation, since_);
  } else if (mode_ == FrameMode::kFacet && !keep_transitions_ && wm_->dimension() >= 4) {
    transition_in_place(f, i, g, j);
    keep_orthonormal(frame_.rotation, since_);
  } else if (mode_ == FrameMode::kFacet) {
    FrameTransition t =
        facet_transition(*wm_, frame_.rotation, f, i, g, j, strategy_, keep_transitions_);
    frame_.rotation = t.after;
    if (keep_transitions_) {
      t.pivot = wm_->point(SurfacePoint{g, at});  // P_edge, on the hinge (§3)
      transitions_.push_back(std::move(t));
    }
    keep_orthonormal(frame_.rotation, since_);
  }
  // Smooth mode already followed the tangent plane in reached() at this point (the
  // interpolated plane is continuous across the edge, so nothing changes here).
  set_point(*wm_, g, at, frame_.origin);
  if (keep_frames_) frames_.push_back(frame_.rotation);
}

namespace {

/// Screen coordinates (frame rows x, y) of layout vector d of face f, without allocating.
Vec2 screen_of(const WalkMesh& wm, const Mat& frame, Index f, const Vec2& d) {
  const auto s = wm.mesh().simplex(f);
  const WalkMesh::Record& l = wm.record(f);
  Vec2 out;
  for (int r = 0; r < 2; ++r) {
    const double p0 = frame.row(r).dot(wm.mesh().position(s[0]));
    const double ex = (frame.row(r).dot(wm.mesh().position(s[1])) - p0) / l.l;
    const double ey = (frame.row(r).dot(wm.mesh().position(s[2])) - p0 - l.x2 * ex) / l.y2;
    out[r] = ex * d.x() + ey * d.y();
  }
  return out;
}

}  // namespace

void FrameTracker::vertex_entered(Index f, const Vec2& in) {
  if (mode_ == FrameMode::kFacet) vertex_in_ = screen_of(*wm_, frame_.rotation, f, in);
}

void FrameTracker::vertex_left(Index g, const Vec2& out) {
  if (mode_ != FrameMode::kFacet) return;
  const double phi = signed_angle(screen_of(*wm_, frame_.rotation, g, out), vertex_in_);
  if (!(std::abs(phi) > 0)) return;
  FrameTransition t;
  if (keep_transitions_) t.before = frame_.rotation;
  // Rows x, y turn by φ in their own plane: screen coordinates turn by +φ, the gaze stays.
  Mat& r = frame_.rotation;
  const double c = std::cos(phi), s = std::sin(phi);
  for (Eigen::Index k = 0; k < r.cols(); ++k) {
    const double x = r(0, k), y = r(1, k);
    r(0, k) = c * x - s * y;
    r(1, k) = s * x + c * y;
  }
  keep_orthonormal(frame_.rotation, since_);
  if (keep_transitions_) {
    const int n = int(r.rows());
    t.path.planes.push_back(RotationPlane{Vec::Unit(n, 0), Vec::Unit(n, 1), phi});
    t.after = frame_.rotation;
    t.pivot = frame_.origin;  // the vertex
    transitions_.push_back(std::move(t));
  }
  if (keep_frames_) frames_.push_back(frame_.rotation);
}

void FrameTracker::reached(const SurfacePoint& p) {
  set_point(*wm_, p.face, p.bary, frame_.origin);
  if (mode_ == FrameMode::kFrames) {
    // §4: the interpolated vertex frame, aligned with the previous view; recomputed, not
    // accumulated, so no round-off builds up.
    vframes_->frame_at(p, scratch_);
    align_view(frame_.rotation, scratch_);
    if (keep_transitions_) {
      FrameTransition t;
      t.before = frame_.rotation;
      t.after = scratch_;
      t.path = rotation_between(t.before, t.after);
      t.pivot = frame_.origin;
      transitions_.push_back(std::move(t));
    }
    frame_.rotation = scratch_;
    return;
  }
  if (mode_ != FrameMode::kSmooth) return;
  // The minimal rotation taking the interpolated tangent plane into x–y (Eq. (1) with tangent
  // planes), applied in place: no heap allocation per path point unless transitions are kept.
  FrameTransition t;
  if (keep_transitions_) t.before = frame_.rotation;
  Rotation* record = keep_transitions_ ? &t.path : nullptr;
  Mat& r = frame_.rotation;
  const bool moved = wm_->dimension() <= kStackDimension
                         ? follow_tangent_plane<kStackDimension>(*tangents_, p, r, record)
                         : follow_tangent_plane<Eigen::Dynamic>(*tangents_, p, r, record);
  if (!moved) return;
  keep_orthonormal(frame_.rotation, since_);
  if (keep_transitions_) {
    t.after = frame_.rotation;
    t.pivot = frame_.origin;
    transitions_.push_back(std::move(t));
  }
}

}  // namespace sw::walk
