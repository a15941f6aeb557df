// Readers on small hand-made inputs: good files give the counts and coordinates that the text
// spells out; broken ones give a ParseError naming the file, the line and the problem.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <cstring>
#include <string>

using sw::MeshData;
using sw::ParseError;
using sw::io::read_mesh;
using sw::io::read_mesh_from_memory;
using sw::io::ReadOptions;

namespace {

const std::string kData = std::string(SPACEWALK_TEST_DIR) + "/data/io/";

MeshData parse(const std::string& text, const std::string& name = "mem.off",
               const ReadOptions& o = {}) {
  return read_mesh_from_memory(text, name, o);
}

/// Expect a ParseError whose text is "name:line: ..." and contains `what`.
void expect_error(const std::string& text, const std::string& name, long line,
                  const std::string& what, const ReadOptions& o = {}) {
  try {
    MeshData m = read_mesh_from_memory(text, name, o);
    ADD_FAILURE() << "no error for " << name << " (expected '" << what << "'), got "
                  << m.num_vertices() << " vertices";
  } catch (const ParseError& e) {
    const std::string msg = e.what();
    const std::string prefix = line > 0 ? name + ":" + std::to_string(line) + ": " : name + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
    EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
  }
}

double P(const MeshData& m, int v, int i) {
  return m.positions[size_t(v) * m.N + i];
}
int S(const MeshData& m, int s, int i) {
  return m.simplices[size_t(s) * (m.K + 1) + i];
}

}  // namespace

// ---------------------------------------------------------------- OFF family

TEST(IoOff, QuadIsFanTriangulatedAndColourScaled) {
  MeshData m = read_mesh(kData + "square.off");
  EXPECT_EQ(m.N, 3);
  EXPECT_EQ(m.K, 2);
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_simplices(), 2);
  // Fan from the first vertex: (0 1 2), (0 2 3).
  EXPECT_EQ(S(m, 0, 0), 0);
  EXPECT_EQ(S(m, 0, 1), 1);
  EXPECT_EQ(S(m, 0, 2), 2);
  EXPECT_EQ(S(m, 1, 0), 0);
  EXPECT_EQ(S(m, 1, 1), 2);
  EXPECT_EQ(S(m, 1, 2), 3);
  EXPECT_EQ(P(m, 2, 0), 1.0);
  EXPECT_EQ(P(m, 2, 1), 1.0);
  // Byte colour 255 0 0 255 scaled to [0,1], copied to both triangles.
  ASSERT_EQ(m.simplex_colors.size(), 8u);
  for (int t = 0; t < 2; ++t) {
    EXPECT_FLOAT_EQ(m.simplex_colors[4 * t + 0], 1.0f);
    EXPECT_FLOAT_EQ(m.simplex_colors[4 * t + 1], 0.0f);
    EXPECT_FLOAT_EQ(m.simplex_colors[4 * t + 3], 1.0f);
  }
  EXPECT_TRUE(m.vertex_colors.empty());
}

TEST(IoOff, PolygonNumberingIsFileOrder) {
  // pentagon (3 triangles) then triangle (1) then quad (2): 6 triangles in that order.
  MeshData m = parse(
      "OFF\n7 3 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 5 0\n6 6 0\n"
      "5 0 1 2 3 4\n3 4 5 6\n4 0 4 6 5\n");
  ASSERT_EQ(m.num_simplices(), 6);
  EXPECT_EQ(S(m, 2, 0), 0);
  EXPECT_EQ(S(m, 2, 1), 3);
  EXPECT_EQ(S(m, 2, 2), 4);
  EXPECT_EQ(S(m, 3, 0), 4);
  EXPECT_EQ(S(m, 3, 1), 5);
  EXPECT_EQ(S(m, 5, 1), 6);
  EXPECT_EQ(S(m, 5, 2), 5);
}

TEST(IoOff, CommentsAndFloatColoursAndIndexColours) {
  MeshData m = parse(
      "# header comment\nOFF # trailing\n3 2 0\n0 0 0 # v0\n1 0 0\n0 1 0\n"
      "3 0 1 2 0.5 0.25 0 1\n3 0 2 1 7\n");
  ASSERT_EQ(m.num_simplices(), 2);
  ASSERT_EQ(m.simplex_colors.size(), 8u);
  EXPECT_FLOAT_EQ(m.simplex_colors[0], 0.5f);
  EXPECT_FLOAT_EQ(m.simplex_colors[1], 0.25f);
  // Index colour: some opaque palette entry, not the default white.
  EXPECT_FLOAT_EQ(m.simplex_colors[7], 1.0f);
  EXPECT_FALSE(m.simplex_colors[4] == 1.0f && m.simplex_colors[5] == 1.0f &&
               m.simplex_colors[6] == 1.0f);
}

