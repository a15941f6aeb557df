#pragma once
/// \file subdivide.hpp
/// Edgewise (Freudenthal–Kuhn) subdivision of a simplicial complex: every K-simplex is cut
/// into k^K simplices whose vertices are the points of barycentric weights (w_0..w_K)/k,
/// w integer. With the simplex vertices taken in increasing global order the subdivision
/// of a shared face depends only on that face, so neighbouring simplices agree (Edelsbrunner
/// & Grayson, "Edgewise subdivision of a simplex", 2000). Vertices are keyed by their exact
/// integer barycentric weights, so shared points get one index without any tolerance.
///
/// An optional involution of the base vertices (e.g. the antipodal map of an icosahedron)
/// identifies each subdivided point with its image: this is how RP² is built from half of a
/// centrally symmetric sphere, glued combinatorially.
#include <spacewalk/mesh/complex.hpp>

#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace sw::shapes {

/// A point of the subdivision: (base vertex, weight) pairs with weights summing to 1.
using Barycentric = std::span<const std::pair<Index, double>>;

/// A base complex, the subdivision level and the map that places the new points.
struct SubdivisionInput {
  int K = 2;                     ///< simplex dimension of the base complex (1..3)
  int N = 3;                     ///< ambient dimension of the output
  std::vector<Index> simplices;  ///< base simplices, K+1 base vertex ids each
  int level = 1;                 ///< k >= 1: each simplex becomes k^K simplices
  /// Optional involution of base vertex ids; a point and its image become one vertex.
  std::function<Index(Index)> identify;
  /// Position of a point (called once per output vertex, on one representative).
  std::function<void(Barycentric, double* out)> position;
};

/// \pre level >= 1, base vertex ids < 2^24, level < 2^16, the base simplices do not repeat
///      vertices; when identify is set, position must be invariant under it
/// \return the subdivided complex (K, N as given); simplices are ordered base simplex by
///         base simplex, each with the orientation of its base simplex as given
/// Subdivide a base complex edgewise.
/// \param in  the base complex, the level, the identification and the positions
MeshData edgewise_subdivide(const SubdivisionInput& in);

}  // namespace sw::shapes
