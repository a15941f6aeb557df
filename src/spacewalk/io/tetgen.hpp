#pragma once
/// \file tetgen.hpp
/// TetGen (and Triangle) meshes: a `.node` file of points with the cells of `.ele`
/// (tetrahedra, 4 or 10 nodes, or Triangle's triangles, 3 or 6 nodes: corners used), `.face`
/// (triangles) and `.edge` (segments) files of the same base name. Points are numbered from
/// 0 or 1 (the first point's number decides, and numbering must be consecutive); attributes
/// and boundary markers are skipped; `#` starts a comment. N = the dimension in the `.node`
/// header (TetGen writes 3, Triangle 2).
#include <spacewalk/io/io.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sw::io {

/// The kind of a TetGen cell file.
enum class TetgenCells {
  kEle,   ///< `.ele`: tetrahedra or triangles
  kFace,  ///< `.face`: triangles
  kEdge   ///< `.edge`: segments
};

/// One TetGen file in memory.
struct TetgenText {
  std::string name;       ///< used in error messages
  std::string_view text;  ///< its bytes
};

/// True when the extension (any case) is .node, .ele, .face or .edge.
/// \param path  a file name
/// \return whether read_mesh() reads it as TetGen
bool is_tetgen_path(const std::string& path);

/// Read the files of a TetGen mesh. Naming `.face` or `.edge` reads that file's cells; naming
/// `.node` or `.ele` reads every one of `.ele`, `.face` and `.edge` that exists, and keeps the
/// highest dimension (the others noted in warnings). `.node` must exist.
/// \param path  one of the files; `text` is its content (the others are read from disk)
/// \throw ParseError "file:line: problem", naming the file at fault
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named `path`
/// \param text  the content of `path`
MeshData read_tetgen(const std::string& path, std::string_view text, const ReadOptions& opts);

/// Parse a node file and cell files already in memory (tests, fuzzers).
/// \throw ParseError as read_tetgen
/// \param node   the .node file
/// \param cells  the cell files with their kinds; the highest dimension present is kept
/// \param opts  4D-coordinate reading and where notes on dropped data go
/// \return the mesh, named after the node file
MeshData read_tetgen_texts(const TetgenText& node,
                           const std::vector<std::pair<TetgenCells, TetgenText>>& cells,
                           const ReadOptions& opts);

}  // namespace sw::io
