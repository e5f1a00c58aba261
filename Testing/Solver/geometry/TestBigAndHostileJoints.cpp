// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 17, big polygons and out-of-range coordinates: the O(n log n) diameter equals the
// every-pair one; a self-intersection in a polygon of 1000 vertices is found and named by its
// edges as the every-pair scan names it; the vertex limit and the coordinate limit reject the
// joint by name; with SkipBadJoints a joint with a 1e308 coordinate is skipped and the good
// joints meshed.
#include "TestSupport.h"
#include "geometry/Diameter.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/Validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace jointmesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A star-shaped polygon of n vertices in the plane z = 0 (radius varying with the angle: not
// convex, so the hull has fewer vertices than the polygon).
Joint Star(int id, int n) {
  Joint j;
  j.id = id;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    const double r = 1.0 + 0.3 * std::sin(7 * a) + 0.05 * std::cos(31 * a);
    j.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return j;
}

double EveryPair(const std::vector<Vec3>& p) {
  double d = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = i + 1; k < p.size(); ++k) d = std::max(d, (p[i] - p[k]).norm());
  return d;
}

TEST(BigPolygons, DiameterOfAStarEqualsEveryPair) {
  for (int n : {5, 64, 65, 1000, 5000}) {
    SCOPED_TRACE(n);
    const PlanarPolygon poly = test::ValidFace(Star(1, n));
    EXPECT_EQ(poly.Diameter(), EveryPair(poly.vertices));
  }
  // A tilted plane: 2D frame coordinates, 3D distances.
  Joint tilted = Star(2, 3000);
  for (Vec3& v : tilted.vertices) v = Vec3(v.x(), v.y() * 0.6, v.y() * 0.8) + Vec3(5, -2, 7);
  const PlanarPolygon poly = test::ValidFace(tilted);
  EXPECT_NEAR(poly.Diameter(), EveryPair(poly.vertices), 1e-14);
}

TEST(BigPolygons, SelfIntersectionInAThousandVerticesNamedByItsEdges) {
  Joint j = Star(4, 1000);
  // Swapping vertices 500 and 501 makes edges 499 (499-501') and 501 (500'-502) cross.
  std::swap(j.vertices[500], j.vertices[501]);
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  EXPECT_FALSE(ValidateJoint(j, {}, poly, d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "self-intersecting: edges 499 and 501 cross");
}

TEST(BigPolygons, VertexLimitNamesTheJointAndTheCount) {
  ValidationOptions o;
  o.maxVerticesPerJoint = 999;
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  EXPECT_FALSE(ValidateJoint(Star(9, 1000), o, poly, d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(Format(d[0]),
            "error: joint 9: 1000 vertices, above the limit of 999 (ValidationOptions::maxVerticesPerJoint)");
  d.clear();
  o.maxVerticesPerJoint = 1000;
  EXPECT_TRUE(ValidateJoint(Star(9, 1000), o, poly, d));
}

TEST(HostileCoordinates, OutOfRangeCoordinatesAreRejectedByName) {
  for (double big : {1e101, 1e154, 1e308}) {
    SCOPED_TRACE(big);
    const Joint j = test::MakeJoint(5, {0, 0, 0, big, 0, 0, big, 1, 0, 0, 1, 0});
    PlanarPolygon poly;
    std::vector<Diagnostic> d;
    EXPECT_FALSE(ValidateJoint(j, {}, poly, d));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].jointId, 5);
    EXPECT_NE(d[0].message.find("vertex 1 has a coordinate out of range"), std::string::npos) << d[0].message;
  }
  // 1e100 is accepted (the limit itself).
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  EXPECT_TRUE(ValidateJoint(test::MakeJoint(5, {0, 0, 0, 1e100, 0, 0, 1e100, 1e100, 0}), {}, poly, d));
}

TEST(HostileCoordinates, SkipBadJointsSkipsThe1e308JointAndMeshesTheOthers) {
  JointNetwork net = test::LoadCase("two_joints");
  net.joints.push_back(test::MakeJoint(77, {0, 0, 0, 1e308, 0, 0, 1e308, 1, 0}));
  MeshOptions o;
  EXPECT_THROW(MeshNetwork(net, o), JointMeshError);
  o.geometry.skipBadJoints = true;
  const MeshResult m = MeshNetwork(net, o);
  EXPECT_FALSE(m.triangles.empty());
  bool named = false;
  for (const Diagnostic& d : m.report.diagnostics)
    named = named || (d.jointId == 77 && d.severity == Severity::Error &&
                      d.message.find("out of range") != std::string::npos);
  EXPECT_TRUE(named);
  for (int id : m.triangleJointId) EXPECT_NE(id, 77);
}

// two_joints (r = 0.1) moved by 1e9: doubles there are 1.19e-7 apart, above 1e-6 r: a warning.
// Moved by 1e15: 0.125 apart, more than r itself: refused, naming the spacing.
TEST(HostileCoordinates, FarFromTheOriginWarnsOrRefuses) {
  auto moved = [](double offset) {
    JointNetwork net = test::LoadCase("two_joints");
    for (Joint& j : net.joints)
      for (Vec3& v : j.vertices) v += Vec3(offset, 0, 0);
    return net;
  };
  auto precisionWarnings = [](const MeshResult& m) {
    int n = 0;
    for (const Diagnostic& d : m.report.diagnostics)
      n += d.severity == Severity::Warning && d.message.rfind("precision: ", 0) == 0;
    return n;
  };
  MeshOptions o;
  o.particleRadius = 0.1;
  EXPECT_EQ(precisionWarnings(MeshNetwork(moved(0.0), o)), 0);
  EXPECT_EQ(precisionWarnings(MeshNetwork(moved(1e9), o)), 1);
  try {
    MeshNetwork(moved(1e15), o);
    ADD_FAILURE() << "not refused";
  } catch (const JointMeshError& e) {
    EXPECT_NE(
        std::string(e.what()).find("precision lost: coordinates up to 1e+15 are resolved only to 0.125"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jointmesh
