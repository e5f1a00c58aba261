// SPDX-License-Identifier: GPL-3.0-or-later
// The conforming method end to end: every intersection made of mesh edges of both joints, no
// duplicate nodes, every joint present, exact joint areas, boundary covered, no overlap, quality
// on dfn128, small features meshed and reported, thread-count independence.
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/MeshConforming.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/mesh/Quality.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace jointmesh {
namespace {

using test::MakeJoint;
using EdgeKey = std::array<int, 2>;

EdgeKey Key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

struct Meshed {
  NetworkGeometry geometry;
  MeshResult mesh;
};

Meshed MeshIt(const JointNetwork& net, double r, bool clip = false, int threads = 0, int steps = 20000) {
  Meshed run;
  GeometryOptions go;
  go.clipToDomain = clip;
  run.geometry = PrepareNetwork(net, go);
  MeshOptions mo;
  mo.method = Method::Conforming;
  mo.numberOfThreads = threads;
  mo.maximumNumberOfSteps = steps;
  run.mesh = MeshConforming(run.geometry, mo, r);
  return run;
}

// Joints (triangleFace) of the triangles on each edge.
std::map<EdgeKey, std::set<int>> EdgeJoints(const MeshResult& m) {
  std::map<EdgeKey, std::set<int>> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      out[Key(m.triangles[t][static_cast<std::size_t>(c)],
              m.triangles[t][static_cast<std::size_t>((c + 1) % 3)])]
          .insert(m.triangleFace[t]);
  return out;
}

// Nodes lying on the closed 3D segment ab (within tol), sorted along it.
std::vector<int> NodesOn(const MeshResult& m, const Vec3& a, const Vec3& b, double tol) {
  std::vector<std::pair<double, int>> on;
  const Vec3 d = b - a;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const double t = (m.nodes[i] - a).dot(d) / d.squaredNorm();
    if (t < -1e-12 || t > 1 + 1e-12) continue;
    if ((m.nodes[i] - (a + t * d)).norm() <= tol) on.emplace_back(t, static_cast<int>(i));
  }
  std::sort(on.begin(), on.end());
  std::vector<int> ids;
  for (const auto& p : on) ids.push_back(p.second);
  return ids;
}

void ExpectConforming(const Meshed& run, const JointNetwork& net) {
  const MeshResult& m = run.mesh;
  const NetworkGeometry& g = run.geometry;
  ASSERT_EQ(m.nodeFace.size(), m.nodes.size());
  ASSERT_EQ(m.nodeOnIntersection.size(), m.nodes.size());
  ASSERT_EQ(m.triangleFace.size(), m.triangles.size());
  const auto edgeJoints = EdgeJoints(m);
  double scale = 0;
  for (const ValidJoint& j : g.joints) scale = std::max(scale, j.polygon.Diameter());
  const double tol = 1e-9 * scale;

  // Every intersection segment is a chain of mesh edges, end to end, each on triangles of both joints.
  for (const IntersectionSegment& s : g.segments) {
    if (s.kind == ContactKind::Point) continue;
    const std::vector<int> on = NodesOn(m, s.p0, s.p1, tol);
    ASSERT_GE(on.size(), 2u);
    EXPECT_LT((m.nodes[static_cast<std::size_t>(on.front())] - s.p0).norm(), tol);
    EXPECT_LT((m.nodes[static_cast<std::size_t>(on.back())] - s.p1).norm(), tol);
    for (std::size_t i = 0; i + 1 < on.size(); ++i) {
      const auto it = edgeJoints.find(Key(on[i], on[i + 1]));
      ASSERT_TRUE(it != edgeJoints.end())
          << "segment piece is not a mesh edge, joints " << g.joints[static_cast<std::size_t>(s.jointA)].id
          << " and " << g.joints[static_cast<std::size_t>(s.jointB)].id;
      EXPECT_TRUE(it->second.count(s.jointA));
      EXPECT_TRUE(it->second.count(s.jointB));
    }
    for (int id : on) EXPECT_TRUE(m.nodeOnIntersection[static_cast<std::size_t>(id)]);
  }
  // The intersection polylines are mesh edges of both joints too.
  if (g.segments.empty()) {
    EXPECT_TRUE(m.intersections.empty());
  }
  for (const IntersectionLine& line : m.intersections)
    for (std::size_t i = 0; i + 1 < line.nodes.size(); ++i)
      EXPECT_TRUE(edgeJoints.count(Key(line.nodes[i], line.nodes[i + 1])));

  // Merging points closer than 1e-9 changes nothing: no two nodes that close.
  {
    std::vector<std::size_t> order(m.nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return m.nodes[a].x() < m.nodes[b].x(); });
    std::size_t close = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size() && m.nodes[order[j]].x() - m.nodes[order[i]].x() <= 1e-9;
           ++j)
        close += (m.nodes[order[j]] - m.nodes[order[i]]).norm() <= 1e-9;
    EXPECT_EQ(close, 0u);
  }
  // Every input joint id appears.
  const std::set<int> ids(m.triangleJointId.begin(), m.triangleJointId.end());
  for (const Joint& j : net.joints) EXPECT_TRUE(ids.count(j.id)) << "joint " << j.id << " missing";

  // Per joint: areas sum to the clipped polygon's area, triangles counter-clockwise (no fold),
  // every triangle on the joint's plane, every boundary edge covered, no overlap: each interior
  // edge has exactly two triangles of the joint, each boundary piece exactly one.
  std::vector<double> area(g.joints.size(), 0.0);
  std::vector<std::map<EdgeKey, int>> uses(g.joints.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const std::size_t k = static_cast<std::size_t>(m.triangleFace[t]);
    const PlanarPolygon& poly = g.joints[k].polygon;
    const auto& tri = m.triangles[t];
    const Vec2 a = poly.plane.Project(m.nodes[static_cast<std::size_t>(tri[0])]);
    const Vec2 b = poly.plane.Project(m.nodes[static_cast<std::size_t>(tri[1])]);
    const Vec2 c = poly.plane.Project(m.nodes[static_cast<std::size_t>(tri[2])]);
    const double signedArea = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    EXPECT_GT(signedArea, 0.0);
    area[k] += signedArea;
    for (int i : tri)
      EXPECT_LT(std::abs(poly.plane.SignedDistance(m.nodes[static_cast<std::size_t>(i)])),
                1e-9 * poly.Diameter());
    for (int e = 0; e < 3; ++e)
      ++uses[k][Key(tri[static_cast<std::size_t>(e)], tri[static_cast<std::size_t>((e + 1) % 3)])];
  }
  for (std::size_t k = 0; k < g.joints.size(); ++k) {
    const PlanarPolygon& poly = g.joints[k].polygon;
    EXPECT_NEAR(area[k], poly.Area(), 1e-9 * poly.Area()) << "joint " << g.joints[k].id;
    // Boundary: each polygon edge is a chain of mesh edges with one triangle of this joint each.
    for (std::size_t v = 0; v < poly.Size(); ++v) {
      const Vec3 a = poly.vertices[v], b = poly.vertices[(v + 1) % poly.Size()];
      const std::vector<int> on = NodesOn(m, a, b, 1e-9 * poly.Diameter());
      ASSERT_GE(on.size(), 2u);
      for (std::size_t i = 0; i + 1 < on.size(); ++i) {
        const auto it = uses[k].find(Key(on[i], on[i + 1]));
        ASSERT_TRUE(it != uses[k].end()) << "boundary piece not covered, joint " << g.joints[k].id;
        EXPECT_EQ(it->second, 1);
      }
    }
    std::size_t open = 0;
    for (const auto& [e, n] : uses[k]) {
      EXPECT_LE(n, 2);
      open += n == 1;
    }
    // Edges with one triangle: exactly the boundary pieces (no hole, no overlap).
    std::size_t boundaryPieces = 0;
    for (std::size_t v = 0; v < poly.Size(); ++v)
      boundaryPieces +=
          NodesOn(m, poly.vertices[v], poly.vertices[(v + 1) % poly.Size()], 1e-9 * poly.Diameter()).size() -
          1;
    EXPECT_EQ(open, boundaryPieces) << "joint " << g.joints[k].id;
  }
}

