#pragma once
/// \file stl.hpp
/// STL (stereolithography) triangle soups, ASCII and binary, read as surfaces in R^3 and
/// written from them.
///
/// ASCII: `solid NAME`, then per triangle `facet normal nx ny nz` / `outer loop` /
/// three `vertex x y z` / `endloop` / `endfacet`, and `endsolid`. Binary: an 80-byte header,
/// a little-endian uint32 triangle count, then 50 bytes per triangle (normal and three corners
/// as float32, a 2-byte attribute). STL lists every corner separately; corners with identical
/// coordinates are one vertex (the format's only notion of sharing), so a closed STL reads
/// closed. Normals are ignored (the walker uses the corners); nearly equal corners need --weld.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// True when `bytes` has the size a binary STL of its triangle count must have (84 + 50·n),
/// whatever its header says (many binary files begin with "solid" too).
/// \param bytes  the whole file
/// \return whether it is a binary STL by its size
bool looks_like_binary_stl(std::string_view bytes);

/// Read an ASCII or binary STL.
/// \throw ParseError "name:line: problem" (line 0 for binary files, with the triangle number)
/// \param bytes  the file's content
/// \param name   the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the surface in R^3, named `name`
MeshData read_stl(std::string_view bytes, const std::string& name, const ReadOptions& opts);

/// STL of a surface in R^3: binary (float32 corners, the header names spacewalk) or ASCII
/// (`solid spacewalk`, corners as the shortest text that reads back exactly). Each facet's
/// normal is the unit normal of its corners in order (zero for a degenerate triangle).
/// \throw IoError for a mesh that is not triangles (K = 2) in R^3, or is inconsistent
/// \param m       the surface
/// \param binary  binary STL instead of ASCII
/// \return the STL file's content
std::string write_stl(const MeshData& m, bool binary);

}  // namespace sw::io
