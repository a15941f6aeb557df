#pragma once
/// \file cells.hpp
/// The cells of a mesh file gathered by dimension before one dimension is kept (internal to
/// io/): VTK, VTU, gmsh and TetGen files mix points, lines, triangles and tetrahedra, and,
/// as the MEDIT reader does, the highest dimension present is kept and the others are
/// reported through ReadOptions::warnings.
#include <spacewalk/io/io.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace sw::io::detail {

/// Simplices of dimension 1..3 in file order, point cells counted, higher-order cells read
/// by their corners counted.
class CellCollector {
 public:
  /// Append one K-simplex (K+1 vertex indices); `line` is where its dimension first occurs.
  /// \return a vertex it repeats, or -1 (then nothing is appended)
  Index add(int k, const Index* v, long line);
  /// Append the fan triangles of a polygon of m >= 3 vertices (io.hpp, fan triangulation).
  /// \return a vertex it repeats, or -1
  Index add_polygon(const Index* v, int m, long line);
  /// A point cell (dimension 0): counted, never kept.
  void add_point(long line);
  /// A higher-order cell read by its corner vertices (counted for one warning).
  void note_corners_only() { ++corners_only_; }
  /// Number of simplices of dimension k gathered so far.
  long long count(int k) const { return static_cast<long long>(cells_[k].size()) / (k + 1); }

  /// Move the simplices of the highest dimension present into m (m.K set) and append a
  /// warning `name:line: skipped n simplices of dimension k (kept dimension K)` for each other
  /// dimension, and one for point cells and for corner-only cells.
  /// \throw ParseError(name, line_if_empty, ...) when no line, triangle or tetrahedron is there
  void finish(MeshData& m, const std::string& name, const ReadOptions& opts, long line_if_empty) &&;

 private:
  std::array<std::vector<Index>, 4> cells_;
  std::array<long, 4> first_line_{0, 0, 0, 0};
  long long points_ = 0;
  long long corners_only_ = 0;
};

}  // namespace sw::io::detail
