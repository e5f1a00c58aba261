// SPDX-License-Identifier: GPL-3.0-or-later
// Each joint's planar straight-line graph: hand-counted vertices and edges, the triple point,
// and on dfn128 the defining property of a PSLG (edges meet only at shared vertices).
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>

namespace jointmesh {
namespace {

using test::MakeJoint;

std::vector<JointGraph> Graphs(const JointNetwork& net) { return BuildJointGraphs(PrepareNetwork(net, {})); }

int CountLabel(const JointGraph& g, bool boundary) {
  int n = 0;
  for (int s : g.edgeSegment) n += (s == -1) == boundary;
  return n;
}

int Degree(const JointGraph& g, int v) {
  int d = 0;
  for (const auto& e : g.edges) d += (e[0] == v) + (e[1] == v);
  return d;
}

int Nearest(const JointGraph& g, const Vec3& p) {
  int best = -1;
  for (std::size_t v = 0; v < g.vertices.size(); ++v)
    if (best < 0 || (g.vertices[v] - p).norm() < (g.vertices[static_cast<std::size_t>(best)] - p).norm())
      best = static_cast<int>(v);
  return best;
}

void ExpectTripleOrigin(const std::vector<JointGraph>& graphs, const Vec3& origin, double tol) {
  // Each 4 x 4 square: two axis segments through it cross at the origin and end at its edge
  // midpoints. Vertices: 4 corners + 4 midpoints + the origin = 9. Edges: 4 boundary edges cut
  // in two = 8, plus 2 segments cut in two at the origin = 4.
  ASSERT_EQ(graphs.size(), 3u);
  for (const JointGraph& g : graphs) {
    EXPECT_EQ(g.vertices.size(), 9u);
    EXPECT_EQ(g.vertices2d.size(), 9u);
    EXPECT_EQ(g.edges.size(), 12u);
    EXPECT_EQ(CountLabel(g, true), 8);
    EXPECT_EQ(CountLabel(g, false), 4);
    const int o = Nearest(g, origin);
    EXPECT_NEAR((g.vertices[static_cast<std::size_t>(o)] - origin).norm(), 0.0, tol);
    EXPECT_EQ(Degree(g, o), 4);
  }
}

TEST(JointGraph, ThreeOrthogonalTriplePointInEveryGraph) {
  ExpectTripleOrigin(Graphs(test::LoadCase("three_orthogonal")), Vec3::Zero(), 0.0);
}

TEST(JointGraph, RotatedThreeOrthogonalStillMeetsInOnePoint) {
  // Rotated and shifted, the planes are no longer axis-aligned and every point is rounded;
  // the triple point must still be one vertex of degree 4 in each graph.
  JointNetwork net = test::LoadCase("three_orthogonal");
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(1.1, Vec3(-2, 0.5, 1).normalized()))
                                .toRotationMatrix();
  const Vec3 shift(3.7, -1.3, 0.9);
  for (Joint& j : net.joints)
    for (Vec3& p : j.vertices) p = R * p + shift;
  ExpectTripleOrigin(Graphs(net), shift, 1e-13);
}

TEST(JointGraph, TwoJoints) {
  // Joint 1 (x = 0): the segment from the interior point (0,0,0) to (0,3,0) on its edge y = 3.
  // 4 corners + 2 = 6 vertices; 5 boundary edges + 1 segment edge. Joint 2 likewise, the
  // segment ending on its edge y = 0 at (0,0,0).
  const auto graphs = Graphs(test::LoadCase("two_joints"));
  for (const JointGraph& g : graphs) {
    EXPECT_EQ(g.vertices.size(), 6u);
    EXPECT_EQ(g.edges.size(), 6u);
    EXPECT_EQ(CountLabel(g, false), 1);
    const int a = Nearest(g, Vec3(0, 0, 0)), b = Nearest(g, Vec3(0, 3, 0));
    EXPECT_EQ(g.vertices[static_cast<std::size_t>(a)], Vec3(0, 0, 0));
    EXPECT_EQ(g.vertices[static_cast<std::size_t>(b)], Vec3(0, 3, 0));
  }
  EXPECT_EQ(Degree(graphs[0], Nearest(graphs[0], Vec3(0, 0, 0))), 1);  // dangling end inside
  EXPECT_EQ(Degree(graphs[0], Nearest(graphs[0], Vec3(0, 3, 0))), 3);
  EXPECT_EQ(Degree(graphs[1], Nearest(graphs[1], Vec3(0, 0, 0))), 3);
}

TEST(JointGraph, TJunctionSegmentOnTheBoundaryIsNotDoubled) {
  JointNetwork net;
  net.joints = {MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                MakeJoint(2, {0, -0.5, 0, 0, 0.5, 0, 0, 0.5, 1, 0, -0.5, 1})};
  const auto graphs = Graphs(net);
  EXPECT_EQ(graphs[0].vertices.size(), 6u);  // 4 corners + both ends inside
  EXPECT_EQ(graphs[0].edges.size(), 5u);
  EXPECT_EQ(graphs[1].vertices.size(), 4u);  // the segment is joint 2's own lower edge
  EXPECT_EQ(graphs[1].edges.size(), 4u);
  EXPECT_EQ(CountLabel(graphs[1], true), 4);
}

TEST(JointGraph, TwoSegmentsOnOneLineBecomeOneEdge) {
  // Joint 3 (x = y) meets joints 1 and 2 on the same z-axis segment.
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1}),
                MakeJoint(2, {-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1}),
                MakeJoint(3, {-0.5, -0.5, -1, 0.5, 0.5, -1, 0.5, 0.5, 1, -0.5, -0.5, 1})};
  for (const JointGraph& g : Graphs(net)) {
    EXPECT_EQ(g.vertices.size(), 6u);
    EXPECT_EQ(g.edges.size(), 7u);
    EXPECT_EQ(CountLabel(g, false), 1);
  }
}

double Cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(JointGraph, Dfn128GraphsArePlanarStraightLineGraphs) {
  const NetworkGeometry geometry = PrepareNetwork(test::LoadCase("dfn128"), {});
  const auto graphs = BuildJointGraphs(geometry);
  ASSERT_EQ(graphs.size(), geometry.joints.size());
  std::size_t segmentEdges = 0;
  for (const JointGraph& g : graphs) {
    const PlanarPolygon& poly = geometry.joints[static_cast<std::size_t>(g.joint)].polygon;
    const double scale = poly.Diameter();
    ASSERT_EQ(g.edges.size(), g.edgeSegment.size());
    // No two vertices closer than the merge distance; every vertex in the joint's closure.
    for (std::size_t i = 0; i < g.vertices2d.size(); ++i) {
      EXPECT_NEAR((poly.plane.Lift(g.vertices2d[i]) - g.vertices[i]).norm(), 0.0, 1e-12 * scale);
      for (std::size_t j = i + 1; j < g.vertices2d.size(); ++j)
        EXPECT_GT((g.vertices2d[i] - g.vertices2d[j]).norm(), kGraphMergeTolerance * scale);
    }
    // Edges meet only at shared end points: no proper crossing, no vertex inside an edge.
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      segmentEdges += g.edgeSegment[e] >= 0;
      const Vec2 a = g.vertices2d[static_cast<std::size_t>(g.edges[e][0])];
      const Vec2 b = g.vertices2d[static_cast<std::size_t>(g.edges[e][1])];
      const double len = (b - a).norm();
      EXPECT_GT(len, 0.0);
      for (std::size_t v = 0; v < g.vertices2d.size(); ++v) {
        if (static_cast<int>(v) == g.edges[e][0] || static_cast<int>(v) == g.edges[e][1]) continue;
        const Vec2 q = g.vertices2d[v];
        const double f = (q - a).dot(b - a) / (len * len);
        const double dist = std::abs(Cross2(b - a, q - a)) / len;
        EXPECT_FALSE(f > 0.0 && f < 1.0 && dist < 1e-9 * scale) << "vertex on an edge of joint " << g.joint;
      }
      for (std::size_t o = e + 1; o < g.edges.size(); ++o) {
        const Vec2 c = g.vertices2d[static_cast<std::size_t>(g.edges[o][0])];
        const Vec2 d = g.vertices2d[static_cast<std::size_t>(g.edges[o][1])];
        const double s1 = Cross2(b - a, c - a), s2 = Cross2(b - a, d - a);
        const double s3 = Cross2(d - c, a - c), s4 = Cross2(d - c, b - c);
        const double eps = 1e-12 * scale * scale;
        EXPECT_FALSE(((s1 > eps && s2 < -eps) || (s1 < -eps && s2 > eps)) &&
                     ((s3 > eps && s4 < -eps) || (s3 < -eps && s4 > eps)))
            << "edges cross in joint " << g.joint;
      }
    }
  }
  // Every crossing or T segment appears in both joints' graphs, so there are at least two
  // segment edges per such segment.
  std::size_t linear = 0;
  for (const IntersectionSegment& s : geometry.segments) linear += s.kind != ContactKind::Point;
  EXPECT_GE(segmentEdges, 2 * linear);
}

}  // namespace
}  // namespace jointmesh