TEST(IoOff, CoffNoffStoffCnoffVertexLayouts) {
  // COFF: x y z r g b a
  MeshData c = parse("COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 0.5\n3 0 1 2\n");
  ASSERT_EQ(c.vertex_colors.size(), 12u);
  EXPECT_FLOAT_EQ(c.vertex_colors[11], 0.5f);
  EXPECT_EQ(P(c, 2, 1), 1.0);
  // NOFF: x y z nx ny nz (normals skipped)
  MeshData n = parse("NOFF\n3 1 0\n0 0 0 0 0 1\n2 0 0 0 0 1\n0 3 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(P(n, 1, 0), 2.0);
  EXPECT_EQ(P(n, 2, 1), 3.0);
  // CNOFF: position, normal, colour
  MeshData cn = parse(
      "CNOFF\n3 1 0\n0 0 0 0 0 1 1 0 0 1\n2 0 0 0 0 1 0 1 0 1\n"
      "0 3 0 0 0 1 0 0 1 0.25\n3 0 1 2\n");
  EXPECT_EQ(P(cn, 2, 1), 3.0);
  EXPECT_FLOAT_EQ(cn.vertex_colors[11], 0.25f);
  // STOFF: position then s t
  MeshData st = parse("STOFF\n3 1 0\n0 0 0 0.1 0.2\n4 0 0 0.3 0.4\n0 5 0 0.5 0.6\n3 0 1 2\n");
  EXPECT_EQ(P(st, 1, 0), 4.0);
  EXPECT_EQ(P(st, 2, 1), 5.0);
}

TEST(IoOff, FourOffEuclideanByDefaultHomogeneousOnRequest) {
  const std::string t = "4OFF\n3 1 0\n2 0 0 2\n0 4 0 2\n0 0 6 2\n3 0 1 2\n";
  MeshData e = parse(t);
  EXPECT_EQ(e.N, 4);
  EXPECT_EQ(P(e, 0, 3), 2.0);
  ReadOptions h;
  h.homogeneous_4off = true;
  MeshData m = parse(t, "mem.off", h);
  EXPECT_EQ(m.N, 3);
  EXPECT_EQ(P(m, 0, 0), 1.0);
  EXPECT_EQ(P(m, 1, 1), 2.0);
  EXPECT_EQ(P(m, 2, 2), 3.0);
  expect_error("4OFF\n3 1 0\n1 0 0 0\n0 1 0 1\n0 0 1 1\n3 0 1 2\n", "h.off", 3,
               "homogeneous coordinate is 0", h);
}

TEST(IoOff, NOffAndFourNOffHomogeneousFirst) {
  MeshData m = parse("nOFF\n5\n3 1 0\n1 2 3 4 5\n0 0 0 0 1\n0 0 0 1 0\n3 0 1 2\n");
  EXPECT_EQ(m.N, 5);
  EXPECT_EQ(P(m, 0, 4), 5.0);
  // 4nOFF dimension 3: 4 numbers per vertex, divisor first.
  MeshData h = parse("4nOFF\n3\n3 1 0\n2 2 4 6\n1 1 0 0\n4 0 4 0\n3 0 1 2\n");
  EXPECT_EQ(h.N, 3);
  EXPECT_EQ(P(h, 0, 0), 1.0);
  EXPECT_EQ(P(h, 0, 1), 2.0);
  EXPECT_EQ(P(h, 0, 2), 3.0);
  EXPECT_EQ(P(h, 2, 1), 1.0);
}

TEST(IoOff, BinaryBigEndian) {
  std::string s = "OFF BINARY\n";
  auto i32 = [&](int32_t v) {
    uint32_t u = uint32_t(v);
    for (int k = 3; k >= 0; --k) s.push_back(char((u >> (8 * k)) & 0xff));
  };
  auto f32 = [&](float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    i32(int32_t(u));
  };
  i32(4), i32(2), i32(0);
  float xyz[4][3] = {{0, 0, 0}, {1.5f, 0, 0}, {0, 2.5f, 0}, {0, 0, -3}};
  for (auto& v : xyz)
    for (float c : v) f32(c);
  i32(3), i32(0), i32(1), i32(2), i32(0);
  i32(3), i32(0), i32(2), i32(3), i32(4), f32(0.5f), f32(0.5f), f32(0.5f), f32(1);
  MeshData m = parse(s, "bin.off");
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_simplices(), 2);
  EXPECT_EQ(P(m, 1, 0), 1.5);
  EXPECT_EQ(P(m, 3, 2), -3.0);
  EXPECT_EQ(S(m, 1, 2), 3);
  ASSERT_EQ(m.simplex_colors.size(), 8u);
  EXPECT_FLOAT_EQ(m.simplex_colors[0], 1.0f);  // default for the face without colour
  EXPECT_FLOAT_EQ(m.simplex_colors[4], 0.5f);
  // Truncated: drop the last 8 bytes.
  expect_error(s.substr(0, s.size() - 8), "bin.off", 1, "unexpected end of data");
  // One colour value is a colour-map index: a whole number, else refused with its value
  // (1e35 once reached an undefined float-to-integer conversion: CI fuzz run, fuzz_off).
  const std::string head = s.substr(0, s.size() - 4 * 9);  // up to the second face
  for (const auto& [index, ok] : std::vector<std::pair<float, bool>>{{7.0f, true},
                                                                     {-2.0f, true},
                                                                     {1e35f, false},
                                                                     {2.5f, false},
                                                                     {NAN, false},
                                                                     {INFINITY, false}}) {
    s = head;
    i32(3), i32(0), i32(2), i32(3), i32(1), f32(index);
    if (ok) {
      EXPECT_EQ(parse(s, "bin.off").simplex_colors.size(), 8u) << index;
    } else {
      expect_error(s, "bin.off", 1, "is not a whole number in range");
    }
  }
}

