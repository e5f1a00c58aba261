// SPDX-License-Identifier: GPL-3.0-or-later
// The conforming method's 1D discretisation: hand-counted nodes on the bundled cases, shared
// nodes on every intersection, polylines end to end, no duplicate nodes, small features found.
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "jointmesh/MeshOptions.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>

namespace jointmesh {
namespace {

using test::MakeJoint;

struct Case {
  NetworkGeometry geometry;
  std::vector<JointGraph> graphs;
  Discretization1D d;
};

Case Discretize(const JointNetwork& net, double spacing, bool clip = false) {
  Case c;
  GeometryOptions go;
  go.clipToDomain = clip;
  c.geometry = PrepareNetwork(net, go);
  c.graphs = BuildJointGraphs(c.geometry);
  c.d = DiscretizeGraphs(c.geometry, c.graphs, spacing);
  return c;
}

// Smallest distance between two distinct global nodes (sorted sweep on x).
double SmallestNodeDistance(const std::vector<Vec3>& nodes) {
  std::vector<std::size_t> order(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return nodes[a].x() < nodes[b].x(); });
  double best = INFINITY;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && nodes[order[j]].x() - nodes[order[i]].x() < best; ++j)
      best = std::min(best, (nodes[order[j]] - nodes[order[i]]).norm());
  return best;
}

// Invariants that hold on every network.
void ExpectSound(const Case& c, double spacing) {
  const Discretization1D& d = c.d;
  EXPECT_FALSE(HasErrors(d.diagnostics));
  ASSERT_EQ(d.joints.size(), c.geometry.joints.size());
  EXPECT_GT(SmallestNodeDistance(d.nodes), 1e-9);
  for (std::size_t k = 0; k < d.joints.size(); ++k) {
    const JointNodes1D& jn = d.joints[k];
    const PlanarPolygon& poly = c.geometry.joints[k].polygon;
    ASSERT_EQ(jn.nodes.size(), jn.nodes2d.size());
    EXPECT_EQ(std::set<int>(jn.nodes.begin(), jn.nodes.end()).size(), jn.nodes.size());
    const double scale = poly.Diameter();
    for (std::size_t i = 0; i < jn.nodes.size(); ++i) {
      // The 2D position in the joint's frame and the shared 3D node agree.
      const Vec3& p = d.nodes[static_cast<std::size_t>(jn.nodes[i])];
      EXPECT_LT((poly.plane.Lift(jn.nodes2d[i]) - p).norm(), 1e-12 * scale);
      EXPECT_LT(std::abs(poly.plane.SignedDistance(p)), 1e-12 * scale);
    }
    // Pieces at most 1.5 spacing (round(L / spacing) pieces), and their lengths sum to the perimeter.
    double perimeter = 0;
    for (const auto& e : jn.boundaryEdges) {
      const double len =
          (jn.nodes2d[static_cast<std::size_t>(e[0])] - jn.nodes2d[static_cast<std::size_t>(e[1])]).norm();
      perimeter += len;
      EXPECT_LE(len, 1.5 * spacing + 1e-12);
    }
    EXPECT_NEAR(perimeter, poly.Perimeter(), 1e-12 * poly.Perimeter());
    for (const auto& e : jn.innerEdges) {
      const double len =
          (jn.nodes2d[static_cast<std::size_t>(e[0])] - jn.nodes2d[static_cast<std::size_t>(e[1])]).norm();
      EXPECT_LE(len, 1.5 * spacing + 1e-12);
    }
  }
  // Every segment of positive length is one chain of nodes from p0 to p1, on the segment, and
  // each of its nodes belongs to both joints.
  std::size_t expectedPolylines = 0;
  for (const IntersectionSegment& s : c.geometry.segments)
    expectedPolylines += s.kind != ContactKind::Point && (s.p1 - s.p0).norm() > d.matchTolerance;
  ASSERT_EQ(d.polylines.size(), expectedPolylines);
  for (const IntersectionPolyline& pl : d.polylines) {
    const IntersectionSegment& s = c.geometry.segments[static_cast<std::size_t>(pl.segment)];
    ASSERT_GE(pl.nodes.size(), 2u);
    EXPECT_LT((d.nodes[static_cast<std::size_t>(pl.nodes.front())] - s.p0).norm(), 1e-12);
    EXPECT_LT((d.nodes[static_cast<std::size_t>(pl.nodes.back())] - s.p1).norm(), 1e-12);
    const Vec3 dir = (s.p1 - s.p0).normalized();
    double length = 0;
    for (std::size_t i = 0; i + 1 < pl.nodes.size(); ++i) {
      const Vec3 step =
          d.nodes[static_cast<std::size_t>(pl.nodes[i + 1])] - d.nodes[static_cast<std::size_t>(pl.nodes[i])];
      EXPECT_GT(step.dot(dir), 0.0);  // monotone along the segment
      length += step.norm();
    }
    EXPECT_NEAR(length, (s.p1 - s.p0).norm(), 1e-9);
    for (int joint : {pl.jointA, pl.jointB}) {
      const auto& nodes = d.joints[static_cast<std::size_t>(joint)].nodes;
      const std::set<int> own(nodes.begin(), nodes.end());
      for (int id : pl.nodes) EXPECT_TRUE(own.count(id)) << "node " << id << " not in joint " << joint;
    }
    for (int id : pl.nodes) EXPECT_TRUE(d.onIntersection[static_cast<std::size_t>(id)]);
  }
}

