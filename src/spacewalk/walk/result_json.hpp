#pragma once
/// \file result_json.hpp
/// The JSON of a walk result, for every K (the `spacewalk trace` / `family --format json`
/// output; keys documented in README.md and docs/curves-and-volumes.md).
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vocabulary.hpp>

#include <nlohmann/json.hpp>

namespace sw::walk {

/// The JSON object of one walk of any K. Every K: dimension, start/end {face, barycentric,
/// point, direction} (face = the simplex), length, requested_length, crossings, vertex_hits,
/// stopped, holonomy_angle, path, path_faces (simplex of each segment), frame (N rows; null
/// without a frame) and, when recorded, frames (one N×N per crossing). K = 2 adds
/// reflections and non_manifold_crossings; K = 1 adds simplex_dimension, branch_choices,
/// turning_angle, curve_mode, frenet, nd_choice; K = 3 adds simplex_dimension, edge_hits and
/// events (one letter per path point after the start). A result that knows its mesh
/// (r.mesh, set by Walkable) adds "mesh" (mesh_record.hpp).
/// \param r  a result with simplex_dimension 1, 2 or 3
/// \throw ArgumentError for another simplex_dimension
/// \return the object described above
nlohmann::json trace_to_json(const WalkResult& r);

/// The JSON object of a family (`spacewalk family --format json`): {"paths": [trace_to_json of
/// each member], "stats": {"crossings", "seconds", "threads", "worker_cpu_seconds"}}, and
/// "mesh" when fr.mesh is set.
/// \param fr  the family
/// \return {"paths", "stats"[, "mesh"]}
/// \throw ArgumentError as trace_to_json() for a member of another simplex_dimension
nlohmann::json family_to_json(const FamilyResult& fr);

/// JSON array of a vector's coordinates.
/// \param v  the vector
/// \return its coordinates as numbers
nlohmann::json vec_json(const Eigen::Ref<const Vec>& v);
/// JSON array of a matrix's rows (each an array).
/// \param m  the matrix
/// \return one array per row
nlohmann::json mat_json(const Mat& m);

}  // namespace sw::walk