TEST(IoOff, Errors) {
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "t.off", 6, "unexpected end of file");
  expect_error("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "t.off", 4, "bad number 'x'");
  expect_error("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "t.off", 4, "non-finite");
  expect_error("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "t.off", 4, "non-finite");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "t.off", 6,
               "vertex index 3 out of range");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "t.off", 6,
               "vertex index -1 out of range");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "t.off", 6,
               "a polygon needs at least 3");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", "t.off", 6, "repeats vertex 1");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.5 0.5\n", "t.off", 6,
               "2 values after the face");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "t.off", 7,
               "after the end of the object");
  expect_error("OFFF\n", "t.off", 1, "unrecognised file format: first token 'OFFF'");
  expect_error("LIST OFFF\n", "t.off", 1, "unknown keyword 'OFFF'");
  expect_error("nOFF\n99\n3 1 0\n", "t.off", 2, "dimension 99 out of range");
  // A header announcing far more than the file holds is refused before allocating.
  expect_error("OFF\n2000000000 1 0\n0 0 0\n", "big.off", 2, "header announces 2000000000 vertex");
  expect_error("OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "big.off", 2, "face");
  expect_error("OFF\n3000000000 1 0\n", "big.off", 2, "exceeds 2^31-1");
  expect_error("OFF\n-3 1 0\n", "big.off", 2, "negative vertex count");
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n", "t.off", 6,
               "file ends first");
  expect_error("", "empty.off", 0, "empty file");
  expect_error("OFF BINARY\n\x00\x00", "b.off", 1, "unexpected end of data");
}

// ---------------------------------------------------------------- MESH family

