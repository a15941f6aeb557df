#pragma once
/// \file swc.hpp
/// spacewalk's own text format for pure K-simplicial complexes in R^N (`.swc`), so that
/// 3-manifolds in R^4 (or curves in R^16) can be saved and read back exactly:
///
///     SPACEWALK-COMPLEX 1
///     N K
///     V S
///     <V lines of N coordinates>
///     <S lines of K+1 0-based vertex indices>
///     [VERTEX-COLORS  followed by V lines of r g b a]
///     [SIMPLEX-COLORS followed by S lines of r g b a]
///
/// `#` starts a comment anywhere; line breaks are not significant. 1 <= N <= 64, 1 <= K <= 3.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// Magic first token of a .swc file.
inline constexpr std::string_view kSwcMagic = "SPACEWALK-COMPLEX";

/// \throw ParseError "name:line: problem"
/// Read a .swc file.
/// \param text  the file's content
/// \param name  the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the complex, named `name`
MeshData read_swc(std::string_view text, const std::string& name, const ReadOptions& opts);

/// .swc text with shortest round-trip coordinates (reads back bit-identical).
/// \param m  the complex (K >= 1)
/// \return the .swc text
/// \throw IoError for K < 1 or an inconsistent mesh
std::string write_swc(const MeshData& m);

}  // namespace sw::io