TEST(Conforming, TwoJoints) {
  const JointNetwork net = test::LoadCase("two_joints");
  const Meshed run = MeshIt(net, 0.1);
  ExpectConforming(run, net);
  // The segment (0,0,0)-(0,3,0) at spacing 0.2: 16 nodes, one polyline, shared by both joints.
  ASSERT_EQ(run.mesh.intersections.size(), 1u);
  EXPECT_EQ(run.mesh.intersections[0].nodes.size(), 16u);
  EXPECT_EQ(run.mesh.intersections[0].jointIdA, 1);
  EXPECT_EQ(run.mesh.intersections[0].jointIdB, 2);
}

TEST(Conforming, ThreeOrthogonal) {
  const JointNetwork net = test::LoadCase("three_orthogonal");
  ExpectConforming(MeshIt(net, 0.1), net);
}

TEST(Conforming, PorePyBenchmarkCase3) {
  const NetworkFile file = ReadNetworkFile(test::TestDataPath("porepy_benchmark_3d_case_3.csv"));
  ExpectConforming(MeshIt(file.network, 0.025, true), file.network);
}

// Triangles with a vertex within `reach` of a reported small feature.
bool NearFeature(const MeshResult& m, const std::array<int, 3>& t, const std::vector<Vec3>& features,
                 double reach) {
  for (int i : t)
    for (const Vec3& f : features)
      if ((m.nodes[static_cast<std::size_t>(i)] - f).norm() <= reach) return true;
  return false;
}

