// 3-manifold walker (Hanson & Ma §3 remark, §5). See volume.hpp for the rules.
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/volume.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/walk/rotation.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw::walk {

namespace {

/// Below this, a unit vector's residual against a subspace is round-off (the previous
/// bending direction inside x, y, z, w; a direction along an edge; no tangent component).
/// Whether a facet is flat is decided relative to the tetrahedra's sizes
/// (VolumeWalker::flat_tolerance).
constexpr double kBend = 1e-12;
/// A projected cone at a vertex contains the direction when its normalised smallest
/// coefficient is above −kVertexCone.
constexpr double kVertexCone = 1e-9;
/// Events a reused result has room for before it grows (an interactive step has a few).
constexpr size_t kReservedEvents = 64;
/// Largest star / edge fan walked at a special point (a corrupt complex cannot loop forever).
constexpr int kMaxFan = 1 << 16;

/// Rows r ← G r for the hinge rotation from → to (hinge_plane), its plane in w.hu, w.hv.
/// With `t`, the same rotation is recorded as an animation plane in view coordinates: rows
/// r ← G r is f ← f Gᵀ = (f Gᵀ fᵀ) f, the plane (f u, f v) turned by −angle.
/// \return false when it is the identity (f untouched)
bool rotate_rows_hinge(Mat& f, const Vec& from, const Vec& to, const Vec& fallback,
                       VolumeScratch& w, double& angle, FrameTransition* t = nullptr) {
  if (!hinge_plane(from, to, fallback, w.hu, w.hv, angle)) return false;
  if (t) t->path.planes.push_back(RotationPlane{f * w.hu, f * w.hv, -angle});
  rotate_plane_ambient(f, w.hu, w.hv, angle);
  return true;
}

/// A frame change at an edge or vertex hit as the SO(N) geodesic (a jump where the frames
/// have opposite orientation, which the carried rows never do but round-off could).
FrameTransition geodesic_transition(const Mat& before, const Mat& after) {
  FrameTransition t;
  t.before = before;
  t.after = after;
  try {
    t.path = rotation_between(before, after);
  } catch (const ArgumentError&) {
    t.path = Rotation{};
  }
  return t;
}

/// x ← the plane rotation (u towards v by angle) of x, in place (Rotation::apply's sum).
void rotate_vector(Vec& x, const Vec& u, const Vec& v, double angle) {
  const double c = sw::math::cos(angle), s = sw::math::sin(angle);
  const double xu = u.dot(x), xv = v.dot(x);
  x += ((c - 1.0) * xu - s * xv) * u + ((c - 1.0) * xv + s * xu) * v;
}

/// x ← q qᵀ x (onto the tetrahedron's 3-space), without temporaries.
void project_onto(const Eigen::Map<const Mat>& q, Vec& x) {
  Vec3 l;
  l.noalias() = q.transpose() * x;
  x.noalias() = q * l;
}

/// Modified Gram–Schmidt (twice) of rows [0, k) only.
void orthonormalize_first(Mat& f, int k) {
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < i; ++j) f.row(i) -= f.row(i).dot(f.row(j)) * f.row(j);
      f.row(i).normalize();
    }
}

int local_index(std::span<const Index> s, Index v) {
  for (int i = 0; i < 4; ++i)
    if (s[i] == v) return i;
  return -1;
}

}  // namespace

