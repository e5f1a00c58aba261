// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 12's small-feature rule and node spacing: the run report's SmallFeatureCounts recounted
// here from the mesh and the features (every triangle with an angle under 25 degrees, and whether
// a vertex of it is within the reach of a small feature), on dfn128 and on every case of
// Examples/Data; the per-joint node-spacing variation on hand-computed node sets and on dfn128.
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/MeshConforming.h"
#include "conforming/SmallFeatures.h"
#include "jointmesh/mesh/Quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace jointmesh {
namespace {

struct Recount {
  std::size_t angles = 0, sizes = 0, under25 = 0, explained = 0;
};

// The rule counted independently of CountSmallFeatures: a triangle under 25 degrees is explained
// when a vertex is within 3 spacings of a feature's point, or of an acute angle's apex within
// h / tan(theta) (the part of the wedge narrower than the spacing h = 2r).
Recount RecountRule(const NetworkGeometry& g, const MeshResult& m, double r) {
  const Discretization1D d = DiscretizeGraphs(g, BuildJointGraphs(g), 2 * r, 1.0, 25.0);
  Recount c;
  for (const SmallFeature& f : d.features) (f.kind == SmallFeature::Kind::AcuteAngle ? c.angles : c.sizes)++;
  const double h = 2 * r;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.nodes[static_cast<std::size_t>(t[0])], &b = m.nodes[static_cast<std::size_t>(t[1])],
               &e = m.nodes[static_cast<std::size_t>(t[2])];
    if (MinimumAngleDeg(a, b, e) >= 25.0) continue;
    ++c.under25;
    bool near = false;
    for (const SmallFeature& f : d.features) {
      double reach = 3 * h;
      if (f.kind == SmallFeature::Kind::AcuteAngle)
        reach = std::max(reach, h / std::tan(std::max(f.size, 0.5) * M_PI / 180.0));
      for (const Vec3* p : {&a, &b, &e}) near = near || (*p - f.where).norm() <= reach;
    }
    c.explained += near;
  }
  return c;
}

MeshResult MeshCase(const NetworkGeometry& g, double r) {
  MeshOptions mo;
  mo.method = Method::Conforming;
  return MeshConforming(g, mo, r);
}

void ExpectReportMatches(const std::string& name, double r, std::size_t maxUnexplained) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase(name), {});
  const MeshResult m = MeshCase(g, r);
  const SmallFeatureCounts& s = m.report.smallFeatures;
  const Recount c = RecountRule(g, m, r);
  std::printf(
      "%s r %g: %zu angles < 25 deg, %zu sizes < spacing; %zu triangles < 25 deg, %zu explained, %zu not\n",
      name.c_str(), r, s.smallAngle, s.smallSize, s.trianglesUnder25, s.explained, s.unexplained);
  EXPECT_EQ(s.smallAngle, c.angles) << name;
  EXPECT_EQ(s.smallSize, c.sizes) << name;
  EXPECT_EQ(s.trianglesUnder25, c.under25) << name;
  EXPECT_EQ(s.explained, c.explained) << name;
  EXPECT_EQ(s.explained + s.unexplained, s.trianglesUnder25) << name;
  EXPECT_LE(s.unexplained, maxUnexplained) << name;
}

// dfn128 at r = 0.06: 189 triangles under 25 degrees, 188 at a feature. The other one (all three
// vertices 1D nodes) is a corner triangle where the local refinement split a boundary piece next
// to an intersection meeting the boundary at 25-40 degrees, away from any feature: the rule's
// target (0) is not met there (docs/CONFORMING.md). Before the star smoothing ran ahead of the
// refinement and slid boundary nodes (issue 12's p01 work) there were 6 of 235.
TEST(FeatureRule, Dfn128) { ExpectReportMatches("dfn128", 0.06, 1); }

// Every other case of Examples/Data, at its E1 radius order and finer: the rule holds.
TEST(FeatureRule, ExampleCases) {
  for (const char* name : {"two_joints", "three_orthogonal"})
    for (double r : {0.1, 0.05}) ExpectReportMatches(name, r, 0);
}

