#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/walk/detail/walk_lanes.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sw::walk {
// No SLP vectorisation here either: walk_lanes.hpp turns it off for the whole engine.

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kLength:
      return "length";
    case StopReason::kBoundary:
      return "boundary";
    case StopReason::kNonManifold:
      return "non-manifold";
    case StopReason::kDegenerate:
      return "degenerate";
    case StopReason::kEndOfCurve:
      return "end";
    case StopReason::kMaxCrossings:
      return "max-crossings";
  }
  return "?";
}

double signed_angle(const Vec2& a, const Vec2& b) {
  return sw::math::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

namespace {
inline double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
inline Vec2 rotate2(const Vec2& v, double a) {
  const double c = sw::math::cos(a), s = sw::math::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

namespace {
/// Local index of global vertex v in face g (or -1).
inline int local_of(const SimplicialComplex& m, Index g, Index v) {
  const auto s = m.simplex(g);
  return s[0] == v ? 0 : s[1] == v ? 1 : s[2] == v ? 2 : -1;
}
}  // namespace

WalkMesh::WalkMesh(const SimplicialComplex& mesh) : mesh_(&mesh) {
  if (mesh.simplex_dimension() != 2)
    throw MeshError("walk: the surface walker needs a triangle mesh (K = 2)");
  const int n = mesh.ambient_dimension();
  const Index nf = mesh.num_simplices();
  // 40 MB at 1M faces: huge pages before the first touch (page faults, TLB; core/memory.hpp).
  rec_ = make_huge_vector(size_t(nf), Record{});
  for (Index f = 0; f < nf; ++f) {
    const auto s = mesh.simplex(f);
    const Eigen::Map<const Vec> v0(mesh.position_ptr(s[0]), n), v1(mesh.position_ptr(s[1]), n),
        v2(mesh.position_ptr(s[2]), n);
    const Vec e1 = v1 - v0, e2 = v2 - v0;
    const double l = e1.norm();
    Record& o = rec_[size_t(f)];
    o.l = l;
    if (!(l > 0)) {
      o.x2 = 0;
      o.y2 = 0;
      continue;
    }
    o.x2 = e2.dot(e1) / l;
    o.y2 = (e2 - (o.x2 / l) * e1).norm();  // accurate for thin triangles
    const double h = std::max({l, e2.norm(), (v2 - v1).norm()});
    if (!(o.y2 * l > tol::kDegenerate * h * h) || !std::isfinite(o.y2)) o.y2 = 0;  // degenerate
  }
  // The crossing table: which neighbour a plain crossing enters and how its vertices line up
  // (replaces two local_of scans of the neighbour's simplex per crossing).
  for (Index f = 0; f < nf; ++f) {
    Record& o = rec_[size_t(f)];
    const auto s = mesh.simplex(f);
    for (int i = 0; i < 3; ++i) {
      o.next[i] = -1;
      o.across[i] = 0;
      const Index g = mesh.neighbor(f, i);
      if (g < 0 || degenerate(g) || degenerate(f)) continue;
      const int j = mesh.neighbor_facet(f, i);
      const int ja = local_of(mesh, g, s[(i + 1) % 3]), kb = local_of(mesh, g, s[(i + 2) % 3]);
      if (j < 0 || j > 2 || ja < 0 || kb < 0 || ja == j || kb == j || ja == kb) continue;
      o.next[i] = g;
      o.across[i] = std::uint8_t(j | (ja == (j + 1) % 3 ? 4 : 0));
    }
  }
}

Mat WalkMesh::face_basis(Index f) const {
  const int n = dimension();
  const auto s = mesh_->simplex(f);
  const Eigen::Map<const Vec> v0(mesh_->position_ptr(s[0]), n), v1(mesh_->position_ptr(s[1]), n),
      v2(mesh_->position_ptr(s[2]), n);
  const Record& l = rec_[size_t(f)];
  Mat b(n, 2);
  b.col(0) = (v1 - v0) / l.l;
  b.col(1) = (v2 - v0 - l.x2 * b.col(0)) / l.y2;
  return b;
}

Vec WalkMesh::lift(Index f, const Vec2& v) const {
  const Mat b = face_basis(f);
  return b.col(0) * v.x() + b.col(1) * v.y();
}

void WalkMesh::point_into(const SurfacePoint& p, double* out) const {
  const int n = dimension();
  const auto s = mesh_->simplex(p.face);
  const double *a = mesh_->position_ptr(s[0]), *b = mesh_->position_ptr(s[1]),
               *c = mesh_->position_ptr(s[2]);
  // ((b0 a + b1 b) + b2 c): the one sum for every lifted point (path, ends, frame origin)
  for (int k = 0; k < n; ++k) out[k] = p.bary[0] * a[k] + p.bary[1] * b[k] + p.bary[2] * c[k];
}

Vec WalkMesh::point(const SurfacePoint& p) const {
  Vec x(dimension());
  point_into(p, x.data());
  return x;
}

Vec2 WalkMesh::layout_point(Index f, const Vec3& b) const {
  const Record& l = rec_[size_t(f)];
  return {b[1] * l.l + b[2] * l.x2, b[2] * l.y2};
}

Vec3 WalkMesh::bary_direction(Index f, const Vec2& d) const {
  const Record& l = rec_[size_t(f)];
  const double db2 = d.y() / l.y2;
  const double db1 = (d.x() - db2 * l.x2) / l.l;
  return {-db1 - db2, db1, db2};
}

Vec2 WalkMesh::project(Index f, const Vec& ambient) const {
  const int n = dimension();
  if (n > kStackDimension) {
    const Mat b = face_basis(f);
    return {b.col(0).dot(ambient), b.col(1).dot(ambient)};
  }
  // face_basis in stack storage (the same arithmetic): the walker projects at every step.
  const auto s = mesh_->simplex(f);
  const Eigen::Map<const Vec> v0(mesh_->position_ptr(s[0]), n), v1(mesh_->position_ptr(s[1]), n),
      v2(mesh_->position_ptr(s[2]), n);
  const Record& l = rec_[size_t(f)];
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::ColMajor, kStackDimension, 2> b(n, 2);
  b.col(0) = (v1 - v0) / l.l;
  b.col(1) = (v2 - v0 - l.x2 * b.col(0)) / l.y2;
  return {b.col(0).dot(ambient), b.col(1).dot(ambient)};
}

Vec2 WalkMesh::direction_at_angle(double radians) {
  return {sw::math::cos(radians), sw::math::sin(radians)};
}

double WalkMesh::corner_angle(Index f, int i) const {
  const Vec2 p = layout(f, i), a = layout(f, (i + 1) % 3) - p, b = layout(f, (i + 2) % 3) - p;
  return sw::math::atan2(std::abs(cross2(a, b)), a.dot(b));
}

Vec2 WalkMesh::edge_outward(Index f, int i) const {
  const Vec2 pj = layout(f, (i + 1) % 3), pk = layout(f, (i + 2) % 3), pi = layout(f, i);
  const Vec2 e = (pk - pj).normalized();
  Vec2 n(-e.y(), e.x());
  if (n.dot(pi - pj) > 0) n = -n;
  return n;
}

Vec3 normalized_bary(const Vec3& b) {
  if (!b.allFinite()) throw ArgumentError("barycentric coordinates must be finite");
  Vec3 c = b.cwiseMax(0.0);
  const double s = c.sum();
  if (!(s > 0)) throw ArgumentError("barycentric coordinates must have a positive sum");
  return c / s;
}

namespace {

/// The 2D transition through edge i of f into face g (edge opposite local j of g): the
/// direction's components along the shared edge and across it are kept (the unfolding of
/// Figure 5 / Eq. (1) in intrinsic form). `parity` is −1 when layouts have opposite
/// orientation (non-orientable surfaces, or just inconsistently oriented input).
struct EdgeMap {
  Vec2 ef, nf, eg, ng;  // edge direction + outward normal in f; same edge direction + inward in g
  int ja = 0, kb = 0;   // locals in g of f's (i+1)%3, (i+2)%3
  Vec2 map(const Vec2& d) const { return d.dot(ef) * eg + d.dot(nf) * ng; }
  int parity() const { return (cross2(ef, nf) > 0) == (cross2(eg, ng) > 0) ? 1 : -1; }
};

EdgeMap edge_map(const WalkMesh& wm, Index f, int i, Index g, int j) {
  const SimplicialComplex& m = wm.mesh();
  const auto sf = m.simplex(f);
  EdgeMap e;
  const int fj = (i + 1) % 3, fk = (i + 2) % 3;
  e.ja = local_of(m, g, sf[fj]);
  e.kb = local_of(m, g, sf[fk]);
  // Layouts are counter-clockwise (y2 > 0), so the outward normal of the edge run from
  // local (i+1) to (i+2) is its unit direction turned clockwise: bit for bit what
  // edge_outward() returns, without normalising each edge twice (profile).
  e.ef = (wm.layout(f, fk) - wm.layout(f, fj)).normalized();
  e.nf = Vec2(e.ef.y(), -e.ef.x());
  e.eg = (wm.layout(g, e.kb) - wm.layout(g, e.ja)).normalized();
  const Vec2 tg = e.ja == (j + 1) % 3 ? e.eg : Vec2(-e.eg);  // edge_outward(g, j)'s direction
  e.ng = Vec2(-tg.y(), tg.x());
  return e;
}

void record_hit(WalkStats& st, const VertexHit& h) {
  ++st.vertex_hits;
  if (st.hits.size() < 1000) st.hits.push_back(h);
}

struct FanEnd {
  bool ok = false;
  StopReason why = StopReason::kLength;
  Index face = 0;
  int lv = 0;
  Vec2 dir;
  int parity = 1;
};

/// Turn around vertex (face, lv) by `psi` starting at angle `pos` from edge (lv→s1) towards
/// edge (lv→s2), crossing the fan's edges as needed (each reported as a crossing).
FanEnd fan_advance(const WalkMesh& wm, Index face, int lv, int s1, int s2, double pos, double psi,
                   WalkObserver* obs, WalkStats& stats) {
  const SimplicialComplex& m = wm.mesh();
  const Index v = m.simplex(face)[lv];
  FanEnd r;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    const double alpha = wm.corner_angle(face, lv);
    if (pos + psi <= alpha) {
      const double ang = std::max(0.0, pos + psi);
      const Vec2 p = wm.layout(face, lv);
      const Vec2 e1 = (wm.layout(face, s1) - p).normalized(),
                 e2 = (wm.layout(face, s2) - p).normalized();
      r.dir = ((sw::math::sin(alpha - ang) * e1 + sw::math::sin(ang) * e2) / sw::math::sin(alpha))
                  .normalized();
      r.ok = true;
      r.face = face;
      r.lv = lv;
      return r;
    }
    psi -= alpha - pos;
    pos = 0;
    const Index g = m.neighbor(face, s1);  // edge (lv, s2) is opposite local s1
    if (g < 0) {
      r.why = SimplicialComplex::is_boundary(g) ? StopReason::kBoundary : StopReason::kNonManifold;
      return r;
    }
    const int jg = m.neighbor_facet(face, s1);
    if (wm.degenerate(g)) {
      r.why = StopReason::kDegenerate;
      return r;
    }
    const EdgeMap em = edge_map(wm, face, s1, g, jg);
    r.parity *= em.parity();
    const Index w = m.simplex(face)[s2];
    const int lvg = local_of(m, g, v), s1g = local_of(m, g, w);
    ++stats.crossings;
    if (obs) {
      Vec3 at = Vec3::Zero();
      at[lvg] = 1;
      obs->crossed(face, s1, g, jg, at);
    }
    face = g;
    lv = lvg;
    s1 = s1g;
    s2 = jg;
  }
  r.why = StopReason::kDegenerate;
  return r;
}

/// Total angle around vertex (f, lv), or a stop reason if the fan is not a closed disk.
bool fan_total_angle(const WalkMesh& wm, Index f, int lv, double& theta, StopReason& why) {
  const SimplicialComplex& m = wm.mesh();
  const Index v = m.simplex(f)[lv];
  Index face = f;
  int l = lv, s1 = (lv + 1) % 3, s2 = (lv + 2) % 3;
  theta = 0;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    theta += wm.corner_angle(face, l);
    const Index g = m.neighbor(face, s1);
    if (g < 0) {
      why = SimplicialComplex::is_boundary(g) ? StopReason::kBoundary : StopReason::kNonManifold;
      return false;
    }
    const int jg = m.neighbor_facet(face, s1);
    const Index w = m.simplex(face)[s2];
    const int lg = local_of(m, g, v), s1g = local_of(m, g, w);
    if (g == f) return true;
    face = g;
    l = lg;
    s1 = s1g;
    s2 = jg;
  }
  why = StopReason::kDegenerate;
  return false;
}

/// Straightest rule at vertex local lv of the current face (the path arrived inside the face
/// with direction st.direction). Updates the state; false = stop (reason in stats).
bool vertex_rule(const WalkMesh& wm, WalkState& st, int lv, WalkObserver* obs, WalkStats& stats) {
  const Index f = st.at.face;
  double theta = 0;
  StopReason why;
  if (!fan_total_angle(wm, f, lv, theta, why)) {
    stats.stopped = why;
    return false;
  }
  const int s1 = (lv + 1) % 3, s2 = (lv + 2) % 3;
  const Vec2 p = wm.layout(f, lv);
  const Vec2 e1 = (wm.layout(f, s1) - p).normalized();
  const Vec2 u = -st.direction;  // backward ray, inside the corner
  const double alpha = wm.corner_angle(f, lv);
  const double phi = std::clamp(sw::math::atan2(std::abs(cross2(e1, u)), e1.dot(u)), 0.0, alpha);
  const double ref_angle = signed_angle(st.direction, st.reference);
  if (obs) obs->vertex_entered(f, st.direction);
  FanEnd fe = fan_advance(wm, f, lv, s1, s2, phi, theta / 2, obs, stats);
  if (!fe.ok) {
    stats.stopped = fe.why;
    return false;
  }
  if (obs) obs->vertex_left(fe.face, fe.dir);
  // Parallel transport through the vertex: the reference keeps its angle to the straightest
  // direction (the geodesic is its own parallel field); mirrored if the fan flipped layouts.
  st.at.face = fe.face;
  st.at.bary = Vec3::Zero();
  st.at.bary[fe.lv] = 1;
  st.direction = fe.dir;
  st.reference = rotate2(fe.dir, fe.parity * ref_angle);
  record_hit(stats,
             VertexHit{wm.mesh().simplex(fe.face)[fe.lv], theta, theta / 2, theta - theta / 2});
  return true;
}

/// If the state sits on a vertex with a direction outside that vertex's corner in the
/// current face, turn around the fan (intrinsic angle) to the face that contains it.
bool settle_at_vertex(const WalkMesh& wm, WalkState& st, WalkObserver* obs, WalkStats& stats) {
  int lv = -1;
  for (int i = 0; i < 3; ++i)
    if (st.at.bary[i] >= 1 - tol::kBarycentricEps) lv = i;
  if (lv < 0) return true;
  const Index f = st.at.face;
  const int s1 = (lv + 1) % 3, s2 = (lv + 2) % 3;
  const Vec2 p = wm.layout(f, lv);
  const Vec2 a = (wm.layout(f, s1) - p).normalized(), b = (wm.layout(f, s2) - p).normalized();
  const double alpha = wm.corner_angle(f, lv);
  // Angle of the direction from edge s1 towards edge s2 (sign from the corner's orientation).
  const double sgn = cross2(a, b) > 0 ? 1.0 : -1.0;
  const double phi = sgn * signed_angle(a, st.direction);
  if (phi >= -kAlongEdge && phi <= alpha + kAlongEdge) return true;
  FanEnd fe;
  if (phi > alpha)
    fe = fan_advance(wm, f, lv, s1, s2, 0, phi, obs, stats);
  else
    fe = fan_advance(wm, f, lv, s2, s1, 0, alpha - phi, obs, stats);
  if (!fe.ok) {
    stats.stopped = fe.why;
    return false;
  }
  const double ref_angle = signed_angle(st.direction, st.reference);
  st.at.face = fe.face;
  st.at.bary = Vec3::Zero();
  st.at.bary[fe.lv] = 1;
  st.direction = fe.dir;
  st.reference = rotate2(fe.dir, fe.parity * ref_angle);
  return true;
}

/// Choose the continuation face across a non-manifold edge: least bending.
bool least_bend(const WalkMesh& wm, Index f, int i, Index nb, Index& g, int& j) {
  const SimplicialComplex& m = wm.mesh();
  const Vec out = wm.lift(f, wm.edge_outward(f, i));
  double best = -std::numeric_limits<double>::infinity();
  g = -1;
  for (HalfFacet hf : m.fan(kNonManifoldBase - nb)) {
    const Index s = Index(hf / 3);
    const int lf = int(hf % 3);
    if (s == f && lf == i) continue;
    if (wm.degenerate(s)) continue;
    const double c = out.dot(-wm.lift(s, wm.edge_outward(s, lf)));
    if (c > best + 1e-12 || (std::abs(c - best) <= 1e-12 && s < g)) {
      best = std::max(best, c);
      g = s;
      j = lf;
    }
  }
  return g >= 0;
}

inline void renormalize(Vec3& b) {
  b = b.cwiseMax(0.0);
  b /= b.sum();
}

}  // namespace

namespace {

using detail::FastLane;
using detail::WalkRun;

/// Plain crossings from `st` (entered through `entry`) until one is not; returns how many.
long long fast_run(const WalkMesh::Record* recs, WalkState& st, int entry, double& remaining,
                   WalkStats& stats, long long crossing_limit, WalkObserver* obs) {
  FastLane lane;
  lane.load(recs, st, entry, remaining, stats, crossing_limit);
  lane.obs = obs;
  const long long n0 = lane.n;
  while (lane.leave()) lane.enter();
  lane.store(st, remaining, stats);
  return lane.n - n0;
}

}  // namespace

namespace detail {

/// \return false when the walk is already over
template <bool kFast>
bool WalkRun<kFast>::start(double length) {
  stats.stopped = StopReason::kLength;
  if (!(length >= 0) || !std::isfinite(length))
    throw ArgumentError("walk length must be finite and >= 0");
  if (st.at.face < 0 || st.at.face >= wm.num_faces())
    throw ArgumentError("start face out of range");
  if (!st.direction.allFinite() || st.direction.norm() == 0)
    throw ArgumentError("walk direction must be finite and nonzero");
  st.direction.normalize();
  if (!st.reference.allFinite() || st.reference.norm() == 0) st.reference = st.direction;
  st.reference.normalize();
  if (wm.degenerate(st.at.face)) {
    stats.stopped = StopReason::kDegenerate;
    return false;
  }
  if (!settle_at_vertex(wm, st, obs, stats)) return false;
  remaining = length;
  zero_run = 0;
  crossing_limit = stats.crossings + opt.max_crossings;
  entry = -1;
  return true;
}

/// One segment of the general code. \return false when the walk is over
template <bool kFast>
bool WalkRun<kFast>::segment() {
  const SimplicialComplex& m = wm.mesh();
  const Index f = st.at.face;
  if (remaining <= 0) {
    if (obs) obs->reached(st.at);
    return false;
  }
  const Vec3 db = wm.bary_direction(f, st.direction);
  Vec3& b = st.at.bary;
  double best = std::numeric_limits<double>::infinity();
  int bi = -1;
  for (int i = 0; i < 3; ++i) {
    if (!(db[i] < 0)) continue;
    if (b[i] <= tol::kBarycentricEps) {
      // On edge i already: sliding along it (direction parallel within kAlongEdge) is not
      // leaving through it. sin(angle to edge) = −db_i × height_i.
      const Vec2 pj = wm.layout(f, (i + 1) % 3), pk = wm.layout(f, (i + 2) % 3);
      const double height = std::abs(cross2(pk - pj, wm.layout(f, i) - pj)) / (pk - pj).norm();
      if (-db[i] * height < kAlongEdge) continue;
    }
    const double t = std::max(b[i], 0.0) / -db[i];
    if (t < best) {
      best = t;
      bi = i;
    }
  }
  if (bi < 0 || !std::isfinite(best)) {
    stats.stopped = StopReason::kDegenerate;
    if (obs) obs->reached(st.at);
    return false;
  }
  if (best >= remaining) {
    b += remaining * db;
    renormalize(b);
    stats.walked += remaining;
    if (obs) obs->reached(st.at);
    return false;
  }
  b += best * db;
  b[bi] = 0;
  renormalize(b);
  stats.walked += best;
  remaining -= best;
  zero_run = best <= 0 ? zero_run + 1 : 0;
  if (zero_run > 64) {
    stats.stopped = StopReason::kDegenerate;
    if (obs) obs->reached(st.at);
    return false;
  }
  const int j = (bi + 1) % 3, k = (bi + 2) % 3;
  if (std::min(b[j], b[k]) < tol::kVertexHit) {
    const int lv = b[j] > b[k] ? j : k;
    b = Vec3::Zero();
    b[lv] = 1;
    if (obs) obs->reached(st.at);
    if (!vertex_rule(wm, st, lv, obs, stats)) return false;
    if (stats.crossings >= crossing_limit) {
      stats.stopped = StopReason::kMaxCrossings;
      return false;
    }
    return true;
  }
  if (obs) obs->reached(st.at);
  Index g = m.neighbor(f, bi);
  int gj = g >= 0 ? m.neighbor_facet(f, bi) : 0;
  if (SimplicialComplex::is_boundary(g)) {
    if (opt.boundary == BoundaryPolicy::kReflect) {
      const Vec2 n = wm.edge_outward(f, bi);
      st.direction -= 2 * st.direction.dot(n) * n;
      st.direction.normalize();
      ++stats.reflections;
      return true;
    }
    stats.stopped = StopReason::kBoundary;
    return false;
  }
  if (SimplicialComplex::is_nonmanifold(g)) {
    if (opt.non_manifold == NonManifoldPolicy::kStop || !least_bend(wm, f, bi, g, g, gj)) {
      stats.stopped = StopReason::kNonManifold;
      return false;
    }
    ++stats.non_manifold_crossings;
  }
  if (wm.degenerate(g)) {
    stats.stopped = StopReason::kDegenerate;
    return false;
  }
  const EdgeMap em = edge_map(wm, f, bi, g, gj);
  Vec3 nb = Vec3::Zero();
  nb[em.ja] = b[j];
  nb[em.kb] = b[k];
  st.direction = em.map(st.direction).normalized();
  st.reference = em.map(st.reference).normalized();
  st.at.face = g;
  st.at.bary = nb;
  entry = gj;
  ++stats.crossings;
  if (obs) obs->crossed(f, bi, g, gj, nb);
  if (stats.crossings >= crossing_limit) {
    stats.stopped = StopReason::kMaxCrossings;
    return false;
  }
  return true;
}

template struct WalkRun<true>;
template struct WalkRun<false>;

}  // namespace detail

namespace {

template <bool kFast>
void walk_impl(const WalkMesh& wm, WalkState& st, double length, const WalkOptions& opt,
               WalkObserver* obs, WalkStats& stats) {
  WalkRun<kFast> run{wm, st, opt, obs, stats};
  if (!run.start(length)) return;
  for (;;) {
    if constexpr (kFast) {
      if (run.entry >= 0 &&
          fast_run(wm.records(), st, run.entry, run.remaining, stats, run.crossing_limit, obs) > 0)
        run.zero_run = 0;
      run.entry = -1;
    }
    if (!run.segment()) return;
  }
}

}  // namespace

void walk(const WalkMesh& wm, WalkState& st, double length, const WalkOptions& opt,
          WalkObserver* obs, WalkStats& stats) {
  if (obs && obs->wants_crossings())
    walk_impl<false>(wm, st, length, opt, obs, stats);
  else
    walk_impl<true>(wm, st, length, opt, obs, stats);
}

}  // namespace sw::walk
