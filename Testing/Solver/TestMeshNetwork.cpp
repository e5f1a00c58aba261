// SPDX-License-Identifier: GPL-3.0-or-later
// MeshNetwork end to end with the Paper method (split faces, otherwise default options) on the bundled cases:
// convergence, planarity of every face's nodes, triangle quality, no overlapping triangles
// (independent separating-axis check), triangle area against the node hull, thread
// independence, seeds, abort.

#include "IndependentChecks.h"
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/geometry/Validation.h"
#include "jointmesh/paper/SplitPaper.h"
#include "relax/RelaxParticles.h"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace jointmesh;

namespace {

// These tests pin down the paper's method, whatever the default method is.
MeshOptions PaperMethodOptions() {
  MeshOptions o;
  o.method = Method::Paper;
  return o;
}

const MeshResult& Meshed(const std::string& name, int threads) {
  static std::map<std::pair<std::string, int>, MeshResult> cache;
  auto it = cache.find({name, threads});
  if (it == cache.end()) {
    MeshOptions o = PaperMethodOptions();
    o.numberOfThreads = threads;
    it = cache.emplace(std::make_pair(name, threads), MeshNetwork(test::LoadCase(name), o)).first;
  }
  return it->second;
}

using P2 = Eigen::Vector2d;
using test::ConvexHullArea;
using test::Cross;

// Fraction of the node hull area covered by triangles: the whole run, and the worst face.
struct Coverage {
  double total = 0.0, worst = 1.0;
};

Coverage CheckMesh(const MeshResult& m) {
  const RunReport& rep = m.report;
  Coverage coverage;
  EXPECT_TRUE(rep.converged) << "max overlap " << rep.maxOverlap;
  EXPECT_LT(rep.maxOverlap, 0.2);
  EXPECT_FALSE(rep.aborted);
  const double r = rep.radius;
  if (!(r > 0.0)) {
    ADD_FAILURE() << "no radius";
    return coverage;
  }
  EXPECT_GE(rep.quality.meanQ, 0.95);

  std::map<int, std::vector<int>> nodesOf, trianglesOf;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) nodesOf[m.nodeFace[i]].push_back(static_cast<int>(i));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    trianglesOf[m.triangleFace[t]].push_back(static_cast<int>(t));
    for (int v : m.triangles[t]) EXPECT_EQ(m.nodeFace[static_cast<std::size_t>(v)], m.triangleFace[t]);
  }
  EXPECT_EQ(nodesOf.size(), rep.faces);

  double worstArea = 1.0, hullSum = 0.0, areaSum = 0.0;
  for (const auto& [face, ids] : nodesOf) {
    // Least-squares plane of the face's nodes: every node on it to 1e-9 of the face's extent.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : ids) mean += m.nodes[static_cast<std::size_t>(i)];
    mean /= static_cast<double>(ids.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    double extent = 0.0;
    for (int i : ids) {
      const Eigen::Vector3d d = m.nodes[static_cast<std::size_t>(i)] - mean;
      cov += d * d.transpose();
      extent = std::max(extent, d.norm());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const Eigen::Vector3d nrm = es.eigenvectors().col(0);
    const Eigen::Vector3d u = es.eigenvectors().col(2), w = es.eigenvectors().col(1);
    double off = 0.0;
    for (int i : ids) off = std::max(off, std::abs((m.nodes[static_cast<std::size_t>(i)] - mean).dot(nrm)));
    EXPECT_LE(off, 1e-9 * std::max(extent, r)) << "face " << face;

    auto to2 = [&](int i) {
      const Eigen::Vector3d d = m.nodes[static_cast<std::size_t>(i)] - mean;
      return P2(d.dot(u), d.dot(w));
    };
    std::vector<P2> pts;
    for (int i : ids) pts.push_back(to2(i));
    const double hull = ConvexHullArea(pts);

    // Triangles: area against the hull; no two overlap (candidates from a grid of 2r cells).
    const auto tit = trianglesOf.find(face);
    if (tit == trianglesOf.end()) {
      // Only a face with too few nodes, or whose nodes were all thrown apart (farther than the
      // cloud rule's 3r), may be left without triangles, and it is reported.
      bool reported = false;
      for (const Diagnostic& diag : rep.diagnostics)
        reported = reported || diag.message.find("face " + std::to_string(face) + " ") != std::string::npos;
      EXPECT_TRUE(reported || hull < 2.0 * r * r)
          << "face " << face << " has no triangle (" << ids.size() << " nodes) and is not reported";
      hullSum += hull;
      continue;
    }
    const std::vector<int>& tris = tit->second;
    std::vector<std::array<P2, 3>> t2(tris.size());
    double area = 0.0;
    for (std::size_t k = 0; k < tris.size(); ++k) {
      for (int v = 0; v < 3; ++v)
        t2[k][static_cast<std::size_t>(v)] =
            to2(m.triangles[static_cast<std::size_t>(tris[k])][static_cast<std::size_t>(v)]);
      area += 0.5 * std::abs(Cross(t2[k][0], t2[k][1], t2[k][2]));
    }
    EXPECT_LE(area, hull * (1.0 + 1e-9)) << "face " << face;
    worstArea = std::min(worstArea, area / hull);
    hullSum += hull;
    areaSum += area;
    const std::size_t overlapping = test::ForEachOverlappingPair(
        t2, 2.0 * r, 1e-9 * r, [](std::size_t, std::size_t) { return true; },
        [](std::size_t, std::size_t) {});
    EXPECT_EQ(overlapping, 0u) << "face " << face;
  }
  // The trimming only peels bridging triangles off the hull: the mesh covers most of it.
  coverage.total = areaSum / hullSum;
  coverage.worst = worstArea;
  std::printf("triangle area / node hull area: total %.4f, worst face %.4f\n", coverage.total,
              coverage.worst);
  return coverage;
}

}  // namespace

