#pragma once
/// \file vtk_cells.hpp
/// VTK cell types as simplices (internal to io/), shared by the legacy `.vtk` and the XML
/// `.vtu` / `.vtp` readers. Lines, polylines, triangles, strips, polygons, pixels, quads and
/// tetrahedra are read (polygons fan-triangulated, strips and quads split, io.hpp); the
/// quadratic edge, triangle, quad and tetrahedron by their corners; vertices are counted
/// and dropped; solid cells that are not tetrahedra (voxels, hexahedra, wedges, pyramids,
/// polyhedra) are refused: spacewalk does not choose a tetrahedral split for them.
#include <spacewalk/io/detail/cells.hpp>

#include <string>

namespace sw::io::detail {

/// VTK's numbers of the cell types this file names.
enum VtkCellType : int {
  kVtkEmptyCell = 0,
  kVtkVertex = 1,
  kVtkPolyVertex = 2,
  kVtkLine = 3,
  kVtkPolyLine = 4,
  kVtkTriangle = 5,
  kVtkTriangleStrip = 6,
  kVtkPolygon = 7,
  kVtkPixel = 8,
  kVtkQuad = 9,
  kVtkTetra = 10,
};

/// Add one VTK cell to `cells`.
/// \param type  VTK cell type number
/// \param ids   its point ids, already checked to be in range
/// \param n     number of ids
/// \param line  line reported for the first cell of its dimension
/// \return "" when added (or dropped as a point cell), else the problem in words (the caller
///         adds file, line and cell number)
std::string add_vtk_cell(int type, const Index* ids, long long n, CellCollector& cells, long line);

}  // namespace sw::io::detail
