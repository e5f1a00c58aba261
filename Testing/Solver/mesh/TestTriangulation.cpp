// SPDX-License-Identifier: GPL-3.0-or-later
// Per-face Delaunay with trimming, and the constrained triangulation, checked by independent
// geometry: hull areas, edge incidences, boundary loops, point coverage, exact polygon areas.
#include "NodeSets.h"
#include "TestSupport.h"
#include "conforming/BuildJointGraphs.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/mesh/Quality.h"
#include "jointmesh/paper/SplitPaper.h"
#include "mesh/TriangulateConstrained.h"
#include "mesh/TriangulateFaces.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>

namespace jointmesh {
namespace {

using test::NodeSetOptions;

constexpr double kR = 0.1;

// The nodes of face f projected to its frame (indexed by particle), and its triangles.
struct FaceView {
  std::vector<Vec2> xy;
  std::vector<std::array<int, 3>> tris;
  std::vector<int> nodes;  // particle indices of the face
};

FaceView View(const PlanarPolygon& poly, const Particles& p, const TriangleMesh& mesh, int f) {
  FaceView v;
  v.xy.resize(p.Size());
  for (std::size_t i = 0; i < p.Size(); ++i) {
    v.xy[i] = poly.plane.Project(p.Position(i));
    if (p.face[i] == f) v.nodes.push_back(static_cast<int>(i));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.face[t] == f) v.tris.push_back(mesh.triangles[t]);
  return v;
}

std::vector<Vec2> NodeCoords(const FaceView& v) {
  std::vector<Vec2> out;
  for (int i : v.nodes) out.push_back(v.xy[i]);
  return out;
}

double MeshArea(const FaceView& v) {
  double a = 0;
  for (const auto& t : v.tris) a += test::TriangleArea2d(v.xy[t[0]], v.xy[t[1]], v.xy[t[2]]);
  return a;
}

// The synthetic node sets (NodeSets.h) leave up to margin + spacing = 3.4r, plus drift and jitter,
// between the boundary nodes and the lattice, wider than a relaxed packing does (2r-3r): with the
// default cloud rule (3r) their boundary rows would come off. These options give them the cloud
// rule at 4r (an edge of 4r is the shortest with room for another particle at its middle) and the
// boundary edge rule at 3r.
TriangulationOptions SyntheticOptions() {
  TriangulationOptions o;
  o.cloudEdgeFactor = 4.0;
  o.maxBoundaryEdgeFactor = 3.0;
  return o;
}

std::vector<Vec2> Rectangle(double w, double h) { return {{0, 0}, {w, 0}, {w, h}, {0, h}}; }
std::vector<Vec2> LShape() { return {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2.5}, {0, 2.5}}; }

// Every check a trimmed paper-mode face must pass; returns the face's view.
void ExpectCleanFace(const PlanarPolygon& poly, const Particles& p, const TriangleMesh& mesh, int f,
                     const NodeSetOptions& o, std::mt19937& rng) {
  const FaceView v = View(poly, p, mesh, f);
  ASSERT_FALSE(v.tris.empty());
  const test::MeshTopology topo = test::Topology(v.xy, v.tris);
  EXPECT_EQ(topo.nonPositive, 0u) << "every triangle counter-clockwise around the face normal";
  EXPECT_EQ(topo.overusedEdges, 0u) << "an edge in more than two triangles means an overlap";
  EXPECT_EQ(topo.pinchedVertices, 0u);
  EXPECT_EQ(topo.boundaryLoops, 1u) << "one outer boundary, no hole";
  EXPECT_EQ(topo.Euler(), 1) << "a disk";
  EXPECT_EQ(topo.usedVertices, v.nodes.size()) << "every node is in the mesh";
  // 3D orientation agrees with the face normal.
  for (const auto& t : v.tris) {
    const Vec3 n = (p.Position(t[1]) - p.Position(t[0])).cross(p.Position(t[2]) - p.Position(t[0]));
    EXPECT_GT(n.dot(poly.plane.normal), 0.0);
    for (int i : t) EXPECT_EQ(p.face[i], f);
  }
  // Nothing outside the node cloud: no triangle centroid beyond the boundary drift (0.4r), or,
  // next to a reflex corner, beyond the centroid rule's 0.5r.
  const double drift = (o.boundaryDrift + o.jitter) * kR;
  for (const auto& t : v.tris) {
    const Vec2 c = (v.xy[t[0]] + v.xy[t[1]] + v.xy[t[2]]) / 3.0;
    if (!poly.Contains2d(c)) {
      EXPECT_LT(test::DistanceToBoundary(poly, c), std::max(drift, 0.5 * kR)) << c.transpose();
    }
  }
  // No hole and no overlap: points well inside the polygon are in exactly one triangle.
  Vec2 lo = poly.vertices2d[0], hi = lo;
  for (const Vec2& q : poly.vertices2d) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  int tested = 0;
  while (tested < 400) {
    const Vec2 q(ux(rng), uy(rng));
    if (!poly.Contains2d(q) || test::DistanceToBoundary(poly, q) < drift + 0.05 * kR) continue;
    ++tested;
    EXPECT_EQ(test::CoverCount(v.xy, v.tris, q), 1) << q.transpose();
  }
}

TEST(TriangulateFaces, PerfectLatticeGivesEquilateralTriangles) {
  const PlanarPolygon poly = test::MakePolygon(Vec3(1, 2, 3), Vec3(1, 1, 2), Rectangle(2.0, 1.5));
  Particles p;
  p.radius = kR;
  std::mt19937 rng(1);
  NodeSetOptions o;
  o.boundaryNodes = false;
  o.jitter = 0.0;
  o.boundaryDrift = 0.0;
  test::AddLatticeNodes(poly, 0, o, rng, p);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces({poly}, p, {}, mesh);
  std::vector<Vec3> nodes;
  for (std::size_t i = 0; i < p.Size(); ++i) nodes.push_back(p.Position(i));
  const QualityStats q = ComputeQuality(nodes, mesh.triangles);
  EXPECT_GT(q.meanQ, 0.99);
  EXPECT_GT(q.minQ, 0.999);
  EXPECT_EQ(rep.unusedNodes, 0u);
  EXPECT_NEAR(q.spacingMean, 1.9 * kR, 1e-9);
  EXPECT_LT(q.spacingCV, 1e-9);
  // 10 rows (y = k 1.9r sqrt(3)/2 <= 1.5) of 11 nodes (x = 0 .. 1.9 and, shifted rows, 0.095 ..
  // 1.995); between two rows 2 * 11 - 2 = 20 equilateral triangles. The trimmed ones are the 4 + 4
  // obtuse triangles closing the zigzag sides (hull edge sqrt(3) 1.9r = 3.3r > 3r).
  EXPECT_EQ(p.Size(), 110u);
  EXPECT_EQ(mesh.triangles.size(), 9u * 20u);
  // Rounding in the tilted plane may also leave slivers along the straight rows (trimmed too).
  EXPECT_GE(rep.trimmedTriangles, 8u);
}

TEST(TriangulateFaces, UntrimmedCoversTheConvexHullExactly) {
  const PlanarPolygon poly = test::MakePolygon(Vec3(0, 0, 0), Vec3(0.3, -0.2, 1), LShape());
  Particles p;
  p.radius = kR;
  std::mt19937 rng(7);
  test::AddLatticeNodes(poly, 0, {}, rng, p);
  TriangulationOptions options;
  options.cloudEdgeFactor = 0.0;
  options.maxBoundaryAngleDeg = 180.0;
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces({poly}, p, options, mesh);
  EXPECT_EQ(rep.trimmedTriangles, 0u);
  const FaceView v = View(poly, p, mesh, 0);
  const double hull = test::ConvexHullArea(NodeCoords(v));
  // Positive triangles whose areas sum to the area of the hull that contains them cannot overlap.
  EXPECT_NEAR(MeshArea(v), hull, 1e-12 * hull);
  const test::MeshTopology topo = test::Topology(v.xy, v.tris);
  EXPECT_EQ(topo.nonPositive, 0u);
  EXPECT_EQ(topo.overusedEdges, 0u);
  EXPECT_EQ(topo.boundaryLoops, 1u);
  EXPECT_EQ(topo.Euler(), 1);
  EXPECT_EQ(topo.usedVertices, p.Size());
  // Delaunay of N points in general position with H on the hull: 2N - 2 - H triangles.
  EXPECT_EQ(v.tris.size(), 2 * p.Size() - 2 - topo.boundaryEdges);
}

TEST(TriangulateFaces, DriftingBoundaryRectangleIsTrimmedToTheNodeCloud) {
  const PlanarPolygon poly = test::MakePolygon(Vec3(5, 0, 0), Vec3(0, 0, -1), Rectangle(3.0, 2.0));
  Particles p;
  p.radius = kR;
  std::mt19937 rng(11);
  const NodeSetOptions o;
  test::AddLatticeNodes(poly, 0, o, rng, p);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces({poly}, p, SyntheticOptions(), mesh);
  EXPECT_GT(rep.trimmedTriangles, 0u) << "inward-drifted boundary nodes leave hull slivers to trim";
  EXPECT_EQ(rep.unusedNodes, 0u);
  ExpectCleanFace(poly, p, mesh, 0, o, rng);
  // Trimmed area lies between the polygon shrunk by the drift and the hull.
  const FaceView v = View(poly, p, mesh, 0);
  const double area = MeshArea(v);
  EXPECT_LT(area, test::ConvexHullArea(NodeCoords(v)));
  EXPECT_GT(area, (3.0 - 0.8 * kR) * (2.0 - 0.8 * kR));
  // No boundary edge longer than the trimming threshold 3r.
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : v.tris)
    for (int i = 0; i < 3; ++i) ++count[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
  for (const auto& [e, c] : count)
    if (c == 1) {
      EXPECT_LE((v.xy[e.first] - v.xy[e.second]).norm(), 3.0 * kR);
    }
}

TEST(TriangulateFaces, ConcaveFaceLosesTheTrianglesBridgingItsNotch) {
  const PlanarPolygon poly = test::MakePolygon(Vec3(0, 0, 1), Vec3(1, 0, 0), LShape());
  for (std::uint32_t seed : {3u, 4u, 5u}) {
    Particles p;
    p.radius = kR;
    std::mt19937 rng(seed);
    const NodeSetOptions o;
    test::AddLatticeNodes(poly, 0, o, rng, p);
    TriangleMesh mesh;
    TriangulationOptions polygonRule = SyntheticOptions();
    polygonRule.maxCentroidOutsideFactor = 0.5;
    const TriangulationReport rep = TriangulateFaces({poly}, p, polygonRule, mesh);
    EXPECT_EQ(rep.unusedNodes, 0u);
    ExpectCleanFace(poly, p, mesh, 0, o, rng);
    // Without the polygon rule the edge and angle rules still empty the notch, but keep the
    // short-edged triangles across the reflex corner.
    TriangleMesh loose;
    TriangulateFaces({poly}, p, SyntheticOptions(), loose);
    EXPECT_GT(loose.triangles.size(), mesh.triangles.size());
    std::size_t acrossCorner = 0;
    const FaceView lv = View(poly, p, loose, 0);
    for (const auto& t : lv.tris) {
      const Vec2 c = (lv.xy[t[0]] + lv.xy[t[1]] + lv.xy[t[2]]) / 3.0;
      if (!poly.Contains2d(c) && test::DistanceToBoundary(poly, c) > 0.5 * kR) {
        ++acrossCorner;
        EXPECT_LT((c - Vec2(1, 1)).norm(), 3.0 * kR) << "only at the reflex corner";
      }
    }
    EXPECT_GE(acrossCorner, 1u);
    const FaceView v = View(poly, p, mesh, 0);
    EXPECT_NEAR(MeshArea(v), poly.Area(), 0.3 * kR * poly.Perimeter());
  }
}

TEST(TriangulateFaces, AngleRuleRemovesASliverOverAnInwardNode) {
  // Boundary nodes 1.4r apart, the middle one 0.3r inward: the hull edge (2.8r) is shorter than
  // the edge rule's 3r and the sliver's centroid is inside the polygon, but its angle opposite
  // the boundary edge is 180 - 2 atan(0.3 / 1.4) = 155.8 degrees.
  const PlanarPolygon poly = test::MakePolygon(Vec3::Zero(), Vec3::UnitZ(), Rectangle(2.8 * kR, 3 * kR));
  Particles p;
  p.radius = kR;
  for (const Vec2& q :
       {Vec2(0, 0), Vec2(1.4, 0.3), Vec2(2.8, 0), Vec2(0.7, 1.6), Vec2(2.1, 1.6), Vec2(1.4, 2.9)})
    p.Add(poly.plane.Lift(kR * q), 0, true);
  TriangleMesh kept, trimmed;
  TriangulationOptions off;
  off.maxBoundaryAngleDeg = 180.0;
  TriangulateFaces({poly}, p, off, kept);
  TriangulateFaces({poly}, p, {}, trimmed);
  const std::array<int, 3> sliver{0, 2, 1};  // counter-clockwise, smallest index first
  EXPECT_EQ(std::count(kept.triangles.begin(), kept.triangles.end(), sliver), 1);
  EXPECT_EQ(std::count(trimmed.triangles.begin(), trimmed.triangles.end(), sliver), 0);
  EXPECT_EQ(trimmed.triangles.size() + 1, kept.triangles.size());
}

// A hexagonal patch of side 2 (19 nodes of a lattice of spacing 2r: 6 * 2^2 = 24 equilateral
// triangles), in a tilted plane, with outliers farther than the cloud rule's 3r.
std::vector<Vec2> HexagonalPatch(bool withCentre) {
  std::vector<Vec2> pts;
  const double a = 2.0 * kR;
  for (int q = -2; q <= 2; ++q)
    for (int s = -2; s <= 2; ++s)
      if (std::abs(q + s) <= 2 && (withCentre || q != 0 || s != 0))
        pts.push_back(Vec2(q * a + s * a / 2, s * a * std::sqrt(3.0) / 2));
  return pts;
}

TEST(TriangulateFaces, HexagonalPatchKeepsItsTrianglesAndReportsFarOutliers) {
  const PlanarPolygon poly = test::MakePolygon(Vec3(1, 2, 3), Vec3(1, -1, 2), Rectangle(1, 1));
  Particles p;
  p.radius = kR;
  for (const Vec2& q : HexagonalPatch(true)) p.Add(poly.plane.Lift(q), 0, false);
  ASSERT_EQ(p.Size(), 19u);
  // One node 5r above the top row, and a pair 2r apart starting 5r right of the patch: 3 nodes with
  // no Delaunay triangle of edges <= 3r (the pair has a neighbour within 3r but no third node).
  const double top = 4.0 * kR * std::sqrt(3.0) / 2;
  p.Add(poly.plane.Lift(Vec2(0, top + 5 * kR)), 0, true);
  p.Add(poly.plane.Lift(Vec2(9 * kR, 0)), 0, true);
  p.Add(poly.plane.Lift(Vec2(11 * kR, 0)), 0, true);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces({poly}, p, {}, mesh);
  EXPECT_EQ(mesh.triangles.size(), 24u);
  EXPECT_EQ(rep.unusedNodes, 3u);
  EXPECT_EQ(rep.duplicateNodes, 0u);
  ASSERT_EQ(rep.isolated.size(), 1u);
  EXPECT_EQ(rep.isolated[0].face, 0);
  EXPECT_EQ(rep.isolated[0].nodes, 3u);
  const FaceView v = View(poly, p, mesh, 0);
  for (const auto& t : v.tris) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(t[i], 19) << "only patch nodes";
      EXPECT_NEAR((v.xy[t[i]] - v.xy[t[(i + 1) % 3]]).norm(), 2 * kR, 1e-12) << "equilateral";
    }
  }
  const test::MeshTopology topo = test::Topology(v.xy, v.tris);
  EXPECT_EQ(topo.usedVertices, 19u);
  EXPECT_EQ(topo.boundaryLoops, 1u);
  EXPECT_EQ(topo.Euler(), 1);
  EXPECT_EQ(topo.overusedEdges + topo.nonPositive, 0u);
  // The hexagon of side 4r: 6 sqrt(3)/4 (4r)^2.
  EXPECT_NEAR(MeshArea(v), 6 * std::sqrt(3.0) / 4 * 16 * kR * kR, 1e-12);
  // Without the cloud rule the hull reaches the outliers; the pair alone is no triangle.
  TriangulationOptions off;
  off.cloudEdgeFactor = 0.0;
  EXPECT_EQ(TriangulateFaces({poly}, p, off, mesh).unusedNodes, 0u);
}