TEST(IoMesh, GridTriangulationAndWrapping) {
  // 3x2 grid, u fastest: vertex (u,v) = v*3+u. Quads (0,0),(1,0) -> 4 triangles.
  const std::string grid = "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n";
  MeshData m = parse("MESH\n3 2\n" + grid, "g.mesh");
  EXPECT_EQ(m.num_vertices(), 6);
  ASSERT_EQ(m.num_simplices(), 4);
  // quad (0,0): a=0 b=1 c=4 d=3 -> (0 1 4), (0 4 3)
  EXPECT_EQ(S(m, 0, 0), 0);
  EXPECT_EQ(S(m, 0, 1), 1);
  EXPECT_EQ(S(m, 0, 2), 4);
  EXPECT_EQ(S(m, 1, 1), 4);
  EXPECT_EQ(S(m, 1, 2), 3);
  // u-wrapped: 3 quads per row, the last one joining column 2 to column 0.
  MeshData u = parse("uMESH\n3 2\n" + grid, "g.mesh");
  ASSERT_EQ(u.num_simplices(), 6);
  EXPECT_EQ(S(u, 4, 0), 2);
  EXPECT_EQ(S(u, 4, 1), 0);
  EXPECT_EQ(S(u, 4, 2), 3);
  // uv-wrapped 3x3: a closed torus, 9 quads = 18 triangles, chi = 9 - 27 + 18 = 0.
  MeshData t = parse("uvMESH\n3 3\n" + grid + "0 2 0\n1 2 0\n2 2 0\n", "g.mesh");
  EXPECT_EQ(t.num_simplices(), 18);
  expect_error("uMESH\n2 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "w.mesh", 2, "at least 3 columns");
}

TEST(IoMesh, ZColourFourAndNVariants) {
  // ZMESH: only z given; x, y are the u, v indices.
  MeshData z = parse("ZMESH\n2 2\n5\n6\n7\n8\n", "z.mesh");
  EXPECT_EQ(P(z, 3, 0), 1.0);
  EXPECT_EQ(P(z, 3, 1), 1.0);
  EXPECT_EQ(P(z, 3, 2), 8.0);
  EXPECT_EQ(P(z, 1, 0), 1.0);
  EXPECT_EQ(P(z, 1, 1), 0.0);
  // CMESH keeps per-vertex RGBA.
  MeshData c =
      parse("CMESH\n2 2\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n1 1 0 1 1 1 0.5\n", "c.mesh");
  ASSERT_EQ(c.vertex_colors.size(), 16u);
  EXPECT_FLOAT_EQ(c.vertex_colors[15], 0.5f);
  // 4MESH: 4 Euclidean coordinates.
  MeshData f = parse("4MESH\n2 2\n0 0 0 1\n1 0 0 1\n0 1 0 1\n1 1 0 7\n", "f.mesh");
  EXPECT_EQ(f.N, 4);
  EXPECT_EQ(P(f, 3, 3), 7.0);
  // nMESH 5 and C4MESH combinations.
  MeshData n = parse("nMESH 5\n2 2\n1 2 3 4 5\n0 0 0 0 0\n0 0 0 0 1\n0 0 0 1 0\n", "n.mesh");
  EXPECT_EQ(n.N, 5);
  EXPECT_EQ(P(n, 0, 4), 5.0);
  MeshData c4 = parse(
      "C4MESH\n2 2\n0 0 0 1 1 0 0 1\n1 0 0 1 1 0 0 1\n0 1 0 1 1 0 0 1\n"
      "1 1 0 1 0 0 1 1\n",
      "c4.mesh");
  EXPECT_EQ(c4.N, 4);
  EXPECT_FLOAT_EQ(c4.vertex_colors[14], 1.0f);
  expect_error("MESH\n2 2\n0.5 0.5 0.5\n1.5 0.5 0.5\n0.5 1.5 0.5\n", "t.mesh", 6,
               "unexpected end of file");
  expect_error("MESH\n100000 100000\n0 0 0\n", "t.mesh", 2, "exceeds 2^31-1");
  expect_error("MESH\n1000 1000\n0 0 0\n", "t.mesh", 2, "header announces 1000000 MESH vertex");
  expect_error("MESH BINARY\n", "t.mesh", 1, "binary MESH is not supported");
}

// ---------------------------------------------------------------- SKEL and VECT

TEST(IoSkelVect, SkelPolylinesBecomeSegments) {
  MeshData m = parse("SKEL\n4 2\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 1 0 0 1\n2 3 0\n", "s.skel");
  EXPECT_EQ(m.K, 1);
  ASSERT_EQ(m.num_simplices(), 4);
  EXPECT_EQ(S(m, 2, 0), 2);
  EXPECT_EQ(S(m, 2, 1), 3);
  EXPECT_EQ(S(m, 3, 0), 3);
  EXPECT_EQ(S(m, 3, 1), 0);
  ASSERT_EQ(m.simplex_colors.size(), 16u);
  EXPECT_FLOAT_EQ(m.simplex_colors[0], 1.0f);
  EXPECT_FLOAT_EQ(m.simplex_colors[1], 0.0f);
  MeshData n = parse("nSKEL 4\n2 1\n0 0 0 0\n1 1 1 1\n2 0 1\n", "n.skel");
  EXPECT_EQ(n.N, 4);
  EXPECT_EQ(n.num_simplices(), 1);
  expect_error("SKEL\n2 1\n0 0 0\n1 1 1\n2 0 0\n", "s.skel", 5, "repeats vertex 0");
  expect_error("SKEL\n2 1\n0 0 0\n1 1 1\n2 0 2\n", "s.skel", 5, "vertex index 2 out of range");
}

TEST(IoSkelVect, VectOpenClosedAndColours) {
  // Polyline A open with 3 vertices (2 segments), B closed with 3 (3 segments), C a point.
  MeshData m = parse(
      "VECT\n3 7 2\n3 -3 1\n1 0 1\n"
      "0 0 0  1 0 0  2 0 0\n"
      "0 1 0  1 1 0  0 2 0\n"
      "5 5 5\n"
      "1 0 0 1\n0 0 1 1\n",
      "v.vect");
  EXPECT_EQ(m.K, 1);
  EXPECT_EQ(m.num_vertices(), 7);
  ASSERT_EQ(m.num_simplices(), 5);
  EXPECT_EQ(S(m, 4, 0), 5);  // closing segment of B: last -> first
  EXPECT_EQ(S(m, 4, 1), 3);
  ASSERT_EQ(m.simplex_colors.size(), 20u);
  EXPECT_FLOAT_EQ(m.simplex_colors[0], 1.0f);  // A red
  EXPECT_FLOAT_EQ(m.simplex_colors[8], 1.0f);  // B inherits red (no colour of its own)
  ASSERT_EQ(m.vertex_colors.size(), 28u);
  EXPECT_FLOAT_EQ(m.vertex_colors[6 * 4 + 2], 1.0f);  // C blue
  MeshData f = parse("4VECT\n1 3 0\n-3\n0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n", "t.vect");
  EXPECT_EQ(f.N, 4);
  EXPECT_EQ(f.num_simplices(), 3);
  expect_error("VECT\n1 3 0\n2\n0\n0 0 0 1 0 0 0 1 0\n", "v.vect", 3, "add up to 2, header says 3");
  expect_error("VECT\n1 2 3\n2\n3\n0 0 0 1 0 0\n1 0 0 1\n1 0 0 1\n1 0 0 1\n", "v.vect", 4,
               "has 3 colours");
  expect_error("VECT\n1 2 0\n0\n0\n0 0 0 1 0 0\n", "v.vect", 3, "vertex count 0");
}

// ---------------------------------------------------------------- LIST and includes

TEST(IoList, IncludesAppearanceAndBraces) {
  MeshData m = read_mesh(kData + "scene.list");
  EXPECT_EQ(m.K, 2);
  EXPECT_EQ(m.num_vertices(), 7);
  ASSERT_EQ(m.num_simplices(), 3);
  // The second child's triangle refers to its own vertices, shifted by 4.
  EXPECT_EQ(S(m, 2, 0), 4);
  EXPECT_EQ(S(m, 2, 2), 6);
  EXPECT_EQ(P(m, 6, 2), 1.0);
  // Colours: the square's red is kept, the inline triangle gets the default.
  ASSERT_EQ(m.simplex_colors.size(), 12u);
  EXPECT_FLOAT_EQ(m.simplex_colors[1], 0.0f);
  EXPECT_FLOAT_EQ(m.simplex_colors[9], 1.0f);
}

TEST(IoList, IncludeLoopIsReported) {
  try {
    read_mesh(kData + "loop_a.list");
    ADD_FAILURE() << "include loop not detected";
  } catch (const ParseError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("include loop"), std::string::npos) << msg;
    EXPECT_NE(msg.find("loop_b.list:3:"), std::string::npos) << msg;
  }
}

