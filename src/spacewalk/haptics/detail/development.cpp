// The developed neighbourhood of P in a 3-manifold (detail/development.hpp).
#include <spacewalk/haptics/detail/development.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw::haptics::detail {

namespace {
// Facets a line crosses before it is left to the walker (a line of the haptic radius crosses
// some sixty).
constexpr int kMaxCrossings = 4096;
// Room kept in the tree for one more line; a fuller tree starts over first.
constexpr size_t kLineRoom = 4096;
}  // namespace

void Development::clear() {
  nodes_.clear();
  root_tet_ = -1;
}

bool Development::finish(Node& n) const {
  Mat3 e;
  for (int j = 0; j < 3; ++j) e.col(j) = n.x[j + 1] - n.x[0];
  const double scale = std::max({e.col(0).norm(), e.col(1).norm(), e.col(2).norm()});
  const double det = e.determinant();
  if (!(std::abs(det) > 1e-12 * scale * scale * scale)) return false;
  const Mat3 inv = e.inverse();  // rows: gradients of b_1, b_2, b_3
  for (int j = 0; j < 3; ++j) n.g[j + 1] = inv.row(j).transpose();
  n.g[0] = -(n.g[1] + n.g[2] + n.g[3]);
  return true;
}

void Development::root(const walk::VolumeWalker& vw, Index tet, const Vec4& bary, const Vec& origin,
                       const Mat& rotation) {
  const SimplicialComplex& c = vw.complex();
  const int N = c.ambient_dimension();
  const bool same = vw_ == &vw && tet == root_tet_ && !nodes_.empty() &&
                    nodes_.size() + kLineRoom <= kMaxNodes && rows_.cols() == N &&
                    rows_ == rotation.topRows(3);
  if (!same) {
    nodes_.clear();
    vw_ = &vw;
    root_tet_ = tet;
    root_origin_ = origin;
    rows_ = rotation.topRows(3);
    for (Vec* v : {&pa_, &e1_, &e2_, &dv_}) v->setZero(N);
    Node n;
    n.tet = tet;
    const auto s = c.simplex(tet);
    for (int j = 0; j < 4; ++j) {
      n.x[j] = view(c.position_ptr(s[j]));
      n.next[j] = kUnknown;
      n.from[j] = -1;
    }
    if (finish(n)) nodes_.push_back(n);  // else every line is left to the walker
  }
  start_ = view(origin.data());
  start_bary_ = bary;
}

Vec3 Development::view(const double* x) const {
  Vec3 v = Vec3::Zero();
  for (int a = 0; a < rows_.cols(); ++a) {
    const double d = x[a] - root_origin_[a];
    for (int i = 0; i < 3; ++i) v[i] += rows_(i, a) * d;
  }
  return v;
}

std::int32_t Development::develop(std::int32_t parent, int f) {
  const SimplicialComplex& c = vw_->complex();
  const Index pt = nodes_[size_t(parent)].tet;
  const Index nb = c.neighbor(pt, f);
  if (nb < 0 || vw_->degenerate(nb) || nodes_.size() >= kMaxNodes) return kNone;
  const int g = c.neighbor_facet(pt, f);
  const auto sp = c.simplex(pt), sn = c.simplex(nb);
  const Node& p = nodes_[size_t(parent)];
  int shared[3], k = 0;
  for (int j = 0; j < 4; ++j)
    if (j != f) shared[k++] = j;
  // The new vertex D at its distances from the shared triangle A B C, in the triangle's frame
  // (e1 along AB, e2 in the plane, the height across it), on the side away from the parent's
  // fourth vertex.
  const int N = c.ambient_dimension();
  pa_ = c.position(sp[shared[0]]);
  e1_ = c.position(sp[shared[1]]) - pa_;
  e1_.normalize();
  e2_ = c.position(sp[shared[2]]) - pa_;
  e2_ -= e2_.dot(e1_) * e1_;
  e2_.normalize();
  dv_ = c.position(sn[g]) - pa_;
  const double d1 = dv_.dot(e1_), d2 = dv_.dot(e2_);
  for (int a = 0; a < N; ++a) dv_[a] -= d1 * e1_[a] + d2 * e2_[a];
  const double d3 = dv_.norm();
  const Vec3& xa = p.x[shared[0]];
  const Vec3 f1 = (p.x[shared[1]] - xa).normalized();
  Vec3 f2 = p.x[shared[2]] - xa;
  f2 = (f2 - f2.dot(f1) * f1).normalized();
  Vec3 f3 = f1.cross(f2);
  if (f3.dot(p.x[f] - xa) > 0) f3 = -f3;
  Node n;
  n.tet = nb;
  for (int j = 0; j < 4; ++j) {
    n.next[j] = kUnknown;
    n.from[j] = -1;
    if (j == g) {
      n.x[j] = xa + d1 * f1 + d2 * f2 + d3 * f3;
      continue;
    }
    for (int i = 0; i < 3; ++i)
      if (sp[shared[i]] == sn[j]) {
        n.x[j] = p.x[shared[i]];
        n.from[j] = std::int8_t(shared[i]);
      }
  }
  n.next[g] = parent;
  for (int j = 0; j < 4; ++j)
    if (j != g && n.from[j] < 0) return kNone;  // the neighbour does not share the facet
  if (!finish(n)) return kNone;
  nodes_.push_back(n);
  return std::int32_t(nodes_.size() - 1);
}