VolumeWalker::VolumeWalker(const SimplicialComplex& c) : c_(&c), N_(c.ambient_dimension()) {
  if (c.simplex_dimension() != 3)
    throw ArgumentError(c.name() + ": the volume walker needs tetrahedra (K=3), got K=" +
                        std::to_string(c.simplex_dimension()));
  if (N_ < 3) throw ArgumentError(c.name() + ": tetrahedra need N >= 3");
  const Index nt = c.num_simplices();
  basis_.assign(size_t(nt) * N_ * 3, 0.0);
  binv_.assign(size_t(nt) * 9, 0.0);
  degenerate_.assign(size_t(nt), 0);
  using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using LMat3 = Eigen::Matrix<long double, 3, 3>;
  LMat m(N_, 3);
  for (Index t = 0; t < nt; ++t) {
    auto s = c.simplex(t);
    const double* v0 = c.position_ptr(s[0]);
    long double mean = 0;
    for (int j = 0; j < 3; ++j) {
      const double* vj = c.position_ptr(s[j + 1]);
      for (int a = 0; a < N_; ++a) m(a, j) = (long double)vj[a] - (long double)v0[a];
      mean += m.col(j).norm() / 3;
    }
    // Modified Gram–Schmidt (twice) in extended precision, so the stored basis and barycentric
    // map are correctly rounded. A double-precision QR leaves each tetrahedron a fixed error
    // of a few ulps that a long walk revisits: on flat-3-torus the direction then drifted
    // linearly (1e-14 per 1000 crossings, position error growing as L²); now it is round-off.
    LMat q = m;
    LMat3 r = LMat3::Zero();
    for (int j = 0; j < 3; ++j) {
      for (int pass = 0; pass < 2; ++pass)
        for (int i = 0; i < j; ++i) {
          const long double d = q.col(i).dot(q.col(j));
          q.col(j) -= d * q.col(i);
        }
      const long double nn = q.col(j).norm();
      if (nn > 0) q.col(j) /= nn;
    }
    r = q.transpose() * m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j) r(i, j) = 0;
    const long double det = r(0, 0) * r(1, 1) * r(2, 2);
    Eigen::Map<Mat> qb(&basis_[size_t(t) * N_ * 3], N_, 3);
    qb = q.cast<double>();
    if (!(std::abs(det) > tol::kDegenerate * mean * mean * mean)) {
      degenerate_[t] = 1;
      continue;
    }
    Eigen::Map<Mat3> bi(&binv_[size_t(t) * 9]);
    bi = LMat3(r.inverse()).cast<double>();
  }
}

Eigen::Map<const Mat> VolumeWalker::basis(Index t) const {
  return Eigen::Map<const Mat>(&basis_[size_t(t) * N_ * 3], N_, 3);
}

Vec VolumeWalker::point(Index t, const Vec4& b) const {
  Vec p;
  point_into(t, b, p);
  return p;
}

void VolumeWalker::point_into(Index t, const Vec4& b, Vec& p) const {
  auto s = c_->simplex(t);
  p.setZero(N_);
  for (int i = 0; i < 4; ++i) p += b(i) * c_->position(s[i]);
}

Vec4 VolumeWalker::rates(Index t, const Vec& d) const {
  Eigen::Map<const Mat> q(&basis_[size_t(t) * N_ * 3], N_, 3);
  Eigen::Map<const Mat3> bi(&binv_[size_t(t) * 9]);
  Vec3 local;
  local.noalias() = q.transpose() * d;
  const Vec3 l = bi * local;
  return Vec4(-l.sum(), l(0), l(1), l(2));
}

double VolumeWalker::flat_tolerance(Index t, int f, Index nb, int g) const {
  // The height of a tetrahedron over its facet f is 1/|∇b_f|; the coordinate scale the
  // largest vertex norm of the two tetrahedra.
  auto height = [&](Index u, int k) {
    Eigen::Map<const Mat3> bi(&binv_[size_t(u) * 9]);
    const Vec3 grad = k == 0 ? Vec3(-(bi.row(0) + bi.row(1) + bi.row(2)).transpose())
                             : Vec3(bi.row(k - 1).transpose());
    return 1.0 / grad.norm();
  };
  double scale = 0;
  for (Index v : c_->simplex(t)) scale = std::max(scale, c_->position(v).norm());
  scale = std::max(scale, c_->position(c_->simplex(nb)[g]).norm());
  return tol::flat_hinge_tolerance(scale, std::min(height(t, f), height(nb, g)));
}

Vec VolumeWalker::outward_normal(Index t, int f) const {
  Vec n;
  outward_normal_into(t, f, n);
  return n;
}

void VolumeWalker::outward_normal_into(Index t, int f, Vec& n) const {
  Eigen::Map<const Mat> q(&basis_[size_t(t) * N_ * 3], N_, 3);
  Eigen::Map<const Mat3> bi(&binv_[size_t(t) * 9]);
  // b_i = row (i−1) of bi applied to local coordinates: its gradient points inward.
  // Extended precision for the same reason as the constructor: Â and B̂ of Eq. (1) are
  // computed at every crossing, and a biased normal would bend straight lines.
  using LVec3 = Eigen::Matrix<long double, 3, 1>;
  LVec3 g;
  for (int a = 0; a < 3; ++a)
    g(a) = f == 0 ? -((long double)bi(0, a) + (long double)bi(1, a) + (long double)bi(2, a))
                  : (long double)bi(f - 1, a);
  g /= g.norm();
  n.resize(N_);
  for (int r = 0; r < N_; ++r)
    n(r) = -double((long double)q(r, 0) * g(0) + (long double)q(r, 1) * g(1) +
                   (long double)q(r, 2) * g(2));
}

