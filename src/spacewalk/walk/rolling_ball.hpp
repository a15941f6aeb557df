#pragma once
/// \file rolling_ball.hpp
/// Hanson's rolling ball (Graphics Gems III, "The Rolling Ball"; the N-D form of Graphics
/// Gems IV, "Rotations for N-dimensional graphics"), the orientation control of Hanson & Ma
/// §5. A drag d on a ball of radius R rolls it like a ball under the palm: with r = |d|,
/// D = √(R² + r²), cos θ = R/D and sin θ = r/D, it rotates in the plane of the unit drag
/// direction u and one axis h out of the drag space (the gaze in 3D, a hidden axis in R^N):
///
///   M = I + (cos θ − 1)(u uᵀ + h hᵀ) + sin θ (u hᵀ − h uᵀ),
///
/// which takes h to cos θ h + sin θ u: the point of the ball facing the viewer (or pole of
/// the hidden axis) goes to the direction of (d, R). For small drags θ = r/R − O(r³/R³).
/// Matrices act on column vectors in view coordinates; applied to a view frame on the left
/// (R ← M R) they turn the displayed object.
#include <spacewalk/core/linalg.hpp>

namespace sw::walk {

/// Hanson's 3D rolling ball in screen coordinates with x right, y up and z towards the
/// viewer: the rotation about the axis (−dy, dx, 0)/r by θ, cos θ = R/√(R² + r²).
/// \param dx, dy  drag (same unit as radius); zero drag gives the identity
/// \param radius  ball radius R
/// \param z_towards_viewer  false when the screen's z is the gaze (into the screen): the same
///        roll written in those coordinates (the axis becomes (dy, −dx, 0)/r)
/// \pre radius > 0
/// \throw ArgumentError if radius is not positive or an input is not finite
/// \return the 3×3 rotation of view coordinates
Mat3 rolling_ball(double dx, double dy, double radius, bool z_towards_viewer = true);

/// Hanson's N-D rolling ball: rotation of R^n in the plane of the unit drag direction
/// u = drag/|drag| (drag given on the view axes 0..drag.size()−1) and the view axis `hidden`,
/// by θ with cos θ = R/√(R² + |drag|²), turning the hidden axis towards u. A drag along x
/// alone rotates exactly in the x–hidden plane; the 3D ball is n = 3, hidden = 2.
/// \param n       dimension, ≥ 2
/// \param drag    drag vector on the first drag.size() view axes (screen x, y, maybe z)
/// \param radius  ball radius R
/// \param hidden  the axis rolled into view, drag.size() ≤ hidden < n
/// \return the n×n rotation (identity for zero drag)
/// \throw ArgumentError on a bad dimension, axis, radius or a non-finite drag
Mat rolling_ball_nd(int n, const Vec& drag, double radius, int hidden);

/// The rotation of R^n turning view axis a towards view axis b by `radians` (rows a, b of a
/// frame multiplied on the left become cos·r_a + sin·r_b and −sin·r_a + cos·r_b).
/// \throw ArgumentError unless 0 ≤ a, b < n and a ≠ b
/// \param n        dimension
/// \param a        the axis turned
/// \param b        the axis it is turned towards
/// \param radians  the angle
/// \return the n×n rotation
Mat axis_plane_rotation(int n, int a, int b, double radians);

}  // namespace sw::walk