TEST(IoList, MixedDimensionsPolicy) {
  std::vector<std::string> warnings;
  ReadOptions o;
  o.warnings = &warnings;
  MeshData m = read_mesh(kData + "mixed.list", o);
  EXPECT_EQ(m.K, 2);
  EXPECT_EQ(m.N, 4);
  EXPECT_EQ(m.num_simplices(), 2);
  EXPECT_EQ(m.num_vertices(), 6);  // the curve's vertices stay (unused)
  EXPECT_EQ(P(m, 2, 3), 0.0);      // square padded with zeros
  EXPECT_EQ(P(m, 5, 3), 1.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dropped 1 simplices of dimension 1"), std::string::npos)
      << warnings[0];
}

TEST(IoList, Errors) {
  expect_error("LIST\n{ < no-such-file.off }\n", "/tmp/x.list", 2,
               "cannot include 'no-such-file.off'");
  expect_error("{ OFF 3 1 0 0 0 0 1 0 0 0 1 0 3 0 1 2 \n", "b.off", 2, "'}' closing the object");
  expect_error("appearance { shading smooth\nOFF\n", "a.off", 1, "unterminated appearance");
  expect_error("INST transform { 1 0 0 0 }\n", "i.off", 1, "INST' is not supported");
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += "{ ";
  expect_error(deep, "deep.off", 1, "nested deeper than");
}

// ---------------------------------------------------------------- OBJ

TEST(IoObj, CornerFormsNegativeIndicesAndLines) {
  MeshData m = read_mesh(kData + "triangle.obj");
  EXPECT_EQ(m.K, 2);
  EXPECT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_simplices(), 2);
  EXPECT_EQ(S(m, 1, 0), 0);  // -4 of 4 -> vertex 0
  EXPECT_EQ(S(m, 1, 1), 2);
  EXPECT_EQ(S(m, 1, 2), 3);
  MeshData l = parse("v 0 0 0 0\nv 1 0 0 0\nv 1 1 0 2\nl 1 2 3\n", "c.obj");
  EXPECT_EQ(l.K, 1);
  EXPECT_EQ(l.N, 4);
  EXPECT_EQ(l.num_simplices(), 2);
  EXPECT_EQ(P(l, 2, 3), 2.0);
  MeshData col = parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n", "c.obj");
  ASSERT_EQ(col.vertex_colors.size(), 12u);
  EXPECT_FLOAT_EQ(col.vertex_colors[5], 1.0f);
  EXPECT_EQ(col.N, 3);
}

