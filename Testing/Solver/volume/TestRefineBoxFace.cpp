// SPDX-License-Identifier: GPL-3.0-or-later
// RefineBoxFace: the box faces' quality pass (issue 14). Invariants: input points and
// constraints kept, no new point on or near a constraint (outside every diametral circle), the
// face covered exactly, fewer badly shaped triangles.
#include "mesh/TriangulateConstrained.h"
#include "volume/RefineBoxFace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

namespace jointmesh {
namespace {

std::size_t CountAbove(const FaceMesh2& m, double ratio) {
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    n += RadiusEdge2(m.xy[static_cast<std::size_t>(t[0])], m.xy[static_cast<std::size_t>(t[1])],
                     m.xy[static_cast<std::size_t>(t[2])]) > ratio;
  return n;
}

double Area(const FaceMesh2& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec2 p = m.xy[static_cast<std::size_t>(t[1])] - m.xy[static_cast<std::size_t>(t[0])];
    const Vec2 q = m.xy[static_cast<std::size_t>(t[2])] - m.xy[static_cast<std::size_t>(t[0])];
    a += 0.5 * std::abs(p[0] * q[1] - p[1] * q[0]);
  }
  return a;
}

TEST(RefineBoxFace, RadiusEdgeOfHandComputedTriangles) {
  EXPECT_NEAR(RadiusEdge2(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(3.0) / 2)), 1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(RadiusEdge2(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)), std::sqrt(0.5), 1e-12);
  // Sides 1, 1 and the base 0.2 apart at the apex: R = abc / 4A.
  const double r = RadiusEdge2(Vec2(0, 0), Vec2(0.2, 0), Vec2(0.1, std::sqrt(1 - 0.01)));
  EXPECT_NEAR(r, 1.0 * 1.0 * 0.2 / (4 * 0.5 * 0.2 * std::sqrt(0.99)) / 0.2, 1e-12);
  EXPECT_TRUE(std::isinf(RadiusEdge2(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0))));
}

TEST(RefineBoxFace, KeepsInputAndConstraintsAndCoversTheFace) {
  // The unit square, its border split every 0.1 (a box-edge chain), a trace from (0.2, 0.3) to
  // (0.8, 0.35) in four pieces, and a few interior points that make slivers.
  FaceMesh2 m;
  const int perSide = 10;
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < perSide; ++i) {
      const double t = static_cast<double>(i) / perSide;
      const Vec2 corners[4] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
      m.xy.push_back(corners[s] + t * (corners[(s + 1) % 4] - corners[s]));
    }
  const int nBorder = static_cast<int>(m.xy.size());
  for (int i = 0; i < nBorder; ++i) m.boundary.push_back({i, (i + 1) % nBorder});
  for (int i = 0; i <= 4; ++i) m.xy.emplace_back(0.2 + 0.15 * i, 0.3 + 0.0125 * i);
  for (int i = 0; i < 4; ++i) m.traces.push_back({nBorder + i, nBorder + i + 1});
  for (const Vec2& p : {Vec2(0.5, 0.7), Vec2(0.52, 0.71), Vec2(0.9, 0.9), Vec2(0.55, 0.1)}) m.xy.push_back(p);
  TriangulateConstrained(m.xy, m.boundary, m.traces, m.triangles);
  const std::vector<Vec2> input = m.xy;
  const std::size_t badBefore = CountAbove(m, 1.1);
  ASSERT_GT(badBefore, 0u);

  const std::size_t added = RefineBoxFace(m, Vec2(0, 0), Vec2(1, 1), 1.1, 12);
  EXPECT_EQ(m.xy.size(), input.size() + added);
  EXPECT_GT(added, 0u);
  for (std::size_t i = 0; i < input.size(); ++i) EXPECT_EQ(m.xy[i], input[i]);
  EXPECT_NEAR(Area(m), 1.0, 1e-12);
  // Measured: 33 triangles above 1.1 before, none after (no small input angle here).
  EXPECT_EQ(CountAbove(m, 1.1), 0u);
  // Every constraint is still a mesh edge (no new point splits it).
  std::set<std::array<int, 2>> edges;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c)
      edges.insert({std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])});
  std::vector<std::array<int, 2>> constraints = m.boundary;
  constraints.insert(constraints.end(), m.traces.begin(), m.traces.end());
  for (const auto& e : constraints) EXPECT_TRUE(edges.count({std::min(e[0], e[1]), std::max(e[0], e[1])}));
  // New points: strictly inside, outside every constraint's diametral circle.
  for (std::size_t i = input.size(); i < m.xy.size(); ++i) {
    const Vec2& p = m.xy[i];
    EXPECT_TRUE(p[0] > 0 && p[0] < 1 && p[1] > 0 && p[1] < 1);
    for (const auto& e : constraints)
      EXPECT_GT((m.xy[static_cast<std::size_t>(e[0])] - p).dot(m.xy[static_cast<std::size_t>(e[1])] - p),
                0.0);
  }
  // A second call finds nothing left that it may mend.
  const std::size_t again = RefineBoxFace(m, Vec2(0, 0), Vec2(1, 1), 1.1, 12);
  EXPECT_EQ(again, 0u);
  std::printf("refine box face: %zu bad before, %zu after, %zu points added (then %zu)\n", badBefore,
              CountAbove(m, 1.1), added, again);
}

}  // namespace
}  // namespace jointmesh