TEST(Mesher, TwoJointsEndToEnd) {
  const MeshResult& m = Meshed("two_joints", 0);
  EXPECT_EQ(m.report.faces, 3u);
  CheckMesh(m);
}

TEST(Mesher, ThreeOrthogonalEndToEnd) { CheckMesh(Meshed("three_orthogonal", 0)); }

TEST(Mesher, Dfn128EndToEnd) { CheckMesh(Meshed("dfn128", 1)); }

// The packing bounds on the split faces: nearest same-face node spacing mean in
// [1.8 r, 2.0 r] with a coefficient of variation under 0.08; and every face's fitted normal
// within 4 degrees of its joint's normal (the paper's bound).
TEST(Mesher, Dfn128DenseEvenAndNormalsTurnLessThanFourDegrees) {
  const MeshResult& m = Meshed("dfn128", 1);
  const double r = m.report.radius;
  EXPECT_GE(m.report.quality.spacingMean, 1.8 * r);
  EXPECT_LE(m.report.quality.spacingMean, 2.0 * r);
  EXPECT_LT(m.report.quality.spacingCV, 0.08);
  const ValidationResult v = ValidateNetwork(test::LoadCase("dfn128"), {});
  std::map<int, const PlanarPolygon*> byId;
  for (const ValidJoint& j : v.joints) byId[j.id] = &j.polygon;
  std::map<int, std::vector<std::size_t>> nodesOf;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) nodesOf[m.nodeFace[i]].push_back(i);
  double worst = 0.0;
  for (const auto& [face, ids] : nodesOf) {
    if (ids.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i : ids) mean += m.nodes[i];
    mean /= static_cast<double>(ids.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t i : ids) cov += (m.nodes[i] - mean) * (m.nodes[i] - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    if (!(es.eigenvalues()(1) > 1e-12 * es.eigenvalues()(2))) continue;  // collinear nodes: no plane
    const Vec3 n0 = byId.at(m.nodeJointId[ids.front()])->plane.normal;
    const double c = std::min(1.0, std::abs(es.eigenvectors().col(0).dot(n0)));
    worst = std::max(worst, std::acos(c) * 180.0 / 3.14159265358979);
  }
  EXPECT_LT(worst, 4.0);
  // The seeding's r_min fallbacks come as one summary warning, not one per face.
  std::size_t perFace = 0, summary = 0;
  for (const Diagnostic& d : m.report.diagnostics) {
    perFace += d.message.find("r_min lowered to") != std::string::npos;
    summary += d.message.find("seeding lowered r_min") != std::string::npos;
  }
  EXPECT_EQ(perFace, 0u);
  EXPECT_LE(summary, 1u);
}

