// SPDX-License-Identifier: GPL-3.0-or-later
// SharedEdgeLines on hand-made triangle sets: the chains, their order and their pairs.
#include "jointmesh/outputs/SharedEdgeLines.h"

#include <gtest/gtest.h>

namespace jointmesh {
namespace {

// Joint 5 above the line 0-1-2 (triangles to nodes 3, 4), joint 2 below (to nodes 5, 6): one
// chain 0-1-2 for the pair (2, 5), whatever the triangles' order and orientation.
TEST(SharedEdgeLines, OneChainAlongAStrip) {
  const std::vector<std::array<int, 3>> triangles = {{1, 2, 4}, {0, 1, 3}, {1, 4, 3}, {1, 0, 5}, {2, 1, 6}};
  const std::vector<int> joints = {5, 5, 5, 2, 2};
  const std::vector<IntersectionLine> lines = SharedEdgeLines(triangles, joints);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].jointIdA, 2);
  EXPECT_EQ(lines[0].jointIdB, 5);
  EXPECT_EQ(lines[0].nodes, (std::vector<int>{0, 1, 2}));
}

// Three joints on one edge 0-1 (a book of three pages): each pair has the edge. A joint's own
// interior edge (1-2 of joint 1) is no line.
TEST(SharedEdgeLines, EdgeOfThreeJoints) {
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 2}, {2, 1, 5}, {0, 1, 3}, {1, 0, 4}};
  const std::vector<int> joints = {1, 1, 2, 3};
  const std::vector<IntersectionLine> lines = SharedEdgeLines(triangles, joints);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(std::make_pair(lines[0].jointIdA, lines[0].jointIdB), std::make_pair(1, 2));
  EXPECT_EQ(std::make_pair(lines[1].jointIdA, lines[1].jointIdB), std::make_pair(1, 3));
  EXPECT_EQ(std::make_pair(lines[2].jointIdA, lines[2].jointIdB), std::make_pair(2, 3));
  for (const IntersectionLine& line : lines) EXPECT_EQ(line.nodes, (std::vector<int>{0, 1}));
}

// A closed loop (a joint 1 square 0-1-2-3 with a joint 2 rim around it) starts at its smallest
// node and ends there; a Paper-like mesh (no shared node) has no line.
TEST(SharedEdgeLines, LoopAndNoSharedNodes) {
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 1},
                                                     {1, 5, 2}, {2, 6, 3}, {3, 7, 0}};
  const std::vector<int> joints = {1, 1, 2, 2, 2, 2};
  const std::vector<IntersectionLine> lines = SharedEdgeLines(triangles, joints);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].nodes, (std::vector<int>{0, 1, 2, 3, 0}));
  EXPECT_TRUE(SharedEdgeLines({{0, 1, 2}, {3, 4, 5}}, {1, 2}).empty());
  EXPECT_THROW(SharedEdgeLines({{0, 1, 2}}, {}), JointMeshError);
}

}  // namespace
}  // namespace jointmesh
