#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sw::walk {

namespace {

/// Largest vertex norm of face f (the coordinate scale of its computed edge normals).
double coordinate_scale(const WalkMesh& wm, Index f) {
  const int n = wm.dimension();
  double r = 0;
  for (Index v : wm.mesh().simplex(f))
    r = std::max(r, Eigen::Map<const Vec>(wm.mesh().position_ptr(v), n).norm());
  return r;
}

/// Height of face f over the edge opposite its local vertex i (twice the area over the edge).
double height_over(const WalkMesh& wm, Index f, int i) {
  const Vec2 p = wm.layout(f, (i + 1) % 3), q = wm.layout(f, (i + 2) % 3);
  const WalkMesh::Record& l = wm.record(f);
  return l.l * l.y2 / (q - p).norm();
}

/// The tolerance of tol::flat_hinge_tolerance for the hinge between face f (edge opposite
/// local i) and face g (edge opposite local j): the faces' vertex norms and their heights over
/// the shared edge.
double hinge_tolerance(const WalkMesh& wm, Index f, int i, Index g, int j) {
  const double scale = std::max(coordinate_scale(wm, f), coordinate_scale(wm, g));
  const double h = std::min(height_over(wm, f, i), height_over(wm, g, j));
  return tol::flat_hinge_tolerance(scale, h);
}

/// B̂ (the new facet's inward edge normal, view coordinates of a frame with the old facet in
/// x–y) split as the paper's Gram–Schmidt does (§3): B̂ = Â cos θ + (z and hidden parts).
struct HingeSplit {
  double sin_bend = 0;      ///< |out-of-screen part of B̂| = sin θ
  double hidden = 0;        ///< |ŵ component| (N >= 4)
  bool flat = false;        ///< sin θ within round-off: no bend direction exists
  bool hidden_out = false;  ///< a ŵ component to remove (alternatives 1, 2 rotate z–ŵ)
  double side = 1;          ///< s = sign(b_z), +1 where b_z is round-off (the tie-break)
};

/// \param tolerance  returns hinge_tolerance of the hinge; called only when some part of B̂
///                   is small enough for it to matter (at most tol::kFlatHingeMax)
template <class Tolerance>
HingeSplit split_hinge(const Vec& b, Tolerance&& tolerance) {
  const Eigen::Index n = b.size();
  HingeSplit h;
  const double bz = b(2);
  h.hidden = n > 3 ? b.tail(n - 3).norm() : 0.0;
  h.sin_bend = sw::math::hypot(bz, h.hidden);
  const double smallest = std::min(h.sin_bend, std::abs(bz));
  const double tol = smallest <= tol::kFlatHingeMax ? tolerance() : tol::kFlatHingeMax;
  h.flat = h.sin_bend <= tol;
  h.side = bz < -tol ? -1.0 : 1.0;  // tie-break: a vanishing b_z goes to +ẑ (docs/walk.md)
  // Once the bend is real its direction is well defined, and so is the z–ŵ angle
  // atan2(|ŵ part|, |b_z|) however small: a round-off ŵ part turns by a round-off angle.
  h.hidden_out = !h.flat && h.hidden > 0;
  return h;
}

/// u ← the unit vector along v's z, w, … components (x and y removed).
void out_of_screen(const Vec& v, Vec& u) {
  u = v;
  u.head(2).setZero();
  u.normalize();
}

/// u ← (x − (x·a) a)/|…|: x made orthogonal to the unit a (the drift of a out of x–y is
/// round-off, so x's direction is kept).
void orthogonal_to(const Vec& x, const Vec& a, Vec& u) {
  u = x - x.dot(a) * a;
  u.normalize();
}

/// The planes of a facet transition (§3) in view coordinates, written into u, v, angle:
/// alternative 1 (hinge_first false: z–ŵ, then the hinge) or 2 (the hinge, then z–ŵ). Both
/// end in the same frame; a flat hinge has none, a fold (B̂ = −Â) half a turn in span(Â, ẑ).
/// \return the number of planes, 0..2
int hinge_route(const Vec& a, const Vec& b, const HingeSplit& h, bool hinge_first, Vec& scratch,
                Vec u[2], Vec v[2], double angle[2]) {
  const Eigen::Index n = a.size();
  const double c = a.dot(b);
  if (h.flat && c > 0) return 0;  // §3: "no rotation takes place"
  Vec& side = scratch;            // s ẑ
  side.setZero(n);
  side(2) = h.side;
  const double bend = sw::math::atan2(h.sin_bend, c);  // the hinge angle θ, cos θ = Â·B̂
  int m = 0;
  auto hinge_side = [&]() {
    // Eq. (1) in span(Â, s ẑ): Ĉ = s ẑ (made ⟂ Â) turns towards Â by θ, taking
    // Â cos θ + Ĉ sin θ onto Â; folded flat (B̂ = −Â) it is half a turn about the edge.
    orthogonal_to(side, a, u[m]);
    v[m] = a;
    angle[m] = h.flat ? M_PI : bend;
    ++m;
  };
  auto z_w = [&](double sign) {
    // Eq. (1) in the z–ŵ plane: the unit out-of-screen part of ±B̂ onto ±s ẑ.
    out_of_screen(b, u[m]);
    if (sign < 0) u[m] = -u[m];
    const double cz = u[m](2) * side(2) * sign;
    v[m] = sign * side - cz * u[m];
    const double sz = v[m].norm();
    v[m] /= sz;
    angle[m] = sw::math::atan2(sz, cz);
    ++m;
  };
  if (h.flat) {  // only the fold: B̂ and Â anti-parallel, the bend has no direction of its own
    hinge_side();
    return m;
  }
  if (!hinge_first) {
    // (1): B̂'s ŵ component removed first (the old facet stays on screen), then the hinge in
    // span(Â, s ẑ).
    if (h.hidden_out) z_w(1.0);
    hinge_side();
  } else {
    // (2): the hinge in span(Â, B̂) first (the new facet lands on screen), then the old
    // facet's image Â cos θ − B̂_out sin θ brought back into x–y–z: its out-of-screen part −B̂_out
    // onto −s ẑ.
    out_of_screen(b, v[0]);  // B̂'s out-of-screen direction (v[0] is overwritten by the hinge)
    const Vec& bout = v[0];
    orthogonal_to(bout, a, u[0]);
    v[0] = a;
    angle[0] = bend;
    m = 1;
    if (h.hidden_out) z_w(-1.0);
  }
  return m;
}

}  // namespace