// E14 bounds a node's offset along its joint's normal by 2r (nodes are seeded on the joint).
// The plane projection after the E14 clamp used to let split-face nodes exceed it (2.06 r);
// the Paper method keeps every face plane inside it (RelaxOptions::Plane::keepWithinNormalLimit).
TEST(Mesher, Dfn128NodesWithinE14OfTheirJointPlane) {
  const MeshResult& m = Meshed("dfn128", 1);
  const ValidationResult v = ValidateNetwork(test::LoadCase("dfn128"), {});
  std::map<int, const PlanarPolygon*> byId;
  for (const ValidJoint& j : v.joints) byId[j.id] = &j.polygon;
  double worst = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const PlanarPolygon* p = byId.at(m.nodeJointId[i]);
    worst = std::max(worst, std::abs(p->plane.SignedDistance(m.nodes[i])) / m.report.radius);
  }
  EXPECT_LE(worst, 2.0 + 1e-9);
}

// The cloud rule of the triangulation (TriangulationOptions::cloudEdgeFactor, 3r), checked from
// the nodes alone, per face, in the plane of the face polygon (where the triangulation works):
// - no node of a short Delaunay triangle is left out: an unused node is never the corner of a
//   triangle of same-face nodes with all edges <= 3r whose circumcircle holds no other node of
//   the face (brute force, no triangulation library);
// - no hole: V - E + F equals the number of pieces (vertex-connected), no edge in more than two
//   triangles or twice in one direction; every boundary edge at most 3r;
// - every unused node is reported, in one warning of the run;
// - area: the triangles cover at least `minCover` of the convex hull of the face's used nodes
//   on every face in one piece with at least 100 nodes (split faces are convex).
namespace {

struct CloudFigures {
  std::size_t unused = 0, pieces = 0, faces = 0;
  double worstCover = 1.0;
};

CloudFigures CheckCloud(const std::string& name, const MeshResult& m, double minCover) {
  CloudFigures out;
  // The faces MeshNetwork triangulated (default options): lengths in their planes.
  const SplitResult split = SplitPaper(PrepareNetwork(test::LoadCase(name), {}), {});
  if (split.faces.size() != m.report.faces) {
    ADD_FAILURE() << "faces differ";
    return out;
  }
  const double r = m.report.radius, d = 3.0 * r;
  std::map<int, std::vector<int>> nodesOf, trianglesOf;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) nodesOf[m.nodeFace[i]].push_back(static_cast<int>(i));
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    trianglesOf[m.triangleFace[t]].push_back(static_cast<int>(t));
  std::vector<char> used(m.nodes.size(), 0);
  for (const auto& t : m.triangles)
    for (int v : t) used[static_cast<std::size_t>(v)] = 1;
  for (const auto& [face, ids] : nodesOf) {
    ++out.faces;
    const Plane& plane = split.faces[static_cast<std::size_t>(face)].polygon.plane;
    auto to2 = [&](int i) { return P2(plane.Project(m.nodes[static_cast<std::size_t>(i)])); };
    auto length = [&](int i, int j) { return (to2(i) - to2(j)).norm(); };
    // Unused nodes: no empty-circumcircle triangle with short edges at them.
    for (int i : ids) {
      if (used[static_cast<std::size_t>(i)]) continue;
      ++out.unused;
      std::vector<int> near;
      for (int j : ids)
        if (j != i && length(i, j) <= d) near.push_back(j);
      for (std::size_t a = 0; a < near.size(); ++a)
        for (std::size_t b = a + 1; b < near.size(); ++b) {
          const int j = near[a], k = near[b];
          if (length(j, k) > d) continue;
          const P2 pi = to2(i), pj = to2(j), pk = to2(k);
          const double den = 2.0 * Cross(pi, pj, pk);
          if (std::abs(den) < 1e-12 * r * r) continue;
          const P2 bj = pj - pi, bk = pk - pi;
          const P2 c = pi + P2(bk.y() * bj.squaredNorm() - bj.y() * bk.squaredNorm(),
                               bj.x() * bk.squaredNorm() - bk.x() * bj.squaredNorm()) /
                                den;
          const double rc = (c - pi).norm() * (1.0 - 1e-9);
          bool empty = true;
          for (int l : ids)
            if (l != i && l != j && l != k && (to2(l) - c).norm() < rc) {
              empty = false;
              break;
            }
          EXPECT_FALSE(empty) << "face " << face << ": node " << i
                              << " is in a short Delaunay triangle but in no mesh triangle";
        }
    }
    // Topology of the face's triangles.
    const auto tit = trianglesOf.find(face);
    if (tit == trianglesOf.end()) continue;
    std::map<std::pair<int, int>, int> directed;
    std::map<int, int> parent;
    std::function<int(int)> root = [&](int x) { return parent[x] == x ? x : parent[x] = root(parent[x]); };
    for (int t : tit->second) {
      const auto& tri = m.triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) {
        ++directed[{tri[k], tri[(k + 1) % 3]}];
        if (!parent.count(tri[k])) parent[tri[k]] = tri[k];
      }
      for (int k = 1; k < 3; ++k) parent[root(tri[k])] = root(tri[0]);
    }
    long edges = 0, pieces = 0;
    for (const auto& [e, c] : directed) {
      EXPECT_EQ(c, 1) << "face " << face << ": edge twice in one direction (overlap or flip)";
      const bool twin = directed.count({e.second, e.first}) > 0;
      if (!twin || e.first < e.second) ++edges;
      if (!twin) {
        EXPECT_LE(length(e.first, e.second), d * (1.0 + 1e-12))
            << "face " << face << ": boundary edge longer than the cloud rule";
      }
    }
    for (const auto& [v, pv] : parent) pieces += root(v) == v;
    const long euler = static_cast<long>(parent.size()) - edges + static_cast<long>(tit->second.size());
    EXPECT_EQ(euler, pieces) << "face " << face << ": a hole";
    out.pieces += static_cast<std::size_t>(pieces);
    if (pieces == 1 && parent.size() >= 100) {
      std::vector<P2> pts;
      for (const auto& [v, pv] : parent) pts.push_back(to2(v));
      double area = 0.0;
      for (int t : tit->second) {
        const auto& tri = m.triangles[static_cast<std::size_t>(t)];
        area += 0.5 * std::abs(Cross(to2(tri[0]), to2(tri[1]), to2(tri[2])));
      }
      const double cover = area / ConvexHullArea(pts);
      out.worstCover = std::min(out.worstCover, cover);
      EXPECT_GE(cover, minCover) << "face " << face;
    }
  }
  // Every unused node is reported: in one warning ("N nodes on M faces are in no triangle ..."),
  // or with its face ("face F got no triangle (too few nodes)").
  std::size_t reported = 0;
  for (const Diagnostic& diag : m.report.diagnostics) {
    if (diag.message.find("are in no triangle") != std::string::npos) reported += std::stoul(diag.message);
    if (diag.message.find("got no triangle") != std::string::npos)
      reported += nodesOf[std::stoi(diag.message.substr(5))].size();
  }
  EXPECT_EQ(reported, out.unused);
  std::printf(
      "faces %zu, pieces %zu, nodes in no triangle %zu of %zu, worst cover of the used-node hull %.4f\n",
      out.faces, out.pieces, out.unused, m.nodes.size(), out.worstCover);
  return out;
}

}  // namespace