Development::Line Development::line(const Vec3& u, double length) {
  Line out;
  if (nodes_.empty()) return out;
  const SimplicialComplex& c = vw_->complex();
  std::int32_t k = 0;
  Vec4 b = start_bary_;
  double remaining = length, travelled = 0;
  for (int crossing = 0; crossing < kMaxCrossings; ++crossing) {
    const Node& n = nodes_[size_t(k)];
    Vec4 db;
    for (int i = 0; i < 4; ++i) db[i] = n.g[i].dot(u);
    const double maxr = db.cwiseAbs().maxCoeff();
    double tmin = std::numeric_limits<double>::infinity(), t2 = tmin;
    int fmin = -1;
    for (int i = 0; i < 4; ++i)
      if (db[i] < -walk::kExitRate * maxr) {
        const double ti = std::max(b[i], 0.0) / -db[i];
        if (ti < tmin) {
          t2 = tmin;
          tmin = ti;
          fmin = i;
        } else if (ti < t2) {
          t2 = ti;
        }
      }
    if (fmin < 0 || !(maxr > 0)) return out;
    // Within round-off of a second facet (an edge): the walker decides. (Within round-off of
    // the end, either answer is the same point: the line ends on the facet, or crosses it and
    // ends at once, or stops on it if it is the boundary, which feels the same.)
    if ((t2 - tmin) * maxr < kNearEdge) return out;
    if (tmin >= remaining) {
      Vec4 e = (b + remaining * db).cwiseMax(0.0);
      out.result = Result::kLength;
      out.length = travelled + remaining;
      out.tet = n.tet;
      out.bary = e / e.sum();
      return out;
    }
    Vec4 e = b + tmin * db;
    e[fmin] = 0;
    for (int i = 0; i < 4; ++i)
      if (i != fmin && e[i] < kNearEdge) return out;  // an edge or a vertex: the walker's rules
    travelled += tmin;
    remaining -= tmin;
    e /= e.sum();
    const Index nb = c.neighbor(n.tet, fmin);
    if (nb == kBoundary) {
      out.result = Result::kBoundary;
      out.length = travelled;
      out.tet = n.tet;
      out.bary = e;
      out.normal = -n.g[fmin].normalized();  // b_fmin grows inwards
      return out;
    }
    std::int32_t next = n.next[fmin];
    if (next == kUnknown) {
      next = develop(k, fmin);
      nodes_[size_t(k)].next[fmin] = next;
    }
    if (next == kNone) return out;
    // The shared vertices keep their weights (the walker's carry across a facet).
    const Node& m = nodes_[size_t(next)];
    Vec4 bc = Vec4::Zero();
    for (int j = 0; j < 4; ++j)
      if (m.from[j] >= 0) bc[j] = e[m.from[j]];
    bc = bc.cwiseMax(0.0);
    b = bc / bc.sum();
    k = next;
  }
  return out;
}

}  // namespace sw::haptics::detail
