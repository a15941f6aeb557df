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
  std::string source;         ///< the file or shape spec as given
  int dimension = 0;          ///< N
  int simplex_dimension = 0;  ///< K
  long long vertices = 0;     ///< vertex count
  long long simplices = 0;    ///< K-simplex count
};

/// \param mesh    a complex
/// \param source  the file or spec it was opened from (empty: mesh.name())
/// \return its record
MeshRecord mesh_record(const SimplicialComplex& mesh, const std::string& source);

/// \param m  a record
/// \return {"source", "dimension", "simplex_dimension", "vertices", "simplices"}
nlohmann::json mesh_record_json(const MeshRecord& m);

/// What a trace, family or view-state file says about the mesh it belongs to.
struct WalkedOn {
  std::optional<MeshRecord> mesh;  ///< the "mesh" record (a view state: its source only)
  int dimension = 0;               ///< a trace's top-level "dimension" (0: none)
};

/// Read the top-level "mesh" and "dimension" of a JSON file, without building the document
/// (the file is parsed as a stream and left once the record is read).
/// \param file  a trace, family or view-state JSON file
/// \return what it says (nothing for a file without either)
/// \throw ParseError for a file that cannot be read or is not JSON
WalkedOn read_walked_on(const std::filesystem::path& file);

/// Refuse a file of paths or a frame walked on another mesh: another dimension, simplex
/// dimension, vertex or simplex count. A file without a record passes.
/// \param file    the file of paths or the frame
/// \param what    how the message names it ("paths", "a frame")
/// \param mesh    the mesh it is to be drawn on
/// \param source  that mesh's file or spec
/// \throw ArgumentError in one line naming both meshes; ParseError as read_walked_on
void check_walked_on(const std::filesystem::path& file, const char* what,
                     const SimplicialComplex& mesh, const std::string& source);

}  // namespace sw::walk
