#pragma once
/// \file grid.hpp
/// Parameter-grid generators shared by the built-in shapes. Identifications (periodic and
/// twisted seams, poles) are made in the index structure: every identified grid point maps
/// to one canonical vertex, whose position is evaluated once, so no welding is needed.
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/kuhn.hpp>

#include <functional>

namespace sw::shapes {

/// How the u = 1 edge of a surface grid is glued to u = 0.
enum class Seam {
  kOpen,      ///< not glued (boundary)
  kPeriodic,  ///< (1, t) ~ (0, t)          (cylinder, torus)
  kTwisted,   ///< (1, t) ~ (0, 1 - t)       (Möbius strip, Klein bottle)
};

/// A nu × nv grid over (s, t) ∈ [0,1]².
struct SurfaceGrid {
  /// \var nu
  /// cells along s
  int nu = 1, nv = 1;         ///< cells along t
  Seam u_seam = Seam::kOpen;  ///< identification of s = 1 with s = 0
  bool v_periodic = false;    ///< (s, 1) ~ (s, 0)
  bool pole_v0 = false;       ///< the row t = 0 is one point: cells touching it become fans
  bool pole_v1 = false;       ///< the row t = 1 is one point
  /// Triangles are counter-clockwise in (s, t), so oriented by ∂s × ∂t; flip reverses that
  /// (used to make closed surfaces in R^3 face outwards).
  bool flip = false;
};

/// Position of a grid point: f(s, t, out) writes N coordinates. It is called once per
/// canonical vertex (at a pole with s = 0).
using SurfaceMap = std::function<void(double s, double t, double* out)>;

/// Triangulate a surface grid. Each quad is split along its shorter diagonal (in R^N), which
/// keeps triangles as close to isotropic as the grid allows.
/// \pre nu >= 3 when u_seam != kOpen, nv >= 3 when v_periodic, nv >= 2 with both poles;
///      the map must be consistent with the identifications
/// \param g  the grid and its identifications
/// \param N  the ambient dimension
/// \param f  the map of the parameter square into R^N
/// \return the surface (K = 2), one vertex per identified grid point
MeshData grid_surface(const SurfaceGrid& g, int N, const SurfaceMap& f);

/// A closed curve (periodic) or open curve of n segments over s ∈ [0,1].
/// \pre n >= 3 when closed
/// \param n       number of segments
/// \param closed  whether s = 1 is glued to s = 0
/// \param N       the ambient dimension
/// \param f       writes the N coordinates of the point at s
/// \return the curve (K = 1): n segments, n vertices when closed, n+1 when open
MeshData grid_curve(int n, bool closed, int N, const std::function<void(double s, double* out)>& f);

/// A periodic n0 × n1 × n2 cube grid over [0,1)³ (a 3-torus), each cube split into the 6
/// Kuhn (Freudenthal) tetrahedra; the split is translation invariant, so neighbouring cubes
/// and the periodic seams agree.
/// \pre every n >= 3
/// \param n0  cubes along the first parameter
/// \param n1  cubes along the second parameter
/// \param n2  cubes along the third parameter
/// \param N   the ambient dimension
/// \param f   writes the N coordinates of the point at (s, t, u) ∈ [0,1)³
/// \return the closed 3-manifold (K = 3): n0·n1·n2 vertices, 6·n0·n1·n2 tetrahedra
MeshData periodic_cube_grid(int n0, int n1, int n2, int N,
                            const std::function<void(double, double, double, double*)>& f);

/// Re-parametrise [t0, t1] by arc length of the curve g (N coordinates): returns n+1
/// parameters whose images are equally spaced in length (trapezoid rule on a fine sampling).
/// \param t0  the first parameter
/// \param t1  the last parameter
/// \param n   the number of intervals (>= 1)
/// \param N   the number of coordinates g writes
/// \param g   the curve: writes the N coordinates of its point at t
/// \return t0 = out[0] < … < out[n] = t1 (for a curve of positive length)
std::vector<double> arclength_parameters(double t0, double t1, int n, int N,
                                         const std::function<void(double t, double* out)>& g);

}  // namespace sw::shapes