TEST(TriangulateFaces, VacancyInsideTheCloudIsNoHole) {
  // Without its centre node the patch has a hexagonal vacancy of side 2r: its 4 triangles have a
  // diagonal of 2 sqrt(3) r or 4r, longer than 3r, but they are enclosed by short triangles and
  // stay: 24 - 6 + 4 = 22 triangles, the same area.
  const PlanarPolygon poly = test::MakePolygon(Vec3(0, 0, 0), Vec3(0, 0, 1), Rectangle(1, 1));
  Particles p;
  p.radius = kR;
  for (const Vec2& q : HexagonalPatch(false)) p.Add(poly.plane.Lift(q), 0, false);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces({poly}, p, {}, mesh);
  EXPECT_EQ(mesh.triangles.size(), 22u);
  EXPECT_EQ(rep.unusedNodes, 0u);
  EXPECT_TRUE(rep.isolated.empty());
  const FaceView v = View(poly, p, mesh, 0);
  const test::MeshTopology topo = test::Topology(v.xy, v.tris);
  EXPECT_EQ(topo.boundaryLoops, 1u);
  EXPECT_EQ(topo.Euler(), 1);
  EXPECT_NEAR(MeshArea(v), 6 * std::sqrt(3.0) / 4 * 16 * kR * kR, 1e-12);
}

