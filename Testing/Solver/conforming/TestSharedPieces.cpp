// SPDX-License-Identifier: GPL-3.0-or-later
// SharedPieces on a hand-made 1D discretisation: a piece on joint 0's boundary and inside joint 1
// (a T-junction) and on a polyline, split once for both joints at the midpoints.
#include "conforming/SharedPieces.h"

#include <gtest/gtest.h>

namespace jointmesh {
namespace {

// Global nodes 0 = (0, 0, 0), 1 = (2, 0, 0), 2 = (0, 1, 0), 3 = (2, 0, 1). Joint 0 has the
// triangle 0-1-2 as its boundary; joint 1 has the piece 1-0 inside (local order 1, 0, 3, in its
// own frame) and the boundary 1-3-0; the polyline runs 0 to 1.
Discretization1D MakeHand() {
  Discretization1D d;
  d.nodes = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0), Vec3(2, 0, 1)};
  d.onBoundary = {1, 1, 1, 1};
  d.onIntersection = {1, 1, 0, 0};
  d.isVertex = {1, 1, 1, 1};
  d.nodeSize = {0.4, 0.4, 0.4, 0.4};
  d.joints.resize(2);
  d.joints[0].nodes = {0, 1, 2};
  d.joints[0].nodes2d = {Vec2(0, 0), Vec2(2, 0), Vec2(0, 1)};
  d.joints[0].boundaryEdges = {{0, 1}, {1, 2}, {2, 0}};
  d.joints[1].nodes = {1, 0, 3};
  d.joints[1].nodes2d = {Vec2(0, 0), Vec2(0, 2), Vec2(1, 0)};
  d.joints[1].boundaryEdges = {{0, 2}, {2, 1}};
  d.joints[1].innerEdges = {{0, 1}};
  d.polylines.resize(1);
  d.polylines[0].nodes = {0, 1};
  return d;
}

TEST(SharedPieces, BoundaryPiecesAnotherJointHasAreShared) {
  const std::vector<std::vector<char>> shared = SharedBoundaryPieces(MakeHand());
  ASSERT_EQ(shared.size(), 2u);
  EXPECT_EQ(shared[0], (std::vector<char>{1, 0, 0}));  // 0-1 is joint 1's inner piece too
  EXPECT_EQ(shared[1], (std::vector<char>{0, 0}));
}

TEST(SharedPieces, RequestsAreOrderedSortedAndUnique) {
  std::vector<JointMesh> meshes(2);
  meshes[0].requests = {{1, 0}, {3, 2}};
  meshes[1].requests = {{0, 1}};
  EXPECT_EQ(CollectRequests(meshes), (std::vector<std::array<int, 2>>{{0, 1}, {2, 3}}));
}

TEST(SharedPieces, APieceIsSplitOnceForEveryJointThatHasIt) {
  Discretization1D d = MakeHand();
  std::vector<char> changed(2, 0);
  // {0, 1} is shared; {2, 3} is no piece of either joint and is skipped.
  EXPECT_EQ(SplitSharedPieces({{0, 1}, {2, 3}}, d, changed), 1u);
  EXPECT_EQ(changed, (std::vector<char>{1, 1}));
  ASSERT_EQ(d.nodes.size(), 5u);
  EXPECT_EQ(d.nodes[4], Vec3(1, 0, 0));
  EXPECT_EQ(d.onBoundary[4], 1);      // on joint 0's boundary
  EXPECT_EQ(d.onIntersection[4], 1);  // inside joint 1, and on the polyline
  EXPECT_EQ(d.isVertex[4], 0);
  EXPECT_DOUBLE_EQ(d.nodeSize[4], 1.0);  // half the piece
  // Joint 0: the new node at the midpoint of its own 2D ends, the piece cut in two.
  EXPECT_EQ(d.joints[0].nodes, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(d.joints[0].nodes2d[3], Vec2(1, 0));
  EXPECT_EQ(d.joints[0].boundaryEdges, (std::vector<std::array<int, 2>>{{0, 3}, {1, 2}, {2, 0}, {3, 1}}));
  // Joint 1: in its frame the piece runs (0, 0) to (0, 2).
  EXPECT_EQ(d.joints[1].nodes, (std::vector<int>{1, 0, 3, 4}));
  EXPECT_EQ(d.joints[1].nodes2d[3], Vec2(0, 1));
  EXPECT_EQ(d.joints[1].innerEdges, (std::vector<std::array<int, 2>>{{0, 3}, {3, 1}}));
  EXPECT_EQ(d.joints[1].boundaryEdges.size(), 2u);
  EXPECT_EQ(d.polylines[0].nodes, (std::vector<int>{0, 4, 1}));
}

}  // namespace
}  // namespace jointmesh
