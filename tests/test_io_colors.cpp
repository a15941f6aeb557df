// Colour policy shared by every reader: components clamped to [0, 1].
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

using namespace sw;

namespace {
void expect_in_unit_range(const std::vector<float>& c) {
  ASSERT_FALSE(c.empty());
  for (float x : c) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LE(x, 1.0f);
  }
}
}  // namespace

TEST(IoColors, PlyFloatColourTooLargeForAFloatIsClamped) {
  const char* ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty float red\nproperty float green\nproperty float blue\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 1e39 0.5 -3\n1 0 0 0 0 0\n0 1 0 1 1 1\n3 0 1 2\n";
  MeshData m = io::read_mesh_from_memory(ply, "c.ply");
  expect_in_unit_range(m.vertex_colors);
  EXPECT_FLOAT_EQ(m.vertex_colors[0], 1.0f);
  EXPECT_FLOAT_EQ(m.vertex_colors[1], 0.5f);
  EXPECT_FLOAT_EQ(m.vertex_colors[2], 0.0f);
}

TEST(IoColors, OffFaceColourAboveOneIsClamped) {
  MeshData m = io::read_mesh_from_memory(
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 2.5 0.25 0.5 1\n", "c.off");
  expect_in_unit_range(m.simplex_colors);
  EXPECT_FLOAT_EQ(m.simplex_colors[0], 1.0f);
  EXPECT_FLOAT_EQ(m.simplex_colors[1], 0.25f);
}