// Several faces in one particle set, particles of different faces interleaved.
struct ManyFaces {
  std::vector<PlanarPolygon> faces;
  Particles particles;
};

ManyFaces MakeManyFaces(std::uint32_t seed) {
  ManyFaces m;
  m.faces.push_back(test::MakePolygon(Vec3(0, 0, 0), Vec3(0, 0, 1), Rectangle(2.0, 1.0)));
  m.faces.push_back(test::MakePolygon(Vec3(1, 0.5, 0), Vec3(1, 0, 0), LShape()));
  m.faces.push_back(test::MakePolygon(Vec3(0, 1, 0), Vec3(0.2, 1, 0.1), {{0, 0}, {2, 0}, {0.3, 1.2}}));
  m.faces.push_back(test::MakePolygon(Vec3(3, 3, 3), Vec3(-1, -1, -1), Rectangle(1.0, 3.0)));
  Particles ordered;
  ordered.radius = kR;
  std::mt19937 rng(seed);
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    test::AddLatticeNodes(m.faces[f], f, {}, rng, ordered);
  std::vector<std::size_t> perm(ordered.Size());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), rng);
  m.particles.radius = kR;
  for (std::size_t i : perm) m.particles.Add(ordered.Position(i), ordered.face[i], ordered.boundary[i]);
  return m;
}