// Triangles with an angle under 10 degrees that have no vertex within 4 r of a reported small feature.
std::size_t SharpAwayFromFeatures(const Meshed& run, double r) {
  const MeshResult& m = run.mesh;
  const Discretization1D d = DiscretizeGraphs(run.geometry, BuildJointGraphs(run.geometry), 2 * r);
  std::vector<Vec3> where;
  for (const SmallFeature& f : d.features) where.push_back(f.where);
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    n += MinimumAngleDeg(m.nodes[static_cast<std::size_t>(t[0])], m.nodes[static_cast<std::size_t>(t[1])],
                         m.nodes[static_cast<std::size_t>(t[2])]) < 10.0 &&
         !NearFeature(m, t, where, 4 * r);
  return n;
}

TEST(Conforming, Dfn128) {
  const JointNetwork net = test::LoadCase("dfn128");
  const double r = 0.06;
  const Meshed run = MeshIt(net, r);
  ExpectConforming(run, net);
  const QualityStats& q = run.mesh.report.quality;
  std::printf(
      "dfn128 conforming: %zu nodes, %zu triangles, mean q %.4f, p01 %.4f, min q %.4f, <20 deg %zu, <10 deg "
      "%zu\n",
      run.mesh.nodes.size(), run.mesh.triangles.size(), q.meanQ, q.p01Q, q.minQ, q.anglesUnder20,
      q.anglesUnder10);
  // Issue 12: mean 0.9863, p01 0.9058, 87 under 20 degrees with the seeding's row along the 1D
  // pieces, the search of the last star smoothing and InsertInBadTriangles (before them 0.9858,
  // 0.8840, 80; main before issue 12's smoothing: 0.9826, 0.8651, 97).
  EXPECT_GE(q.meanQ, 0.9855);
  EXPECT_GE(q.p01Q, 0.90);
  EXPECT_LE(q.anglesUnder20, 88u);
  EXPECT_EQ(SharpAwayFromFeatures(run, r), 0u);
}

// Issue 12: the star smoothing slides a joint's own boundary nodes along its edges. They must
// stay on the polygon (every boundary node within 1e-9 D of one of its joint's edges) and the
// joint's triangles must still cover exactly its area.
TEST(Conforming, SlidBoundaryNodesStayOnTheBoundary) {
  const Meshed run = MeshIt(test::LoadCase("dfn128"), 0.06);
  const MeshResult& m = run.mesh;
  const std::size_t nJ = run.geometry.joints.size();
  std::vector<double> area(nJ, 0.0);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    const Vec3& a = m.nodes[static_cast<std::size_t>(tr[0])];
    area[static_cast<std::size_t>(m.triangleFace[t])] +=
        0.5 * (m.nodes[static_cast<std::size_t>(tr[1])] - a)
                  .cross(m.nodes[static_cast<std::size_t>(tr[2])] - a)
                  .norm();
  }
  for (std::size_t k = 0; k < nJ; ++k)
    EXPECT_NEAR(area[k], run.geometry.joints[k].polygon.Area(), 1e-9 * run.geometry.joints[k].polygon.Area())
        << "joint " << k;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (!m.nodeBoundary[i] || m.nodeOnIntersection[i]) continue;
    const PlanarPolygon& poly = run.geometry.joints[static_cast<std::size_t>(m.nodeFace[i])].polygon;
    double best = INFINITY;
    for (std::size_t v = 0; v < poly.Size(); ++v) {
      const Vec3& p = poly.vertices[v];
      const Vec3 e = poly.vertices[(v + 1) % poly.Size()] - p;
      const double s = std::clamp((m.nodes[i] - p).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (m.nodes[i] - (p + s * e)).norm());
    }
    EXPECT_LT(best, 1e-9 * poly.Diameter()) << "node " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

