#pragma once
/// \file mesh_record.hpp
/// The mesh a walk was walked on, as the trace and family JSON record it (the "mesh" object:
/// source, dimension, simplex_dimension, vertices, simplices), and the check that a file of
/// paths or a frame belongs to the mesh it is drawn on (`spacewalk render --paths/--frame`).
#include <spacewalk/mesh/complex.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace sw::walk {

/// The mesh a walk was walked on.
struct MeshRecord {
  std::string source;  ///< the file or shape spec as given
  int dimension = 0;   ///< N
  int simplex_dimension = 0;
  long long vertices = 0, simplices = 0;
};

/// The record of a complex opened from `source`.
MeshRecord mesh_record(const SimplicialComplex& mesh, const std::string& source);

/// {"source", "dimension", "simplex_dimension", "vertices", "simplices"}.
nlohmann::json mesh_record_json(const MeshRecord& m);

/// What a trace, family or view-state file says about the mesh it belongs to.
struct WalkedOn {
  std::optional<MeshRecord> mesh;  ///< the "mesh" record (a view state: its source only)
  int dimension = 0;               ///< a trace's top-level "dimension" (0: none)
};

/// Read the top-level "mesh" and "dimension" of a JSON file, without building the document
/// (the file is parsed as a stream and left once the record is read).
/// \throw ParseError for a file that cannot be read or is not JSON
WalkedOn read_walked_on(const std::filesystem::path& file);

/// Refuse a file of paths or a frame (`what`: "paths", "a frame") walked on another mesh than
/// `mesh` (opened from `source`): another dimension, simplex dimension, vertex or simplex count. A
/// file without a record passes. \throw ArgumentError in one line naming both meshes; ParseError as
/// read_walked_on
void check_walked_on(const std::filesystem::path& file, const char* what,
                     const SimplicialComplex& mesh, const std::string& source);

}  // namespace sw::walk
