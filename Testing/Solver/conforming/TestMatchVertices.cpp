// SPDX-License-Identifier: GPL-3.0-or-later
// MatchVertices: graph vertices of different joints within the tolerance are one id, the first
// occurrence keeps its position, across a cell boundary of the hash too.
#include "conforming/MatchVertices.h"

#include <gtest/gtest.h>

namespace jointmesh {
namespace {

JointGraph GraphOf(std::initializer_list<Vec3> vertices) {
  JointGraph g;
  g.vertices = vertices;
  return g;
}

TEST(MatchVertices, VerticesWithinTheToleranceAreOneNode) {
  PointMatcher matcher(1e-6);
  const std::vector<JointGraph> graphs = {GraphOf({Vec3(0, 0, 0), Vec3(1, 0, 0)}),
                                          GraphOf({Vec3(1 + 4e-7, 3e-7, 0), Vec3(2, 0, 0)}),
                                          GraphOf({Vec3(1 + 2e-6, 0, 0), Vec3(0, 0, -5e-7)})};
  const std::vector<std::vector<int>> ids = MatchVertices(graphs, matcher);
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_EQ(ids[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(ids[1], (std::vector<int>{1, 2}));  // 5e-7 from (1, 0, 0): matched
  EXPECT_EQ(ids[2], (std::vector<int>{3, 0}));  // 2e-6 from it: a new node; 5e-7 from the origin
  ASSERT_EQ(matcher.Points().size(), 4u);
  EXPECT_EQ(matcher.Points()[1], Vec3(1, 0, 0));  // the first occurrence's position, exactly
  EXPECT_EQ(matcher.Points()[3], Vec3(1 + 2e-6, 0, 0));
}

TEST(MatchVertices, MatchesAcrossACellBoundary) {
  // Cells of side 0.5: x = 0.49 and x = 0.51 lie in cells 0 and 1, 0.02 apart.
  PointMatcher matcher(0.5);
  const std::vector<JointGraph> graphs = {GraphOf({Vec3(0.49, 0, 0)}), GraphOf({Vec3(0.51, -0.01, 0.01)}),
                                          GraphOf({Vec3(1.2, 0, 0)})};
  const std::vector<std::vector<int>> ids = MatchVertices(graphs, matcher);
  EXPECT_EQ(ids[1][0], 0);
  EXPECT_EQ(ids[2][0], 1);                       // 0.71 from the first: beyond the tolerance
  EXPECT_EQ(matcher.Find(Vec3(0.99, 0, 0)), 0);  // 0.5 from (0.49, 0, 0): within (<=)
  EXPECT_EQ(matcher.Find(Vec3(-0.2, 0, 0.6)), -1);
}

// Issue 17: cell indices of coordinates near 1e154-1e308 overflowed (UBSan: signed overflow in
// the cell key). Clamped now: far points still match themselves and only themselves.
TEST(MatchVertices, HugeCoordinatesMatchByDistance) {
  PointMatcher matcher(1e-6);
  const int a = matcher.Insert(Vec3(1e308, -1e308, 0));
  const int b = matcher.Insert(Vec3(1e300, -1e300, 1e154));
  const int c = matcher.Insert(Vec3(0, 0, 0));
  EXPECT_EQ(matcher.Find(Vec3(1e308, -1e308, 0)), a);
  EXPECT_EQ(matcher.Find(Vec3(1e300, -1e300, 1e154)), b);
  EXPECT_EQ(matcher.Find(Vec3(0, 0, 5e-7)), c);
  EXPECT_EQ(matcher.Find(Vec3(1e307, -1e308, 0)), -1);
}

}  // namespace
}  // namespace jointmesh
