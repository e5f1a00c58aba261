// SPDX-License-Identifier: GPL-3.0-or-later
// Pairwise contacts of joints, clipping, pair search and PrepareNetwork's error handling, on
// hand-made cases whose answer is computed by hand in the comments.
#include "TestSupport.h"
#include "geometry/FindOverlappingBoxes.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace jointmesh {
namespace {

using test::MakeJoint;

constexpr double kPi = 3.14159265358979323846;

NetworkGeometry Prepare(const std::vector<Joint>& joints, GeometryOptions options = {}) {
  JointNetwork net;
  net.joints = joints;
  return PrepareNetwork(net, options);
}

// The segment's end points, ordered so p0 < p1 lexicographically (x, then y, then z).
std::array<Vec3, 2> Ends(const IntersectionSegment& s) {
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  return less(s.p1, s.p0) ? std::array<Vec3, 2>{s.p1, s.p0} : std::array<Vec3, 2>{s.p0, s.p1};
}

void ExpectPoint(const Vec3& p, const Vec3& q, double tol = 1e-12) {
  EXPECT_NEAR((p - q).norm(), 0.0, tol) << "got " << p.transpose() << ", expected " << q.transpose();
}

TEST(Intersection, TwoJointsSegmentIsXZeroZZeroYZeroToThree) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("two_joints"), {});
  ASSERT_EQ(g.joints.size(), 2u);
  ASSERT_EQ(g.segments.size(), 1u);
  const IntersectionSegment& s = g.segments[0];
  EXPECT_EQ(s.kind, ContactKind::Crossing);
  EXPECT_EQ(s.jointA, 0);
  EXPECT_EQ(s.jointB, 1);
  EXPECT_FALSE(s.onBoundaryA);
  EXPECT_FALSE(s.onBoundaryB);
  const auto e = Ends(s);
  ExpectPoint(e[0], Vec3(0, 0, 0), 0.0);
  ExpectPoint(e[1], Vec3(0, 3, 0), 0.0);
}

TEST(Intersection, ThreeOrthogonalGivesThreeAxisSegments) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("three_orthogonal"), {});
  ASSERT_EQ(g.segments.size(), 3u);
  // Joints 1, 2, 3 have normals x, y, z: pair (1,2) meets on the z axis, (1,3) on y, (2,3) on x.
  const Vec3 axis[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
  for (int k = 0; k < 3; ++k) {
    const IntersectionSegment& s = g.segments[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.kind, ContactKind::Crossing);
    const auto e = Ends(s);
    ExpectPoint(e[0], -2.0 * axis[k], 0.0);
    ExpectPoint(e[1], 2.0 * axis[k], 0.0);
  }
}

TEST(Intersection, TJunctionEdgeOfOneInInteriorOfOther) {
  // A: z = 0, [-1,1]^2. B: x = 0, y in [-0.5,0.5], z in [0,1]; B's lower edge lies inside A.
  const NetworkGeometry g = Prepare({MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                                     MakeJoint(2, {0, -0.5, 0, 0, 0.5, 0, 0, 0.5, 1, 0, -0.5, 1})});
  ASSERT_EQ(g.segments.size(), 1u);
  const IntersectionSegment& s = g.segments[0];
  EXPECT_EQ(s.kind, ContactKind::TJunction);
  EXPECT_FALSE(s.onBoundaryA);
  EXPECT_TRUE(s.onBoundaryB);
  const auto e = Ends(s);
  ExpectPoint(e[0], Vec3(0, -0.5, 0), 0.0);
  ExpectPoint(e[1], Vec3(0, 0.5, 0), 0.0);
}

TEST(Intersection, SharedEdgeOfTwoJointsAtRightAngles) {
  // A: z = 0, [0,1]^2; B: x = 0, y,z in [0,1]. They share the edge x = z = 0, y in [0,1].
  const NetworkGeometry g = Prepare({MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}),
                                     MakeJoint(2, {0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1})});
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].kind, ContactKind::SharedEdge);
  EXPECT_TRUE(g.segments[0].onBoundaryA && g.segments[0].onBoundaryB);
  const auto e = Ends(g.segments[0]);
  ExpectPoint(e[0], Vec3(0, 0, 0), 0.0);
  ExpectPoint(e[1], Vec3(0, 1, 0), 0.0);
}

