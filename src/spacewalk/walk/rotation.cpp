#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/rotation.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace sw::walk {

namespace {

// G R for one plane, G = I + (c−1)(uuᵀ+vvᵀ) + s(vuᵀ − uvᵀ): two rank-one updates. The row
// temporaries live on the stack up to MaxN columns (Eigen::Dynamic: heap); the products are the
// same Eigen kernels whatever the storage, so the result does not depend on MaxN.
template <int MaxN>
void left_plane_n(Mat& r, const Eigen::Ref<const Vec>& u, const Eigen::Ref<const Vec>& v,
                  double th) {
  using Row = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, MaxN>;
  const double c1 = sw::math::cos(th) - 1.0, s = sw::math::sin(th);
  Row ru(r.cols()), rv(r.cols());
  ru.noalias() = u.transpose() * r;
  rv.noalias() = v.transpose() * r;
  r.noalias() += u * (c1 * ru - s * rv);
  r.noalias() += v * (c1 * rv + s * ru);
}

void left_plane(Mat& r, const RotationPlane& p, double t) {
  rotate_plane_left(r, p.u, p.v, t * p.angle);
}

// R G for one plane.
void right_plane(Mat& r, const RotationPlane& p, double t) {
  const double th = t * p.angle, c1 = sw::math::cos(th) - 1.0, s = sw::math::sin(th);
  const Vec ru = r * p.u, rv = r * p.v;
  r.noalias() += (c1 * ru + s * rv) * p.u.transpose();
  r.noalias() += (c1 * rv - s * ru) * p.v.transpose();
}

void check_finite_unit(const Vec& v, const char* what) {
  if (!v.allFinite() || v.norm() == 0.0)
    throw ArgumentError(std::string(what) + ": not a finite nonzero vector");
}

}  // namespace

void rotate_plane_left(Mat& frame, const Eigen::Ref<const Vec>& u, const Eigen::Ref<const Vec>& v,
                       double angle) {
  if (frame.cols() <= kStackDimension)
    left_plane_n<kStackDimension>(frame, u, v, angle);
  else
    left_plane_n<Eigen::Dynamic>(frame, u, v, angle);
}

namespace {

// Rows r ← G r: frame ← frame Gᵀ, G = I + (c−1)(uuᵀ+vvᵀ) + s(vuᵀ − uvᵀ); column temporaries on
// the stack up to MaxN rows (Eigen::Dynamic: heap).
template <int MaxN>
void ambient_plane_n(Mat& f, const Eigen::Ref<const Vec>& u, const Eigen::Ref<const Vec>& v,
                     double th) {
  using Col = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  const double c1 = sw::math::cos(th) - 1.0, s = sw::math::sin(th);
  Col cu(f.rows()), cv(f.rows());
  cu.noalias() = f * u;
  cv.noalias() = f * v;
  f.noalias() += (c1 * cu - s * cv) * u.transpose();
  f.noalias() += (c1 * cv + s * cu) * v.transpose();
}

}  // namespace

void rotate_plane_ambient(Mat& frame, const Eigen::Ref<const Vec>& u,
                          const Eigen::Ref<const Vec>& v, double angle) {
  if (frame.rows() <= kStackDimension)
    ambient_plane_n<kStackDimension>(frame, u, v, angle);
  else
    ambient_plane_n<Eigen::Dynamic>(frame, u, v, angle);
}

void plane_rotation(Mat& frame, const Vec& a_hat, const Vec& c_hat, double theta) {
  // Eq. (1): components along â, ĉ mix by [[cos, sin], [−sin, cos]]: ĉ turns towards â.
  left_plane(frame, RotationPlane{c_hat, a_hat, theta}, 1.0);
}

double Rotation::total_angle() const {
  double s = 0;
  for (const auto& p : planes) s += std::abs(p.angle);
  return s;
}

Vec Rotation::apply(const Vec& x, double t) const {
  Vec y = x;
  for (const auto& p : planes) {
    const double th = t * p.angle, c = sw::math::cos(th), s = sw::math::sin(th);
    const double xu = p.u.dot(y), xv = p.v.dot(y);
    y += ((c - 1.0) * xu - s * xv) * p.u + ((c - 1.0) * xv + s * xu) * p.v;
  }
  return y;
}

Mat Rotation::matrix(int n, double t) const {
  Mat m = Mat::Identity(n, n);
  apply_left(m, t);
  return m;
}

void Rotation::apply_left(Mat& frame, double t) const {
  for (const auto& p : planes) left_plane(frame, p, t);
}

