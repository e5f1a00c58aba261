// SPDX-License-Identifier: GPL-3.0-or-later
// InsertInBadTriangles on hand-made joints (issue 12).
#include "conforming/ImproveStars.h"
#include "conforming/InsertInBadTriangles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

double Area(const std::vector<Vec2>& p, const std::vector<std::array<int, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) {
    const Vec2 u = p[static_cast<std::size_t>(t[1])] - p[static_cast<std::size_t>(t[0])];
    const Vec2 v = p[static_cast<std::size_t>(t[2])] - p[static_cast<std::size_t>(t[0])];
    a += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

std::size_t Under(const std::vector<Vec2>& p, const std::vector<std::array<int, 3>>& tris, double below) {
  std::size_t n = 0;
  for (const auto& t : tris)
    n += SignedQuality(p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])],
                       p[static_cast<std::size_t>(t[2])]) < below;
  return n;
}

// A regular pentagon of fixed boundary nodes, fanned from vertex 0 without a centre node: two
// 108-degree ears (q 0.618) and a 36-72-72 triangle (q 0.854), all under 0.9. A node inserted in
// one of them, with the flips of its edges and its smoothing, makes fewer triangles under 0.9
// (with the centre node, five 72-degree isosceles ones of q 0.969), the smallest ratio kept, the
// domain the same (area, boundary nodes).
TEST(InsertInBadTriangles, PentagonFanGetsACentreNode) {
  std::vector<Vec2> pts;
  for (int k = 0; k < 5; ++k) pts.emplace_back(std::cos(k * 0.4 * M_PI), std::sin(k * 0.4 * M_PI));
  const std::vector<Vec2> boundary = pts;
  std::vector<std::array<int, 3>> tris{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  std::vector<char> move(5, kStarFixed);
  const double area = Area(pts, tris);
  ASSERT_EQ(Under(pts, tris, 0.9), 3u);
  const std::size_t added = InsertInBadTriangles(pts, move, tris, {}, 10, 0.9);
  EXPECT_GE(added, 1u);
  ASSERT_EQ(pts.size(), 5 + added);
  EXPECT_EQ(move.size(), pts.size());
  EXPECT_EQ(tris.size(), 3 + 2 * added);
  EXPECT_LE(Under(pts, tris, 0.9), 1u);
  EXPECT_NEAR(Area(pts, tris), area, 1e-12);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(pts[i], boundary[i]);
  double least = INFINITY;
  for (const auto& t : tris)
    least = std::min(least,
                     SignedQuality(pts[static_cast<std::size_t>(t[0])], pts[static_cast<std::size_t>(t[1])],
                                   pts[static_cast<std::size_t>(t[2])]));
  EXPECT_GE(least, 0.6);
}

// The same fan with its inner edge 0-3 a constraint: that edge stays an edge of the mesh.
TEST(InsertInBadTriangles, ConstraintEdgeIsNeverFlipped) {
  std::vector<Vec2> pts;
  for (int k = 0; k < 5; ++k) pts.emplace_back(std::cos(k * 0.4 * M_PI), std::sin(k * 0.4 * M_PI));
  std::vector<std::array<int, 3>> tris{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  std::vector<char> move(5, kStarFixed);
  InsertInBadTriangles(pts, move, tris, {{0, 3}}, 10, 0.9);
  std::size_t sides = 0;
  for (const auto& t : tris)
    for (std::size_t c = 0; c < 3; ++c)
      sides += (t[c] == 0 && t[(c + 1) % 3] == 3) || (t[c] == 3 && t[(c + 1) % 3] == 0);
  EXPECT_EQ(sides, 2u);
}

// The unit square cut by its diagonal (two right isosceles triangles, q 0.83): a centre node
// only makes four of them, so nothing is inserted and nothing changes.
TEST(InsertInBadTriangles, NoGainNoChange) {
  std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  std::vector<std::array<int, 3>> tris{{0, 1, 2}, {0, 2, 3}};
  std::vector<char> move(4, kStarFixed);
  const auto keepPts = pts;
  const auto keepTris = tris;
  EXPECT_EQ(InsertInBadTriangles(pts, move, tris, {}, 10, 0.9), 0u);
  EXPECT_EQ(pts, keepPts);
  EXPECT_EQ(tris, keepTris);
  EXPECT_EQ(move.size(), 4u);
}

}  // namespace
}  // namespace jointmesh
