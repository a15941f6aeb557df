// core/: the flat point list the walkers return their paths in (PointArray).
#include <spacewalk/core/point_array.hpp>

#include <gtest/gtest.h>

#include <numeric>

using sw::ArgumentError;
using sw::PointArray;
using sw::Vec;

TEST(PointArray, StoresPointsContiguouslyInOrder) {
  PointArray a(3);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.size(), 0u);
  for (int k = 0; k < 100; ++k) a.push_back(Vec::LinSpaced(3, 3 * k, 3 * k + 2));
  ASSERT_EQ(a.size(), 100u);
  EXPECT_EQ(a.dimension(), 3);
  // Point k is coordinates 3k, 3k+1, 3k+2 of one block.
  for (size_t i = 0; i < 300; ++i) EXPECT_EQ(a.data()[i], double(i));
  EXPECT_EQ(a[57], Vec::LinSpaced(3, 171, 173));
  EXPECT_EQ(a.front(), Vec::LinSpaced(3, 0, 2));
  EXPECT_EQ(a.back(), Vec::LinSpaced(3, 297, 299));
}

TEST(PointArray, IteratesLikeTheVectorsItReplaces) {
  PointArray a;
  EXPECT_EQ(a.dimension(), 0);
  std::vector<Vec> ref;
  for (int k = 0; k < 7; ++k) ref.push_back(Vec::Constant(5, 0.5 * k));
  for (const Vec& v : ref) a.push_back(v);
  EXPECT_EQ(a.dimension(), 5);  // fixed by the first point
  size_t k = 0;
  for (const auto& p : a) EXPECT_EQ(p, ref[k++]);
  EXPECT_EQ(k, ref.size());
  EXPECT_EQ(a.end() - a.begin(), 7);
  EXPECT_EQ(a.to_vectors(), ref);
  a[3](4) = -1;  // writable view into the block
  EXPECT_EQ(a.data()[3 * 5 + 4], -1);
}

TEST(PointArray, EmplaceBackAppendsAZeroPointToFillIn) {
  PointArray a(4);
  a.push_back(Vec::Ones(4));
  auto x = a.emplace_back();
  EXPECT_EQ(Vec(x), Vec::Zero(4));
  x += 2 * Vec::Ones(4);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1], Vec::Constant(4, 2));
  EXPECT_EQ(a[0], Vec::Ones(4));
  double* more = a.grow(3);  // three zero points to fill in, after the two
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(more, a.data() + 8);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(more[i], 0.0);
  more[11] = 7;
  EXPECT_EQ(a.back()(3), 7);
  EXPECT_EQ(a[1], Vec::Constant(4, 2));  // earlier points kept
}

TEST(PointArray, RefusesAPointOfAnotherDimension) {
  PointArray a(3);
  a.push_back(Vec::Zero(3));
  EXPECT_THROW(a.push_back(Vec::Zero(4)), ArgumentError);
  EXPECT_THROW(a.push_back(Vec::Zero(2)), ArgumentError);
  EXPECT_EQ(a.size(), 1u);  // nothing half-appended
  a.clear();
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.dimension(), 3);
}
