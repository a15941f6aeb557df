// STL, ASCII and binary: a closed tetrahedron reads closed (shared corners are one vertex),
// both encodings give the same mesh, and damaged files are refused with file, line or size.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/topology.hpp>

#include <gtest/gtest.h>

#include "io_support.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace {

using sw::test::expect_parse_error;

const std::string kData = std::string(SPACEWALK_TEST_DIR) + "/data/io/";

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(IoStl, AsciiAndBinaryTetrahedraAreTheSameClosedSphere) {
  for (const char* f : {"tetra.stl", "tetra-binary.stl"}) {
    SCOPED_TRACE(f);
    const sw::MeshData m = sw::io::read_mesh(kData + f);
    EXPECT_EQ(m.N, 3);
    EXPECT_EQ(m.K, 2);
    EXPECT_EQ(m.num_vertices(), 4);  // 12 corners, 4 points
    EXPECT_EQ(m.num_simplices(), 4);
    const auto c = sw::SimplicialComplex::build(m);
    const auto t = sw::compute_topology(c);
    EXPECT_EQ(t.euler_characteristic, 2);
    EXPECT_EQ(t.boundary_facets, 0);
    EXPECT_TRUE(t.orientable);
  }
  const auto a = sw::io::read_mesh(kData + "tetra.stl");
  const auto b = sw::io::read_mesh(kData + "tetra-binary.stl");
  EXPECT_EQ(a.positions, b.positions);  // the corners are small integers: exact in float32
  EXPECT_EQ(a.simplices, b.simplices);
}

TEST(IoStl, BinaryIsRecognisedBySizeEvenWithASolidHeader) {
  std::string b = slurp(kData + "tetra-binary.stl");
  ASSERT_EQ(b.size(), 84u + 50u * 4u);
  b.replace(0, 5, "solid");
  EXPECT_EQ(sw::io::read_mesh_from_memory(b, "x.bin").num_simplices(), 4);
  // Truncated: the size no longer matches the count, and the message says what it should be.
  expect_parse_error(b.substr(0, b.size() - 7), "t.stl", 0, "must be 284 bytes");
}

TEST(IoStl, DamagedAsciiNamesTheLine) {
  const std::string good = slurp(kData + "tetra.stl");
  std::string bad = good;
  bad.replace(bad.find("vertex 0 1 0"), 12, "vertex 0 x 0");
  expect_parse_error(bad, "t.stl", 5, "vertex coordinate");
  expect_parse_error("solid s\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n", "t.stl", -1,
                     "vertex");
  expect_parse_error("solid s\nendsolid s\n", "t.stl", 0, "no (non-degenerate) triangle");
  expect_parse_error("solid s\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\n", "t.stl", 4,
                     "vertex coordinate");
}