TEST(Intersection, CoplanarNeighboursShareAnEdgeWithoutError) {
  // Two unit squares side by side in z = 0 sharing x = 1, y in [0,1].
  const NetworkGeometry g = Prepare({MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}),
                                     MakeJoint(2, {1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0})});
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].kind, ContactKind::SharedEdge);
  const auto e = Ends(g.segments[0]);
  ExpectPoint(e[0], Vec3(1, 0, 0), 0.0);
  ExpectPoint(e[1], Vec3(1, 1, 0), 0.0);
}

void ExpectCoplanarOverlapError(const Joint& a, const Joint& b) {
  try {
    Prepare({a, b});
    ADD_FAILURE() << "no error for a coplanar overlap";
  } catch (const JointMeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("joints " + std::to_string(a.id) + " and " + std::to_string(b.id)), std::string::npos)
        << what;
    EXPECT_NE(what.find("coplanar"), std::string::npos) << what;
  }
}

TEST(Intersection, CoplanarOverlapIsAnErrorNamingBothJoints) {
  const Joint square = MakeJoint(5, {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0});
  // Partly overlapping (edges cross).
  ExpectCoplanarOverlapError(square, MakeJoint(7, {1, 1, 0, 3, 1, 0, 3, 3, 0, 1, 3, 0}));
  // Identical (no edge crosses, no vertex strictly inside).
  ExpectCoplanarOverlapError(square, MakeJoint(8, {2, 2, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0}));
  // A triangle on the diagonal: its edges run along the square's and through its interior.
  ExpectCoplanarOverlapError(square, MakeJoint(9, {0, 0, 0, 2, 0, 0, 2, 2, 0}));
  // Contained in the interior, in a tilted plane.
  ExpectCoplanarOverlapError(MakeJoint(10, {0, 0, 0, 4, 0, 4, 4, 4, 4, 0, 4, 0}),
                             MakeJoint(11, {1, 1, 1, 2, 1, 2, 2, 2, 2, 1, 2, 1}));
}

TEST(Intersection, ThreeJointsOnOneLine) {
  // Three vertical joints containing the z axis: x = 0, y = 0 and x = y.
  const NetworkGeometry g =
      Prepare({MakeJoint(1, {0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1}),
               MakeJoint(2, {-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1}),
               MakeJoint(3, {-0.5, -0.5, -1, 0.5, 0.5, -1, 0.5, 0.5, 1, -0.5, -0.5, 1})});
  ASSERT_EQ(g.segments.size(), 3u);
  for (const IntersectionSegment& s : g.segments) {
    EXPECT_EQ(s.kind, ContactKind::Crossing);
    const auto e = Ends(s);
    ExpectPoint(e[0], Vec3(0, 0, -1), 0.0);
    ExpectPoint(e[1], Vec3(0, 0, 1), 0.0);
  }
}

TEST(Intersection, CrossingOneBillionthFromAVertex) {
  // A: z = 0, [0,1]^2. B: the vertical plane x + y = c, c = 1e-9, cuts A's corner (0,0) off
  // along the chord from (c,0,0) to (0,c,0), of length sqrt(2) c.
  const double c = 1e-9;
  const NetworkGeometry g =
      Prepare({MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}),
               MakeJoint(2, {c + 1, -1, -1, -1, c + 1, -1, -1, c + 1, 1, c + 1, -1, 1})});
  ASSERT_EQ(g.segments.size(), 1u);
  const IntersectionSegment& s = g.segments[0];
  EXPECT_EQ(s.kind, ContactKind::Crossing);
  const auto e = Ends(s);
  // c + 1 - 1 is c up to the rounding of c + 1 (2^-53 relative to 1).
  ExpectPoint(e[0], Vec3(0, c, 0), 1e-15);
  ExpectPoint(e[1], Vec3(c, 0, 0), 1e-15);
  EXPECT_NEAR((e[1] - e[0]).norm(), std::sqrt(2.0) * c, 1e-15);
}

TEST(Intersection, JointsMeetingAtOneDegree) {
  // A: z = 0, [-1,1]^2. B: a 2 x 1 rectangle through the y axis, tilted 1 degree out of z = 0.
  const double t = kPi / 180.0, cx = std::cos(t), sz = std::sin(t);
  const NetworkGeometry g =
      Prepare({MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
               MakeJoint(2, {cx, -0.5, sz, cx, 0.5, sz, -cx, 0.5, -sz, -cx, -0.5, -sz})});
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].kind, ContactKind::Crossing);
  const auto e = Ends(g.segments[0]);
  ExpectPoint(e[0], Vec3(0, -0.5, 0), 1e-14);
  ExpectPoint(e[1], Vec3(0, 0.5, 0), 1e-14);
}