TEST(TriangulateFaces, SeveralInterleavedFacesEachCleanAndInFaceOrder) {
  const ManyFaces m = MakeManyFaces(21);
  TriangleMesh mesh;
  TriangulationOptions polygonRule = SyntheticOptions();  // one face is concave
  polygonRule.maxCentroidOutsideFactor = 0.5;
  const TriangulationReport rep = TriangulateFaces(m.faces, m.particles, polygonRule, mesh);
  EXPECT_EQ(rep.unusedNodes, 0u);
  EXPECT_TRUE(rep.degenerateFaces.empty());
  ASSERT_EQ(mesh.face.size(), mesh.triangles.size());
  EXPECT_TRUE(std::is_sorted(mesh.face.begin(), mesh.face.end()));
  std::mt19937 rng(5);
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    SCOPED_TRACE(f);
    ExpectCleanFace(m.faces[f], m.particles, mesh, f, {}, rng);
  }
}

TEST(TriangulateFaces, BoundaryNodesFarOutsideThePolygonStayInTheMesh) {
  // Paper-mode boundary particles wander several r off the polygon: the default rules follow the
  // nodes; the polygon rule would peel the boundary row off and drop its nodes.
  const PlanarPolygon poly = test::MakePolygon(Vec3(0, 0, 0), Vec3(1, 2, 2), Rectangle(2.0, 1.2));
  Particles p;
  p.radius = kR;
  std::mt19937 rng(13);
  NodeSetOptions o;
  o.boundaryOffset = 2.0;
  test::AddLatticeNodes(poly, 0, o, rng, p);
  TriangleMesh mesh;
  TriangulationOptions options = SyntheticOptions();
  options.cloudEdgeFactor = 6.0;  // the boundary row is 2r further out than in SyntheticOptions
  EXPECT_EQ(TriangulateFaces({poly}, p, options, mesh).unusedNodes, 0u);
  const FaceView v = View(poly, p, mesh, 0);
  const test::MeshTopology topo = test::Topology(v.xy, v.tris);
  EXPECT_EQ(topo.boundaryLoops, 1u);
  EXPECT_EQ(topo.Euler(), 1);
  EXPECT_EQ(topo.overusedEdges + topo.nonPositive, 0u);
  TriangulationOptions polygonRule = options;
  polygonRule.maxCentroidOutsideFactor = 0.5;
  EXPECT_GT(TriangulateFaces({poly}, p, polygonRule, mesh).unusedNodes, 0u);
}