VolumeState VolumeWalker::start(const VolumeStart& st) const {
  if (st.tet < 0 || st.tet >= c_->num_simplices())
    throw ArgumentError("start tetrahedron " + std::to_string(st.tet) + " out of range [0," +
                        std::to_string(c_->num_simplices()) + ")");
  if (degenerate(st.tet))
    throw ArgumentError("start tetrahedron " + std::to_string(st.tet) + " is degenerate");
  Vec4 b = st.barycentric;
  if (!b.allFinite() || b.minCoeff() < -tol::kBarycentricEps || !(b.sum() > 0))
    throw ArgumentError("start: barycentric coordinates must be >= 0 with a positive sum");
  b = b.cwiseMax(0.0);
  b /= b.sum();
  if (st.direction.size() != N_)
    throw ArgumentError("direction: expected " + std::to_string(N_) + " components, got " +
                        std::to_string(st.direction.size()));
  if (!st.direction.allFinite()) throw ArgumentError("direction: not finite");
  const Mat q = basis(st.tet);
  Vec d = q * (q.transpose() * st.direction);
  if (!(d.norm() > 1e-12 * st.direction.norm()))
    throw ArgumentError("the direction has no component in tetrahedron " + std::to_string(st.tet));
  d.normalize();
  VolumeState s;
  s.tet = st.tet;
  s.bary = b;
  s.direction = d;
  Mat f(N_, N_);
  f.row(0) = d.transpose();
  for (int k = 1; k < 3; ++k) {  // complete x inside the tetrahedron's 3-space
    Vec best;
    double bn = -1;
    for (int j = 0; j < 3; ++j) {
      Vec e = q.col(j);
      for (int i = 0; i < k; ++i) e -= e.dot(f.row(i).transpose()) * f.row(i).transpose();
      if (e.norm() > bn) bn = e.norm(), best = e / e.norm();
    }
    f.row(k) = best.transpose();
  }
  for (int k = 3; k < N_; ++k) f.row(k) = axis_completion(f, k).transpose();
  orthonormalize_rows(f);
  if (f.determinant() < 0) f.row(N_ - 1) *= -1.0;
  s.frame.rotation = f;
  s.frame.origin = point(s.tet, s.bary);
  s.prev_w.setZero(N_);  // sized now, so the first bent facet does not allocate it
  return s;
}

void VolumeWalker::carry_hidden_rows(Mat& f, const Mat& old) const {
  orthonormalize_first(f, 3);
  for (int i = 3; i < N_; ++i) {
    Vec r = old.row(i).transpose();
    for (int j = 0; j < i; ++j) r -= r.dot(f.row(j).transpose()) * f.row(j).transpose();
    if (r.norm() < 1e-6) r = axis_completion(f, i);
    f.row(i) = r.normalized().transpose();
  }
  orthonormalize_first(f, N_);
  if (N_ >= 4 && (f.determinant() < 0) != (old.determinant() < 0)) f.row(N_ - 1) *= -1.0;
}

