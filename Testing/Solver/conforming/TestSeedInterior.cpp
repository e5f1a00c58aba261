// SPDX-License-Identifier: GPL-3.0-or-later
// The interior counts (E3 and hexagonal) with hand-computed values; the seeding's clearance test;
// the row along the 1D pieces at hand-computed places.
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/ConstraintGrid.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/SeedInterior.h"
#include "conforming/SizeField.h"
#include "core/Constants.h"
#include "geometry/PolygonLocator.h"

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

// A square of side 10 h (h = 2r = 0.12): 10 boundary pieces of h a side. The row along them puts a
// particle at sqrt(3) / 2 h inside the midpoint of every piece, the apex of the equilateral
// triangle on it: exactly there (before any relaxation) for each piece at least 2 h from its
// side's corners (no other side's row point within 0.75 h), never for a corner piece (its apex is
// 0.518 h from the next side's first node, under 0.75 h). Every interior seed is inside.
TEST(SeedInterior, RowOfParticlesAlongThePieces) {
  const double r = 0.06, h = 2 * r, side = 10 * h;
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(1, {0, 0, 0, side, 0, 0, side, side, 0, 0, side, 0}));
  const NetworkGeometry g = PrepareNetwork(net, GeometryOptions{});
  const Discretization1D d = DiscretizeGraphs(g, BuildJointGraphs(g), h);
  const ValidJoint& joint = g.joints[0];
  const detail::PolygonLocator locator(joint.polygon);
  const JointNodes1D& jn = d.joints[0];
  ASSERT_EQ(jn.boundaryEdges.size(), 40u);
  const std::vector<char> shared(jn.boundaryEdges.size(), 0);
  const std::vector<AcuteWedge> acute;
  MeshOptions options;
  options.method = Method::Conforming;
  const JointContext ctx{joint,   locator,           0, d, jn, shared, acute, r, side * std::sqrt(2.0),
                         options, options.conforming};
  const Box2 box = BoundingBox(joint.polygon.vertices2d);
  const ConstraintGrid edges(jn, box, r);
  const SizeField size(ctx);
  JointMesh out;
  out.requested = RequestedCount(ctx, size, box, jn.nodes.size());
  Seeds seeds(ctx, box);
  SeedInterior(ctx, edges, size, jn.nodes.size(), seeds, out);
  const std::size_t n1 = jn.nodes.size();
  ASSERT_GT(seeds.pts.size(), n1 + 40);
  auto apex = [&](const std::array<int, 2>& e) {
    const Vec2 a = jn.nodes2d[static_cast<std::size_t>(e[0])], b = jn.nodes2d[static_cast<std::size_t>(e[1])];
    const Vec2 t = (b - a) / (b - a).norm();
    Vec2 q = 0.5 * (a + b) + 0.5 * std::sqrt(3.0) * h * Vec2(-t.y(), t.x());
    if (!joint.polygon.Contains2d(q)) q = 0.5 * (a + b) - 0.5 * std::sqrt(3.0) * h * Vec2(-t.y(), t.x());
    return q;
  };
  auto seeded = [&](const Vec2& q) {
    for (std::size_t i = n1; i < seeds.pts.size(); ++i)
      if ((seeds.pts[i] - q).norm() <= 1e-12 * side) return true;
    return false;
  };
  std::size_t away = 0;
  for (const auto& e : jn.boundaryEdges) {
    const Vec2 m =
        0.5 * (jn.nodes2d[static_cast<std::size_t>(e[0])] + jn.nodes2d[static_cast<std::size_t>(e[1])]);
    double toCorner = INFINITY;
    for (const Vec2& c : joint.polygon.vertices2d) toCorner = std::min(toCorner, (m - c).norm());
    // A corner piece's apex is 0.518 h from the other side's first 1D node: not seeded.
    if (toCorner < h) {
      EXPECT_FALSE(seeded(apex(e))) << m.transpose();
    }
    if (toCorner < 2 * h) continue;
    ++away;
    EXPECT_TRUE(seeded(apex(e))) << m.transpose();
  }
  EXPECT_EQ(away, 24u);  // 6 of the 10 pieces a side have their midpoint 2 h or more from a corner
  for (std::size_t i = n1; i < seeds.pts.size(); ++i) EXPECT_TRUE(joint.polygon.Contains2d(seeds.pts[i]));
}

}  // namespace
}  // namespace jointmesh