TEST(TriangulateFaces, SameOutputOnOneAndTwoThreads) {
  const ManyFaces m = MakeManyFaces(33);
  TriangulationOptions one, two;
  one.numberOfThreads = 1;
  two.numberOfThreads = 2;
  TriangleMesh a, b;
  TriangulateFaces(m.faces, m.particles, one, a);
  TriangulateFaces(m.faces, m.particles, two, b);
  EXPECT_FALSE(a.triangles.empty());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.face, b.face);
}

TEST(TriangulateFaces, DegenerateFacesAndDuplicatesAreReported) {
  std::vector<PlanarPolygon> faces(4, test::MakePolygon(Vec3(0, 0, 0), Vec3(0, 0, 1), Rectangle(1, 1)));
  Particles p;
  p.radius = kR;
  p.Add(Vec3(0, 0, 0), 0, true);  // face 0: two nodes
  p.Add(Vec3(1, 0, 0), 0, true);
  for (int i = 0; i < 4; ++i) p.Add(Vec3(0.2 * i, 0.1 * i, 0), 1, false);  // face 1: collinear
  // face 2: no node. face 3: a unit right triangle and a duplicate of its first corner
  p.Add(Vec3(0, 0, 0), 3, false);
  p.Add(Vec3(0.2, 0, 0), 3, false);
  p.Add(Vec3(0, 0.2, 0), 3, false);
  p.Add(Vec3(0, 0, 0), 3, false);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces(faces, p, {}, mesh);
  EXPECT_EQ(rep.degenerateFaces, (std::vector<int>{0, 1}));
  EXPECT_EQ(rep.duplicateNodes, 1u);
  EXPECT_EQ(rep.unusedNodes, 2u + 4u + 1u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (std::array<int, 3>{6, 7, 8})) << "the first of the duplicates is kept";
  EXPECT_EQ(mesh.face[0], 3);
}

TEST(TriangulateFaces, FaceIndexOutOfRangeAndNonFiniteNodesThrow) {
  Particles p;
  p.radius = kR;
  p.Add(Vec3(0, 0, 0), 1, false);
  TriangleMesh mesh;
  Particles q;
  q.radius = kR;
  q.Add(Vec3(0, 0, 0), 0, false);
  q.Add(Vec3(std::nan(""), 0, 0), 0, false);
  EXPECT_THROW(
      TriangulateFaces({test::MakePolygon(Vec3(0, 0, 0), Vec3(0, 0, 1), Rectangle(1, 1))}, q, {}, mesh),
      JointMeshError);
  std::vector<std::array<int, 3>> tris;
  EXPECT_THROW(TriangulateConstrained({{0, 0}, {1, 0}, {0, INFINITY}}, {{0, 1}, {1, 2}, {2, 0}}, {}, tris),
               JointMeshError);
  EXPECT_THROW(
      TriangulateFaces({test::MakePolygon(Vec3(0, 0, 0), Vec3(0, 0, 1), Rectangle(1, 1))}, p, {}, mesh),
      JointMeshError);
}

// ---------------------------------------------------------------- constrained

// A planar straight-line graph built point by point: nodes every `step` along straight edges.
struct Graph {
  std::vector<Vec2> points;
  std::vector<std::array<int, 2>> boundary, inner;