// The last quality target: fewer triangles under 20 degrees than gmsh's 125 at the same
// spacing (docs/CONFORMING.md: the local refinement and the shared splits bring 154 down).
TEST(Conforming, Dfn128FewerThan125Under20Degrees) {
  const Meshed run = MeshIt(test::LoadCase("dfn128"), 0.06);
  EXPECT_LT(run.mesh.report.quality.anglesUnder20, 125u);
}

TEST(Conforming, SameResultWithOneAndTwoThreads) {
  const JointNetwork net = test::LoadCase("dfn128");
  const Meshed a = MeshIt(net, 0.1, false, 1, 3000), b = MeshIt(net, 0.1, false, 2, 3000);
  EXPECT_EQ(a.mesh.nodes, b.mesh.nodes);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.triangleFace, b.mesh.triangleFace);
}

// Small features: a 4 x 4 host joint z = 0 and a few vertical joints crossing it.
JointNetwork Host() {
  JointNetwork net;
  net.joints = {MakeJoint(1, {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0})};
  return net;
}

bool Reported(const MeshResult& m, int jointId) {
  for (const Diagnostic& d : m.report.diagnostics)
    if (d.severity == Severity::Warning && d.message.find("small feature") != std::string::npos &&
        (d.jointId == jointId || d.otherJointId == jointId))
      return true;
  return false;
}

constexpr double kR = 0.1;

TEST(ConformingSmallFeatures, TwoIntersectionsATenthOfRApart) {
  JointNetwork net = Host();
  const double x = 0.1 * kR;
  net.joints.push_back(MakeJoint(2, {0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1}));
  net.joints.push_back(MakeJoint(3, {x, -1.5, -1, x, 1.2, -1, x, 1.2, 1, x, -1.5, 1}));
  const Meshed run = MeshIt(net, kR);
  ExpectConforming(run, net);
  EXPECT_TRUE(Reported(run.mesh, 1));
}

TEST(ConformingSmallFeatures, TwoDegreeIntersectionAngle) {
  // Joints 2 and 3 cross joint 1 on lines through the origin 2 degrees apart.
  JointNetwork net = Host();
  const double a = 2.0 * M_PI / 180.0;
  const Vec3 d(std::cos(a), std::sin(a), 0);
  net.joints.push_back(MakeJoint(2, {-1.5, 0, -1, 1.5, 0, -1, 1.5, 0, 1, -1.5, 0, 1}));
  const Vec3 p = -1.2 * d, q = 1.2 * d;
  net.joints.push_back(MakeJoint(3, {p.x(), p.y(), -1, q.x(), q.y(), -1, q.x(), q.y(), 1, p.x(), p.y(), 1}));
  const Meshed run = MeshIt(net, kR);
  ExpectConforming(run, net);
  EXPECT_TRUE(Reported(run.mesh, 1));
}

TEST(ConformingSmallFeatures, IntersectionEndingNearACorner) {
  // Joint 2 (plane y = 2 - 0.05 r) crosses joint 1 from x = 0.5 to joint 1's edge x = 2, where
  // the segment ends 0.05 r from joint 1's corner (2, 2).
  JointNetwork net = Host();
  const double y = 2 - 0.05 * kR;
  net.joints.push_back(MakeJoint(2, {0.5, y, -1, 3, y, -1, 3, y, 1, 0.5, y, 1}));
  const Meshed run = MeshIt(net, kR);
  ExpectConforming(run, net);
  EXPECT_TRUE(Reported(run.mesh, 1));
}

TEST(ConformingSmallFeatures, SliverOfAHundredthOfR) {
  // Joint 2 (x = 2 - 0.01 r) cuts a sliver 0.01 r wide off joint 1 along its edge x = 2.
  JointNetwork net = Host();
  const double x = 2 - 0.01 * kR;
  net.joints.push_back(MakeJoint(2, {x, -3, -1, x, 3, -1, x, 3, 1, x, -3, 1}));
  const Meshed run = MeshIt(net, kR);
  ExpectConforming(run, net);
  EXPECT_TRUE(Reported(run.mesh, 1));
}

