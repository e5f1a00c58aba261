// SPDX-License-Identifier: GPL-3.0-or-later
// Joint validation: each bad input gets its own error naming the joint; good joints pass exactly.
#include "TestSupport.h"
#include "jointmesh/geometry/Validation.h"
#include "jointmesh/inputs/NetworkCsv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace jointmesh {
namespace {

using test::MakeJoint;

std::string ErrorOf(const Joint& joint, double tolerance = 1e-6) {
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  ValidationOptions options;
  options.planarityTolerance = tolerance;
  if (ValidateJoint(joint, options, poly, d)) return "";
  EXPECT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].jointId, joint.id);
  return Format(d[0]);
}

TEST(Validation, SquareIsValidWithExactAreaAndFrame) {
  const Joint j = MakeJoint(3, {0, 3, 3, 0, -3, 3, 0, -3, -3, 0, 3, -3});
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  ASSERT_TRUE(ValidateJoint(j, {}, poly, d));
  EXPECT_NEAR(poly.Area(), 36.0, 1e-12);
  EXPECT_NEAR(poly.Perimeter(), 24.0, 1e-12);
  EXPECT_NEAR(poly.Diameter(), std::sqrt(72.0), 1e-12);
  EXPECT_NEAR(std::abs(poly.plane.normal.x()), 1.0, 1e-15);
  EXPECT_NEAR(poly.Centroid().norm(), 0.0, 1e-12);
  for (const Vec3& p : poly.vertices) EXPECT_NEAR(p.x(), 0.0, 1e-15);
}

TEST(Validation, NonConvexLShapeKeepsItsArea) {
  const Joint j = MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0});
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  ASSERT_TRUE(ValidateJoint(j, {}, poly, d));
  EXPECT_NEAR(poly.Area(), 3.0, 1e-12);
  EXPECT_EQ(poly.Size(), 6u);
  EXPECT_TRUE(poly.Contains2d(poly.plane.Project(Vec3(0.5, 1.5, 0))));
  EXPECT_FALSE(poly.Contains2d(poly.plane.Project(Vec3(1.5, 1.5, 0))));
}

TEST(Validation, ClockwiseInputBecomesCounterClockwiseAroundItsNormal) {
  const Joint j = MakeJoint(1, {0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0});
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  ASSERT_TRUE(ValidateJoint(j, {}, poly, d));
  EXPECT_GT(poly.Area(), 0.0);
  EXPECT_NEAR(std::abs(poly.plane.normal.z()), 1.0, 1e-15);
}

TEST(Validation, SlightlyNonPlanarIsProjected) {
  const Joint j = MakeJoint(1, {0, 0, 0, 1, 0, 1e-8, 1, 1, 0, 0, 1, 1e-8});
  PlanarPolygon poly;
  std::vector<Diagnostic> d;
  ASSERT_TRUE(ValidateJoint(j, {}, poly, d));
  for (const Vec3& p : poly.vertices) EXPECT_NEAR(poly.plane.SignedDistance(p), 0.0, 1e-15);
}

TEST(Validation, BadInputsNameTheJointAndTheProblem) {
  EXPECT_NE(
      ErrorOf(MakeJoint(7, {0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0})).find("joint 7: fewer than 3 distinct"),
      std::string::npos);
  EXPECT_NE(ErrorOf(MakeJoint(8, {0, 0, 0, 1, 0, 0, 2, 0, 0})).find("zero area"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(MakeJoint(9, {0, 0, 0, 1, nan, 0, 1, 1, 0})).find("vertex 1 has a non-finite"),
            std::string::npos);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorOf(MakeJoint(9, {0, 0, 0, 1, 0, 0, inf, 1, 0})).find("non-finite"), std::string::npos);
  // A bow tie.
  EXPECT_NE(ErrorOf(MakeJoint(10, {0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0})).find("self-intersecting"),
            std::string::npos);
  // Vertex 2 lifted by 0.1 on a unit square: off by 0.025 from the best-fit plane.
  const std::string np = ErrorOf(MakeJoint(11, {0, 0, 0, 1, 0, 0, 1, 1, 0.1, 0, 1, 0}));
  EXPECT_NE(np.find("joint 11: not planar"), std::string::npos) << np;
  EXPECT_NE(np.find("0.025"), std::string::npos) << np;
  EXPECT_EQ(ErrorOf(MakeJoint(11, {0, 0, 0, 1, 0, 0, 1, 1, 0.1, 0, 1, 0}), 0.1), "");
}

TEST(Validation, NetworkWithOneBadJointKeepsTheOthers) {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0}));
  net.joints.push_back(MakeJoint(2, {0, 0, 0, 1, 0, 0, 2, 0, 0}));
  net.joints.push_back(MakeJoint(3, {0, 0, 1, 1, 0, 1, 1, 1, 1}));
  net.joints.push_back(MakeJoint(3, {0, 0, 2, 1, 0, 2, 1, 1, 2}));
  const ValidationResult r = ValidateNetwork(net, {});
  ASSERT_EQ(r.joints.size(), 2u);
  EXPECT_EQ(r.joints[0].id, 1);
  EXPECT_EQ(r.joints[1].id, 3);
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].jointId, 2);
  EXPECT_NE(r.diagnostics[1].message.find("duplicate joint id"), std::string::npos);
}

TEST(NetworkCsv, ReadsTheBundledCasesAndReportsBadLines) {
  const JointNetwork two = test::LoadCase("two_joints");
  ASSERT_EQ(two.joints.size(), 2u);
  EXPECT_EQ(two.joints[1].id, 2);
  EXPECT_EQ(two.joints[1].vertices[2], Vec3(-2, 4, 0));
  EXPECT_EQ(test::LoadCase("dfn128").joints.size(), 128u);

  std::istringstream bad("joint_id,set_id,vertices...\n1,1,0,0,0,1,0,0,1,1,0\n2,1,0,0,0,1,x,0,1,1,0\n");
  try {
    ReadNetworkCsv(bad, "bad.csv");
    FAIL() << "no error";
  } catch (const JointMeshError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: field 7 is not a number"), std::string::npos)
        << e.what();
  }
  std::istringstream ragged("1,1,0,0,0,1,0,0,1,1\n");
  EXPECT_THROW(ReadNetworkCsv(ragged, "r.csv"), JointMeshError);
  EXPECT_THROW(ReadNetworkCsv("/nonexistent/x.csv"), JointMeshError);

  std::ostringstream out;
  WriteNetworkCsv(test::LoadCase("dfn128"), out);
  std::istringstream back(out.str());
  const JointNetwork again = ReadNetworkCsv(back, "again");
  const JointNetwork orig = test::LoadCase("dfn128");
  ASSERT_EQ(again.joints.size(), orig.joints.size());
  for (std::size_t i = 0; i < orig.joints.size(); ++i)
    EXPECT_EQ(again.joints[i].vertices, orig.joints[i].vertices);
}

}  // namespace
}  // namespace jointmesh
