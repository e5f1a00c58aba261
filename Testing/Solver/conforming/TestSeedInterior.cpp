// SPDX-License-Identifier: GPL-3.0-or-later
// The interior counts (E3 and hexagonal) with hand-computed values; the seeding's clearance test.
#include "conforming/ConstraintGrid.h"
#include "conforming/SeedInterior.h"
#include "core/Constants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

TEST(SeedInterior, InteriorCounts) {
  // E3: ceil(S / (pi r^2) + n_b / 2) - n_b - n_i = ceil(10.5 + 2) - 4 - 2 = 7.
  EXPECT_EQ(InteriorCountOf(InteriorCount::E3, 10.5 * detail::kPi, 1.0, 4, 2), 7u);
  // r = 0.5: S / (pi r^2) = 42, ceil(42 + 3) - 6 - 1 = 38.
  EXPECT_EQ(InteriorCountOf(InteriorCount::E3, 10.5 * detail::kPi, 0.5, 6, 1), 38u);
  // Hexagonal: round(S / (2 sqrt 3 r^2) - n_b / 2 - n_i) = round(20.3 - 2 - 2) = 16.
  EXPECT_EQ(InteriorCountOf(InteriorCount::Hexagonal, 20.3 * 2 * std::sqrt(3.0), 1.0, 4, 2), 16u);
  // More 1D nodes than room: none.
  EXPECT_EQ(InteriorCountOf(InteriorCount::E3, 1.0, 1.0, 10, 0), 0u);
  EXPECT_EQ(InteriorCountOf(InteriorCount::Hexagonal, 1.0, 1.0, 10, 0), 0u);
}

TEST(SeedInterior, BoundaryNodesAreTheEndsOfBoundaryPieces) {
  JointNodes1D jn;
  jn.nodes = {7, 8, 9, 10, 11};
  jn.boundaryEdges = {{0, 1}, {1, 3}, {3, 0}};
  jn.innerEdges = {{2, 4}};
  EXPECT_EQ(BoundaryNodes(jn), (std::vector<char>{1, 1, 0, 1, 0}));
}

TEST(SeedInterior, ClearIsDistanceAtLeastTheClearance) {
  // The square [0, 4]^2 (boundary pieces) with the inner piece (1, 2)-(3, 2), cells 2r = 1.
  JointNodes1D jn;
  jn.nodes2d = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2}};
  jn.boundaryEdges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  jn.innerEdges = {{4, 5}};
  const ConstraintGrid edges(jn, Box2{{0, 0}, {4, 4}}, 0.5);
  // (2, 1): 1 from the inner piece and from the bottom edge; (2, 2.75): 0.75 from the inner one.
  EXPECT_DOUBLE_EQ(edges.Distance({2, 1}, 1.5), 1.0);
  EXPECT_TRUE(edges.Clear({2, 1}, 1.0));
  EXPECT_FALSE(edges.Clear({2, 1}, 1.0 + 1e-12));
  EXPECT_TRUE(edges.Clear({2, 2.75}, 0.75));
  EXPECT_FALSE(edges.Clear({2, 2.75}, 0.8));
  // Past the piece's end: (0.5, 2) is 0.5 from the end (1, 2) and from the left edge.
  EXPECT_FALSE(edges.Clear({0.5, 2}, 0.6));
  EXPECT_TRUE(edges.Clear({0.5, 2}, 0.5));
  // Every query of a 0.25-step raster agrees with Distance(p, d) >= d, for three clearances.
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j)
      for (double d : {0.3, 0.65, 1.2}) {
        const Vec2 p(0.25 * i, 0.25 * j);
        EXPECT_EQ(edges.Clear(p, d), edges.Distance(p, d) >= d) << p.transpose() << " " << d;
      }
}

}  // namespace
}  // namespace jointmesh
