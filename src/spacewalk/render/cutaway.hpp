#pragma once
/// \file cutaway.hpp
/// Seeing into a 3-manifold (its tetrahedra fill the projection volume): a cut-away keeps the
/// tetrahedra near the walker and shows the boundary of what it keeps as a surface; a slice
/// shows the manifold's intersection with the plane through the walker across the gaze. Both
/// are surfaces (K = 2) in the manifold's R^N, drawn like any surface: opaque, shaded and, in
/// R^4, coloured by their own 4D depth, so near and far never blend into grey.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <string_view>
#include <vector>

namespace sw::render {

/// What a cut-away keeps.
enum class CutShape {
  kBall,      ///< tetrahedra whose centre lies within `radius` of P in view coordinates
  kGeodesic,  ///< tetrahedra within `radius` of P's tetrahedron, walking from centre to centre
  kSlab,      ///< tetrahedra whose centre lies within `radius` of P along the gaze z
};

/// The words of CutShape ("ball", "geodesic", "slab"). \return false for another word
/// \param word  the word to read
/// \param[out] out  the shape, set only when the word is one of them
bool parse_cut_shape(std::string_view word, CutShape& out);

/// A surface shown in place of a 3-manifold, and where each of its triangles comes from.
struct CutSurface {
  SimplicialComplex surface;      ///< K = 2 in the manifold's R^N; empty when nothing is kept
  std::vector<Index> source_tet;  ///< per triangle: the tetrahedron it bounds or cuts
  Index kept = 0;                 ///< cut-away: tetrahedra kept
};

/// The cut-away around P = f.origin: the faces of the kept tetrahedra that no other kept
/// tetrahedron shares (the kept region's boundary, the manifold's own boundary included).
/// The tetrahedron `start` (P's, when >= 0) is always kept, so the walker is never cut away.
/// \param m       a 3-manifold (K = 3) in R^N
/// \param f       the walking view frame (rows: screen x, y, gaze z, w, ...; origin P)
/// \param shape   what is kept
/// \param radius  in mesh units, >= 0 (a negative radius is taken as 0)
/// \param start   P's tetrahedron, or -1; kGeodesic walks from it (without one, it keeps as kBall)
/// \return the kept region's boundary and the tetrahedron of each triangle
/// \throw ArgumentError when m is not made of tetrahedra or f is of another dimension
CutSurface cut_away(const SimplicialComplex& m, const ViewFrame& f, CutShape shape, double radius,
                    Index start = -1);

/// The slice through P = f.origin across the gaze: the manifold's intersection with the
/// hyperplane of R^N through P orthogonal to the gaze row z of f (in the walking view it
/// projects to the plane of the screen through P: a 4D perspective keeps z's sign). Each
/// tetrahedron the hyperplane crosses gives a triangle or a quadrilateral (two triangles),
/// their corners on its edges where z is 0; corners on a shared edge are one vertex.
/// \param m  a 3-manifold (K = 3) in R^N
/// \param f  the walking view frame (rows: screen x, y, gaze z, w, ...; origin P)
/// \return the slice and the tetrahedron each triangle cuts
/// \throw ArgumentError when m is not made of tetrahedra or f is of another dimension
CutSurface slice(const SimplicialComplex& m, const ViewFrame& f);

}  // namespace sw::render
