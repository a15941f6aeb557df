// The mesh formats of other tools: VTK legacy and XML, gmsh MSH, TetGen in; STL and VTK out.
// Files written by the tools themselves (tests/data/formats, README there) give the same
// complex in every format; the mathematics checks them (Euler characteristic and boundary of
// a 3-ball and of S^2 x I, the volume of the unit cube); small hand-written files check
// each layout and each refusal (file:line: problem).
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/io/vtk.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <gtest/gtest.h>

#include "io_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using sw::test::expect_parse_error;

const std::string kData = std::string(SPACEWALK_TEST_DIR) + "/data/formats/";

sw::TopologyInfo topology(const sw::MeshData& m) {
  return sw::compute_topology(sw::SimplicialComplex::build(m));
}

/// Sum of the signed volumes of the tetrahedra (positive when consistently oriented).
double volume(const sw::MeshData& m) {
  double v = 0;
  for (sw::Index s = 0; s < m.num_simplices(); ++s) {
    const double* p[4];
    for (int i = 0; i < 4; ++i) p[i] = m.positions.data() + 3 * size_t(m.simplices[4 * s + i]);
    double a[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a[r][c] = p[r + 1][c] - p[0][c];
    v += (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
          a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
          a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])) /
         6;
  }
  return v;
}

std::string base64(const std::string& b) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < b.size(); i += 3) {
    const size_t n = std::min<size_t>(3, b.size() - i);
    std::uint32_t w = 0;
    for (size_t j = 0; j < 3; ++j) w = w << 8 | (j < n ? std::uint8_t(b[i + j]) : 0u);
    for (size_t j = 0; j < 4; ++j) out += j <= n ? k[(w >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

template <class T>
std::string bytes_of(const std::vector<T>& v, bool big_endian) {
  std::string s;
  for (const T& x : v) {
    char b[sizeof(T)];
    std::memcpy(b, &x, sizeof(T));
    for (size_t i = 0; i < sizeof(T); ++i) s += b[big_endian ? sizeof(T) - 1 - i : i];
  }
  return s;
}

}  // namespace

// ---- files written by gmsh, VTK and TetGen -------------------------------------------------

TEST(IoFormats, GmshShellIsTheSameSolidInEveryEncodingAndInVtksOwnFiles) {
  std::vector<std::string> warnings;
  sw::io::ReadOptions ro;
  ro.warnings = &warnings;
  const sw::MeshData ref = sw::io::read_mesh(kData + "shell.msh", ro);
  EXPECT_EQ(ref.N, 3);
  EXPECT_EQ(ref.K, 3);
  EXPECT_EQ(ref.num_vertices(), 106);
  EXPECT_EQ(ref.num_simplices(), 296);
  // gmsh adds the boundary triangles, curves and corner points: dropped, and said so.
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("skipped 11 simplices of dimension 1"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("skipped 204 simplices of dimension 2"), std::string::npos)
      << warnings[1];
  EXPECT_NE(warnings[2].find("skipped 4 point cells"), std::string::npos) << warnings[2];
  // S^2 x I: chi = chi(S^2) chi(I) = 2; its boundary two spheres of 204 triangles in all.
  const auto t = topology(ref);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.boundary_components, 2);
  EXPECT_EQ(t.boundary_facets, 204);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.orientable);
  // The VTK files hold the doubles of shell.msh: bit for bit. gmsh's binary files hold its
  // own doubles, which its ASCII files print to 16 digits.
  const sw::MeshData bin = sw::io::read_mesh(kData + "shell-bin.msh");
  for (const char* f :
       {"shell22.msh", "shell-appended-zlib.vtu", "shell-vtk-binary.vtk", "shell22-bin.msh"}) {
    SCOPED_TRACE(f);
    const sw::MeshData m = sw::io::read_mesh(kData + f);
    const bool binary = std::string(f) == "shell22-bin.msh";
    EXPECT_EQ(m.positions, binary ? bin.positions : ref.positions);
    EXPECT_EQ(m.simplices, ref.simplices);
  }
  ASSERT_EQ(bin.positions.size(), ref.positions.size());
  for (size_t i = 0; i < bin.positions.size(); ++i)
    EXPECT_NEAR(bin.positions[i], ref.positions[i], 1e-15);
}

