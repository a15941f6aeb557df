#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/locate.hpp>

#include <algorithm>
#include <limits>
#include <string>

namespace sw::walk {

namespace {

SimplexPoint nearest_on_curve(const SimplicialComplex& c, const Vec& x) {
  double best = std::numeric_limits<double>::infinity();
  Index at = 0;
  double at_t = 0;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    const Vec a = c.position(c.simplex(s)[0]), b = c.position(c.simplex(s)[1]);
    const Vec e = b - a;
    const double ee = e.squaredNorm();
    const double t = ee > 0 ? std::clamp((x - a).dot(e) / ee, 0.0, 1.0) : 0.0;
    const double d = (a + t * e - x).norm();
    if (d < best) best = d, at = s, at_t = t;
  }
  SimplexPoint p{at, Barycentric(2)};
  p.bary << 1.0 - at_t, at_t;
  return p;
}

SimplexPoint nearest_on_surface(const SimplicialComplex& m, const Vec& x) {
  const int n = m.ambient_dimension();
  double best = std::numeric_limits<double>::infinity();
  Index bf = 0;
  Vec3 bb(1.0 / 3, 1.0 / 3, 1.0 / 3);
  for (Index f = 0; f < m.num_simplices(); ++f) {
    const auto s = m.simplex(f);
    const Eigen::Map<const Vec> v0(m.position_ptr(s[0]), n), v1(m.position_ptr(s[1]), n),
        v2(m.position_ptr(s[2]), n);
    const Vec e1 = v1 - v0, e2 = v2 - v0, r = x - v0;
    const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2), d = e1.dot(r), e = e2.dot(r);
    const double det = a * c - b * b;
    auto consider = [&](double s1, double s2) {
      const double d2 = (r - s1 * e1 - s2 * e2).squaredNorm();
      if (d2 < best) {
        best = d2;
        bf = f;
        bb = Vec3(1 - s1 - s2, s1, s2);
      }
    };
    if (det > 0) {
      const double s1 = (c * d - b * e) / det, s2 = (a * e - b * d) / det;
      if (s1 >= 0 && s2 >= 0 && s1 + s2 <= 1) {
        consider(s1, s2);
        continue;
      }
    }
    // Closest points on the three edges.
    auto seg = [&](const Vec& p, const Vec& q, double& t) {
      const Vec pq = q - p;
      const double l2 = pq.squaredNorm();
      t = l2 > 0 ? std::clamp((x - p).dot(pq) / l2, 0.0, 1.0) : 0.0;
    };
    double t;
    seg(v0, v1, t);
    consider(t, 0);
    seg(v0, v2, t);
    consider(0, t);
    seg(v1, v2, t);
    consider(1 - t, t);
  }
  // Renormalised as a start point is (clamp round-off negatives, sum 1).
  bb = bb.cwiseMax(0.0);
  bb /= bb.sum();
  return SimplexPoint{bf, Barycentric(bb)};
}

SimplexPoint containing_tetrahedron(const SimplicialComplex& mesh, const Vec& x) {
  const int n = mesh.ambient_dimension();
  for (Index t = 0; t < mesh.num_simplices(); ++t) {
    auto s = mesh.simplex(t);
    Mat m(n, 3);
    for (int j = 0; j < 3; ++j) m.col(j) = mesh.position(s[j + 1]) - mesh.position(s[0]);
    const auto qr = m.colPivHouseholderQr();
    if (qr.rank() < 3) continue;  // degenerate: no 3-space to be inside
    const Vec3 l = qr.solve(x - mesh.position(s[0]));
    const Vec4 b(1 - l.sum(), l(0), l(1), l(2));
    const double scale = m.colwise().norm().maxCoeff();
    const Vec at = mesh.position(s[0]) * b(0) + mesh.position(s[1]) * b(1) +
                   mesh.position(s[2]) * b(2) + mesh.position(s[3]) * b(3);
    if (b.minCoeff() >= -kLocateInside && (at - x).norm() <= kLocateInside * scale)
      return SimplexPoint{t, Barycentric(Vec4(b.cwiseMax(0.0)))};
  }
  throw ArgumentError("the point lies in no tetrahedron of the mesh");
}

}  // namespace

SimplexPoint locate(const SimplicialComplex& c, const Vec& x) {
  const int n = c.ambient_dimension();
  if (x.size() != n)
    throw ArgumentError("the point has " + std::to_string(x.size()) +
                        " coordinates, the mesh lives in R^" + std::to_string(n));
  if (!x.allFinite()) throw ArgumentError("the point is not finite");
  if (c.num_simplices() == 0) throw ArgumentError("the mesh has no simplex to locate a point on");
  switch (c.simplex_dimension()) {
    case 1:
      return nearest_on_curve(c, x);
    case 2:
      return nearest_on_surface(c, x);
    case 3:
      return containing_tetrahedron(c, x);
    default:
      throw ArgumentError("points are located on curves, surfaces and 3-manifolds only");
  }
}

}  // namespace sw::walk