TEST(IoObj, Errors) {
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "e.obj", 4,
               "vertex reference 4 out of range");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "e.obj", 4,
               "vertex reference 0 out of range");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -4 2\n", "e.obj", 4,
               "vertex reference -4 out of range");
  expect_error("v 0 0 0\nv 1 0 0\nf 1 2\n", "e.obj", 3, "a polygon needs at least 3");
  expect_error("v 0 0 0\nv 1 0\n", "e.obj", 2, "but the first one had 3");
  expect_error("v 0 0 0\nv 1 0 nan\n", "e.obj", 2, "non-finite");
  expect_error("v 0 0 0\nbogus 1 2\n", "e.obj", 2, "unknown OBJ statement 'bogus'");
  expect_error("v 0 0 0\nv 1 0 0\nf 1 x 2\n", "e.obj", 3, "bad vertex reference 'x'");
}

// ---------------------------------------------------------------- PLY

TEST(IoPly, AsciiWithColoursAndSkippedProperty) {
  MeshData m = read_mesh(kData + "tri.ply");
  EXPECT_EQ(m.N, 3);
  EXPECT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_simplices(), 3);
  EXPECT_EQ(S(m, 2, 0), 0);
  EXPECT_EQ(S(m, 2, 2), 3);
  ASSERT_EQ(m.vertex_colors.size(), 16u);
  EXPECT_FLOAT_EQ(m.vertex_colors[4 + 1], 1.0f);
  EXPECT_FLOAT_EQ(m.vertex_colors[3], 1.0f);  // no alpha property -> opaque
  EXPECT_EQ(P(m, 2, 1), 1.0);
}

TEST(IoPly, BinaryBigEndianFourDimensionsAndListTypes) {
  std::string s =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nproperty double w\nproperty short tag\n"
      "element face 1\nproperty list ushort uint vertex_indices\nend_header\n";
  auto be = [&](const void* p, int n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (int i = n - 1; i >= 0; --i) s.push_back(char(b[i]));  // host is little-endian
  };
  double v[3][4] = {{0, 0, 0, 0.5}, {1, 0, 0, 0.25}, {0, 1, 0, -1}};
  for (auto& row : v) {
    for (double c : row) be(&c, 8);
    int16_t tag = 7;
    be(&tag, 2);
  }
  uint16_t n = 3;
  be(&n, 2);
  for (uint32_t i : {2u, 1u, 0u}) be(&i, 4);
  MeshData m = parse(s, "b.ply");
  EXPECT_EQ(m.N, 4);
  ASSERT_EQ(m.num_simplices(), 1);
  EXPECT_EQ(S(m, 0, 0), 2);
  EXPECT_EQ(P(m, 2, 3), -1.0);
  EXPECT_EQ(P(m, 1, 3), 0.25);
  expect_error(s.substr(0, s.size() - 3), "b.ply", 11, "unexpected end of data");
}

