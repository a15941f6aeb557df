#pragma once
/// \file vocabulary.hpp
/// The words every walker shares, for curves (K = 1), surfaces (K = 2) and 3-manifolds
/// (K = 3): a point of a simplex and the reason a walk stopped.
#include <spacewalk/core/linalg.hpp>

namespace sw::walk {

/// Why a walk stopped (every K).
enum class StopReason {
  kLength,        ///< walked the requested kLength
  kEndOfCurve,    ///< reached an end of an open curve (K = 1)
  kBoundary,      ///< reached a boundary facet (or a boundary vertex / edge with no way on)
  kNonManifold,   ///< reached a facet shared by 3 or more simplices, policy `stop`
  kDegenerate,    ///< a degenerate simplex ahead, or no progress possible
  kMaxCrossings,  ///< the walk's crossing limit was reached
};
/// "length", "end", "boundary", "non-manifold", "degenerate", "max-crossings" (the JSON
/// `stopped` values).
const char* to_string(StopReason r);

/// Barycentric coordinates of a point of a K-simplex (K + 1 numbers, K <= 3), in fixed
/// storage: a point is copied without allocating.
using Barycentric = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 4, 1>;

/// A point of a simplicial complex of any K: the simplex and its barycentrics.
struct SimplexPoint {
  Index simplex = 0;
  Barycentric bary;
};

}  // namespace sw::walk