TEST(Intersection, NonConvexLShapeCrossedInTwoIntervals) {
  // L = [0,2]x[0,1] u [0,1]x[0,2] in z = 0; the vertical plane x + y = 2.5 crosses the upper arm
  // from (0.5,2) to (1,1.5) and the right arm from (1.5,1) to (2,0.5), missing the notch.
  const NetworkGeometry g = Prepare({MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0}),
                                     MakeJoint(2, {3.5, -1, -1, -1, 3.5, -1, -1, 3.5, 1, 3.5, -1, 1})});
  ASSERT_EQ(g.segments.size(), 2u);
  std::vector<std::array<Vec3, 2>> ends{Ends(g.segments[0]), Ends(g.segments[1])};
  std::sort(ends.begin(), ends.end(), [](const auto& x, const auto& y) { return x[0].x() < y[0].x(); });
  for (const IntersectionSegment& s : g.segments) EXPECT_EQ(s.kind, ContactKind::Crossing);
  ExpectPoint(ends[0][0], Vec3(0.5, 2, 0));
  ExpectPoint(ends[0][1], Vec3(1, 1.5, 0));
  ExpectPoint(ends[1][0], Vec3(1.5, 1, 0));
  ExpectPoint(ends[1][1], Vec3(2, 0.5, 0));
}

TEST(Intersection, VertexTouchingTheInteriorIsAPointContact) {
  // A triangle standing on A's interior point (0,0,0) with one vertex.
  const NetworkGeometry g = Prepare(
      {MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}), MakeJoint(2, {0, 0, 0, 1, 0, 1, -1, 0, 1})});
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].kind, ContactKind::Point);
  EXPECT_FALSE(g.segments[0].onBoundaryA);
  EXPECT_TRUE(g.segments[0].onBoundaryB);
  ExpectPoint(g.segments[0].p0, Vec3(0, 0, 0), 0.0);
}

TEST(Intersection, SeparatedJointsHaveNoContact) {
  // Boxes overlap, but B lies wholly above A's plane.
  const NetworkGeometry g = Prepare({MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                                     MakeJoint(2, {0, 0, 1e-12, 1, 0, 1, -1, 0, 1})});
  EXPECT_TRUE(g.segments.empty());
}

TEST(Clipping, TiltedSquareClippedToAQuarter) {
  // The square with corners (+-1, +-1, x) lies in the plane z = x, area 2 * 2 sqrt(2); the box
  // x >= 0, y >= 0 keeps one quarter: sqrt(2).
  JointNetwork net;
  net.joints = {MakeJoint(4, {-1, -1, -1, 1, -1, 1, 1, 1, 1, -1, 1, -1})};
  net.domain = Box{Vec3(0, 0, -2), Vec3(2, 2, 2)};
  GeometryOptions options;
  options.clipToDomain = true;
  const NetworkGeometry g = PrepareNetwork(net, options);
  ASSERT_EQ(g.joints.size(), 1u);
  EXPECT_NEAR(g.joints[0].polygon.Area(), std::sqrt(2.0), 1e-12);
  for (const Vec3& p : g.joints[0].polygon.vertices) {
    EXPECT_GE(p.x(), 0.0);
    EXPECT_GE(p.y(), 0.0);
    EXPECT_NEAR(p.z(), p.x(), 1e-12);
  }
  ASSERT_EQ(g.diagnostics.size(), 1u);
  EXPECT_EQ(g.diagnostics[0].jointId, 4);
}

