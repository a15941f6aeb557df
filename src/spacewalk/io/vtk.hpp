#pragma once
/// \file vtk.hpp
/// VTK legacy `.vtk` meshes: `DATASET UNSTRUCTURED_GRID` and `POLYDATA`, ASCII and BINARY
/// (big-endian), in both layouts of the cell arrays: count-prefixed (file versions up to 4.2)
/// and OFFSETS / CONNECTIVITY (5.1). Cell types as in detail/vtk_cells.hpp. Points are the
/// 3 coordinates of POINTS; a mesh in R^N (N != 3) carries all N coordinates in the point
/// data array kVtkCoordinatesArray (N components per point, any numeric type), which then
/// gives the positions. `DATASET STRUCTURED_POINTS` is a scalar field (field.hpp) and is
/// refused here with a pointer to `field:PATH`.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// Name of the point data array that holds all N coordinates of a mesh in R^N (VTK and VTU).
inline constexpr std::string_view kVtkCoordinatesArray = "spacewalk:coordinates";

/// True when the text begins with the legacy header `# vtk DataFile Version` (any case).
/// \param bytes  the start of a file (or all of it)
/// \return whether read_vtk() is the reader for it
bool looks_like_vtk_legacy(std::string_view bytes);

/// Read a legacy VTK mesh.
/// \throw ParseError "name:line: problem" (binary data: the line of its keyword and the byte)
/// \param bytes  the file's content
/// \param name   the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `name`
MeshData read_vtk(std::string_view bytes, const std::string& name, const ReadOptions& opts);

/// Legacy VTK (file version 4.2, readable by every VTK and meshio): UNSTRUCTURED_GRID of
/// LINE, TRIANGLE or TETRA cells; POINTS holds the first 3 coordinates (zeros below N = 3);
/// for N != 3 the point data array kVtkCoordinatesArray holds all N. ASCII numbers are the
/// shortest text that reads back exactly; BINARY is big-endian double and int32.
/// \throw IoError for K outside 1..3 or an inconsistent mesh
/// \param m       the mesh
/// \param binary  BINARY instead of ASCII
/// \return the VTK file's content
std::string write_vtk(const MeshData& m, bool binary);

}  // namespace sw::io
