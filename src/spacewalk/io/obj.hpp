#pragma once
/// \file obj.hpp
/// Wavefront OBJ: `v` (3 or 4 coordinates, or x y z r g b), `f` polygons with `v`, `v/vt`,
/// `v/vt/vn`, `v//vn` corners and negative (relative) indices, `l` polylines; the other
/// standard statements are ignored. Writer for N=3 or 4, K=1 or 2.
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>

namespace sw::io {

/// Parse OBJ text. Faces give K=2 (then `l` lines are dropped with a warning); otherwise `l`
/// lines give K=1. Indices must refer to vertices defined earlier in the file.
/// \throw ParseError "name:line: problem"
/// \param text  the file's content
/// \param name  the file name for messages
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `name`
MeshData read_obj(std::string_view text, const std::string& name, const ReadOptions& opts);

/// OBJ text: `v` lines (with r g b when vertex colours exist and N=3), then `f` (K=2) or `l`
/// (K=1) lines with 1-based indices.
/// \throw IoError for N other than 3 or 4, or K=3
/// \param m  the mesh
/// \return the OBJ text
std::string write_obj(const MeshData& m);

}  // namespace sw::io