// One joint at r = 0.1 (spacing 0.2): the triangle A = (0, 0), B = (2, 0), C with angles 20
// degrees at A, 40 at B and 120 at C, C's corner cut by a piece C1 C2 of 0.3 r = 0.03 (C1, C2 at
// 0.03 / (2 sin 60) from C along CB and CA). The rule reports the 20-degree wedge at A and the
// piece (at its midpoint, size 0.03), nothing else: not the 40-degree corner at B, no vertex
// closer than the spacing to an edge (C1 and C2 are joined through the piece; every other vertex
// is at least 0.5 from the edges it is not on). Meshed, every triangle under 25 degrees is at one
// of the two.
TEST(FeatureRule, HandMadeWedgePieceAndCorner) {
  const double deg = M_PI / 180.0, r = 0.1;
  const Vec3 a(0, 0, 0), b(2, 0, 0);
  const double ac = 2 * std::sin(40 * deg) / std::sin(120 * deg);
  const Vec3 c(ac * std::cos(20 * deg), ac * std::sin(20 * deg), 0);
  const double t = 0.3 * r / (2 * std::sin(60 * deg));
  const Vec3 c1 = c + t * (b - c).normalized(), c2 = c + t * (a - c).normalized();
  ASSERT_NEAR((c1 - c2).norm(), 0.03, 1e-12);
  JointNetwork net;
  net.joints.push_back({7, 0, {a, b, c1, c2}});
  const NetworkGeometry g = PrepareNetwork(net, {});
  const Discretization1D d =
      DiscretizeGraphs(g, BuildJointGraphs(g), 2 * r, kSmallSizeFactor, kSmallAngleDeg);
  ASSERT_EQ(d.features.size(), 2u);
  std::size_t angles = 0, pieces = 0;
  for (const SmallFeature& f : d.features) {
    EXPECT_EQ(f.joint, 0);
    if (f.kind == SmallFeature::Kind::AcuteAngle) {
      ++angles;
      EXPECT_NEAR(f.size, 20.0, 1e-9);
      EXPECT_NEAR((f.where - a).norm(), 0.0, 1e-12);
    } else {
      ++pieces;
      EXPECT_EQ(f.kind, SmallFeature::Kind::ShortEdge);
      EXPECT_NEAR(f.size, 0.03, 1e-12);
      EXPECT_NEAR((f.where - 0.5 * (c1 + c2)).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(angles, 1u);
  EXPECT_EQ(pieces, 1u);
  const MeshResult m = MeshCase(g, r);
  const SmallFeatureCounts& s = m.report.smallFeatures;
  EXPECT_EQ(s.smallAngle, 1u);
  EXPECT_EQ(s.smallSize, 1u);
  EXPECT_GT(s.trianglesUnder25, 0u);  // the wedge at A forces one
  EXPECT_EQ(s.unexplained, 0u);
  EXPECT_EQ(s.explained, s.trianglesUnder25);
}

// One group, triangle (0,0), (1,0), (0,3): nearest distances 1, 1, 3 (the third node's nearest
// is (0,0)); mean 5/3, std sqrt(11/3 - 25/9) = sqrt(8)/3, CV = sqrt(8)/5.
TEST(FeatureRule, SpacingVariationHandComputed) {
  const std::vector<Vec3> nodes{{0, 0, 0}, {1, 0, 0}, {0, 3, 0}};
  const std::vector<std::array<int, 3>> tris{{0, 1, 2}};
  EXPECT_NEAR(JointSpacingVariation(nodes, tris, {0}, {1, 1, 1}), std::sqrt(8.0) / 5.0, 1e-14);
  // Normalised by the local size: the third node's size 3 makes every ratio 1.
  EXPECT_NEAR(JointSpacingVariation(nodes, tris, {0}, {1, 1, 3}), 0.0, 1e-14);
  // Three groups, CV 0 (a unit equilateral triangle), sqrt(8)/5 twice: the median is sqrt(8)/5;
  // the nodes of one group do not see the others' (the far copies would be nearer otherwise).
  std::vector<Vec3> more = nodes;
  for (double x : {10.0, 20.0})
    for (const Vec3& p : nodes) more.push_back(p + Vec3(x, 0, 0));
  more.push_back({30, 0, 0});
  more.push_back({31, 0, 0});
  more.push_back({30.5, std::sqrt(0.75), 0});
  const std::vector<std::array<int, 3>> groups{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}};
  EXPECT_NEAR(JointSpacingVariation(more, groups, {1, 1, 2, 0}, std::vector<double>(more.size(), 1.0)),
              std::sqrt(8.0) / 5.0, 1e-12);
  // Two groups: the first triangle alone (sqrt(8)/5), and the copies at 10 and 20 with the
  // equilateral triangle (ratios seven times 1 and twice 3: CV sqrt(56/81) / (13/9) =
  // sqrt(56)/13); an even count takes the lower middle one, sqrt(8)/5.
  EXPECT_NEAR(JointSpacingVariation(more, groups, {1, 0, 0, 0}, std::vector<double>(more.size(), 1.0)),
              std::sqrt(8.0) / 5.0, 1e-12);
  // Groups 1-4 have no triangle (not counted): the lower middle of {0, sqrt(8)/5} is 0.
  EXPECT_NEAR(JointSpacingVariation(more, groups, {0, 0, 0, 5}, std::vector<double>(more.size(), 1.0)), 0.0,
              1e-12);
}

// dfn128: the report's figure is the recomputed one; measured 0.0703 (issue 12's target 0.05 is
// not reached, docs/CONFORMING.md), bounded here so that it does not grow. It was 0.0710 before
// the boundary nodes slid in the star smoothing (the smoothing makes the triangles rounder, p01
// 0.865 -> 0.884, at the price of a slightly less even spacing), 0.0732 after it, and 0.0703
// since the seeding starts a row of interior particles along every 1D piece (p01 0.890); 0.0720
// with the search of the last star smoothing and InsertInBadTriangles on top (p01 0.906).
TEST(FeatureRule, Dfn128SpacingVariation) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("dfn128"), {});
  const MeshResult m = MeshCase(g, 0.06);
  const double cv = JointSpacingVariation(m.nodes, m.triangles, m.triangleFace, m.nodeSize);
  std::printf("dfn128 spacing CV per joint, median: %.4f\n", cv);
  EXPECT_EQ(m.report.quality.spacingCVJointMedian, cv);
  EXPECT_GT(cv, 0.0);
  EXPECT_LE(cv, 0.0725);
}

}  // namespace
}  // namespace jointmesh
