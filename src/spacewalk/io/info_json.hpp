#pragma once
/// \file info_json.hpp
/// The JSON summary of a mesh that `spacewalk info --json` prints and the Python module's
/// `Mesh.info()` returns (keys documented in the README, "info --json keys").
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <nlohmann/json.hpp>

namespace sw::io {

/// The summary object of `c`, whose topology is `t`.
/// \param c  the complex (its name, weld counters)
/// \param t  compute_topology(c)
/// \return name, dimension, simplex_dimension, counts, euler_characteristic, components,
///         boundary, orientable, manifold, genus (null unless a closed connected surface),
///         Gauss–Bonnet (surfaces only), bbox_min, bbox_max, mean_edge_length, weld counters
nlohmann::json info_to_json(const SimplicialComplex& c, const TopologyInfo& t);

/// info_to_json(c, compute_topology(c)).
nlohmann::json info_to_json(const SimplicialComplex& c);

}  // namespace sw::io