void Rotation::apply_right(Mat& frame, double t) const {
  // R G1 G2 … must equal (… G2ᵀ G1ᵀ Rᵀ)ᵀ; applying the planes in order to the right means
  // the *first* plane acts last on an ambient vector, so reverse to keep "planes[0] first".
  for (auto it = planes.rbegin(); it != planes.rend(); ++it) right_plane(frame, *it, t);
}

Rotation Rotation::inverse() const {
  Rotation r;
  r.planes.assign(planes.rbegin(), planes.rend());
  for (auto& p : r.planes) p.angle = -p.angle;
  return r;
}

bool hinge_plane(const Eigen::Ref<const Vec>& from, const Eigen::Ref<const Vec>& to,
                 const Eigen::Ref<const Vec>& fallback, Vec& u, Vec& v, double& angle) {
  const double cos_t = from.dot(to);
  u.noalias() = from - cos_t * to;  // Gram–Schmidt: Ĉ ∝ from − Â cos θ (Â = to)
  const double sin_t = u.norm();
  if (sin_t <= tol::kParallel) {
    if (cos_t > 0) return false;  // parallel: no rotation (§3)
    // Anti-parallel: rotate by π in a plane containing `from` (hinge folded flat).
    const bool have = fallback.size() == from.size();
    if (have) v.noalias() = fallback - fallback.dot(from) * from;
    if (!have || v.norm() < 1e-8) {
      Eigen::Index k = 0;
      from.cwiseAbs().minCoeff(&k);
      v.setZero(from.size());
      v(k) = 1.0;
      v -= from(k) * from;
    }
    v.normalize();
    u = from;
    angle = M_PI;
    return true;
  }
  // Eq. (1) with Â = to, Ĉ = w/|w|, θ = atan2(sin, cos) (accurate for small angles): it turns
  // Ĉ towards Â, taking from = Â cos θ + Ĉ sin θ onto Â.
  u /= sin_t;
  v = to;
  angle = sw::math::atan2(sin_t, cos_t);
  return true;
}

Mat FrameTransition::frame_at(double t) const {
  if (t >= 1.0) return after;
  if (t <= 0.0) return before;
  Mat f = before;
  const size_t m = path.planes.size();
  if (!staged || m < 2) {
    path.apply_left(f, t);
    return f;
  }
  const double x = t * double(m);
  const size_t k = std::min(m - 1, size_t(x));
  for (size_t i = 0; i < k; ++i) left_plane(f, path.planes[i], 1.0);
  left_plane(f, path.planes[k], x - double(k));
  return f;
}

Rotation hinge_rotation(const Vec& from, const Vec& to, const Vec& fallback) {
  if (from.size() != to.size()) throw ArgumentError("hinge_rotation: vector sizes differ");
  check_finite_unit(from, "hinge_rotation");
  check_finite_unit(to, "hinge_rotation");
  Rotation r;
  RotationPlane p;
  if (hinge_plane(from, to, fallback, p.u, p.v, p.angle)) r.planes.push_back(std::move(p));
  return r;
}