void VolumeWalker::cross_facet(VolumeState& s, int f, Index nb, int g, const VolumeWalkOptions& o,
                               VolumeScratch& w, FrameTransition* t) const {
  outward_normal_into(s.tet, f, w.a);  // Â: leaves the old tetrahedron
  outward_normal_into(nb, g, w.b);
  w.b = -w.b;  // B̂: enters the new one
  // Eq. (1) one dimension up: the plane of Â and B̂ (both orthogonal to the shared triangle).
  Mat& F = s.frame.rotation;
  if (t) {
    t->before = F;
    t->path.planes.clear();
    t->staged = true;  // the hinge first, then the hidden axes (as the rows are turned)
  }
  // A flat facet (the sine of the bend within round-off) turns nothing (§3); a folded one
  // (Â = −B̂) is half a turn.
  const double cos_bend = w.a.dot(w.b);
  const double sin_bend = (w.a - cos_bend * w.b).norm();
  const bool flat = sin_bend <= tol::kFlatHingeMax && sin_bend <= flat_tolerance(s.tet, f, nb, g);
  double angle = 0;
  const bool bent =
      !(flat && cos_bend > 0) && rotate_rows_hinge(F, w.a, w.b, s.direction, w, angle, t);
  w.d = s.direction;
  if (bent) rotate_vector(w.d, w.hu, w.hv, angle);
  // Barycentrics: the shared triangle's vertices keep their weights.
  auto so = c_->simplex(s.tet);
  auto sn = c_->simplex(nb);
  Vec4 b = Vec4::Zero();
  for (int j = 0; j < 4; ++j) {
    if (j == g) continue;
    const int k = local_index(so, sn[j]);
    if (k >= 0) b(j) = s.bary(k);
  }
  b = b.cwiseMax(0.0);
  b /= b.sum();
  s.tet = nb;
  s.bary = b;
  if (bent) {
    // Keep the invariants exact against round-off: the direction and rows 0..2 lie in the
    // new tetrahedron's 3-space. (A flat crossing leaves them untouched, bit for bit.)
    const Eigen::Map<const Mat> q = basis(nb);
    project_onto(q, w.d);
    s.direction = w.d / w.d.norm();
    for (int i = 0; i < 3; ++i) {
      w.r = F.row(i).transpose();
      project_onto(q, w.r);
      F.row(i) = w.r.transpose();
    }
  }
  if (o.align_hidden && N_ >= 4 && !flat) {
    w.w.noalias() = w.a - cos_bend * w.b;
    {
      for (int i = 0; i < 3; ++i) w.w -= w.w.dot(F.row(i).transpose()) * F.row(i).transpose();
      w.w.normalize();
      w.r = F.row(3).transpose();
      w.t = w.w;
      if (!(w.r.dot(w.w) >= 0)) w.t = -w.t;
      if (N_ >= 5) w.fb = F.row(4).transpose();
      rotate_rows_hinge(F, w.r, w.t, N_ >= 5 ? w.fb : w.empty, w, angle, t);
      if (N_ >= 5 && s.prev_w.size() == N_ && s.prev_w.squaredNorm() > 0) {
        // Fifth axis: the previous winged facet's bending direction, outside x,y,z,w.
        w.x = s.prev_w;
        for (int i = 0; i < 4; ++i) w.x -= w.x.dot(F.row(i).transpose()) * F.row(i).transpose();
        if (w.x.norm() > kBend) {
          w.x.normalize();
          w.r = F.row(4).transpose();
          w.t = w.x;
          if (!(w.r.dot(w.x) >= 0)) w.t = -w.t;
          if (N_ >= 6) w.fb = F.row(5).transpose();
          rotate_rows_hinge(F, w.r, w.t, N_ >= 6 ? w.fb : w.empty, w, angle, t);
        }
      }
      s.prev_w = w.w;
    }
  }
  keep_orthonormal(F, s.rotations_since);
  if (t) t->after = F;
}

