#pragma once
/// \file vtu.hpp
/// VTK XML meshes: `.vtu` (UnstructuredGrid, what ParaView saves) and `.vtp` (PolyData),
/// parsed with tinyxml2. Every piece is read (points numbered on from the previous pieces);
/// DataArrays may be `ascii`, `binary` (base64, inline) or `appended` (raw or base64), each
/// uncompressed or zlib-compressed (`compressor="vtkZLibDataCompressor"`), little- or
/// big-endian, with UInt32 or UInt64 headers. Cell types as in detail/vtk_cells.hpp; the N-D
/// convention of vtk.hpp (point data array kVtkCoordinatesArray) applies.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// True when the text is XML that begins `<?xml` or `<VTKFile` (after blanks or a BOM).
/// \param bytes  the start of a file (or all of it)
/// \return whether read_vtu() is the reader for it
bool looks_like_vtk_xml(std::string_view bytes);

/// Read a VTK XML UnstructuredGrid or PolyData file.
/// \throw ParseError "name:line: problem" (the line of the element at fault; malformed XML at
///        tinyxml2's line)
/// \param bytes  the file's content
/// \param name   the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `name`
MeshData read_vtu(std::string_view bytes, const std::string& name, const ReadOptions& opts);

}  // namespace sw::io
