#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <deque>

namespace sw::walk {

namespace {

/// A curve vertex counts as straight (no Frenet normal) below this |T_out − T_in| made ⟂ T
/// (absolute, on unit tangents), as kCollinear for the curve walker.
constexpr double kStraight = 1e-9;

/// Turn f by π in the plane of rows i and j (negate both): keeps det +1.
void half_turn(Mat& f, int i, int j) {
  f.row(i) *= -1.0;
  f.row(j) *= -1.0;
}

/// Rows 2.. of f completed from `hint` (rows 2.. of a neighbouring frame) by Gram–Schmidt
/// against the rows before, so the completion moves continuously with the neighbour; rows that
/// collapse fall back to coordinate axes. Makes det +1 with the last row.
void complete_from(Mat& f, const Mat& hint) {
  const int n = int(f.rows());
  int row = 2;
  auto add = [&](Vec e, double min_norm) {
    for (int pass = 0; pass < 2; ++pass)
      for (int q = 0; q < row; ++q) e -= e.dot(f.row(q).transpose()) * f.row(q).transpose();
    if (!(e.norm() > min_norm)) return;
    f.row(row++) = e.normalized().transpose();
  };
  for (int k = 2; k < n && row < n; ++k) add(hint.row(k).transpose(), 0.5);
  for (int k = 0; k < n && row < n; ++k) add(Vec::Unit(n, k), 0.5);
  for (int k = 0; k < n && row < n; ++k) add(Vec::Unit(n, k), 1e-6);
  orthonormalize_rows(f);
  if (f.determinant() < 0) f.row(n - 1) *= -1.0;
}

Eigen::Quaterniond quat_of(const Mat& f) {
  const Mat3 r = f.transpose();  // columns x, y, z: a rotation matrix
  return Eigen::Quaterniond(r).normalized();
}

/// Vertex adjacency (CSR) of the edges of a complex's simplices.
void vertex_graph(const SimplicialComplex& c, std::vector<Index>& start, std::vector<Index>& adj) {
  const Index nv = c.num_vertices();
  const int k = c.simplex_dimension();
  start.assign(size_t(nv) + 1, 0);
  for (Index s = 0; s < c.num_simplices(); ++s)
    for (Index v : c.simplex(s)) start[size_t(v) + 1] += k;
  for (Index v = 0; v < nv; ++v) start[size_t(v) + 1] += start[size_t(v)];
  adj.assign(size_t(start.back()), -1);
  std::vector<Index> fill(start.begin(), start.end() - 1);
  for (Index s = 0; s < c.num_simplices(); ++s) {
    const auto sv = c.simplex(s);
    for (size_t a = 0; a < sv.size(); ++a)
      for (size_t b = 0; b < sv.size(); ++b)
        if (a != b) adj[size_t(fill[size_t(sv[a])]++)] = sv[b];
  }
}

}  // namespace

Mat slerp_frames(const Mat& a, const Mat& b, double t) {
  if (t <= 0) return a;
  if (t >= 1) return b;
  if (a.rows() == 3) {
    const Eigen::Quaterniond q = quat_of(a).slerp(t, quat_of(b));
    return q.toRotationMatrix().transpose();
  }
  return FrameGeodesic(a, b).frame_at(t);
}

Mat slerp_tilt_twist(const Mat& a, const Mat& b, double t) {
  if (t <= 0) return a;
  if (t >= 1) return b;
  const int n = int(a.rows());
  if (n == 3) {
    // Frames as unit quaternions (rotation matrix = Fᵀ). Tilt: the ambient rotation taking
    // n_a onto n_b (about n_a × n_b); twist: the rest, a rotation about the body z.
    const Eigen::Quaterniond qa = quat_of(a), qb = quat_of(b);
    const Eigen::Quaterniond qm =
        Eigen::Quaterniond::FromTwoVectors(Vec3(a.row(2).transpose()), Vec3(b.row(2).transpose()));
    const Eigen::Quaterniond qw = (qm * qa).conjugate() * qb;
    const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
    return (id.slerp(t, qm) * qa * id.slerp(t, qw)).normalized().toRotationMatrix().transpose();
  }
  Mat from(n, 2), to(n, 2);
  for (int k = 0; k < 2; ++k) {
    from.col(k) = a.row(k).transpose();
    to.col(k) = b.row(k).transpose();
  }
  // Tilt: the minimal rotation M between the tangent planes (rows r ← M(t) r); twist: the
  // rotation W (view coordinates, block-diagonal: in-plane and normal space) with b = W·M a.
  const Rotation back = minimal_rotation(from, to).inverse();
  Mat a1 = a, at = a;
  back.apply_right(a1, 1.0);
  back.apply_right(at, t);
  Mat out = FrameGeodesic(a1, b).frame_at(t) * a1.transpose() * at;
  orthonormalize_rows(out);
  return out;
}

void align_view(const Mat& previous, Mat& f) {
  const int n = int(f.rows());
  Eigen::Matrix2d m = previous.topRows(2) * f.topRows(2).transpose();
  if (m.determinant() < 0 && n >= 3) {
    half_turn(f, 1, n - 1);
    m.col(1) *= -1.0;
  }
  // The rotation R(φ) nearest to m (R f_xy ≈ previous_xy): φ = atan2(m10 − m01, m00 + m11).
  const double phi = sw::math::atan2(m(1, 0) - m(0, 1), m(0, 0) + m(1, 1));
  rotate_rows(f, 0, 1, -phi);  // new x = cos φ x − sin φ y, new y = sin φ x + cos φ y
}

VertexFrames::VertexFrames(const WalkMesh& wm, const TangentField& tangents)
    : mesh_(&wm.mesh()), wm_(&wm), n_(wm.dimension()), k_(2) {
  build_surface(wm, tangents);
}

VertexFrames::VertexFrames(const SimplicialComplex& curve)
    : mesh_(&curve), n_(curve.ambient_dimension()), k_(1) {
  if (curve.simplex_dimension() != 1)
    throw ArgumentError("vertex frames: expected a curve (K = 1), got K = " +
                        std::to_string(curve.simplex_dimension()));
  if (n_ < 2) throw ArgumentError("vertex frames: curves need N >= 2");
  build_curve(curve);
}

Eigen::Map<const Mat> VertexFrames::frame_map(Index v) const {
  return Eigen::Map<const Mat>(&frames_[size_t(v) * size_t(n_) * size_t(n_)], n_, n_);
}

Mat VertexFrames::vertex_frame(Index v) const {
  return frame_map(v);
}

void VertexFrames::build_surface(const WalkMesh& wm, const TangentField& tf) {
  const SimplicialComplex& m = wm.mesh();
  const Index nv = m.num_vertices();
  const size_t nn = size_t(n_) * size_t(n_);
  frames_.assign(size_t(nv) * nn, 0.0);
  std::vector<Index> start, adj;
  vertex_graph(m, start, adj);
  std::vector<char> done(size_t(nv), 0);
  std::deque<Index> queue;
  auto store = [&](Index v, const Mat& f) {
    Eigen::Map<Mat>(&frames_[size_t(v) * nn], n_, n_) = f;
    done[size_t(v)] = 1;
  };
  for (Index root = 0; root < nv; ++root) {
    if (done[size_t(root)]) continue;
    store(root, complete_frame(tf.vertex_plane(root)));
    if (start[size_t(root) + 1] > start[size_t(root)]) ++roots_;
    queue.push_back(root);
    while (!queue.empty()) {
      const Index p = queue.front();
      queue.pop_front();
      const Mat fp = frame_map(p);
      for (Index q = start[size_t(p)]; q < start[size_t(p) + 1]; ++q) {
        const Index c = adj[size_t(q)];
        if (done[size_t(c)]) continue;
        const Mat plane = tf.vertex_plane(c);
        Mat fc(n_, n_);
        if (n_ == 3) {
          // The minimal rotation taking n_p onto n_c (about n_p × n_c) moves the whole frame.
          const Vec3 np = Vec3(fp.row(2).transpose());
          const Vec3 nc = Vec3(plane.col(0)).cross(Vec3(plane.col(1))).normalized();
          const Eigen::Quaterniond g = Eigen::Quaterniond::FromTwoVectors(np, nc);
          // The vertex plane is unoriented: transport to whichever side of it is nearer.
          const Eigen::Quaterniond g2 = Eigen::Quaterniond::FromTwoVectors(np, -nc);
          const Mat3 r = (np.dot(nc) >= 0 ? g : g2).toRotationMatrix();
          fc = (r * Mat3(fp.transpose())).transpose();
        } else {
          Mat from(n_, 2);
          from.col(0) = fp.row(0).transpose();
          from.col(1) = fp.row(1).transpose();
          fc = fp * minimal_rotation(from, plane).matrix(n_).transpose();
        }
        orthonormalize_rows(fc);
        if (fc.determinant() < 0) fc.row(n_ - 1) *= -1.0;
        store(c, fc);
        queue.push_back(c);
      }
    }
  }
}

void VertexFrames::build_curve(const SimplicialComplex& c) {
  const Index nv = c.num_vertices();
  const size_t nn = size_t(n_) * size_t(n_);
  frames_.assign(size_t(nv) * nn, 0.0);
  // Incident segments of every vertex (CSR).
  std::vector<Index> start(size_t(nv) + 1, 0), segs;
  for (Index s = 0; s < c.num_simplices(); ++s)
    for (Index v : c.simplex(s)) ++start[size_t(v) + 1];
  for (Index v = 0; v < nv; ++v) start[size_t(v) + 1] += start[size_t(v)];
  segs.assign(size_t(start.back()), -1);
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index s = 0; s < c.num_simplices(); ++s)
      for (Index v : c.simplex(s)) segs[size_t(fill[size_t(v)]++)] = s;
  }
  auto other = [&](Index s, Index v) {
    const auto sv = c.simplex(s);
    return sv[0] == v ? sv[1] : sv[0];
  };
  auto unit = [](Vec d) { return d.norm() > 0 ? Vec(d.normalized()) : d; };
  // Tangent line (bisector of the first two incident segments, or the one segment) and the
  // discrete Frenet normal (curvature vector ⟂ T; empty on a straight run).
  auto tangent_normal = [&](Index v, Vec& t, Vec& nrm) {
    const Index b = start[size_t(v)], e = start[size_t(v) + 1];
    const Vec x = c.position(v);
    nrm = Vec();
    if (e - b >= 2) {
      const Vec din = unit(x - c.position(other(segs[size_t(b)], v)));
      const Vec dout = unit(c.position(other(segs[size_t(b) + 1], v)) - x);
      t = unit(din + dout);
      if (!(t.norm() > 0)) t = dout;  // a cusp: the segment leaving
      const Vec k = dout - din;
      const Vec kp = k - k.dot(t) * t;
      if (kp.norm() > kStraight) nrm = kp.normalized();
    } else {
      t = unit(c.position(other(segs[size_t(b)], v)) - x);
    }
  };
  auto make = [&](Vec t, Vec nrm, const Mat* parent) {
    Mat f = Mat::Zero(n_, n_);
    if (parent && t.dot(parent->row(0).transpose()) < 0) t = -t;
    f.row(0) = t.transpose();
    Vec y;
    if (n_ == 2) {
      y = Vec2(-t(1), t(0));  // J·T: right-handed
    } else {
      if (nrm.size() == 0 && parent) nrm = parent->row(1).transpose();  // transport across
      if (nrm.size() > 0) {
        y = nrm - nrm.dot(t) * t;
        if (!(y.norm() > kStraight)) y = Vec();
      }
      if (y.size() == 0) {
        y = Vec::Unit(n_, std::abs(t(0)) < 0.9 ? 0 : 1);
        y -= y.dot(t) * t;
      }
      y.normalize();
      if (parent && y.dot(parent->row(1).transpose()) < 0) y = -y;  // Frenet sign continuous
    }
    f.row(1) = y.transpose();
    if (n_ == 3) {
      f.row(2) = Vec3(t).cross(Vec3(y)).transpose();
    } else if (n_ > 3) {
      complete_from(f, parent ? *parent : Mat(Mat::Identity(n_, n_)));
    }
    orthonormalize_rows(f);
    if (f.determinant() < 0) f.row(n_ - 1) *= -1.0;  // (N = 2: J·T already det +1)
    return f;
  };
  std::vector<char> done(size_t(nv), 0);
  std::deque<Index> queue;
  auto store = [&](Index v, const Mat& f) {
    Eigen::Map<Mat>(&frames_[size_t(v) * nn], n_, n_) = f;
    done[size_t(v)] = 1;
  };
  for (Index root = 0; root < nv; ++root) {
    if (done[size_t(root)] || start[size_t(root) + 1] == start[size_t(root)]) continue;
    Vec t, nrm;
    tangent_normal(root, t, nrm);
    store(root, make(t, nrm, nullptr));
    ++roots_;
    queue.push_back(root);
    while (!queue.empty()) {
      const Index p = queue.front();
      queue.pop_front();
      const Mat fp = frame_map(p);
      for (Index q = start[size_t(p)]; q < start[size_t(p) + 1]; ++q) {
        const Index ch = other(segs[size_t(q)], p);
        if (done[size_t(ch)]) continue;
        tangent_normal(ch, t, nrm);
        store(ch, make(t, nrm, &fp));
        queue.push_back(ch);
      }
    }
  }
  for (Index v = 0; v < nv; ++v)  // isolated vertices: the identity
    if (!done[size_t(v)]) Eigen::Map<Mat>(&frames_[size_t(v) * nn], n_, n_).setIdentity();
}

void VertexFrames::frame_at(const SurfacePoint& p, Mat& out) const {
  const auto s = mesh_->simplex(p.face);
  const Mat basis = wm_->face_basis(p.face);
  Mat f[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = frame_map(s[i]);
    // Agree with the face's orientation before blending (one-sided surfaces, mixed winding).
    if ((f[i].topRows(2) * basis).determinant() < 0) half_turn(f[i], 1, n_ - 1);
  }
  const Vec3& b = p.bary;
  const double s01 = b[0] + b[1];
  const Mat a = s01 > 0 ? slerp_tilt_twist(f[0], f[1], b[1] / s01) : f[0];
  out = slerp_tilt_twist(a, f[2], b[2]);
}

void VertexFrames::curve_frame_at(Index s, double u, Mat& out) const {
  const auto sv = mesh_->simplex(s);
  const Vec e = mesh_->position(sv[1]) - mesh_->position(sv[0]);
  Mat f[2];
  for (int i = 0; i < 2; ++i) {
    f[i] = frame_map(sv[i]);
    if (f[i].row(0).dot(e) < 0) half_turn(f[i], 0, 1);
  }
  out = slerp_frames(f[0], f[1], u);
}

}  // namespace sw::walk
