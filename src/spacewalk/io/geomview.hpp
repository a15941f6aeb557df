#pragma once
/// \file geomview.hpp
/// Geomview formats: OFF family (OFF, COFF, NOFF, CNOFF, STOFF, 4OFF, nOFF, 4nOFF, binary
/// OFF), MESH family (MESH, 4MESH, u/v/uvMESH wrapping, nMESH, CMESH, Z variants), SKEL /
/// nSKEL, VECT / 4VECT, LIST and `{ < file }` includes; writers for OFF/nOFF and VECT.
/// See docs/formats.md for the exact grammar accepted and the policies.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// Largest depth of nested `< file` includes.
inline constexpr int kMaxIncludeDepth = 16;
/// Largest nesting of `{ }` / LIST objects (bounds the parser's recursion).
inline constexpr int kMaxObjectNesting = 64;

/// True when the first token of `text` (after comments and an appearance block) starts a
/// Geomview object: an OFF/MESH/SKEL/VECT keyword, LIST, `{`, `<` or `appearance`.
/// \param text  the start of a file (or all of it)
/// \return whether read_geomview() is the reader for it
bool looks_like_geomview(std::string_view text);

/// Parse a Geomview file held in memory.
/// \param name  file name for messages and for resolving relative includes
/// \throw ParseError "name:line: problem"
/// \param text  the file's content
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh (a LIST's children of the highest simplex dimension), named `name`
MeshData read_geomview(std::string_view text, const std::string& name, const ReadOptions& opts);

/// OFF text of a surface (K=2): "OFF" for N=3, "4OFF" for N=4, else "nOFF N"; with
/// `always_ndim` the "nOFF N" form is used for every N. Vertex colours -> C prefix, simplex
/// colours -> RGBA after each face.
/// \throw IoError when K != 2
/// \param m            the surface
/// \param always_ndim  write "nOFF N" also for N = 3 and 4
/// \return the OFF text
std::string write_off(const MeshData& m, bool always_ndim);

/// VECT text of a curve (K=1): consecutive segments that share their end vertex are chained
/// into one polyline (closed when it returns to its start); unused vertices become 1-point
/// polylines. "VECT" for N=3, "4VECT" for N=4, else "nVECT N".
/// \throw IoError when K != 1
/// \param m  the curve
/// \return the VECT text
std::string write_vect(const MeshData& m);

}  // namespace sw::io
