#pragma once
// The reference surface walker for cross-checking the fast engine (walk/surface.hpp): the
// paper's construction in ambient R^N, unfolding each new face with the hinge rotation of
// Eq. (1) applied to the ambient direction, barycentrics by least squares, vertex hits by
// the ambient fan angles. It shares only the connectivity with the engine. Slow (O(N) per
// crossing with several allocations): for tests only.
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace walkref {

using namespace sw;
using namespace sw::walk;

inline int local_of(const SimplicialComplex& m, Index g, Index v) {
  const auto s = m.simplex(g);
  return s[0] == v ? 0 : s[1] == v ? 1 : s[2] == v ? 2 : -1;
}

/// Choose the continuation face across a non-manifold edge: least bending.
inline bool least_bend(const WalkMesh& wm, Index f, int i, Index nb, Index& g, int& j) {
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

struct AmbientFace {
  Vec v[3];
};

inline AmbientFace ambient_face(const SimplicialComplex& m, Index f) {
  AmbientFace a;
  const auto s = m.simplex(f);
  for (int i = 0; i < 3; ++i) a.v[i] = m.position(s[i]);
  return a;
}

// Barycentrics of a point (and derivative of a direction) by least squares in the face plane.
inline Vec3 ambient_bary(const AmbientFace& a, const Vec& x, bool direction) {
  Mat e(x.size(), 2);
  e.col(0) = a.v[1] - a.v[0];
  e.col(1) = a.v[2] - a.v[0];
  const Eigen::Matrix2d g = e.transpose() * e;
  const Vec2 s = g.ldlt().solve(e.transpose() * (direction ? x : Vec(x - a.v[0])));
  return direction ? Vec3(-s[0] - s[1], s[0], s[1]) : Vec3(1 - s[0] - s[1], s[0], s[1]);
}

// Unit vector in the face plane ⟂ edge (j,k), pointing away from vertex i.
inline Vec ambient_outward(const AmbientFace& a, int i) {
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  const Vec e = (a.v[k] - a.v[j]).normalized();
  Vec w = a.v[i] - a.v[j];
  w -= w.dot(e) * e;
  return -w.normalized();
}

inline double ambient_corner(const AmbientFace& a, int i) {
  const Vec p = (a.v[(i + 1) % 3] - a.v[i]).normalized(),
            q = (a.v[(i + 2) % 3] - a.v[i]).normalized();
  return std::atan2((q - q.dot(p) * p).norm(), p.dot(q));
}

/// The reference walk from `start` (the fast engine's representation in and out).
inline WalkState walk_reference(const WalkMesh& wm, const WalkState& start, double length,
                                const WalkOptions& opt, WalkStats& stats,
                                std::vector<Vec>* path = nullptr) {
  const SimplicialComplex& m = wm.mesh();
  Index f = start.at.face;
  Vec p = wm.point(start.at);
  Vec d = wm.lift(f, start.direction).normalized();
  Vec3 b = start.at.bary;
  double remaining = length;
  stats.stopped = StopReason::kLength;
  if (path) path->push_back(p);
  auto finish = [&]() {
    WalkState out;
    out.at = SurfacePoint{f, normalized_bary(b)};
    out.direction = wm.project(f, d).normalized();
    out.reference = out.direction;
    return out;
  };
  for (long long guard = 0; guard < opt.max_crossings; ++guard) {
    const AmbientFace a = ambient_face(m, f);
    const Vec3 db = ambient_bary(a, d, true);
    double best = std::numeric_limits<double>::infinity();
    int bi = -1;
    for (int i = 0; i < 3; ++i) {
      if (!(db[i] < 0)) continue;
      if (b[i] <= tol::kBarycentricEps) {
        const Vec e = a.v[(i + 2) % 3] - a.v[(i + 1) % 3];
        Vec w = a.v[i] - a.v[(i + 1) % 3];
        w -= w.dot(e) / e.squaredNorm() * e;
        if (-db[i] * w.norm() < kAlongEdge) continue;
      }
      const double t = std::max(b[i], 0.0) / -db[i];
      if (t < best) {
        best = t;
        bi = i;
      }
    }
    if (bi < 0) {
      stats.stopped = StopReason::kDegenerate;
      return finish();
    }
    if (best >= remaining) {
      p += remaining * d;
      b = ambient_bary(a, p, false);
      stats.walked += remaining;
      if (path) path->push_back(p);
      return finish();
    }
    p += best * d;
    remaining -= best;
    stats.walked += best;
    b = ambient_bary(a, p, false);
    b[bi] = 0;
    b = b.cwiseMax(0.0) / b.cwiseMax(0.0).sum();
    if (path) path->push_back(p);
    const int j = (bi + 1) % 3, k = (bi + 2) % 3;
    if (std::min(b[j], b[k]) < tol::kVertexHit) {
      // Straightest rule with ambient angles: total angle θ by walking the fan, then turn
      // θ/2 from the backward ray.
      int lv = b[j] > b[k] ? j : k;
      const Index v = m.simplex(f)[lv];
      p = m.position(v);
      double theta = 0;
      {
        Index face = f;
        int l = lv, s1 = (lv + 1) % 3, s2 = (lv + 2) % 3;
        for (int g2 = 0;; ++g2) {
          theta += ambient_corner(ambient_face(m, face), l);
          const Index g = m.neighbor(face, s1);
          if (g < 0 || g2 > (1 << 20)) {
            stats.stopped = g == kBoundary ? StopReason::kBoundary : StopReason::kNonManifold;
            b = Vec3::Zero();
            b[lv] = 1;
            return finish();
          }
          const Index w = m.simplex(face)[s2];
          const int jg = m.neighbor_facet(face, s1);
          if (g == f) break;
          l = local_of(m, g, v);
          s1 = local_of(m, g, w);
          s2 = jg;
          face = g;
        }
      }
      Index face = f;
      int l = lv, s1 = (lv + 1) % 3, s2 = (lv + 2) % 3;
      AmbientFace af = ambient_face(m, face);
      const Vec e1 = (af.v[s1] - af.v[l]).normalized();
      const Vec u = -d;
      double pos = std::atan2((u - u.dot(e1) * e1).norm(), u.dot(e1));
      double psi = theta / 2;
      for (;;) {
        af = ambient_face(m, face);
        const double alpha = ambient_corner(af, l);
        if (pos + psi <= alpha) {
          const double ang = std::max(0.0, pos + psi);
          const Vec a1 = (af.v[s1] - af.v[l]).normalized(), a2 = (af.v[s2] - af.v[l]).normalized();
          d = ((std::sin(alpha - ang) * a1 + std::sin(ang) * a2) / std::sin(alpha)).normalized();
          break;
        }
        psi -= alpha - pos;
        pos = 0;
        const Index g = m.neighbor(face, s1);
        const Index w = m.simplex(face)[s2];
        const int jg = m.neighbor_facet(face, s1);
        ++stats.crossings;
        l = local_of(m, g, v);
        s1 = local_of(m, g, w);
        s2 = jg;
        face = g;
      }
      f = face;
      b = Vec3::Zero();
      b[l] = 1;
      ++stats.vertex_hits;
      continue;
    }
    Index g = m.neighbor(f, bi);
    int gj = g >= 0 ? m.neighbor_facet(f, bi) : 0;
    if (g == kBoundary) {
      if (opt.boundary == BoundaryPolicy::kReflect) {
        const Vec n = ambient_outward(a, bi);
        d -= 2 * d.dot(n) * n;
        ++stats.reflections;
        continue;
      }
      stats.stopped = StopReason::kBoundary;
      return finish();
    }
    if (g <= kNonManifoldBase) {
      if (opt.non_manifold == NonManifoldPolicy::kStop || !least_bend(wm, f, bi, g, g, gj)) {
        stats.stopped = StopReason::kNonManifold;
        return finish();
      }
      ++stats.non_manifold_crossings;
    }
    // Eq. (1): rotate in the plane of the old face's outward normal Â and the new face's
    // inward normal B̂ (both ⟂ the edge), taking Â onto B̂: the direction unfolds into g.
    const AmbientFace ag = ambient_face(m, g);
    const Vec out = ambient_outward(a, bi), in = -ambient_outward(ag, gj);
    d = hinge_rotation(out, in).apply(d).normalized();
    const Vec3 nb = ambient_bary(ag, p, false);
    b = nb;
    b[gj] = 0;
    b = b.cwiseMax(0.0) / b.cwiseMax(0.0).sum();
    f = g;
    ++stats.crossings;
  }
  stats.stopped = StopReason::kMaxCrossings;
  return finish();
}

}  // namespace walkref
