// SPDX-License-Identifier: GPL-3.0-or-later
// UniqueEdges, the smoothing's edge list: what sorting every triangle side and removing
// duplicates gives.
#include "conforming/SmoothInterior.h"

#include <gtest/gtest.h>

namespace jointmesh {
namespace {

TEST(SmoothInterior, UniqueEdgesOfTwoTrianglesSharingOne) {
  std::vector<std::array<int, 2>> edges{{9, 9}};  // replaced
  UniqueEdges({{0, 1, 2}, {2, 1, 3}}, 4, edges);
  EXPECT_EQ(edges, (std::vector<std::array<int, 2>>{{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(SmoothInterior, UniqueEdgesSkipUnusedNodes) {
  // A fan around node 4 over nodes 0-3 (node 5 in no triangle): 4 spokes and 4 rim edges.
  std::vector<std::array<int, 2>> edges;
  UniqueEdges({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}, 6, edges);
  EXPECT_EQ(edges, (std::vector<std::array<int, 2>>{
                       {0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}));
  UniqueEdges({}, 6, edges);
  EXPECT_TRUE(edges.empty());
}

}  // namespace
}  // namespace jointmesh