TEST(IoPly, Errors) {
  const std::string h =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  expect_error(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "e.ply", 13, "vertex index 5 out of range");
  expect_error(h + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "e.ply", 13, "a polygon needs at least 3");
  expect_error(h + "0.5 0.5 0.5\n1.5 0.5 0.5\n", "e.ply", 12, "unexpected end of file");
  expect_error(
      "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
      "end_header\n0 0\n",
      "e.ply", 3, "header announces 1000000000");
  expect_error(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\n"
      "end_header\n0 0\n",
      "e.ply", 3, "property 1 missing");
  expect_error("ply\nformat ascii 2.0\n", "e.ply", 2, "unsupported PLY version");
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float64x x\n", "e.ply", 4,
               "unknown property type");
}

// ---------------------------------------------------------------- MEDIT

TEST(IoMedit, TetrahedraKeptTrianglesSkipped) {
  std::vector<std::string> warnings;
  ReadOptions o;
  o.warnings = &warnings;
  MeshData m = read_mesh(kData + "tet.mesh", o);
  EXPECT_EQ(m.N, 3);
  EXPECT_EQ(m.K, 3);
  EXPECT_EQ(m.num_vertices(), 5);
  ASSERT_EQ(m.num_simplices(), 2);
  EXPECT_EQ(S(m, 1, 0), 1);  // 1-based "2 3 4 5" -> 1 2 3 4
  EXPECT_EQ(S(m, 1, 3), 4);
  EXPECT_EQ(P(m, 4, 2), 1.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("skipped 1 simplices of dimension 2"), std::string::npos)
      << warnings[0];
}

TEST(IoMedit, Errors) {
  const std::string h = "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 1 1 0\n";
  expect_error(h + "Edges\n1\n1 3 0\nEnd\n", "e.mesh", 9, "vertex index 3 out of range [1, 2]");
  expect_error(h + "Edges\n1\n0 1 0\nEnd\n", "e.mesh", 9, "1-based");
  expect_error(h + "Edges\n1\n1 2 0\n", "e.mesh", 10, "missing End");
  expect_error(h + "Wombats\n1\nEnd\n", "e.mesh", 7, "unknown MEDIT keyword 'Wombats'");
  expect_error("MeshVersionFormatted 1\nDimension 3\nVertices\n900000000\n0 0 0 0\n", "e.mesh", 4,
               "header announces 900000000");
}

// ---------------------------------------------------------------- .swc

TEST(IoSwc, ReadsTetrahedraInR4) {
  MeshData m = parse(
      "SPACEWALK-COMPLEX 1\n4 3\n5 2\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
      "-1 -1 -1 -1\n0 1 2 3\n0 1 2 4\n",
      "t.swc");
  EXPECT_EQ(m.N, 4);
  EXPECT_EQ(m.K, 3);
  EXPECT_EQ(m.num_simplices(), 2);
  EXPECT_EQ(S(m, 1, 3), 4);
  EXPECT_EQ(P(m, 4, 3), -1.0);
  expect_error("SPACEWALK-COMPLEX 1\n4 4\n", "t.swc", 2, "K=4 out of range");
  expect_error("SPACEWALK-COMPLEX 2\n", "t.swc", 1, "version 2");
  expect_error("SPACEWALK-COMPLEX 1\n3 1\n2 1\n0 0 0\n1 1 1\n0 2\n", "t.swc", 6,
               "vertex index 2 out of range");
  expect_error("SPACEWALK-COMPLEX 1\n3 1\n2 1\n0 0 0\n1 1 1\n0 1\nFOO\n", "t.swc", 7,
               "unknown section 'FOO'");
  expect_error("SPACEWALK-COMPLEX 1\n3 1\n200000000 1\n0 0 0\n", "t.swc", 3, "header announces");
}

TEST(IoDispatch, UnknownFormatAndMissingFile) {
  expect_error("hello world\n", "x.dat", 1, "unrecognised file format: first token 'hello'");
  try {
    read_mesh("/nonexistent/dir/file.off");
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/file.off: cannot open"),
              std::string::npos)
        << e.what();
  }
}