  int Point(const Vec2& p) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (points[i] == p) return static_cast<int>(i);
    points.push_back(p);
    return static_cast<int>(points.size()) - 1;
  }
  // Points along a to b at about `step`, consecutive pairs added as edges.
  void Chain(const Vec2& a, const Vec2& b, double step, bool isBoundary) {
    const int m = std::max(1, static_cast<int>(std::lround((b - a).norm() / step)));
    int prev = Point(a);
    for (int k = 1; k <= m; ++k) {
      const int cur = Point(k == m ? b : Vec2(a + (b - a) * (static_cast<double>(k) / m)));
      (isBoundary ? boundary : inner).push_back({prev, cur});
      prev = cur;
    }
  }
  void Loop(const std::vector<Vec2>& corners, double step) {
    for (std::size_t i = 0; i < corners.size(); ++i)
      Chain(corners[i], corners[(i + 1) % corners.size()], step, true);
  }
  // Jittered lattice points inside `poly` away from every edge by `clearance`.
  void Fill(const PlanarPolygon& poly, double h, double clearance, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-0.15 * h, 0.15 * h);
    std::vector<std::array<int, 2>> all = boundary;
    all.insert(all.end(), inner.begin(), inner.end());
    for (double y = -h; y < 4; y += h * 0.866)
      for (double x = -h; x < 4; x += h) {
        const Vec2 q(x + u(rng), y + u(rng));
        if (!poly.Contains2d(q)) continue;
        bool clear = true;
        for (const auto& e : all)
          clear = clear && test::DistanceToSegment(q, points[e[0]], points[e[1]]) > clearance;
        if (clear) points.push_back(q);
      }
  }
};

std::set<std::pair<int, int>> EdgeSet(const std::vector<std::array<int, 3>>& tris) {
  std::set<std::pair<int, int>> s;
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) s.insert({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
  return s;
}

// Triangles on each side of every undirected edge.
std::map<std::pair<int, int>, int> EdgeUse(const std::vector<std::array<int, 3>>& tris) {
  std::map<std::pair<int, int>, int> m;
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) ++m[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
  return m;
}

double Area(const std::vector<Vec2>& pts, const std::vector<std::array<int, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) a += test::TriangleArea2d(pts[t[0]], pts[t[1]], pts[t[2]]);
  return a;
}

void ExpectConstraintsHonoured(const Graph& g, const std::vector<std::array<int, 3>>& tris) {
  const auto use = EdgeUse(tris);
  for (const auto& e : g.boundary) {
    const auto it = use.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
    ASSERT_NE(it, use.end()) << "boundary edge " << e[0] << "-" << e[1] << " is a mesh edge";
    EXPECT_EQ(it->second, 1) << "boundary edge with one triangle inside";
  }
  for (const auto& e : g.inner) {
    const auto it = use.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
    ASSERT_NE(it, use.end()) << "inner edge " << e[0] << "-" << e[1] << " is a mesh edge";
    EXPECT_EQ(it->second, 2) << "inner edge with a triangle on each side";
  }
  const test::MeshTopology topo = test::Topology(g.points, tris);
  EXPECT_EQ(topo.nonPositive, 0u);
  EXPECT_EQ(topo.overusedEdges, 0u);
}