bool VolumeWalker::edge_hit(VolumeState& s, const int zero[2], StopReason* why) const {
  const Index t0 = s.tet;
  auto sv = c_->simplex(t0);
  int pq[2], n = 0;
  for (int i = 0; i < 4; ++i)
    if (i != zero[0] && i != zero[1]) pq[n++] = i;
  const Index gp = sv[pq[0]], gq = sv[pq[1]];
  const Vec vp = c_->position(gp);
  const Vec e = (c_->position(gq) - vp).normalized();
  auto perp = [&](const Vec& x) {
    Vec y = x - x.dot(e) * e;
    return Vec(y.normalized());
  };
  struct Wedge {
    Index tet;
    Vec ra, rperp;
    double angle;
  };
  std::vector<Wedge> fan;
  Index cur = t0, va = sv[zero[0]], vb = sv[zero[1]];
  bool closed = false;
  for (int it = 0; it < kMaxFan; ++it) {
    const Vec ra = perp(c_->position(va) - vp), rb = perp(c_->position(vb) - vp);
    Vec rp = rb - rb.dot(ra) * ra;
    const double ang = sw::math::atan2(rp.norm(), std::clamp(ra.dot(rb), -1.0, 1.0));
    fan.push_back({cur, ra, rp.normalized(), ang});
    // Cross the facet (p, q, vb): it is opposite va.
    auto sc = c_->simplex(cur);
    const Index nb = c_->neighbor(cur, local_index(sc, va));
    if (nb == kBoundary) {
      *why = StopReason::kBoundary;
      return false;
    }
    if (nb < 0) {
      *why = StopReason::kNonManifold;
      return false;
    }
    if (nb == t0) {
      closed = true;
      break;
    }
    auto sn = c_->simplex(nb);
    Index other = -1;
    for (int j = 0; j < 4; ++j)
      if (sn[j] != gp && sn[j] != gq && sn[j] != vb) other = sn[j];
    va = vb;
    vb = other;
    cur = nb;
  }
  if (!closed) {
    *why = StopReason::kDegenerate;
    return false;
  }
  double theta = 0;
  for (const auto& w : fan) theta += w.angle;
  const Vec d = s.direction;
  const double dpar = d.dot(e);
  const Vec dperp = d - dpar * e;
  const double m = dperp.norm();
  if (m <= kBend) return true;  // sliding along the edge: carry on to its end vertex
  const Vec u0 = dperp / m;
  const Vec inc = -u0;  // the ray back into the incoming wedge
  const double phi0 =
      std::clamp(sw::math::atan2(inc.dot(fan[0].rperp), inc.dot(fan[0].ra)), 0.0, fan[0].angle);
  // Polthier–Schmies in the cross-section: Θ/2 of dihedral angle on each side.
  double phi = phi0 + 0.5 * theta;
  if (phi >= theta) phi -= theta;
  size_t k = 0;
  double cum = 0;
  while (k + 1 < fan.size() && phi > cum + fan[k].angle) cum += fan[k++].angle;
  const double psi = std::clamp(phi - cum, 0.0, fan[k].angle);
  const Wedge& w = fan[k];
  const Vec u1 = sw::math::cos(psi) * w.ra + sw::math::sin(psi) * w.rperp;
  // Carry rows 0..2: (ê, u0, v0) in the old tetrahedron → (ê, u1, v1) in the new one, with
  // v = the velocity turned by +90° in the cross-section orientation given by the fan order.
  const Vec v0 = u0.dot(fan[0].ra) * fan[0].rperp - u0.dot(fan[0].rperp) * fan[0].ra;
  const Vec v1 = u1.dot(w.ra) * w.rperp - u1.dot(w.rperp) * w.ra;
  Mat& F = s.frame.rotation;
  const Mat old = F;
  for (int i = 0; i < 3; ++i) {
    const Vec r = old.row(i).transpose();
    F.row(i) = (r.dot(e) * e + r.dot(u0) * u1 + r.dot(v0) * v1).transpose();
  }
  carry_hidden_rows(F, old);
  // New state: on the edge, in the wedge's tetrahedron.
  auto sn = c_->simplex(w.tet);
  Vec4 b = Vec4::Zero();
  b(local_index(sn, gp)) = s.bary(pq[0]);
  b(local_index(sn, gq)) = s.bary(pq[1]);
  b /= b.sum();
  s.tet = w.tet;
  s.bary = b;
  const Mat q = basis(w.tet);
  Vec dn = dpar * e + m * u1;
  dn = q * (q.transpose() * dn);
  s.direction = dn.normalized();
  return true;
}