// Local refinement: joint 2 crosses the 4 x 4 host diagonally (45 degrees to its edges) and
// meets the host's top edge 0.2 r from the corner (2, 2) and its left edge 0.2 r from (-2, -2).
// With the 1D nodes alone the corner triangle (corner, segment end, the next node 2r down the
// right edge) has an angle of atan(0.2 r / 2 r) = 5.7 degrees; no graph angle is under 45
// degrees, so the refinement (boundary splits near the corners, shared splits on the segment,
// circumcentres) must leave no triangle under 20 degrees, and the mesh stays conforming.
std::size_t TrianglesUnder20(const MeshResult& m) {
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    n += MinimumAngleDeg(m.nodes[static_cast<std::size_t>(t[0])], m.nodes[static_cast<std::size_t>(t[1])],
                         m.nodes[static_cast<std::size_t>(t[2])]) < 20.0;
  return n;
}

TEST(ConformingRefinement, SegmentEndsNearTwoCorners) {
  JointNetwork net = Host();
  const Vec3 p(2 - 0.2 * kR, 2, 0), d = Vec3(-1, -1, 0).normalized();
  const Vec3 a = p - 0.5 * d, b = p + 6.5 * d;
  net.joints.push_back(MakeJoint(2, {a.x(), a.y(), -1, b.x(), b.y(), -1, b.x(), b.y(), 1, a.x(), a.y(), 1}));
  Meshed run;
  run.geometry = PrepareNetwork(net, {});
  MeshOptions mo;
  mo.method = Method::Conforming;
  ConformingOptions off;
  off.refineRounds = 0;
  off.starSweeps = 0;
  off.splitPasses = 0;
  MeshOptions moOff = mo;
  moOff.conforming = off;
  run.mesh = MeshConforming(run.geometry, moOff, kR);
  ExpectConforming(run, net);
  EXPECT_GT(TrianglesUnder20(run.mesh), 0u);  // the corner slivers, without refinement
  run.mesh = MeshConforming(run.geometry, mo, kR);
  ExpectConforming(run, net);
  EXPECT_EQ(TrianglesUnder20(run.mesh), 0u);
  EXPECT_TRUE(Reported(run.mesh, 1));
}

}  // namespace
}  // namespace jointmesh

namespace jointmesh {
namespace {

TEST(Conforming, AbortFromProgressStopsTheRun) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("dfn128"), {});
  MeshOptions mo;
  mo.method = Method::Conforming;
  int calls = 0;
  const MeshResult m = MeshConforming(g, mo, 0.06, [&](double fraction, double) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    ++calls;
    return false;
  });
  EXPECT_TRUE(m.report.aborted);
  EXPECT_GE(calls, 1);
  // The 1D discretisation is complete; joints not reached have no triangles.
  EXPECT_EQ(m.intersections.size(), g.segments.size());
  EXPECT_LT(std::set<int>(m.triangleJointId.begin(), m.triangleJointId.end()).size(), g.joints.size());
}

}  // namespace
}  // namespace jointmesh