// Formerly DISABLED: the polygon (centroid) rule peeled the mesh off the drifting boundary
// particles (dfn128: 8,571 of 67,996 nodes in no triangle, the worst small face kept 1% of its node
// hull). The cloud rule follows the relaxed nodes instead.
TEST(Mesher, TrianglesCoverTheNodeHull) {
  for (const char* name : {"two_joints", "three_orthogonal", "dfn128"}) {
    SCOPED_TRACE(name);
    const MeshResult& m = Meshed(name, 1);
    CheckMesh(m);
    // The clouds' outlines are ragged (measured worst: two_joints 0.931, three_orthogonal 0.863,
    // dfn128 0.664); the polygon rule left one face 1% of its hull.
    const CloudFigures f = CheckCloud(name, m, 0.6);
    // Thrown-out nodes are few: under 3% of the nodes (measured: two_joints 1 of 1,786,
    // three_orthogonal 0 of 2,090, dfn128 783 of 67,996).
    EXPECT_LT(static_cast<double>(f.unused), 0.03 * static_cast<double>(m.nodes.size()));
  }
}

// Faces of one joint (the halves of a split joint) cover it once: no two of their triangles
// overlap in the joint's plane. With the paper's plane per face (E16) they settled at different
// offsets along the normal and slid over each other (dfn128: 1,345 pairs); the Paper method fits
// one plane per joint.
TEST(Mesher, FacesOfOneJointDoNotOverlap) {
  for (const char* name : {"two_joints", "three_orthogonal", "dfn128"}) {
    SCOPED_TRACE(name);
    const MeshResult& m = Meshed(name, 1);
    const ValidationResult v = ValidateNetwork(test::LoadCase(name), {});
    std::map<int, const PlanarPolygon*> byId;
    for (const ValidJoint& j : v.joints) byId[j.id] = &j.polygon;
    const std::size_t overlapping = test::CountSameJointOverlaps(
        m.nodes, m.triangles, m.triangleFace, m.triangleJointId, m.report.radius,
        [&](int id) -> const Plane& { return byId.at(id)->plane; }, [](std::size_t) {});
    EXPECT_EQ(overlapping, 0u);
  }
}

