#pragma once
/// \file detail/lift.hpp
/// The point of a path on an edge, in R^N: the lift the path recorders share (trace.cpp,
/// bulk.cpp). Not public API.
#include <spacewalk/core/linalg.hpp>

namespace sw::walk::detail {

/// out = bj·vj + bk·vk over the edge's two vertices: the barycentric sum
/// (b0·v0 + b1·v1) + b2·v2 of WalkMesh::point_into() bit for bit when the third barycentric is
/// a zero, since y + ±0 = y for y ≠ 0 and two terms commute. \return false when a coordinate
/// came out 0 (or the check underflowed): then only the three-term sum has the sign of zero
/// right, and the caller recomputes it. kN: N, or 0 for n at run time.
template <int kN>
inline bool lift_edge_point(const double* vj, const double* vk, double bj, double bk, double* out,
                            int n) {
  const int m = kN > 0 ? kN : n;
  double product = 1;
  for (int i = 0; i < m; ++i) {
    out[i] = bj * vj[i] + bk * vk[i];
    product *= out[i];
  }
  return product != 0;
}

}  // namespace sw::walk::detail