TEST(IoFormats, TetgenCubeFillsTheUnitCubeFromZeroAndOneBasedFiles) {
  for (const char* f : {"cube-tetgen.node", "cube-tetgen.ele", "cube-tetgen1.node"}) {
    SCOPED_TRACE(f);
    std::vector<std::string> warnings;
    sw::io::ReadOptions ro;
    ro.warnings = &warnings;
    const sw::MeshData m = sw::io::read_mesh(kData + f, ro);
    EXPECT_EQ(m.K, 3);
    const auto t = topology(m);
    EXPECT_EQ(t.euler_characteristic, 1);  // a 3-ball
    EXPECT_EQ(t.boundary_components, 1);
    EXPECT_TRUE(t.manifold);
    EXPECT_NEAR(std::abs(volume(m)), 1.0, 1e-12);  // it fills the cube exactly
    // The first file has its boundary .face as well: read, and reported as not kept.
    EXPECT_EQ(warnings.size(), std::string(f).find("tetgen1") == std::string::npos ? 1u : 0u);
  }
  // Naming the .face reads the cube's boundary: a sphere of 144 triangles.
  const sw::MeshData b = sw::io::read_mesh(kData + "cube-tetgen.face");
  EXPECT_EQ(b.K, 2);
  EXPECT_EQ(b.num_simplices(), 144);
  const auto t = topology(b);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.boundary_facets, 0);
}

// ---- VTK legacy ----------------------------------------------------------------------------

TEST(IoFormats, VtkLegacyLayoutsAndEncodingsGiveTheSameTetrahedra) {
  const std::string points = "POINTS 5 double\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1\n";
  const std::string v42 = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n" +
                          points +
                          "CELLS 3 13\n4 0 1 2 3\n4 1 2 3 4\n2 0 4\nCELL_TYPES 3\n10 10 3\n";
  const std::string v51 = "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n" +
                          points +
                          "CELLS 4 10\nOFFSETS vtktypeint64\n0 4 8 10\nCONNECTIVITY "
                          "vtktypeint64\n0 1 2 3 1 2 3 4 0 4\nCELL_TYPES 3\n10\n10\n3\n";
  std::string bin = "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  bin += "POINTS 5 float\n" +
         bytes_of(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, true) + "\n";
  bin += "CELLS 3 13\n" +
         bytes_of(std::vector<std::int32_t>{4, 0, 1, 2, 3, 4, 1, 2, 3, 4, 2, 0, 4}, true) + "\n";
  bin += "CELL_TYPES 3\n" + bytes_of(std::vector<std::int32_t>{10, 10, 3}, true) + "\n";
  for (const std::string& text : {v42, v51, bin}) {
    std::vector<std::string> warnings;
    sw::io::ReadOptions ro;
    ro.warnings = &warnings;
    const sw::MeshData m = sw::io::read_mesh_from_memory(text, "t.vtk", ro);
    EXPECT_EQ(m.K, 3);
    EXPECT_EQ(m.simplices, (std::vector<sw::Index>{0, 1, 2, 3, 1, 2, 3, 4}));
    EXPECT_EQ(m.positions.size(), 15u);
    EXPECT_EQ(m.positions[12], 1.0);
    ASSERT_EQ(warnings.size(), 1u);  // the line cell
    EXPECT_NE(warnings[0].find("skipped 1 simplices of dimension 1"), std::string::npos);
  }
}

