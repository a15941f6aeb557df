#pragma once
/// \file projective.hpp
/// Maps of the real projective plane used by the `projective-plane` and `boy` shapes and by
/// figure code: each takes a point p of the unit sphere S² and is invariant under p -> -p,
/// so it is a map of RP² = S²/±.
#include <spacewalk/core/linalg.hpp>

namespace sw::shapes {

/// The embedding of RP² in R^4 of the paper's Figure 10:
/// (x,y,z) -> (yz, xz, xy, x² - y²).
/// \param p  a unit vector of R^3
/// \return a point of R^4
Vec4 projective_plane_point(const Vec3& p);

/// The 3D projection family of that embedding,
///   P_α(q) = (q0, q2, cos α · q1 + sin α · q3) = (yz, xy, cos α·xz + sin α·(x² - y²)),
/// from Steiner's Roman surface (α = 0) to the cross-cap (α = π/2); the paper's Figure 10
/// shows a projection part way between the two.
/// \param p4    a point of R^4 (the image of projective_plane_point)
/// \param alpha the mixing angle in radians
/// \pre p4.size() == 4
/// \return the point in R^3 (as a Vec of size 3)
Vec projective_plane_projection(const Vec& p4, double alpha);

/// Boy's surface, Bryant–Kusner parametrisation, written over the sphere so it has no pole:
/// for p with p_z >= 0 take w = (p_x + i p_y)/(1 + p_z) in the closed unit disk (for p_z < 0
/// use -p, the same point of RP²), then with D = w⁶ + √5 w³ - 1
///   g1 = -3/2 Im(w(1 - w⁴)/D),  g2 = -3/2 Re(w(1 + w⁴)/D),  g3 = Im((1 + w⁶)/D) - 1/2,
///   Boy(p) = (g1, g2, g3)/(g1² + g2² + g3²).
/// D has no zero in the closed unit disk and antipodal points of the unit circle map to the
/// same point, so this is a smooth immersion of RP² (Bryant 1988, Kusner 1987).
/// \param p  a unit vector of R^3
/// \return the point of Boy's surface in R^3
Vec3 boy_point(const Vec3& p);

}  // namespace sw::shapes
