#pragma once
/// \file frame.hpp
/// The view frame of the paper (§3): where the whole object is placed for display.
#include <spacewalk/core/linalg.hpp>

namespace sw {

/// The view frame: an orthonormal N×N matrix whose rows are, in order, screen x, screen y,
/// the gaze z and the hidden axes w, …; plus the origin (the interest point P in R^N).
/// A vertex V is displayed at view coordinates `rotation * (V - origin)`: its first three
/// components go to the 3D projection volume, the rest are hidden (4D depth = component 3).
/// Invariant kept by the walker: the current facet lies in the x–y plane, P at the origin.
struct ViewFrame {
  Mat rotation;  ///< N×N, orthonormal rows (x, y, z, w, …)
  Vec origin;    ///< interest point in R^N

  static ViewFrame identity(int n) { return {Mat::Identity(n, n), Vec::Zero(n)}; }
  int dimension() const { return static_cast<int>(origin.size()); }
  /// View coordinates of an ambient point.
  Vec to_view(const Vec& v) const { return rotation * (v - origin); }
};

}  // namespace sw
