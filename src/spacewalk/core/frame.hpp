#pragma once
/// \file frame.hpp
/// The view frame of the paper (§3): where the whole object is placed for display.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/math.hpp>

#include <cmath>

namespace sw {

/// The view frame: an orthonormal N×N matrix whose rows are, in order, screen x, screen y,
/// the gaze z and the hidden axes w, …; plus the origin (the interest point P in R^N).
/// A vertex V is displayed at view coordinates `rotation * (V - origin)`: its first three
/// components go to the 3D projection volume, the rest are hidden (4D depth = component 3).
/// Invariant kept by the walker: the current facet lies in the x–y plane, P at the origin.
struct ViewFrame {
  Mat rotation;  ///< N×N, orthonormal rows (x, y, z, w, …)
  Vec origin;    ///< interest point in R^N

  /// The frame that shows R^n as it is: identity rotation, origin at 0.
  /// \param n  the ambient dimension N (>= 1)
  /// \return the identity view frame of R^n
  static ViewFrame identity(int n) { return {Mat::Identity(n, n), Vec::Zero(n)}; }
  /// \return the ambient dimension N (the origin's size)
  int dimension() const { return static_cast<int>(origin.size()); }
  /// View coordinates of an ambient point.
  /// \param v  a point of R^N
  /// \return `rotation * (v - origin)`, its coordinates along the frame's rows
  Vec to_view(const Vec& v) const { return rotation * (v - origin); }
};

/// Rotate frame rows i and j in their own plane by angle a, in place (no allocation):
/// new row_i = cos a·row_i + sin a·row_j, new row_j = −sin a·row_i + cos a·row_j. Turning
/// rows x and y this way turns the picture about the gaze (the heading on screen).
/// \pre 0 <= i, j < r.rows(), i != j
/// \param r  the frame's rotation (rows are the axes), changed in place
/// \param i  the first row
/// \param j  the second row
/// \param a  the angle in radians, from row i towards row j
inline void rotate_rows(Mat& r, int i, int j, double a) {
  const double c = sw::math::cos(a), s = sw::math::sin(a);
  for (Eigen::Index k = 0; k < r.cols(); ++k) {
    const double ri = r(i, k), rj = r(j, k);
    r(i, k) = c * ri + s * rj;
    r(j, k) = -s * ri + c * rj;
  }
}

}  // namespace sw
