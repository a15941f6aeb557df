#pragma once
/// \file ply.hpp
/// PLY (Stanford polygon file): ascii 1.0, binary_little_endian 1.0, binary_big_endian 1.0.
/// Vertex coordinates are the properties x, y, z, w, then x4, x5, ... (N = how many there
/// are, consecutively from x); red/green/blue/alpha give colours; every other property is
/// skipped. `face` lists (vertex_indices or vertex_index, any integer types) are
/// fan-triangulated; an `edge` element (vertex1, vertex2) gives a curve when there are no
/// faces. Other elements are skipped.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// \throw ParseError "name:line: problem" (binary errors name the header line and byte offset)
/// Read an ASCII or binary PLY file.
/// \param data  the file's content
/// \param name  the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `name`
MeshData read_ply(std::string_view data, const std::string& name, const ReadOptions& opts);

/// PLY text/bytes: double coordinates named as above; K=2 -> `face` element, K=1 -> `edge`
/// element; colours as uchar red/green/blue/alpha.
/// \throw IoError for K=3 (PLY has no standard tetrahedron element; use .swc or .mesh)
/// \param m       the curve or surface
/// \param binary  binary_little_endian instead of ascii
/// \return the PLY file's content
std::string write_ply(const MeshData& m, bool binary);

}  // namespace sw::io