namespace jointmesh {
namespace {

std::size_t CountContaining(const MeshResult& m, const std::string& text) {
  std::size_t n = 0;
  for (const Diagnostic& d : m.report.diagnostics) n += d.message.find(text) != std::string::npos;
  return n;
}

// The fixed 1D nodes keep the max overlap above 0.2 r, so the default run ends at its step
// limit on every joint: reported as such, never as converged.
TEST(ConformingRelaxation, StepLimitIsReportedNotConverged) {
  const JointNetwork net = test::LoadCase("three_orthogonal");
  const Meshed run = MeshIt(net, 0.1);
  EXPECT_FALSE(run.mesh.report.converged);
  EXPECT_FALSE(run.mesh.report.aborted);
  EXPECT_EQ(run.mesh.report.steps, ConformingOptions{}.maxRelaxSteps);
  EXPECT_EQ(CountContaining(run.mesh, "(the step limit), not converged"), run.geometry.joints.size());
  EXPECT_EQ(CountContaining(run.mesh, "0 stopped on the stall criterion, 3 at the step limit"), 1u);
}

// A stall criterion that can never be met (an improvement of 100%) stops every joint at the
// second check (step 20 of 500): reported as a stall, not converged, not aborted, and the mesh
// is still conforming.
TEST(ConformingRelaxation, StallIsReportedNotConverged) {
  const JointNetwork net = test::LoadCase("three_orthogonal");
  Meshed run;
  run.geometry = PrepareNetwork(net, {});
  MeshOptions mo;
  mo.method = Method::Conforming;
  ConformingOptions co;
  co.maxRelaxSteps = 500;
  co.stallChecks = 1;
  co.stallImprovement = 1.0;
  mo.conforming = co;
  run.mesh = MeshConforming(run.geometry, mo, 0.1);
  ExpectConforming(run, net);
  EXPECT_FALSE(run.mesh.report.converged);
  EXPECT_FALSE(run.mesh.report.aborted);
  EXPECT_EQ(run.mesh.report.steps, 20);
  EXPECT_EQ(CountContaining(run.mesh, "fell by less than 100% in the last 1 checks"),
            run.geometry.joints.size());
  EXPECT_EQ(CountContaining(run.mesh, "step limit), not converged"), 0u);
  EXPECT_EQ(CountContaining(run.mesh, "3 stopped on the stall criterion, 0 at the step limit"), 1u);
}

// Lattice seeding on a 2.4 x 2 rectangle at r = 0.1 with nothing after it (no relaxation,
// smoothing or refinement): 44 boundary nodes (12 pieces of 0.2 on the x edges, 10 on the y
// edges), E3 count ceil(4.8 / (pi 0.01) + 22) - 44 = 131, lattice spacing
// a = sqrt(2 * 4.8 / (sqrt(3) (131 + 22))). Lattice nodes have their nearest neighbour at exactly
// a, and their rows are parallel to a longest edge (y = 0 or y = 2), at multiples of the row
// height sqrt(3) a / 2 from it (the first row one row height inside). Before the lattice, the
// row along the 1D pieces (at sqrt(3) / 2 * 0.2 from every side, the apexes of the equilateral
// triangles on the pieces): the lattice keeps 1.3 r from it, so the lattice has the band's
// nodes fewer (61 of the 131 here).
TEST(ConformingSeeding, LatticeRowsAtTheCountsDensity) {
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(1, {0, 0, 0, 2.4, 0, 0, 2.4, 2, 0, 0, 2, 0}));
  const NetworkGeometry g = PrepareNetwork(net, {});
  MeshOptions mo;
  mo.method = Method::Conforming;
  ConformingOptions co;
  co.maxRelaxSteps = 0;
  co.smoothingIterations = 0;
  co.refineRounds = 0;
  co.starSweeps = 0;
  co.splitPasses = 0;
  mo.conforming = co;
  const MeshResult m = MeshConforming(g, mo, 0.1);
  std::size_t n1 = 0;
  while (n1 < m.nodeBoundary.size() && m.nodeBoundary[n1]) ++n1;
  ASSERT_EQ(n1, 44u);
  ASSERT_EQ(m.nodes.size() - n1, 131u);
  EXPECT_EQ(CountContaining(m, "relaxation off"), 1u);
  const double a = std::sqrt(2.0 * 4.8 / (std::sqrt(3.0) * (131.0 + 22.0)));
  const double rowH = 0.5 * std::sqrt(3.0) * a;
  std::size_t onLattice = 0, fromBottom = 0, fromTop = 0, onRow = 0;
  const double rowAt = 0.5 * std::sqrt(3.0) * 0.2;
  for (std::size_t i = n1; i < m.nodes.size(); ++i) {
    const Vec3& p = m.nodes[i];
    const double toSide = std::min({p.x(), 2.4 - p.x(), p.y(), 2.0 - p.y()});
    onRow += std::abs(toSide - rowAt) < 1e-9;
    double nearest = INFINITY;
    for (std::size_t j = n1; j < m.nodes.size(); ++j)
      if (j != i) nearest = std::min(nearest, (m.nodes[i] - m.nodes[j]).norm());
    if (std::abs(nearest - a) > 1e-9) continue;
    ++onLattice;
    const double up = m.nodes[i].y() / rowH, down = (2.0 - m.nodes[i].y()) / rowH;
    fromBottom += std::abs(up - std::round(up)) < 1e-9 && std::round(up) >= 1.0;
    fromTop += std::abs(down - std::round(down)) < 1e-9 && std::round(down) >= 1.0;
  }
  EXPECT_GE(onLattice, 55u);  // the random top-up fills the rest near the boundary
  // The row: the 44 pieces less the corner ones (their apex is 0.52 * 0.2 from the next side's
  // first node) and a few where two sides' rows meet.
  EXPECT_GE(onRow, 30u);
  EXPECT_LE(onRow, 36u);
  EXPECT_EQ(std::max(fromBottom, fromTop), onLattice);
}

}  // namespace
}  // namespace jointmesh
