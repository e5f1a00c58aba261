// SPDX-License-Identifier: GPL-3.0-or-later
// FindJointFeatures on a hand-made graph: a segment leaving a corner at 10 degrees to the bottom
// edge (an acute angle) and a segment ending 0.1 below the top edge (a close vertex and edge).
#include "conforming/SmallFeatures.h"
#include "core/Constants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

struct Hand {
  NetworkGeometry geometry;
  JointGraph graph;
};

// Joint 0 (id 11): the square [0, 4]^2 in z = 0. Segment 0 (with joint 1, id 12) runs from the
// corner v0 to v2 = (4, 4 tan 10 deg) on the right edge; segment 1 (with joint 2, id 13) from
// v6 = (1, 2) to v5 = (1, 3.9).
Hand MakeHand() {
  Hand h;
  const double y2 = 4 * std::tan(10 * detail::kPi / 180.0);
  h.geometry.joints.resize(3);
  for (int k = 0; k < 3; ++k) h.geometry.joints[static_cast<std::size_t>(k)].id = 11 + k;
  h.geometry.joints[0].polygon =
      PlanarPolygon::FromPlaneCoordinates(Plane{}, {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)});
  h.geometry.segments.resize(2);
  h.geometry.segments[0].jointA = 0;
  h.geometry.segments[0].jointB = 1;
  h.geometry.segments[1].jointA = 0;
  h.geometry.segments[1].jointB = 2;
  JointGraph& g = h.graph;
  g.vertices2d = {Vec2(0, 0), Vec2(4, 0), Vec2(4, y2), Vec2(4, 4), Vec2(0, 4), Vec2(1, 3.9), Vec2(1, 2)};
  for (const Vec2& q : g.vertices2d) g.vertices.emplace_back(q.x(), q.y(), 0.0);
  g.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}, {0, 2}, {6, 5}};
  g.edgeSegment = {-1, -1, -1, -1, -1, 0, 1};
  return h;
}

TEST(SmallFeatures, AcuteAngleAndCloseVertexOfAHandMadeGraph) {
  const Hand h = MakeHand();
  std::vector<SmallFeature> features;
  std::vector<Diagnostic> diagnostics;
  FeatureLog log(h.geometry, features, diagnostics);
  const FeatureThresholds limits{0.9, 0.5, 20.0};
  const std::vector<CloseVertex> close =
      FindJointFeatures(h.graph, h.geometry.joints[0].polygon, 0, limits, log);

  // Within 0.9 of an edge they are not joined to: v5, 0.1 below the top edge (edge 3), only
  // (v1 is 4 sin 10 = 0.69 from segment 0 and v2 0.71 above the bottom edge, but each is joined to
  // that edge's end by a boundary edge; v6 is 1 from the left edge).
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].vertex, 5);
  EXPECT_EQ(close[0].edge, 3);
  EXPECT_NEAR(close[0].distance, 0.1, 1e-12);

  // Vertex order: the 10-degree angle at v0 between the bottom edge and segment 0, then v5.
  ASSERT_EQ(features.size(), 2u);
  EXPECT_EQ(features[0].kind, SmallFeature::Kind::AcuteAngle);
  EXPECT_EQ(features[0].joint, 0);
  EXPECT_EQ(features[0].otherJoint, 1);
  EXPECT_EQ(features[0].where, Vec3(0, 0, 0));
  EXPECT_NEAR(features[0].size, 10.0, 1e-9);
  EXPECT_EQ(features[1].kind, SmallFeature::Kind::CloseVertices);
  EXPECT_EQ(features[1].otherJoint, 2);  // the top edge is boundary: v5's own segment names it
  EXPECT_EQ(features[1].where, Vec3(1, 3.9, 0));
  EXPECT_NEAR(features[1].size, 0.1, 1e-12);

  ASSERT_EQ(diagnostics.size(), 2u);
  EXPECT_EQ(diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(diagnostics[0].jointId, 11);
  EXPECT_EQ(diagnostics[0].otherJointId, 12);
  EXPECT_EQ(diagnostics[0].message,
            "small feature: acute angle of angle 10 at (0, 0, 0) (intersection with joint 12)");
  EXPECT_EQ(diagnostics[1].otherJointId, 13);
  EXPECT_EQ(diagnostics[1].message,
            "small feature: close vertex and edge of size 0.1 at (1, 3.9, 0) (intersection with joint 13)");
}

TEST(SmallFeatures, ThresholdsDecideWhatIsReported) {
  const Hand h = MakeHand();
  std::vector<SmallFeature> features;
  std::vector<Diagnostic> diagnostics;
  FeatureLog log(h.geometry, features, diagnostics);
  // Close pairs below 0.9 are still returned (they set local sizes) but none is reported below
  // 0.05; no angle is under 5 degrees.
  const std::vector<CloseVertex> close =
      FindJointFeatures(h.graph, h.geometry.joints[0].polygon, 0, FeatureThresholds{0.9, 0.05, 5.0}, log);
  EXPECT_EQ(close.size(), 1u);
  EXPECT_TRUE(features.empty());
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(log.OtherJoint(0, -1), -1);
  EXPECT_EQ(log.OtherJoint(2, 1), 0);
}

}  // namespace
}  // namespace jointmesh
