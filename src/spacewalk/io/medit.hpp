#pragma once
/// \file medit.hpp
/// MEDIT ASCII `.mesh` (INRIA): MeshVersionFormatted, Dimension, Vertices, Edges, Triangles,
/// Quadrilaterals, Tetrahedra, and the other standard sections (skipped by their known sizes).
/// Indices are 1-based; the trailing reference label of each entry is ignored.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// The highest-dimensional cells present are kept: Tetrahedra (K=3), else Triangles and
/// Quadrilaterals (each quad split into (a,b,c),(a,c,d); K=2), else Edges (K=1). Lower
/// sections are skipped (noted in warnings). Hexahedra/Prisms/Pyramids are skipped.
/// \throw ParseError "name:line: problem"
/// \param text  the file's content
/// \param name  the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `name`
MeshData read_medit(std::string_view text, const std::string& name, const ReadOptions& opts);

/// MEDIT text: Dimension N, Vertices with reference 0, then Edges/Triangles/Tetrahedra.
/// \throw IoError for N other than 2 or 3 (MEDIT is planar or spatial; use .swc)
/// \param m  the mesh (K = 1, 2 or 3)
/// \return the MEDIT text
std::string write_medit(const MeshData& m);

}  // namespace sw::io
