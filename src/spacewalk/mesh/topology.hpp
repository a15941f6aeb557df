#pragma once
/// \file topology.hpp
/// Topological and metric summary of a complex (what `spacewalk info` prints).
#include <spacewalk/mesh/complex.hpp>

#include <optional>

namespace sw {

/// What `spacewalk info` reports of a complex: counts, Euler characteristic, components,
/// boundary, manifoldness, orientability, genus, the Gauss–Bonnet check and the bounding box.
struct TopologyInfo {
  int dimension = 0;                   ///< N
  int simplex_dimension = 0;           ///< K
  Index vertices = 0;                  ///< vertices used by at least one simplex
  Index isolated_vertices = 0;         ///< vertices no simplex uses (not in `vertices`)
  long long edges = 0;                 ///< distinct 1-simplices
  long long faces = 0;                 ///< distinct 2-simplices (K >= 2)
  long long tetrahedra = 0;            ///< 3-simplices (K == 3)
  Index simplices = 0;                 ///< K-simplices (after welding)
  long long euler_characteristic = 0;  ///< V - E + F - T over used vertices
  Index components = 0;                ///< connected components (through shared vertices)
  Index boundary_facets = 0;           ///< facets used by one simplex
  Index boundary_components =
      0;  ///< components of the boundary (K >= 2: via shared (K-2)-faces; K=1: end points)
  Index nonmanifold_facets = 0;  ///< facets shared by three or more simplices
  /// Vertices whose star falls apart into several pieces joined only at the vertex (a
  /// bow-tie / pinch point: the simplices around it are not connected through facets that
  /// contain it). K >= 2; a curve's branch points are non-manifold facets instead. For K = 3
  /// this detects a disconnected link, not a connected link other than a sphere or disk.
  Index nonmanifold_vertices = 0;
  bool manifold = true;    ///< no non-manifold facets and no non-manifold vertices
  bool orientable = true;  ///< consistent orientation exists across manifold facets
  std::optional<long long>
      genus;  ///< closed connected orientable surface: (2-χ)/2; non-orientable: demigenus 2-χ
  // Surfaces only (K == 2):
  double total_angle_deficit = 0;    ///< Σ_interior (2π - θ_v) + Σ_boundary (π - θ_v)
  double gauss_bonnet_expected = 0;  ///< 2πχ
  /// \var bbox_min
  /// smallest coordinates of the used vertices (N; the bounding box's lower corner)
  Vec bbox_min, bbox_max;       ///< largest coordinates of the used vertices (N)
  double mean_edge_length = 0;  ///< mean length of the distinct edges
};

/// Compute the summary. Cost O(simplices log).
/// \param c  the complex
/// \return its summary
TopologyInfo compute_topology(const SimplicialComplex& c);

/// Angle sum around each vertex of a surface (K == 2), and whether it is a boundary vertex.
/// \pre c.simplex_dimension() == 2
/// \param c            the surface
/// \param angle_sum    set to one entry per vertex: the sum of its corner angles (radians)
/// \param on_boundary  set to one entry per vertex: 1 when it lies on a boundary edge
void vertex_angle_sums(const SimplicialComplex& c, std::vector<double>& angle_sum,
                       std::vector<char>& on_boundary);

}  // namespace sw