TEST(TriangulateConstrained, SquareWithInnerSegmentAndTJunction) {
  // Unit square; an inner segment y = 0.5 from x = 0.2 to 0.8; from its middle a segment up to
  // the top edge (a T-junction on the boundary and one on the inner segment).
  Graph g;
  g.Loop({{0, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}}, 0.1);
  g.Chain({0.2, 0.5}, {0.5, 0.5}, 0.1, false);
  g.Chain({0.5, 0.5}, {0.8, 0.5}, 0.1, false);
  g.Chain({0.5, 0.5}, {0.5, 1.0}, 0.1, false);
  const PlanarPolygon square =
      test::MakePolygon(Vec3::Zero(), Vec3::UnitZ(), {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  std::mt19937 rng(2);
  g.Fill(square, 0.1, 0.04, rng);
  const std::size_t inside = g.points.size();
  g.points.push_back({1.5, 0.5});  // points outside the domain are left out
  g.points.push_back({-0.3, 1.4});
  std::vector<std::array<int, 3>> tris;
  const ConstrainedReport rep = TriangulateConstrained(g.points, g.boundary, g.inner, tris);
  EXPECT_EQ(rep.duplicatePoints, 0u);
  EXPECT_EQ(rep.splitConstraints, 0u);
  EXPECT_EQ(rep.constraintsOutside, 0u);
  EXPECT_EQ(rep.unusedPoints, 2u);
  ExpectConstraintsHonoured(g, tris);
  EXPECT_NEAR(Area(g.points, tris), 1.0, 1e-12);
  for (const auto& t : tris)
    for (int i : t) EXPECT_LT(static_cast<std::size_t>(i), inside);
  const test::MeshTopology topo = test::Topology(g.points, tris);
  EXPECT_EQ(topo.boundaryLoops, 1u);
  EXPECT_EQ(topo.Euler(), 1);
  EXPECT_EQ(topo.usedVertices, inside);
}

TEST(TriangulateConstrained, HoleIsLeftOutByNestingLevel) {
  // An L-shaped domain with a square hole and, around the hole, an inner segment that ends on it.
  Graph g;
  g.Loop({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2.5}, {0, 2.5}}, 0.1);
  g.Loop({{0.3, 0.3}, {0.3, 0.6}, {0.6, 0.6}, {0.6, 0.3}}, 0.1);  // clockwise: orientation is free
  g.Chain({0.6, 0.5}, {2.5, 0.5}, 0.1, false);
  const PlanarPolygon outer = test::MakePolygon(Vec3::Zero(), Vec3::UnitZ(), LShape());
  const PlanarPolygon hole =
      test::MakePolygon(Vec3::Zero(), Vec3::UnitZ(), {{0.3, 0.3}, {0.6, 0.3}, {0.6, 0.6}, {0.3, 0.6}});
  std::mt19937 rng(3);
  Graph filled = g;
  filled.Fill(outer, 0.1, 0.04, rng);
  std::vector<Vec2> keep(filled.points.begin(),
                         filled.points.begin() + static_cast<std::ptrdiff_t>(g.points.size()));
  for (std::size_t i = g.points.size(); i < filled.points.size(); ++i)
    if (!hole.Contains2d(filled.points[i])) keep.push_back(filled.points[i]);
  keep.push_back({0.45, 0.45});  // a point in the hole is left out
  g.points = keep;
  std::vector<std::array<int, 3>> tris;
  EXPECT_EQ(TriangulateConstrained(g.points, g.boundary, g.inner, tris).unusedPoints, 1u);
  ExpectConstraintsHonoured(g, tris);
  const double area = 3.0 + 1.5 - 0.09;
  EXPECT_NEAR(Area(g.points, tris), area, 1e-12 * area);
  for (const auto& t : tris) {
    const Vec2 c = (g.points[t[0]] + g.points[t[1]] + g.points[t[2]]) / 3.0;
    EXPECT_TRUE(outer.Contains2d(c) && !hole.Contains2d(c)) << c.transpose();
  }
  const test::MeshTopology topo = test::Topology(g.points, tris);
  EXPECT_EQ(topo.boundaryLoops, 2u);
  EXPECT_EQ(topo.Euler(), 0) << "an annulus";
}

TEST(TriangulateConstrained, PointOnABoundaryEdgeSplitsIt) {
  const std::vector<Vec2> pts{{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 0}, {1, 0.5}};
  const std::vector<std::array<int, 2>> boundary{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  std::vector<std::array<int, 3>> tris;
  const ConstrainedReport rep = TriangulateConstrained(pts, boundary, {}, tris);
  EXPECT_EQ(rep.splitConstraints, 1u);
  EXPECT_NEAR(Area(pts, tris), 2.0, 1e-15);
  const auto edges = EdgeSet(tris);
  EXPECT_TRUE(edges.count({0, 4}) && edges.count({1, 4}));
  EXPECT_FALSE(edges.count({0, 1}));
  EXPECT_EQ(tris.size(), 5u);
}

TEST(TriangulateConstrained, DuplicatePointsUseTheFirstIndex) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 1}};
  const std::vector<std::array<int, 2>> boundary{{0, 1}, {1, 4}, {4, 3}, {3, 0}};
  std::vector<std::array<int, 3>> tris;
  const ConstrainedReport rep = TriangulateConstrained(pts, boundary, {}, tris);
  EXPECT_EQ(rep.duplicatePoints, 1u);
  EXPECT_EQ(rep.unusedPoints, 1u);
  ASSERT_EQ(tris.size(), 2u);
  for (const auto& t : tris)
    for (int i : t) EXPECT_NE(i, 4);
  EXPECT_NEAR(Area(pts, tris), 1.0, 1e-15);
}