Rotation minimal_rotation(const Mat& from, const Mat& to, Vec* principal_angles) {
  if (from.rows() != to.rows() || from.cols() != to.cols())
    throw ArgumentError("minimal_rotation: plane bases have different sizes");
  const int k = static_cast<int>(from.cols());
  Eigen::JacobiSVD<Mat> svd(from.transpose() * to, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat u = from * svd.matrixU(), v = to * svd.matrixV();
  Rotation r;
  if (principal_angles) principal_angles->resize(k);
  // Singular values come in decreasing order = increasing angles.
  for (int i = 0; i < k; ++i) {
    const Vec ui = u.col(i), vi = v.col(i);
    const double c = ui.dot(vi);
    Vec w = vi - c * ui;
    const double s = w.norm();
    const double th = sw::math::atan2(s, c);
    if (principal_angles) (*principal_angles)(i) = th;
    if (s <= tol::kParallel) continue;
    r.planes.push_back({ui, w / s, th});  // turns u_i towards v_i by θ_i: u_i → v_i
  }
  return r;
}

namespace {

/// rotate_plane_to_xy with N-sized temporaries of at most MaxN rows on the stack (MaxN =
/// Eigen::Dynamic: on the heap). The arithmetic is minimal_rotation(plane, I_{N×2}) followed
/// by Rotation::apply_left, specialised to `to` = (e_x, e_y).
template <int MaxN>
bool plane_to_xy(Mat& frame, const Eigen::Ref<const Mat>& y, Rotation* record) {
  using Col = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxN, 1>;
  // fromᵀ to with to = (e_x, e_y) is the transpose of the plane's first two rows.
  const Eigen::Matrix2d m = y.topRows<2>().transpose();
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d& uu = svd.matrixU();
  const Eigen::Matrix2d& vv = svd.matrixV();
  Col u[2], w[2];
  double angle[2];
  int planes = 0;
  for (int i = 0; i < 2; ++i) {
    Col& ui = u[planes];
    Col& wi = w[planes];
    ui.noalias() = y.col(0) * uu(0, i) + y.col(1) * uu(1, i);  // principal vector of span(y)
    // v_i = (e_x, e_y)·V_i: V's column in the first two coordinates, zero below.
    const double c = ui(0) * vv(0, i) + ui(1) * vv(1, i);
    wi.noalias() = -c * ui;
    wi(0) += vv(0, i);
    wi(1) += vv(1, i);
    const double s = wi.norm();
    if (s <= tol::kParallel) continue;
    wi /= s;
    angle[planes++] = sw::math::atan2(s, c);
  }
  if (planes == 0) return false;
  for (int k = 0; k < planes; ++k) {
    rotate_plane_left(frame, u[k], w[k], angle[k]);
    if (record) record->planes.push_back({u[k], w[k], angle[k]});
  }
  return true;
}

}  // namespace

bool rotate_plane_to_xy(Mat& frame, const Eigen::Ref<const Mat>& plane, Rotation* record) {
  const Eigen::Index n = frame.rows();
  if (frame.cols() != n || plane.rows() != n || plane.cols() != 2 || n < 2)
    throw ArgumentError("rotate_plane_to_xy: need an N×N frame and an N×2 plane (N >= 2)");
  return n <= kStackDimension ? plane_to_xy<kStackDimension>(frame, plane, record)
                              : plane_to_xy<Eigen::Dynamic>(frame, plane, record);
}

Rotation rotation_between(const Mat& from, const Mat& to) {
  if (from.rows() != to.rows() || from.cols() != to.cols() || from.rows() != from.cols())
    throw ArgumentError("rotation_between: frames must be square and of equal size");
  const int n = static_cast<int>(from.rows());
  const Mat q = to * from.transpose();  // to = Q from
  if (q.determinant() < 0)
    throw ArgumentError("rotation_between: frames have opposite orientation");
  // Q is orthogonal, hence normal: its real Schur form T = UᵀQU is block diagonal with 2×2
  // rotation blocks (the invariant planes), +1 (fixed axes) and −1 (paired into π-planes).
  Eigen::RealSchur<Mat> schur(q);
  const Mat& t = schur.matrixT();
  const Mat& u = schur.matrixU();
  Rotation r;
  std::vector<int> minus_one;
  for (int i = 0; i < n;) {
    if (i + 1 < n && t(i + 1, i) != 0.0) {
      // Q u1 = T(i,i) u1 + T(i+1,i) u2: u1 turns towards u2 by φ.
      const double phi = sw::math::atan2(t(i + 1, i) - t(i, i + 1), t(i, i) + t(i + 1, i + 1));
      if (std::abs(phi) > tol::kParallel) r.planes.push_back({u.col(i), u.col(i + 1), phi});
      i += 2;
    } else {
      if (t(i, i) < 0) minus_one.push_back(i);
      i += 1;
    }
  }
  if (minus_one.size() % 2 != 0)
    throw ArgumentError("rotation_between: frames have opposite orientation");
  for (size_t j = 0; j + 1 < minus_one.size(); j += 2)
    r.planes.push_back({u.col(minus_one[j]), u.col(minus_one[j + 1]), M_PI});
  return r;
}

FrameGeodesic::FrameGeodesic(Mat from, Mat to)
    : from_(std::move(from)), to_(std::move(to)), rot_(rotation_between(from_, to_)) {}

Mat FrameGeodesic::frame_at(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0.0) return from_;
  if (t == 1.0) return to_;
  Mat f = from_;
  rot_.apply_left(f, t);
  return f;
}

double FrameGeodesic::angle() const {
  double s = 0;
  for (const auto& p : rot_.planes) s += p.angle * p.angle;
  return std::sqrt(s);
}

bool keep_orthonormal(Mat& frame, int& rotations_since) {
  if (++rotations_since < kReorthonormalizeEvery) return false;
  rotations_since = 0;
  orthonormalize_rows(frame);
  return true;
}

Vec axis_completion(const Mat& rows, int k) {
  const int n = static_cast<int>(rows.cols());
  Vec best;
  double best_norm = -1;
  for (int j = 0; j < n; ++j) {
    Vec e = Vec::Unit(n, j);
    for (int i = 0; i < k; ++i) e -= e.dot(rows.row(i).transpose()) * rows.row(i).transpose();
    const double nn = e.norm();
    if (nn > best_norm) best_norm = nn, best = e / nn;
  }
  return best;
}

}  // namespace sw::walk
