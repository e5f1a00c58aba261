// SPDX-License-Identifier: GPL-3.0-or-later
// ImproveStars and SignedQuality on hand-made stars.
#include "conforming/ImproveStars.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

TEST(ImproveStars, SignedQualityOfKnownTriangles) {
  EXPECT_NEAR(SignedQuality(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(3.0) / 2)), 1.0, 1e-12);
  // Right isosceles: 2 r_in / R = (2 - sqrt 2) / (sqrt 2 / 2) = 2 sqrt 2 - 2.
  EXPECT_NEAR(SignedQuality(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)), 2 * std::sqrt(2.0) - 2, 1e-12);
  EXPECT_EQ(SignedQuality(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)), -1.0);  // clockwise
  EXPECT_EQ(SignedQuality(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)), -1.0);  // degenerate
}

// The unit square's corners (fixed 1D nodes) and one interior node at (0.7, 0.6), in four
// counter-clockwise triangles around it.
struct Star {
  std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.7, 0.6)};
  std::vector<std::array<int, 3>> tris{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
};

TEST(ImproveStars, OffCentreNodeMovesToTheMeanOfItsNeighbours) {
  Star s;
  ImproveStars(s.pts, 4, {0}, s.tris, 10, 0.9);
  // The mean of the neighbours (each corner counted in two triangles) is the centre, exactly;
  // there the four triangles are right isosceles (q 0.83 < 0.9), and no candidate beats it.
  EXPECT_EQ(s.pts[4], Vec2(0.5, 0.5));
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(s.pts[static_cast<std::size_t>(c)], Star().pts[static_cast<std::size_t>(c)]);
}

TEST(ImproveStars, FixedOrGoodEnoughNodesStay) {
  Star s;
  ImproveStars(s.pts, 4, {1}, s.tris, 10, 0.9);  // fixed (a boundary split node)
  EXPECT_EQ(s.pts[4], Vec2(0.7, 0.6));
  ImproveStars(s.pts, 4, {0}, s.tris, 10, 0.1);  // every triangle above q 0.1 already
  EXPECT_EQ(s.pts[4], Vec2(0.7, 0.6));
}

// The unit square with a boundary node at (0.2, 0) on its bottom edge and a fixed node at the
// centre: sliding, the boundary node goes to the middle of its edge (the mirror image of its
// star there), exactly on the edge; the corners, fixed, stay.
struct BoundaryStar {
  std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.2, 0), Vec2(0.5, 0.5)};
  std::vector<std::array<int, 3>> tris{{0, 4, 5}, {4, 1, 5}, {1, 2, 5}, {2, 3, 5}, {3, 0, 5}};
};

TEST(ImproveStars, BoundaryNodeSlidesAlongItsEdgeOnly) {
  BoundaryStar s;
  ImproveStars(s.pts, {kStarFixed, kStarFixed, kStarFixed, kStarFixed, kStarSlide, kStarFixed}, s.tris, 10,
               0.9);
  EXPECT_EQ(s.pts[4], Vec2(0.5, 0.0));
  EXPECT_EQ(s.pts[5], Vec2(0.5, 0.5));
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(s.pts[static_cast<std::size_t>(c)], BoundaryStar().pts[static_cast<std::size_t>(c)]);
}

TEST(ImproveStars, CornerMarkedToSlideStays) {
  // Corner 0 has two boundary neighbours (3 and 4) that are not on one line with it.
  BoundaryStar s;
  ImproveStars(s.pts, {kStarSlide, kStarFixed, kStarFixed, kStarFixed, kStarFixed, kStarFixed}, s.tris, 10,
               0.99);
  EXPECT_EQ(s.pts[0], Vec2(0, 0));
  // Free, the same node would move inside: the sliding rule is what holds it.
  ImproveStars(s.pts, {kStarFree, kStarFixed, kStarFixed, kStarFixed, kStarFixed, kStarFixed}, s.tris, 10,
               0.99);
  EXPECT_NE(s.pts[0], Vec2(0, 0));
}

// Issue 12: with the search, a free node over a fixed segment goes to the apex that makes its
// triangle equilateral (the ideal point over a fixed 1D piece), which the four plain candidates
// do not reach (the mean of its neighbours is on the segment).
TEST(ImproveStars, SearchPutsTheNodeAtTheEquilateralApex) {
  std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(0.3, 0.4)};
  const std::vector<std::array<int, 3>> tris{{0, 1, 2}};
  std::vector<Vec2> plain = pts;
  ImproveStars(plain, {kStarFixed, kStarFixed, kStarFree}, tris, 10, 0.99);
  EXPECT_LT(SignedQuality(plain[0], plain[1], plain[2]), 0.99);
  ImproveStars(pts, {kStarFixed, kStarFixed, kStarFree}, tris, 10, 0.99, true);
  EXPECT_NEAR(pts[2].x(), 0.5, 1e-12);
  EXPECT_NEAR(pts[2].y(), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_EQ(pts[0], Vec2(0, 0));
  EXPECT_EQ(pts[1], Vec2(1, 0));
}

// With the search, the off-centre node of the square still ends at the centre (the four right
// isosceles triangles: the smallest sum of squared shortfalls by symmetry), within the search's
// last step.
TEST(ImproveStars, SearchKeepsTheSymmetricOptimum) {
  Star s;
  ImproveStars(s.pts, {kStarFixed, kStarFixed, kStarFixed, kStarFixed, kStarFree}, s.tris, 10, 0.9, true);
  EXPECT_NEAR(s.pts[4].x(), 0.5, 1e-3);
  EXPECT_NEAR(s.pts[4].y(), 0.5, 1e-3);
  for (const auto& t : s.tris)
    EXPECT_NEAR(SignedQuality(s.pts[static_cast<std::size_t>(t[0])], s.pts[static_cast<std::size_t>(t[1])],
                              s.pts[static_cast<std::size_t>(t[2])]),
                2 * std::sqrt(2.0) - 2, 1e-4);
}

// With the search a node moves only where no triangle of its star falls under both its ratio
// and 0.8: node 4 of a fan whose triangle (0, 1, 4) is thin (q 0.107) and whose triangle
// (2, 3, 4) is isosceles over a long edge (q 0.635, the best for its height): lifting node 4 out
// of the thin one lowers that one, so node 4 stays; without the search (max-min) it moves.
TEST(ImproveStars, SearchDropsNoTriangleUnderTheKeepRatio) {
  const double h = std::sqrt(3.0) / 2;
  std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(1.5, h), Vec2(-0.5, h), Vec2(0.5, 0.12)};
  const std::vector<std::array<int, 3>> tris{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  ASSERT_LT(SignedQuality(pts[0], pts[1], pts[4]), 0.2);
  ASSERT_LT(SignedQuality(pts[2], pts[3], pts[4]), 0.8);
  const std::vector<char> move{kStarFixed, kStarFixed, kStarFixed, kStarFixed, kStarFree};
  std::vector<Vec2> plain = pts;
  ImproveStars(plain, move, tris, 10, 0.9);
  EXPECT_NE(plain[4], pts[4]);
  ImproveStars(pts, move, tris, 10, 0.9, true);
  EXPECT_EQ(pts[4], Vec2(0.5, 0.12));
}

}  // namespace
}  // namespace jointmesh
