#pragma once
/// \file io.hpp
/// Reading and writing meshes: one entry point for every supported file format.
///
/// Readers produce pure simplicial complexes (sw::MeshData). Polygons are fan-triangulated
/// from their first vertex in file order: a polygon of m vertices (v0 v1 ... v_{m-1}) gives
/// the m-2 consecutive triangles (v0 v1 v2), (v0 v2 v3), ...; start points given on the CLI
/// refer to these triangle numbers. Per-face colours are copied to each triangle of the
/// polygon. Formats and policies are documented in docs/formats.md.
#include <spacewalk/mesh/complex.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sw::io {

/// Options of read_mesh.
struct ReadOptions {
  /// 4OFF / 4MESH / 4SKEL / 4VECT: read the 4th coordinate as a homogeneous divisor (giving
  /// points of R^3) instead of a 4th Euclidean coordinate (the default).
  bool homogeneous_4off = false;
  /// When set, readers append notes on data they dropped (e.g. a LIST child of lower simplex
  /// dimension, OBJ `l` lines next to faces, MEDIT sections not used).
  std::vector<std::string>* warnings = nullptr;
};

/// Read any supported file, choosing the format from its content (keyword / magic line) and,
/// for OBJ, STL and TetGen (.node .ele .face .edge), its extension.
/// \param path  file to read
/// \return the mesh; name = path
/// \throw ParseError "file:line: problem" for unreadable, malformed or unsupported files
/// \param opts  4D-coordinate reading and where notes on dropped data go
MeshData read_mesh(const std::string& path, const ReadOptions& opts = {});

/// Parse a buffer already in memory as if it were the file `name` (used by tests and fuzzers;
/// Geomview `{ < file }` includes are resolved relative to `name`).
/// \throw ParseError as read_mesh
/// \param text  the file's content
/// \param name  the file name: for messages, includes and the extension-chosen formats
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh; name = `name`
MeshData read_mesh_from_memory(std::string_view text, const std::string& name,
                               const ReadOptions& opts = {});

/// Output formats.
enum class Format {
  kAuto,       ///< from the extension (.off .obj .ply .vect .mesh .swc .stl .vtk)
  kOff,        ///< Geomview OFF (K=2); 4OFF for N=4, nOFF for other N
  kNoff,       ///< Geomview nOFF with explicit dimension (K=2, any N)
  kObj,        ///< Wavefront kObj, N=3 or 4; faces (K=2) or `l` segments (K=1)
  kPlyAscii,   ///< PLY ascii 1.0; faces (K=2) or edges (K=1)
  kPlyBinary,  ///< PLY binary_little_endian 1.0, double coordinates
  kVect,       ///< Geomview VECT / 4VECT / nVECT for curves (K=1)
  kMedit,      ///< MEDIT .mesh: Edges / Triangles / Tetrahedra
  kSimplex,    ///< spacewalk's .swc text format: K-simplices in R^N
  kStlBinary,  ///< binary STL (float32), triangles in R^3 only
  kStlAscii,   ///< ASCII STL, triangles in R^3 only
  kVtk,        ///< VTK legacy ASCII UNSTRUCTURED_GRID (any K, N; vtk.hpp)
  kVtkBinary   ///< VTK legacy BINARY (big-endian double and int32)
};

/// Options of write_mesh.
struct WriteOptions {
  Format format = Format::kAuto;  ///< the format; kAuto: from the file's extension
  bool force = false;             ///< overwrite an existing file
};

/// Write a mesh, choosing the format from the extension when Auto. Refuses to overwrite an
/// existing file unless force; writes a temporary file in the same folder, then renames it.
/// Coordinates are written with the shortest decimal text that reads back exactly.
/// \pre m is consistent (positions a multiple of N, indices in range)
/// \throw IoError when the file exists, the format cannot hold the mesh (e.g. OFF for K=3),
///        the extension is unknown, or writing fails
/// \param m     the mesh
/// \param path  the destination file
/// \param opts  format and whether to overwrite
void write_mesh(const MeshData& m, const std::string& path, const WriteOptions& opts = {});

/// Serialise to a string in the given format (not Auto).
/// \throw IoError when the format cannot hold the mesh
/// \param m       the mesh
/// \param format  the format (not Format::kAuto)
/// \return the file's content (bytes for the binary formats)
std::string write_mesh_to_string(const MeshData& m, Format format);

/// Format for a file name's extension; Auto when unknown.
/// \param path  a file name (the extension counts in any case)
/// \return the format its extension names (.ply: binary PLY, .stl: binary STL, .vtk: ASCII VTK)
Format format_from_extension(const std::string& path);
/// Format from its CLI name: off, noff, obj, ply (= ply-binary), ply-ascii, ply-binary, vect,
/// medit, swc, stl (= stl-binary), stl-ascii, stl-binary, vtk (= vtk-ascii), vtk-binary.
/// \throw ArgumentError on an unknown name
/// \param name  the name a user typed
/// \return the format
Format parse_format(std::string_view name);
/// CLI name of a format.
/// \param f  a format
/// \return its CLI name ("auto" for Format::kAuto)
std::string format_name(Format f);

}  // namespace sw::io