TEST(Conforming1D, TwoJointsHandCounted) {
  // Joint 1 (x = 0, 6 x 6): 4 edges of 6 at spacing 0.2 = 30 pieces each, 120 boundary nodes
  // (the segment end (0,3,0) splits an edge in two halves of 15 pieces). Joint 2 (z = 0, 4 x 4):
  // 80 boundary nodes. The segment (0,0,0)-(0,3,0): 15 pieces, 14 inner nodes, shared.
  const Case c = Discretize(test::LoadCase("two_joints"), 0.2);
  ExpectSound(c, 0.2);
  EXPECT_EQ(c.d.nodes.size(), 120u + 80u + 14u);
  EXPECT_EQ(c.d.joints[0].nodes.size(), 120u + 14u + 1u);
  EXPECT_EQ(c.d.joints[1].nodes.size(), 80u + 14u + 1u);
  EXPECT_EQ(c.d.joints[0].boundaryEdges.size(), 120u);
  EXPECT_EQ(c.d.joints[1].boundaryEdges.size(), 80u);
  EXPECT_EQ(c.d.joints[0].innerEdges.size(), 15u);
  EXPECT_EQ(c.d.joints[1].innerEdges.size(), 15u);
  ASSERT_EQ(c.d.polylines.size(), 1u);
  EXPECT_EQ(c.d.polylines[0].nodes.size(), 16u);
  EXPECT_TRUE(c.d.features.empty());
  std::size_t onIntersection = 0, onBoundary = 0;
  for (std::size_t i = 0; i < c.d.nodes.size(); ++i) {
    onIntersection += c.d.onIntersection[i];
    onBoundary += c.d.onBoundary[i];
  }
  EXPECT_EQ(onIntersection, 16u);
  EXPECT_EQ(onBoundary, 200u);
}

TEST(Conforming1D, ThreeOrthogonalTriplePointIsOneNode) {
  // Each 4 x 4 square: 8 boundary edges of 2 (10 pieces) = 80 boundary nodes, 4 half-axes of 2
  // (9 inner nodes each) and the origin. Globally the 6 axis ends are shared by two boundaries:
  // 3 * 80 - 6 boundary nodes, 6 * 9 half-axis nodes, 1 triple point.
  const Case c = Discretize(test::LoadCase("three_orthogonal"), 0.2);
  ExpectSound(c, 0.2);
  EXPECT_EQ(c.d.nodes.size(), 3u * 80u - 6u + 54u + 1u);
  for (const JointNodes1D& jn : c.d.joints) {
    EXPECT_EQ(jn.nodes.size(), 80u + 36u + 1u);
    EXPECT_EQ(jn.innerEdges.size(), 40u);
  }
  ASSERT_EQ(c.d.polylines.size(), 3u);
  for (const auto& pl : c.d.polylines) {
    EXPECT_EQ(pl.nodes.size(), 21u);
    // The middle node is the origin, the same global node on all three lines.
    EXPECT_EQ(c.d.nodes[static_cast<std::size_t>(pl.nodes[10])], Vec3::Zero());
    EXPECT_EQ(pl.nodes[10], c.d.polylines[0].nodes[10]);
  }
}

TEST(Conforming1D, SpacingIsTheNearestDivisionOfEachEdge) {
  // A 1 x 0.5 rectangle at spacing 0.3: 1 / 0.3 = 3.33 -> 3 pieces, 0.5 / 0.3 = 1.67 -> 2 pieces.
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 0.5, 0, 0, 0.5, 0})};
  const Case c = Discretize(net, 0.3);
  ExpectSound(c, 0.3);
  EXPECT_EQ(c.d.nodes.size(), 2u * 3u + 2u * 2u);
}

