// SPDX-License-Identifier: GPL-3.0-or-later
// The interior counts (E3 and hexagonal) with hand-computed values.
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

}  // namespace
}  // namespace jointmesh
