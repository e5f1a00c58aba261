// SPDX-License-Identifier: GPL-3.0-or-later
// The acute wedges the local refinement leaves alone, from hand-made small features.
#include "conforming/RefineLocally.h"

#include <gtest/gtest.h>

namespace jointmesh {
namespace {

TEST(RefineLocally, AcuteWedgesReachWhereTheWedgeIsNarrowerThan2r) {
  NetworkGeometry g;
  g.joints.resize(2);
  for (ValidJoint& j : g.joints)
    j.polygon =
        PlanarPolygon::FromPlaneCoordinates(Plane{}, {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)});
  std::vector<SmallFeature> features = {
      {SmallFeature::Kind::AcuteAngle, 1, -1, Vec3(1, 2, 0), 10.0},
      {SmallFeature::Kind::ShortEdge, 0, -1, Vec3(3, 3, 0), 0.01},  // not a wedge
      {SmallFeature::Kind::AcuteAngle, 1, 0, Vec3(2, 1, 0), 0.2},   // taken as 0.5 degrees
  };
  const std::vector<std::vector<AcuteWedge>> acute = AcuteWedges(g, features, 0.1);
  ASSERT_EQ(acute.size(), 2u);
  EXPECT_TRUE(acute[0].empty());
  ASSERT_EQ(acute[1].size(), 2u);
  EXPECT_EQ(acute[1][0].apex, Vec2(1, 2));
  EXPECT_NEAR(acute[1][0].reach, 1.134256363923542, 1e-12);  // 2r / tan(10 degrees)
  EXPECT_EQ(acute[1][1].apex, Vec2(2, 1));
  EXPECT_NEAR(acute[1][1].reach, 22.91773002586192, 1e-10);  // 2r / tan(0.5 degrees)
}

}  // namespace
}  // namespace jointmesh
