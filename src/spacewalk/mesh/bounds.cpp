#include <spacewalk/mesh/bounds.hpp>

#include <algorithm>
#include <cmath>

namespace sw {

BoundingSphere bounding_sphere(const SimplicialComplex& c) {
  BoundingSphere b;
  const Index nv = c.num_vertices();
  b.center = Vec::Zero(c.ambient_dimension());
  if (nv == 0) return b;
  Vec lo = c.position(0), hi = lo;
  for (Index v = 1; v < nv; ++v) {
    lo = lo.cwiseMin(c.position(v));
    hi = hi.cwiseMax(c.position(v));
  }
  b.center = 0.5 * (lo + hi);
  double r2 = 0;
  for (Index v = 0; v < nv; ++v) r2 = std::max(r2, (c.position(v) - b.center).squaredNorm());
  b.radius = r2 > 0 ? std::sqrt(r2) : 1.0;
  return b;
}

}  // namespace sw
