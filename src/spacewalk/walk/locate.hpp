#pragma once
/// \file locate.hpp
/// Where an ambient point lies on a complex of any K: the start of a walk given as a point
/// (`--start-point`, the viewer's "place near", Python's `point=`).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/vocabulary.hpp>

namespace sw::walk {

/// A point of a 3-manifold counts as inside a tetrahedron when its barycentrics are
/// >= −kLocateInside and it lies within kLocateInside × (longest edge from vertex 0) of the
/// tetrahedron's 3-space (round-off of a point given in decimal).
inline constexpr double kLocateInside = 1e-9;

/// The simplex point of `c` for the ambient point x (brute force over the simplices,
/// O(simplices × N)):
///  - K = 1, 2: the nearest point of the complex (ties: the lowest simplex index);
///  - K = 3: the first tetrahedron that contains x (within kLocateInside), barycentrics
///    clamped to >= 0 (a point outside every tetrahedron has no nearest *interior* to walk
///    from: it is refused).
/// \param c  a curve, surface or 3-manifold
/// \param x  N coordinates
/// \return the simplex and its K + 1 barycentrics (each >= 0, sum 1 up to round-off)
/// \throw ArgumentError if x has the wrong size or is not finite, the complex has no
///        simplex, K is not 1..3, or (K = 3) no tetrahedron contains x
SimplexPoint locate(const SimplicialComplex& c, const Vec& x);

}  // namespace sw::walk