TEST(IoFormats, VtkPolydataSplitsStripsPolygonsAndReadsNdCoordinates) {
  const std::string text =
      "# vtk DataFile Version 3.0\np\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 1 0 0 0 1 0 1 1 0\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\n"
      "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3 4\n"
      "FIELD FieldData 1\nspacewalk:coordinates 4 4 double\n0 0 0 0 1 0 0 1 0 1 0 2 1 1 0 3\n";
  const sw::MeshData m = sw::io::read_mesh_from_memory(text, "p.vtk");
  EXPECT_EQ(m.N, 4);
  EXPECT_EQ(m.K, 2);
  // A strip's second triangle is flipped to keep the orientation of the first.
  EXPECT_EQ(m.simplices, (std::vector<sw::Index>{0, 1, 2, 2, 1, 3}));
  EXPECT_TRUE(topology(m).orientable);
  EXPECT_EQ(m.positions[15], 3.0);
  const std::string quad =
      "# vtk DataFile Version 3.0\np\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\n";
  EXPECT_EQ(sw::io::read_mesh_from_memory(quad, "q.vtk").simplices,
            (std::vector<sw::Index>{0, 1, 2, 0, 2, 3}));
}

TEST(IoFormats, VtkRefusalsNameTheLine) {
  const std::string head = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  expect_parse_error(head + "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 2\n", "t.vtk", 7,
                     "CELLS without CELL_TYPES");
  expect_parse_error(
      head + "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 5\nCELL_TYPES 1\n5\n", "t.vtk",
      7, "point index 5 out of range [0, 3)");
  expect_parse_error(
      head + "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 1\nCELL_TYPES 1\n5\n", "t.vtk",
      7, "repeats point 1");
  expect_parse_error(head + "POINTS 2 double\n0 0 0 1 0 nan\n", "t.vtk", 6, "non-finite");
  expect_parse_error(head +
                         "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n"
                         "POINT_DATA 2\n",
                     "t.vtk", 11, "POINT_DATA 2 differs from the 3 points");
  expect_parse_error("# vtk DataFile Version 4.2\nt\nUTF8\n", "t.vtk", 3,
                     "expected ASCII or BINARY");
  expect_parse_error("# vtk DataFile Version 4.2\nt\nASCII\nDATASET RECTILINEAR_GRID\n", "t.vtk", 4,
                     "is not read");
}

TEST(IoFormats, VtkStructuredPointsStaysAFieldAndMeshesAreNotFields) {
  const std::string field =
      "# vtk DataFile Version 3.0\nf\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\n"
      "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 4\nSCALARS f float 1\nLOOKUP_TABLE default\n"
      "0 1 2 3\n";
  EXPECT_EQ(sw::io::read_field_from_memory(field, "f.vtk").values.size(), 4u);
  expect_parse_error(field, "f.vtk", 4, "open it as field:f.vtk");
  const std::string mesh = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  try {
    sw::io::read_field_from_memory(mesh, "m.vtk");
    ADD_FAILURE() << "a mesh read as a field";
  } catch (const sw::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("is a mesh, not a scalar field"), std::string::npos)
        << e.what();
  }
}

TEST(IoFormats, VtkWriterRoundTripsExactlyInEveryDimension) {
  for (const char* spec : {"torus:res=12x6", "clifford-torus:res=8x8", "16-cell", "trefoil",
                           "figure8-curve", "flat-3-torus"}) {
    SCOPED_TRACE(spec);
    const sw::MeshData m = sw::shapes::make_shape(spec);
    for (sw::io::Format f : {sw::io::Format::kVtk, sw::io::Format::kVtkBinary}) {
      const std::string text = sw::io::write_mesh_to_string(m, f);
      const sw::MeshData back = sw::io::read_mesh_from_memory(text, "w.vtk");
      EXPECT_EQ(back.N, m.N);
      EXPECT_EQ(back.K, m.K);
      EXPECT_EQ(back.positions, m.positions);
      EXPECT_EQ(back.simplices, m.simplices);
      EXPECT_EQ(text.find(std::string(sw::io::kVtkCoordinatesArray)) != std::string::npos,
                m.N != 3);
    }
  }
}