TEST(TriangulateConstrained, CrossingConstraintsAndBadEdgesThrow) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.2, 0.2}, {0.8, 0.8}, {0.2, 0.8}, {0.8, 0.2}};
  const std::vector<std::array<int, 2>> boundary{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  std::vector<std::array<int, 3>> tris;
  try {
    TriangulateConstrained(pts, boundary, {{4, 5}, {6, 7}}, tris);
    ADD_FAILURE() << "crossing inner edges must throw";
  } catch (const JointMeshError& e) {
    EXPECT_NE(std::string(e.what()).find("inner edge 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TriangulateConstrained(pts, boundary, {{4, 8}}, tris), JointMeshError);
  EXPECT_THROW(TriangulateConstrained(pts, boundary, {{4, 4}}, tris), JointMeshError);
  // Repeated and overlapping collinear constraints are merged.
  std::vector<Vec2> more = pts;
  more.push_back({0.5, 0.5});
  ConstrainedReport rep;
  ASSERT_NO_THROW(rep = TriangulateConstrained(more, boundary, {{0, 1}, {4, 5}, {8, 5}}, tris));
  EXPECT_EQ(rep.splitConstraints, 1u) << "4-5 through point 8";
  EXPECT_NEAR(Area(more, tris), 1.0, 1e-15);
  const auto edges = EdgeSet(tris);
  EXPECT_TRUE(edges.count({4, 8}) && edges.count({5, 8}) && edges.count({0, 1}));
  // No triangle from collinear or no points.
  EXPECT_EQ(TriangulateConstrained({{0, 0}, {1, 1}, {2, 2}}, {{0, 1}, {1, 2}}, {}, tris).unusedPoints, 3u);
  EXPECT_TRUE(tris.empty());
  EXPECT_EQ(TriangulateConstrained({}, {}, {}, tris).unusedPoints, 0u);
  EXPECT_TRUE(tris.empty());
  // Edges that only share end points are fine.
  EXPECT_NO_THROW(TriangulateConstrained(pts, boundary, {{4, 5}, {5, 6}, {4, 0}}, tris));
  EXPECT_NEAR(Area(pts, tris), 1.0, 1e-15);
}

// The planar straight-line graphs of real networks (boundary, intersection segments cut at triple
// points and T-junctions), with nodes every ~`step` along every graph edge as the conforming
// method places them: every constraint is a mesh edge, the area is the joint's.
void ExpectGraphsTriangulate(const JointNetwork& net, double step) {
  const NetworkGeometry geo = PrepareNetwork(net, {});
  const std::vector<JointGraph> graphs = BuildJointGraphs(geo);
  ASSERT_EQ(graphs.size(), geo.joints.size());
  std::size_t inner = 0;
  for (const JointGraph& jg : graphs) {
    SCOPED_TRACE("joint " + std::to_string(geo.joints[jg.joint].id));
    Graph g;
    g.points = jg.vertices2d;
    for (std::size_t e = 0; e < jg.edges.size(); ++e)
      g.Chain(jg.vertices2d[jg.edges[e][0]], jg.vertices2d[jg.edges[e][1]], step, jg.edgeSegment[e] < 0);
    inner += g.inner.size();
    std::vector<std::array<int, 3>> tris;
    ConstrainedReport rep;
    ASSERT_NO_THROW(rep = TriangulateConstrained(g.points, g.boundary, g.inner, tris));
    EXPECT_EQ(rep.duplicatePoints, 0u);
    EXPECT_EQ(rep.splitConstraints, 0u);
    EXPECT_EQ(rep.constraintsOutside, 0u);
    ExpectConstraintsHonoured(g, tris);
    const double area = geo.joints[jg.joint].polygon.Area();
    EXPECT_NEAR(Area(g.points, tris), area, 1e-12 * area);
  }
  EXPECT_GT(inner, 0u);
}

TEST(TriangulateConstrained, JointGraphsOfTheBundledCases) {
  ExpectGraphsTriangulate(test::LoadCase("two_joints"), 0.2);
  ExpectGraphsTriangulate(test::LoadCase("three_orthogonal"), 0.2);
  ExpectGraphsTriangulate(test::LoadCase("dfn128"), 0.12);
  ExpectGraphsTriangulate(ReadNetworkFile(test::TestDataPath("porepy_benchmark_3d_case_3.csv")).network, 0.1);
}

TEST(TriangulateFaces, PaperFacesOfDfn128WithSyntheticNodes) {
  const NetworkGeometry geo = PrepareNetwork(test::LoadCase("dfn128"), {});
  const SplitResult split = SplitPaper(geo, {});
  std::vector<PlanarPolygon> faces;
  for (const Face& f : split.faces) faces.push_back(f.polygon);
  Particles p;
  p.radius = 0.06;
  std::mt19937 rng(8);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) test::AddLatticeNodes(faces[f], f, {}, rng, p);
  TriangleMesh mesh;
  const TriangulationReport rep = TriangulateFaces(faces, p, SyntheticOptions(), mesh);
  std::vector<Vec3> nodes;
  for (std::size_t i = 0; i < p.Size(); ++i) nodes.push_back(p.Position(i));
  const QualityStats q = ComputeQuality(nodes, mesh.triangles, p.face);
  // Figures for the record (the synthetic nodes crowd at acute corners and in faces thinner than
  // r, so their quality says little about the relaxed packings).
  std::printf(
      "dfn128 faces %zu nodes %zu triangles %zu trimmed %zu unused %zu degenerate %zu meanQ %.4f p01Q %.4f "
      "minQ %.4f <20 %zu <10 %zu\n",
      faces.size(), p.Size(), mesh.triangles.size(), rep.trimmedTriangles, rep.unusedNodes,
      rep.degenerateFaces.size(), q.meanQ, q.p01Q, q.minQ, q.anglesUnder20, q.anglesUnder10);
  // The cloud rule may cut a face into pieces (thin faces, acute corners: the synthetic nodes
  // leave gaps wider than 4r there) but never opens a hole: V - E + F = number of pieces.
  std::size_t bad = 0, severalPieces = 0;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const FaceView v = View(faces[f], p, mesh, f);
    const test::MeshTopology topo = test::Topology(v.xy, v.tris);
    if (topo.components > 1 || topo.pinchedVertices > 0) ++severalPieces;
    if (topo.Euler() != static_cast<long>(topo.components) || topo.usedVertices != v.nodes.size() ||
        topo.nonPositive || topo.overusedEdges) {
      ++bad;
      std::printf(
          "face %d: nodes %zu used %zu tris %zu loops %zu euler %ld pinched %zu area %.4g short edge %.4g\n",
          f, v.nodes.size(), topo.usedVertices, v.tris.size(), topo.boundaryLoops, topo.Euler(),
          topo.pinchedVertices, faces[f].Area(), faces[f].ShortestEdge());
    }
  }
  std::printf("faces in several pieces or pinched: %zu\n", severalPieces);
  EXPECT_EQ(bad, 0u) << "every face without holes, with every node";
  EXPECT_EQ(rep.unusedNodes, 0u);
  EXPECT_TRUE(rep.degenerateFaces.empty());
}

}  // namespace
}  // namespace jointmesh
