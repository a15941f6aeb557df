#include <spacewalk/io/detail/vtk_cells.hpp>

#include <fmt/format.h>

namespace sw::io::detail {

namespace {

/// Name and point count (0 = any) of a type, for the messages; nullptr when unknown.
struct TypeInfo {
  const char* name;
  long long points;
};

TypeInfo type_info(int type) {
  switch (type) {
    case kVtkEmptyCell:
      return {"EMPTY_CELL", 0};
    case kVtkVertex:
      return {"VERTEX", 1};
    case kVtkPolyVertex:
      return {"POLY_VERTEX", 0};
    case kVtkLine:
      return {"LINE", 2};
    case kVtkPolyLine:
      return {"POLY_LINE", 0};
    case kVtkTriangle:
      return {"TRIANGLE", 3};
    case kVtkTriangleStrip:
      return {"TRIANGLE_STRIP", 0};
    case kVtkPolygon:
      return {"POLYGON", 0};
    case kVtkPixel:
      return {"PIXEL", 4};
    case kVtkQuad:
      return {"QUAD", 4};
    case kVtkTetra:
      return {"TETRA", 4};
    case 11:
      return {"VOXEL", 8};
    case 12:
      return {"HEXAHEDRON", 8};
    case 13:
      return {"WEDGE", 6};
    case 14:
      return {"PYRAMID", 5};
    case 15:
      return {"PENTAGONAL_PRISM", 10};
    case 16:
      return {"HEXAGONAL_PRISM", 12};
    case 21:
      return {"QUADRATIC_EDGE", 3};
    case 22:
      return {"QUADRATIC_TRIANGLE", 6};
    case 23:
      return {"QUADRATIC_QUAD", 8};
    case 24:
      return {"QUADRATIC_TETRA", 10};
    case 25:
      return {"QUADRATIC_HEXAHEDRON", 20};
    case 26:
      return {"QUADRATIC_WEDGE", 15};
    case 27:
      return {"QUADRATIC_PYRAMID", 13};
    case 28:
      return {"BIQUADRATIC_QUAD", 9};
    case 42:
      return {"POLYHEDRON", 0};
    default:
      return {nullptr, 0};
  }
}

}  // namespace

std::string add_vtk_cell(int type, const Index* ids, long long n, CellCollector& cells, long line) {
  const TypeInfo info = type_info(type);
  if (!info.name)
    return fmt::format("unknown VTK cell type {} (spacewalk reads types 1-10 and 21-24, 28)", type);
  if (info.points && n != info.points)
    return fmt::format("a {} (type {}) has {} points, this one {}", info.name, type, info.points,
                       n);
  auto repeats = [&](Index r) { return fmt::format("the {} repeats point {}", info.name, r); };
  Index r = -1;
  switch (type) {
    case kVtkEmptyCell:
      return "";
    case kVtkVertex:
    case kVtkPolyVertex:
      cells.add_point(line);
      return "";
    case kVtkLine:
    case 21:  // quadratic edge: corners 0 1, then the mid-edge point
      if (type != kVtkLine) cells.note_corners_only();
      r = cells.add(1, ids, line);
      break;
    case kVtkPolyLine:
      if (n < 2) return fmt::format("a POLY_LINE needs at least 2 points, this one has {}", n);
      for (long long i = 0; i + 1 < n && r < 0; ++i) r = cells.add(1, ids + i, line);
      break;
    case kVtkTriangle:
    case 22:
      if (type != kVtkTriangle) cells.note_corners_only();
      r = cells.add(2, ids, line);
      break;
    case kVtkTriangleStrip:
      if (n < 3) return fmt::format("a TRIANGLE_STRIP needs at least 3 points, this one has {}", n);
      // Every other triangle of a strip is flipped to keep one orientation.
      for (long long i = 0; i + 2 < n && r < 0; ++i) {
        const Index t[3] = {ids[i + (i & 1)], ids[i + 1 - (i & 1)], ids[i + 2]};
        r = cells.add(2, t, line);
      }
      break;
    case kVtkPolygon:
      if (n < 3) return fmt::format("a POLYGON needs at least 3 points, this one has {}", n);
      if (n > (1 << 20)) return fmt::format("a POLYGON of {} points", n);
      r = cells.add_polygon(ids, int(n), line);
      break;
    case kVtkPixel: {  // corners in x-then-y order: the boundary is 0 1 3 2
      const Index q[4] = {ids[0], ids[1], ids[3], ids[2]};
      r = cells.add_polygon(q, 4, line);
      break;
    }
    case kVtkQuad:
    case 23:
    case 28:
      if (type != kVtkQuad) cells.note_corners_only();
      r = cells.add_polygon(ids, 4, line);
      break;
    case kVtkTetra:
    case 24:
      if (type != kVtkTetra) cells.note_corners_only();
      r = cells.add(3, ids, line);
      break;
    default:
      return fmt::format(
          "{} cells (type {}) are not simplices; spacewalk reads tetrahedra as solid cells "
          "(split the mesh into tetrahedra first)",
          info.name, type);
  }
  return r >= 0 ? repeats(r) : "";
}

}  // namespace sw::io::detail
