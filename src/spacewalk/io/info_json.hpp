#pragma once
/// \file info_json.hpp
/// The JSON summary of a mesh that `spacewalk info --json` prints and the Python module's
/// `Mesh.info()` returns (keys documented in the README, "info --json keys").
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <nlohmann/json.hpp>

namespace sw::io {

/// The topological type when the invariants fix it (classification of compact surfaces:
/// orientability, χ and the number of boundary circles; a connected manifold curve is a
/// circle or an arc): "sphere", "torus", "disk", "annulus", "genus-g orientable surface",
/// "RP^2 (projective plane)", "Klein bottle", "Möbius strip", "non-orientable surface with k
/// crosscaps", each with ", b boundary circles" where that is not in the name; null for
/// non-manifold, disconnected or empty complexes and for 3-manifolds.
/// \param t  the complex's topology (compute_topology())
/// \return the type's name as a JSON string, or JSON null when the invariants do not fix it
nlohmann::json surface_type(const TopologyInfo& t);

/// Vertices the default weld (BuildOptions::weld with default_weld_tolerance()) would merge
/// in `c`: seams a file printed to a few digits, which would otherwise read as holes.
/// \param c  the complex, as read (unwelded)
/// \return how many vertices would be merged away
long long count_near_coincident(const SimplicialComplex& c);

/// The summary object of `c`, whose topology is `t`.
/// \param c  the complex (its name, weld counters)
/// \param t  compute_topology(c)
/// \param near_coincident  count_near_coincident() of the unwelded data, or 0 when welded
/// \return name, dimension, simplex_dimension, counts, euler_characteristic, components,
///         boundary, orientable, manifold, genus (null unless a closed connected surface),
///         Gauss–Bonnet (surfaces only), bbox_min, bbox_max, mean_edge_length, weld counters,
///         surface_type, near_coincident_vertices
nlohmann::json info_to_json(const SimplicialComplex& c, const TopologyInfo& t,
                            long long near_coincident);

/// info_to_json(c, compute_topology(c), count_near_coincident(c)).
/// \param c  the complex
/// \return the summary object, as the overload above
nlohmann::json info_to_json(const SimplicialComplex& c);

}  // namespace sw::io