FrameTransition facet_transition(const WalkMesh& wm, const Mat& frame, Index f, int i, Index g,
                                 int j, NdStrategy strategy, bool with_path) {
  FrameTransition t;
  t.before = frame;
  // Â: f's outward edge normal, B̂: g's inward edge normal, both ⟂ the edge (§3, Figure 6).
  const Vec a = frame * wm.lift(f, wm.edge_outward(f, i));
  const Vec b = frame * wm.lift(g, -wm.edge_outward(g, j));
  const HingeSplit h = split_hinge(b, [&] { return hinge_tolerance(wm, f, i, g, j); });
  Vec scratch, u[2], v[2];
  double angle[2];
  // The target frame, the same for every alternative: the planes of alternative 1.
  const int m = hinge_route(a, b, h, false, scratch, u, v, angle);
  t.after = frame;
  for (int k = 0; k < m; ++k) rotate_plane_left(t.after, u[k], v[k], angle[k]);
  if (!with_path || m == 0) return t;
  if (strategy == NdStrategy::kGeodesic && frame.rows() >= 4) {
    t.path = rotation_between(t.before, t.after);  // (3): one SO(N) geodesic
    return t;
  }
  const int mr = strategy == NdStrategy::kHingeFirst && frame.rows() >= 4
                     ? hinge_route(a, b, h, true, scratch, u, v, angle)
                     : m;
  for (int k = 0; k < mr; ++k) t.path.planes.push_back(RotationPlane{u[k], v[k], angle[k]});
  t.staged = true;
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
    const double disc = sw::math::hypot(h(0, 0) - h(1, 1), h(0, 1) + h(1, 0));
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
  // The crossing scratch, sized once: no crossing allocates (a re-levelling comes only every
  // kReorthonormalizeEvery rotations, and must not be the first to size its storage).
  const int n = wm.dimension();
  w_.basis.setZero(n, 2);
  w_.plane.setZero(n, 2);
  for (Vec* x : {&w_.lifted, &w_.a, &w_.b, &w_.side, &w_.u[0], &w_.u[1], &w_.v[0], &w_.v[1]})
    x->setZero(n);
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
/// holds a view frame. \return 1 when it rotated, 0 for a flat hinge (no rotation), −1 for
/// the anti-parallel case (hinge folded flat), which the general code handles.
int facet_transition3(const WalkMesh& wm, Mat& frame, Index f, int i, Index g, int j) {
  const Eigen::Map<const Mat3> r(frame.data());
  const Vec3 a = r * lift3(wm, f, wm.edge_outward(f, i));
  const Vec3 b = r * lift3(wm, g, -wm.edge_outward(g, j));
  const double cos_t = b.dot(a);
  const Vec3 w = b - cos_t * a;
  const double sin_t = w.norm();
  // The tolerance is only needed, and computed, for a bend too small to be sure of.
  if (sin_t <= tol::kFlatHingeMax && sin_t <= hinge_tolerance(wm, f, i, g, j))
    return cos_t > 0 ? 0 : -1;
  const Vec3 u = w / sin_t;  // named: an expression would be copied to the heap for the Ref
  rotate_plane_left(frame, u, a, sw::math::atan2(sin_t, cos_t));
  return 1;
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

bool FrameTracker::transition_in_place(Index f, int i, Index g, int j) {
  Vec &a = w_.a, &b = w_.b;
  view_of_lift(f, wm_->edge_outward(f, i), a);
  view_of_lift(g, -wm_->edge_outward(g, j), b);
  // facet_transition's `after`: the planes of alternative 1 (every alternative ends there).
  const HingeSplit h = split_hinge(b, [&] { return hinge_tolerance(*wm_, f, i, g, j); });
  const int m = hinge_route(a, b, h, false, w_.side, w_.u, w_.v, w_.angle);
  for (int k = 0; k < m; ++k) rotate_plane_left(frame_.rotation, w_.u[k], w_.v[k], w_.angle[k]);
  return m > 0;
}

void FrameTracker::level_facet(Index g) {
  // Round-off tilts the facet out of x–y by a few ulps per rotation, and the next hinge
  // inherits the tilt: the minimal rotation taking g's plane back into x–y (a rotation by that
  // tilt) keeps it at round-off however long the walk.
  view_of_lift(g, Vec2(1, 0), w_.a);
  view_of_lift(g, Vec2(0, 1), w_.b);
  w_.plane.col(0) = w_.a;
  w_.plane.col(1) = w_.b;
  rotate_plane_to_xy(frame_.rotation, w_.plane);
}

void FrameTracker::crossed(Index f, int i, Index g, int j, const Vec3& at) {
  if (mode_ == FrameMode::kFacet) {
    // A flat hinge leaves the frame as it is, bit for bit (§3: no rotation takes place).
    int rotated = -1;
    if (!keep_transitions_ && wm_->dimension() == 3)
      rotated = facet_transition3(*wm_, frame_.rotation, f, i, g, j);
    else if (!keep_transitions_)
      rotated = transition_in_place(f, i, g, j) ? 1 : 0;
    FrameTransition t;
    if (rotated < 0) {
      t = facet_transition(*wm_, frame_.rotation, f, i, g, j, strategy_, keep_transitions_);
      rotated = (t.after.array() != t.before.array()).any() ? 1 : 0;
      frame_.rotation = t.after;
    }
    if (rotated > 0 && keep_orthonormal(frame_.rotation, since_)) level_facet(g);
    if (keep_transitions_) {
      t.after = frame_.rotation;
      t.pivot = wm_->point(SurfacePoint{g, at});  // P_edge, on the hinge (§3)
      transitions_.push_back(std::move(t));
    }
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
  const double c = sw::math::cos(phi), s = sw::math::sin(phi);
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