// ---- VTK XML -------------------------------------------------------------------------------

TEST(IoFormats, VtuBigEndianUInt64HeadersAndPiecesAreRead) {
  // Two pieces, big-endian, 64-bit headers: base64 of [byte count][data].
  auto da = [](const std::string& type, const std::string& name, int comps,
               const std::string& raw) {
    std::uint64_t n = raw.size();
    std::string h;
    for (int i = 7; i >= 0; --i) h += char((n >> (8 * i)) & 0xff);
    return "<DataArray type=\"" + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
           std::to_string(comps) + "\" format=\"binary\">" + base64(h) + base64(raw) +
           "</DataArray>";
  };
  auto piece = [&](double z) {
    const std::string pts = bytes_of(std::vector<double>{0, 0, z, 1, 0, z, 0, 1, z}, true);
    return "<Piece NumberOfPoints=\"3\" NumberOfCells=\"1\"><Points>" +
           da("Float64", "Points", 3, pts) + "</Points><Cells>" +
           da("Int64", "connectivity", 1, bytes_of(std::vector<std::int64_t>{0, 1, 2}, true)) +
           da("Int64", "offsets", 1, bytes_of(std::vector<std::int64_t>{3}, true)) +
           da("UInt8", "types", 1, std::string(1, char(5))) + "</Cells></Piece>";
  };
  const std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
      "byte_order=\"BigEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>" +
      piece(0) + piece(2) + "</UnstructuredGrid></VTKFile>\n";
  const sw::MeshData m = sw::io::read_mesh_from_memory(text, "b.vtu");
  EXPECT_EQ(m.num_vertices(), 6);
  EXPECT_EQ(m.simplices, (std::vector<sw::Index>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(m.positions[17], 2.0);
}

TEST(IoFormats, VtuRefusalsNameTheElement) {
  expect_parse_error("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n<Unstructured",
                     "x.vtu", -1, "malformed XML");
  expect_parse_error("<?xml version=\"1.0\"?>\n<Other/>\n", "x.vtu", 2, "not a VTK XML file");
  expect_parse_error(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
      "compressor=\"vtkLZ4DataCompressor\"/>\n",
      "x.vtu", 2, "is not read");
  expect_parse_error(
      "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece "
      "NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n<DataArray "
      "type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">AAA$</DataArray>\n",
      "x.vtu", -1, "malformed XML");
  expect_parse_error(
      "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece "
      "NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n<DataArray "
      "type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">AAA$</DataArray>\n"
      "</Points></Piece></UnstructuredGrid></VTKFile>",
      "x.vtu", 5, "invalid base64 character");
}

// ---- gmsh ----------------------------------------------------------------------------------

TEST(IoFormats, GmshTagsWithGapsParametricNodesAndQuadraticElements) {
  // MSH 4.1: node tags 10, 20, 30, 40 (gaps), one parametric block (u, v after x y z), a
  // 10-node tetrahedron read by its corners.
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"solid\"\n"
      "$EndPhysicalNames\n$Nodes\n2 10 10 100\n3 1 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n0 1 0\n"
      "0 0 1\n2 1 1 6\n50\n60\n70\n80\n90\n100\n0.5 0 0 0.1 0.2\n0.5 0.5 0 0 0\n0 0.5 0 0 0\n"
      "0 0 0.5 0 0\n0.5 0 0.5 0 0\n0 0.5 0.5 0 0\n$EndNodes\n$Elements\n1 1 1 1\n"
      "3 1 11 1\n7 10 20 30 40 50 60 70 80 90 100\n$EndElements\n";
  std::vector<std::string> warnings;
  sw::io::ReadOptions ro;
  ro.warnings = &warnings;
  const sw::MeshData m = sw::io::read_mesh_from_memory(text, "q.msh", ro);
  EXPECT_EQ(m.K, 3);
  EXPECT_EQ(m.num_vertices(), 10);
  EXPECT_EQ(m.simplices, (std::vector<sw::Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.positions[12], 0.5);  // node 50, its parameters skipped
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("corner vertices"), std::string::npos);
  expect_parse_error(text.substr(0, text.find("$EndElements")), "q.msh", -1,
                     "unexpected end of file (expected $EndElements)");
  std::string bad = text;
  bad.replace(bad.find("7 10 20 30 40"), 13, "7 10 20 30 41");
  expect_parse_error(bad, "q.msh", 36, "refers to node 41, which $Nodes does not define");
}

// ---- writers -------------------------------------------------------------------------------

TEST(IoFormats, StlWriterRoundTripsAndRefusesWhatItCannotHold) {
  const sw::MeshData m = sw::shapes::make_shape("torus:res=16x8");
  const sw::MeshData a = sw::io::read_mesh_from_memory(
      sw::io::write_mesh_to_string(m, sw::io::Format::kStlAscii), "a.stl");
  // Shared corners are merged again (numbered in order of first use): every corner of every
  // triangle is the same point, exactly for ASCII, as float32 for binary.
  auto same_corners = [&](const sw::MeshData& r, bool as_float) {
    ASSERT_EQ(r.num_vertices(), m.num_vertices());
    ASSERT_EQ(r.num_simplices(), m.num_simplices());
    for (size_t c = 0; c < m.simplices.size(); ++c)
      for (int i = 0; i < 3; ++i) {
        const double x = m.positions[3 * size_t(m.simplices[c]) + i];
        ASSERT_EQ(r.positions[3 * size_t(r.simplices[c]) + i], as_float ? double(float(x)) : x);
      }
  };
  same_corners(a, false);
  const std::string bin = sw::io::write_mesh_to_string(m, sw::io::Format::kStlBinary);
  EXPECT_EQ(bin.size(), 84u + 50u * size_t(m.num_simplices()));
  const sw::MeshData b = sw::io::read_mesh_from_memory(bin, "b.stl");
  same_corners(b, true);
  const auto t = topology(b);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(t.boundary_facets, 0);
  for (const char* spec : {"16-cell", "clifford-torus:res=6x6", "trefoil"}) try {
      sw::io::write_mesh_to_string(sw::shapes::make_shape(spec), sw::io::Format::kStlBinary);
      ADD_FAILURE() << spec << " written as STL";
    } catch (const sw::IoError& e) {
      EXPECT_NE(std::string(e.what()).find("STL holds triangles in R^3"), std::string::npos)
          << e.what();
    }
}

TEST(IoFormats, PathsAsVtkPolylinesCarryCrossingAndFace) {
  sw::PointArray p1(4), p2(4);
  const double a[] = {0, 0, 0, 1, 1, 0, 0, 2, 2, 0, 0, 3};
  const double b[] = {5, 5, 5, 6};
  for (int i = 0; i < 3; ++i) std::copy(a + 4 * i, a + 4 * i + 4, p1.grow(1));
  std::copy(b, b + 4, p2.grow(1));
  const std::vector<sw::Index> f1{7, 8}, f2{};
  const std::string text = sw::io::paths_to_text("vtk", {{4, &p1, &f1, 9}, {4, &p2, &f2, 3}});
  const sw::MeshData m = sw::io::read_mesh_from_memory(text, "p.vtk");
  EXPECT_EQ(m.N, 4);  // all coordinates kept
  EXPECT_EQ(m.K, 1);
  EXPECT_EQ(m.simplices, (std::vector<sw::Index>{0, 1, 1, 2}));
  EXPECT_EQ(m.positions[11], 3.0);
  EXPECT_NE(text.find("CELL_DATA 2\nFIELD FieldData 3\npath 1 2 int\n0\n0\ncrossing 1 2 int\n0\n"
                      "1\nface 1 2 int\n7\n8\n"),
            std::string::npos)
      << text;
}