bool VolumeWalker::vertex_hit(VolumeState& s, int lv, StopReason* why) const {
  const Index v = c_->simplex(s.tet)[lv];
  const Vec pv = c_->position(v);
  // The star of v, through the facets that contain v.
  std::vector<Index> star{s.tet};
  bool has_boundary = false, has_nm = false;
  for (size_t i = 0; i < star.size() && star.size() < size_t(kMaxFan); ++i) {
    auto st = c_->simplex(star[i]);
    for (int j = 0; j < 4; ++j) {
      if (st[j] == v) continue;
      const Index nb = c_->neighbor(star[i], j);
      if (nb == kBoundary)
        has_boundary = true;
      else if (nb < 0)
        has_nm = true;
      else if (std::find(star.begin(), star.end(), nb) == star.end())
        star.push_back(nb);
    }
  }
  // Vertex tangent 3-space T_v.
  Mat U;
  if (N_ == 3) {
    U = Mat::Identity(3, 3);
  } else {
    Mat M = Mat::Zero(N_, N_);
    for (Index t : star) {
      const Mat q = basis(t);
      M += q * q.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Mat> es(M);
    U = es.eigenvectors().rightCols(3);
  }
  const Vec3 dv = U.transpose() * s.direction;
  if (!(dv.norm() > kBend)) {
    *why = StopReason::kDegenerate;
    return false;
  }
  Index best_t = -1;
  double best = -std::numeric_limits<double>::infinity();
  Vec3 best_l;
  int best_loc[3] = {0, 0, 0};
  for (Index t : star) {
    if (degenerate(t)) continue;
    auto st = c_->simplex(t);
    Mat3 W;
    int loc[3], n = 0;
    for (int j = 0; j < 4; ++j)
      if (st[j] != v) {
        W.col(n) = U.transpose() * (c_->position(st[j]) - pv);
        loc[n++] = j;
      }
    const Vec3 l = W.colPivHouseholderQr().solve(dv);
    const double score = l.minCoeff() / l.cwiseAbs().sum();
    if (score > best) {
      best = score, best_t = t, best_l = l;
      std::copy(loc, loc + 3, best_loc);
    }
  }
  if (best_t < 0 || best < -kVertexCone) {
    *why = has_boundary ? StopReason::kBoundary
                        : (has_nm ? StopReason::kNonManifold : StopReason::kDegenerate);
    return false;
  }
  auto st = c_->simplex(best_t);
  Vec dn = Vec::Zero(N_);
  const Vec3 l = best_l.cwiseMax(0.0);
  for (int j = 0; j < 3; ++j) dn += l(j) * (c_->position(st[best_loc[j]]) - pv);
  // Rows 0..2: through T_v into the new tetrahedron (the inverse of its projection).
  const Mat q = basis(best_t);
  const Mat3 L = U.transpose() * q;
  const Mat3 Li = L.inverse();
  Mat& F = s.frame.rotation;
  const Mat old = F;
  for (int i = 0; i < 3; ++i) {
    const Vec3 x = U.transpose() * old.row(i).transpose();
    F.row(i) = (q * (Li * x)).transpose();
  }
  carry_hidden_rows(F, old);
  Vec4 b = Vec4::Zero();
  b(local_index(st, v)) = 1.0;
  s.tet = best_t;
  s.bary = b;
  s.direction = dn.normalized();
  return true;
}

VolumeWalkResult VolumeWalker::advance(VolumeState& s, double length,
                                       const VolumeWalkOptions& o) const {
  VolumeWalkResult res;
  VolumeScratch work;
  advance(s, length, o, res, work);
  return res;
}

void VolumeWalker::advance(VolumeState& s, double length, const VolumeWalkOptions& o,
                           VolumeWalkResult& res, VolumeScratch& work,
                           std::vector<FrameTransition>* transitions) const {
  if (!std::isfinite(length) || length < 0)
    throw ArgumentError(
        "length: a 3-manifold walk needs a finite length >= 0 (reverse the "
        "direction to walk backwards)");
  // Every field is rewritten; the containers keep their storage (room for a step's events
  // from the start, so a longer step than the ones before does not grow them).
  if (work.a.size() != N_)
    for (Vec* v : {&work.a, &work.b, &work.d, &work.w, &work.x, &work.r, &work.t, &work.fa,
                   &work.fb, &work.hu, &work.hv})
      v->setZero(N_);
  if (res.path.simplices.capacity() < kReservedEvents) {
    if (res.path.points.dimension() != N_) res.path.points = PointArray(N_);
    res.path.points.reserve(kReservedEvents);
    res.path.simplices.reserve(kReservedEvents);
    res.path.events.reserve(kReservedEvents);
  }
  res.dimension = N_;
  res.simplex_dimension = 3;
  res.has_frame = true;
  res.stopped = StopReason::kLength;
  res.requested_length = length;
  res.length = 0;
  res.crossings = res.edge_hits = res.vertex_hits = 0;
  res.path.points.clear();
  res.path.simplices.clear();
  res.path.events.clear();
  res.frames.clear();
  res.start = SimplexPoint{s.tet, Barycentric(s.bary)};
  point_into(s.tet, s.bary, res.start_point);
  res.start_direction = s.direction;
  s.frame.origin = res.start_point;
  res.start_frame = s.frame;
  if (transitions) transitions->clear();
  if (o.record_path) res.path.points.push_back(res.start_point);
  double remaining = length, travelled = 0;
  int stalls = 0;
  res.stopped = StopReason::kLength;
  while (remaining > 0) {
    const Index t = s.tet;
    if (degenerate(t)) {
      res.stopped = StopReason::kDegenerate;
      break;
    }
    const Vec4 db = rates(t, s.direction);
    const double maxr = db.cwiseAbs().maxCoeff();
    double tmin = std::numeric_limits<double>::infinity();
    int fmin = -1;
    for (int i = 0; i < 4; ++i)
      if (db(i) < -kExitRate * maxr) {
        const double ti = std::max(s.bary(i), 0.0) / -db(i);
        if (ti < tmin) tmin = ti, fmin = i;
      }
    if (fmin < 0 || !(maxr > 0)) {
      res.stopped = StopReason::kDegenerate;
      break;
    }
    if (tmin >= remaining) {
      Vec4 b = (s.bary + remaining * db).cwiseMax(0.0);
      s.bary = b / b.sum();
      travelled += remaining;
      remaining = 0;
      break;
    }
    Vec4 b = s.bary + tmin * db;
    b(fmin) = 0;
    travelled += tmin;
    remaining -= tmin;
    stalls = tmin > 0 ? 0 : stalls + 1;
    if (stalls > kMaxStalls) {
      res.stopped = StopReason::kDegenerate;
      break;
    }
    int zeros[4], nz = 0;
    for (int i = 0; i < 4; ++i)
      if (i == fmin || (b(i) <= tol::kVertexHit && db(i) <= kExitRate * maxr)) {
        b(i) = 0;
        zeros[nz++] = i;
      }
    b = b.cwiseMax(0.0);
    s.bary = b / b.sum();
    if (res.crossings + res.edge_hits + res.vertex_hits >= o.max_crossings) {
      res.stopped = StopReason::kMaxCrossings;
      break;
    }
    if (o.cancel && res.crossings % kCancelEvery == kCancelEvery - 1) o.cancel->check();
    bool ok = true;
    StopReason why = StopReason::kLength;
    FrameTransition* rec = nullptr;  // this event's transition, when they are recorded
    if (transitions && nz >= 1 && nz <= 3) rec = &transitions->emplace_back();
    if (nz == 1) {
      const Index nb = c_->neighbor(t, fmin);
      if (nb == kBoundary) {
        ok = false, why = StopReason::kBoundary;
      } else if (nb < 0) {
        ok = false, why = StopReason::kNonManifold;
      } else {
        cross_facet(s, fmin, nb, c_->neighbor_facet(t, fmin), o, work, rec);
        ++res.crossings;
      }
    } else if (nz == 2 || nz == 3) {
      const Mat before = rec ? s.frame.rotation : Mat();
      if (nz == 2) {
        ok = edge_hit(s, zeros, &why);
        if (ok) ++res.edge_hits;
      } else {
        int lv = 0;
        for (int i = 0; i < 4; ++i)
          if (b(i) > 0) lv = i;
        ok = vertex_hit(s, lv, &why);
        if (ok) ++res.vertex_hits;
      }
      if (rec && ok) *rec = geodesic_transition(before, s.frame.rotation);
    } else {
      ok = false, why = StopReason::kDegenerate;
    }
    if (rec) {
      if (ok) {
        point_into(s.tet, s.bary, rec->pivot);  // on the shared triangle, edge or vertex
      } else {
        transitions->pop_back();  // the walk stopped here: nothing turned
      }
    }
    if (o.record_path) {
      res.path.simplices.push_back(t);
      point_into(s.tet, s.bary, work.x);
      res.path.points.push_back(work.x);
      res.path.events.push_back(!ok       ? VolumeEvent::kStop
                                : nz == 1 ? VolumeEvent::kFacet
                                : nz == 2 ? VolumeEvent::kEdge
                                          : VolumeEvent::kVertex);
    }
    if (!ok) {
      res.stopped = why;
      break;
    }
    if (o.record_frames) res.frames.push_back(s.frame.rotation);
  }
  res.length = travelled;
  res.end = SimplexPoint{s.tet, Barycentric(s.bary)};
  point_into(s.tet, s.bary, res.end_point);
  res.end_direction = s.direction;
  s.frame.origin = res.end_point;
  res.frame = s.frame;
  if (o.record_path) {
    res.path.simplices.push_back(s.tet);
    res.path.points.push_back(res.end_point);
  }
}

VolumeWalkResult VolumeWalker::walk(const VolumeStart& st, double length,
                                    const VolumeWalkOptions& o) const {
  VolumeState s = start(st);
  return advance(s, length, o);
}

}  // namespace sw::walk