TEST(Conforming1D, Dfn128) {
  const double r = 0.06;
  const Case c = Discretize(test::LoadCase("dfn128"), 2 * r);
  ExpectSound(c, 2 * r);
}

TEST(Conforming1D, PorePyBenchmarkCase3) {
  const NetworkFile file = ReadNetworkFile(test::TestDataPath("porepy_benchmark_3d_case_3.csv"));
  const Case c = Discretize(file.network, 0.05, true);
  ExpectSound(c, 0.05);
  EXPECT_FALSE(c.d.polylines.empty());
}

TEST(Conforming1D, RotatedTriplePointStillOneNode) {
  // Rotated, the triple point is computed in three different planes and differs by rounding:
  // matching across joints must still make it one node.
  JointNetwork net = test::LoadCase("three_orthogonal");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  for (Joint& j : net.joints)
    for (Vec3& p : j.vertices) p = R * p + Vec3(1.3, 0.2, -4.1);
  const Case c = Discretize(net, 0.2);
  ExpectSound(c, 0.2);
  EXPECT_EQ(c.d.nodes.size(), 3u * 80u - 6u + 54u + 1u);
}

TEST(Conforming1D, SmallFeaturesAreReported) {
  // Joint 1 (z = 0, 4 x 4); joint 2 (x = 0.01) and joint 3 (x = 0.02) cross it on two parallel
  // lines 0.01 apart, far below the spacing 0.2.
  JointNetwork net;
  net.joints = {MakeJoint(1, {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0}),
                MakeJoint(2, {0.01, -1, -1, 0.01, 1, -1, 0.01, 1, 1, 0.01, -1, 1}),
                MakeJoint(3, {0.02, -1.5, -1, 0.02, 1, -1, 0.02, 1, 1, 0.02, -1.5, 1})};
  const Case c = Discretize(net, 0.2);
  ExpectSound(c, 0.2);
  bool close = false;
  for (const SmallFeature& f : c.d.features)
    close = close ||
            (f.kind == SmallFeature::Kind::CloseVertices && f.joint == 0 && std::abs(f.size - 0.01) < 1e-12);
  EXPECT_TRUE(close);
  bool named = false;
  for (const Diagnostic& d : c.d.diagnostics)
    named = named || (d.jointId == 1 && d.severity == Severity::Warning);
  EXPECT_TRUE(named);
}

// Graded edges (the size field's h / k on an intersection, growing by g along the boundary from
// the line's ends) have unequal pieces in 3D; each joint's 2D nodes must be where the 3D nodes
// are (they were at equal steps, which distorted the joint's triangles in 3D).
TEST(DiscretizeGraphs, GradedNodesAreAtTheSamePlaceIn2DAndIn3D) {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}));
  net.joints.push_back(MakeJoint(2, {0, -5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5}));
  Case c;
  c.geometry = PrepareNetwork(net, GeometryOptions{});
  c.graphs = BuildJointGraphs(c.geometry);
  GradedSizes sizes;
  sizes.jointSpacing = {0.5, 0.5};
  sizes.intersectionRefinement = 4;
  sizes.gradation = 0.5;
  c.d = DiscretizeGraphs(c.geometry, c.graphs, 0.5, 0.5, 20.0, 0.0, &sizes);
  ASSERT_EQ(c.d.joints.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const JointNodes1D& jn = c.d.joints[k];
    const PlanarPolygon& poly = c.geometry.joints[k].polygon;
    double shortest = INFINITY, longest = 0;
    for (const auto& e : jn.boundaryEdges) {
      const double l =
          (jn.nodes2d[static_cast<std::size_t>(e[0])] - jn.nodes2d[static_cast<std::size_t>(e[1])]).norm();
      shortest = std::min(shortest, l);
      longest = std::max(longest, l);
    }
    EXPECT_LT(shortest, 0.2);  // graded from the line's ends (0.167; 0.5 without grading)
    EXPECT_GT(longest, 0.45);
    for (std::size_t i = 0; i < jn.nodes.size(); ++i)
      EXPECT_LT((poly.plane.Lift(jn.nodes2d[i]) - c.d.nodes[static_cast<std::size_t>(jn.nodes[i])]).norm(),
                1e-9)
          << "joint " << k << " node " << i;
  }
}

}  // namespace
}  // namespace jointmesh