TEST(Clipping, JointWhollyOutsideTheDomainIsReported) {
  JointNetwork net;
  net.joints = {MakeJoint(1, {0.2, 0.2, 0.5, 0.8, 0.2, 0.5, 0.8, 0.8, 0.5}),
                MakeJoint(42, {0, 0, 5, 1, 0, 5, 1, 1, 5, 0, 1, 5})};
  GeometryOptions options;
  options.clipToDomain = true;
  options.domain = Box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const NetworkGeometry g = PrepareNetwork(net, options);
  ASSERT_EQ(g.joints.size(), 1u);
  EXPECT_EQ(g.joints[0].id, 1);
  EXPECT_NEAR(g.joints[0].polygon.Area(), 0.18, 1e-15);  // inside: unchanged
  ASSERT_EQ(g.diagnostics.size(), 1u);
  EXPECT_EQ(g.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(g.diagnostics[0].jointId, 42);
  EXPECT_NE(Format(g.diagnostics[0]).find("joint 42"), std::string::npos);
}

TEST(Clipping, NonConvexJointCutInTwoIsReported) {
  // A U in z = 0.5: arms [0,1]x[0,3] and [2,3]x[0,3] joined by [0,3]x[0,1]; the box y >= 2
  // keeps the two arm tips, 1 + 1 = 2, as one ring joined along y = 2 (reported).
  JointNetwork net;
  net.joints = {
      MakeJoint(9, {0, 0, 0.5, 3, 0, 0.5, 3, 3, 0.5, 2, 3, 0.5, 2, 1, 0.5, 1, 1, 0.5, 1, 3, 0.5, 0, 3, 0.5})};
  GeometryOptions options;
  options.clipToDomain = true;
  options.domain = Box{Vec3(-1, 2, 0), Vec3(4, 4, 1)};
  const NetworkGeometry g = PrepareNetwork(net, options);
  ASSERT_EQ(g.joints.size(), 1u);
  EXPECT_NEAR(g.joints[0].polygon.Area(), 2.0, 1e-12);
  ASSERT_EQ(g.diagnostics.size(), 2u);
  EXPECT_EQ(g.diagnostics[1].severity, Severity::Warning);
  EXPECT_EQ(g.diagnostics[1].jointId, 9);
}

TEST(BadJoints, CoplanarOverlapSkippedLeavesOutTheLaterJoint) {
  JointNetwork net = test::LoadCase("two_joints");
  net.joints.push_back(MakeJoint(3, {1, 1, 0, 3, 1, 0, 3, 3, 0}));  // overlaps joint 2 in z = 0
  GeometryOptions options;
  options.skipBadJoints = true;
  const NetworkGeometry g = PrepareNetwork(net, options);
  ASSERT_EQ(g.joints.size(), 2u);
  EXPECT_EQ(g.joints[1].id, 2);
  ASSERT_EQ(g.segments.size(), 1u);
  EXPECT_EQ(g.segments[0].kind, ContactKind::Crossing);
  ASSERT_EQ(g.diagnostics.size(), 2u);
  EXPECT_EQ(g.diagnostics[0].jointId, 2);
  EXPECT_EQ(g.diagnostics[0].otherJointId, 3);
  EXPECT_EQ(g.diagnostics[1].jointId, 3);
  EXPECT_EQ(g.diagnostics[1].severity, Severity::Error);
}

TEST(BadJoints, SkippedAndReportedOrThrownNamingEachBadJoint) {
  JointNetwork net = test::LoadCase("two_joints");
  net.joints.push_back(MakeJoint(77, {0, 0, 9, 1, 1, 9}));                      // 2 vertices
  net.joints.push_back(MakeJoint(78, {0, 0, 9, 1, 0, 9, 1, 1, 9.5, 0, 1, 9}));  // not planar
  try {
    PrepareNetwork(net, {});
    ADD_FAILURE() << "no error";
  } catch (const JointMeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("joint 77"), std::string::npos) << what;
    EXPECT_NE(what.find("joint 78"), std::string::npos) << what;
  }
  GeometryOptions options;
  options.skipBadJoints = true;
  const NetworkGeometry g = PrepareNetwork(net, options);
  EXPECT_EQ(g.joints.size(), 2u);
  EXPECT_EQ(g.segments.size(), 1u);
  ASSERT_EQ(g.diagnostics.size(), 2u);
  EXPECT_EQ(g.diagnostics[0].jointId, 77);
  EXPECT_EQ(g.diagnostics[1].jointId, 78);
  EXPECT_EQ(g.diagnostics[0].severity, Severity::Error);
}

TEST(PairSearch, SameAsBruteForceOnRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 10.0), size(0.05, 1.5);
  std::vector<Box> boxes;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 lo(pos(rng), pos(rng), pos(rng));
    boxes.push_back({lo, lo + Vec3(size(rng), size(rng), size(rng))});
  }
  boxes.push_back({Vec3(-1, -1, -1), Vec3(11, 11, 11)});  // spans every cell
  boxes.push_back({Vec3(2, 2, 2), Vec3(2, 2, 2)});        // a point
  boxes.push_back(boxes[3]);                              // exact duplicate
  std::vector<std::array<int, 2>> expected;
  const int n = static_cast<int>(boxes.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (boxes[i].Overlaps(boxes[j])) expected.push_back({i, j});
  EXPECT_EQ(FindOverlappingBoxes(boxes), expected);
}

}  // namespace
}  // namespace jointmesh