TEST(Mesher, OneAndTwoThreadsIdenticalDifferentSeedsDiffer) {
  const MeshResult& a = Meshed("dfn128", 1);
  const MeshResult& b = Meshed("dfn128", 2);
  EXPECT_EQ(a.report.steps, b.report.steps);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  bool same = true;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) same = same && a.nodes[i] == b.nodes[i];
  EXPECT_TRUE(same);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangleFace, b.triangleFace);

  MeshOptions o = PaperMethodOptions();
  o.randomSeed = 2;
  const MeshResult c = MeshNetwork(test::LoadCase("three_orthogonal"), o);
  const MeshResult& d = Meshed("three_orthogonal", 0);
  bool differ = c.nodes.size() != d.nodes.size();
  for (std::size_t i = 0; !differ && i < c.nodes.size(); ++i) differ = c.nodes[i] != d.nodes[i];
  EXPECT_TRUE(differ);
}

TEST(Mesher, AbortFromProgressStopsWithinOneCheckInterval) {
  int calls = 0;
  // The relaxation's checks report its max overlap; the phases before it (geometry, splitting,
  // seeding) report 0 and are not asked to stop.
  const MeshResult m =
      MeshNetwork(test::LoadCase("dfn128"), PaperMethodOptions(), [&](double, double overlap) {
        if (overlap == 0.0) return true;
        ++calls;
        return calls < 3;  // abort at the third check
      });
  EXPECT_TRUE(m.report.aborted);
  EXPECT_FALSE(m.report.converged);
  EXPECT_EQ(calls, 3);
  EXPECT_LE(m.report.steps, 3 * 10);  // checkInterval 10: stopped at the check that asked
  EXPECT_GT(m.report.steps, 2 * 10);
  EXPECT_TRUE(m.triangles.empty());
}
