#pragma once
/// \file gmsh.hpp
/// gmsh `.msh` meshes, MSH 2.2 (2.0, 2.1) and 4.1, ASCII and binary (either byte order, as the
/// file's endianness marker says). Nodes keep their file order; elements refer to them by
/// tag (any positive numbering, gaps allowed). Element types: points (15), lines (1),
/// triangles (2), quadrangles (3, split (a b c), (a c d)), tetrahedra (4), and the
/// higher-order lines, triangles, quadrangles and tetrahedra by their corner nodes;
/// hexahedra, prisms and pyramids are refused. The highest dimension present is kept (gmsh
/// files carry the boundary curves and surfaces of a volume mesh too). Points are in R^3.
/// Sections other than $MeshFormat, $Nodes and $Elements are skipped.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// True when the first token is `$MeshFormat` (or MSH 1's `$NOD`, refused by read_gmsh).
/// \param bytes  the start of a file (or all of it)
/// \return whether read_gmsh() is the reader for it
bool looks_like_gmsh(std::string_view bytes);

/// Read a gmsh MSH file.
/// \throw ParseError "name:line: problem" (binary data: the line of its section and the byte)
/// \param bytes  the file's content
/// \param name   the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh of the highest element dimension present, named `name`
MeshData read_gmsh(std::string_view bytes, const std::string& name, const ReadOptions& opts);

}  // namespace sw::io
