// SPDX-License-Identifier: GPL-3.0-or-later
// The size field of the conforming method (issue 12): per-joint base sizes, the intersection
// refinement h / k graded by g, a small joint's spacing on the line it shares with a big one, the
// defaults unchanged, bad options refused by name.
#include "TestSupport.h"
#include "conforming/SizeField.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/core/Diagnostics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace jointmesh {
namespace {

using test::MakeJoint;

// A: the 10 x 10 square z = 0; B: the 10 x 10 square x = 0. They cross on the y axis, which
// runs across both.
JointNetwork CrossingSquares(double halfB = 5.0) {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}));
  net.joints.push_back(
      MakeJoint(2, {0, -halfB, -halfB, 0, halfB, -halfB, 0, halfB, halfB, 0, -halfB, halfB}));
  return net;
}

struct Edge {
  int a, b, face;
};

std::vector<Edge> Edges(const MeshResult& m) {
  std::set<std::array<int, 3>> seen;
  std::vector<Edge> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      int a = m.triangles[t][static_cast<std::size_t>(c)],
          b = m.triangles[t][static_cast<std::size_t>((c + 1) % 3)];
      if (a > b) std::swap(a, b);
      if (seen.insert({a, b, m.triangleFace[t]}).second) out.push_back({a, b, m.triangleFace[t]});
    }
  return out;
}

double Length(const MeshResult& m, const Edge& e) {
  return (m.nodes[static_cast<std::size_t>(e.a)] - m.nodes[static_cast<std::size_t>(e.b)]).norm();
}

// On the y axis (x = z = 0), within tol.
bool OnLine(const Vec3& p, double tol = 1e-9) { return std::abs(p.x()) < tol && std::abs(p.z()) < tol; }

// No two nodes at one point.
void ExpectNoDuplicateNodes(const MeshResult& m) {
  std::vector<std::array<double, 3>> pts;
  for (const Vec3& p : m.nodes) pts.push_back({p.x(), p.y(), p.z()});
  std::sort(pts.begin(), pts.end());
  EXPECT_EQ(std::adjacent_find(pts.begin(), pts.end()), pts.end());
}

MeshOptions Refined(double k, double g) {
  MeshOptions o;
  o.particleRadius = 0.25;  // h = 0.5
  o.sizeField.intersectionRefinement = k;
  o.sizeField.gradation = g;
  return o;
}

TEST(SizeField, DefaultsAreOffAndTheGradationAloneChangesNothing) {
  EXPECT_FALSE(SizeFieldOptions{}.Active());
  const JointNetwork net = CrossingSquares();
  MeshOptions a, b;
  a.particleRadius = b.particleRadius = 0.25;
  b.sizeField.gradation = 2.0;  // ignored while the field is uniform and k = 1
  const MeshResult ma = MeshNetwork(net, a), mb = MeshNetwork(net, b);
  ASSERT_EQ(ma.nodes.size(), mb.nodes.size());
  for (std::size_t i = 0; i < ma.nodes.size(); ++i) EXPECT_EQ(ma.nodes[i], mb.nodes[i]);
  EXPECT_EQ(ma.triangles, mb.triangles);
  ASSERT_EQ(ma.nodeSize.size(), ma.nodes.size());
  for (double h : ma.nodeSize) EXPECT_EQ(h, 0.5);
  EXPECT_EQ(ma.report.smallestSize, 0.5);
  EXPECT_EQ(ma.report.largestSize, 0.5);
}

// The two-joint case: k = 4 gives edges of h / 4 on the line and h at distance
// >= (k - 1) h / g from it, within 20%; every node on the line is one node of both joints.
TEST(SizeField, IntersectionRefinementGivesAQuarterOnTheLineAndHFarFromIt) {
  const double h = 0.5, k = 4, g = 0.5;
  const MeshResult m = MeshNetwork(CrossingSquares(), Refined(k, g));
  ASSERT_FALSE(m.triangles.empty());
  ExpectNoDuplicateNodes(m);
  double onSum = 0, farSum = 0;
  int onCount = 0, farCount = 0;
  std::map<std::array<int, 2>, std::set<int>> lineEdgeFaces;
  const double far = (k - 1) * h / g;  // 3
  for (const Edge& e : Edges(m)) {
    const Vec3 &pa = m.nodes[static_cast<std::size_t>(e.a)], &pb = m.nodes[static_cast<std::size_t>(e.b)];
    if (OnLine(pa) && OnLine(pb)) {
      lineEdgeFaces[{e.a, e.b}].insert(e.face);
      if (e.face == 0) onSum += Length(m, e), ++onCount;
      continue;
    }
    // Distance from the line in the joint's plane: |x| on A (z = 0), |z| on B (x = 0).
    const double da = std::hypot(pa.x(), pa.z()), db = std::hypot(pb.x(), pb.z());
    if (std::min(da, db) >= far) farSum += Length(m, e), ++farCount;
  }
  ASSERT_GT(onCount, 0);
  ASSERT_GT(farCount, 100);
  EXPECT_NEAR(onSum / onCount, h / k, 0.2 * h / k);
  EXPECT_NEAR(farSum / farCount, h, 0.2 * h);
  // The line: 10 / (h / k) = 80 pieces, each an edge of both joints.
  EXPECT_NEAR(static_cast<double>(lineEdgeFaces.size()), 10.0 / (h / k), 2.0);
  for (const auto& [edge, faces] : lineEdgeFaces) EXPECT_EQ(faces.size(), 2u);
  // Node sizes: h / k on the line, h far from it.
  EXPECT_NEAR(m.report.smallestSize, h / k, 1e-12);
  EXPECT_NEAR(m.report.largestSize, h, 1e-12);
  EXPECT_GE(m.report.quality.meanQ, 0.965);  // 0.969 measured (0.939 with a random band)
}

// Radius ratio 2 r_in / R of a triangle of the mesh (1 equilateral, 0 degenerate).
double RadiusRatio(const MeshResult& m, const std::array<int, 3>& t) {
  const Vec3 &p = m.nodes[static_cast<std::size_t>(t[0])], &q = m.nodes[static_cast<std::size_t>(t[1])],
             &s = m.nodes[static_cast<std::size_t>(t[2])];
  const double a = (q - s).norm(), b = (s - p).norm(), c = (p - q).norm();
  return (b + c - a) * (c + a - b) * (a + b - c) / (a * b * c);
}

// The graded band next to the line (k = 4, g = 0.5, triangles whose centroid is within 0.5 of
// it, both joints): rows parallel to the line (SeedInterior's Layers) and 2D boundary nodes where
// the graded 3D ones are (DiscretizeGraphs) make it nearly as good as the rest.
TEST(SizeField, TheGradedBandNextToTheLineIsWellShaped) {
  const MeshResult m = MeshNetwork(CrossingSquares(), Refined(4, 0.5));
  std::vector<double> band, all;
  for (const auto& t : m.triangles) {
    const Vec3 c = (m.nodes[static_cast<std::size_t>(t[0])] + m.nodes[static_cast<std::size_t>(t[1])] +
                    m.nodes[static_cast<std::size_t>(t[2])]) /
                   3.0;
    const double q = RadiusRatio(m, t);
    all.push_back(q);
    if (std::hypot(c.x(), c.z()) < 0.5) band.push_back(q);
  }
  ASSERT_GT(band.size(), 500u);
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  std::sort(band.begin(), band.end());
  const double p01 = band[band.size() / 100];
  std::printf("band: %zu triangles, mean %.4f, p01 %.4f, min %.4f; all: %zu, mean %.4f\n", band.size(),
              mean(band), p01, band.front(), all.size(), mean(all));
  // Measured 0.972, 0.819, 0.969 (random band and uniform 2D boundary nodes: 0.892, 0.368, 0.939).
  EXPECT_GE(mean(band), 0.97);
  EXPECT_GE(p01, 0.80);
  EXPECT_GE(band.front(), 0.6);  // 0.731
  EXPECT_GE(mean(all), 0.965);
}

// By joint size: a 2 x 2 joint crossing the middle of a 20 x 20 one gets nodes at its own
// spacing D / N on the line they share, and each joint keeps its own spacing away from it.
TEST(SizeField, ASmallJointGetsItsOwnSpacingOnTheLineItSharesWithABigOne) {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {-10, -10, 0, 10, -10, 0, 10, 10, 0, -10, 10, 0}));
  net.joints.push_back(MakeJoint(2, {0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1}));
  MeshOptions o;
  o.sizeField.mode = SizeFieldMode::ByJointSize;
  o.sizeField.elementsAcross = 10;
  const MeshResult m = MeshNetwork(net, o);
  ExpectNoDuplicateNodes(m);
  const double hBig = std::sqrt(800.0) / 10, hSmall = std::sqrt(8.0) / 10;
  double onSum = 0, bigSum = 0;
  int onCount = 0, bigCount = 0;
  std::map<std::array<int, 2>, std::set<int>> lineEdgeFaces;
  for (const Edge& e : Edges(m)) {
    const Vec3 &pa = m.nodes[static_cast<std::size_t>(e.a)], &pb = m.nodes[static_cast<std::size_t>(e.b)];
    if (OnLine(pa) && OnLine(pb)) {
      lineEdgeFaces[{e.a, e.b}].insert(e.face);
      if (e.face == 0) onSum += Length(m, e), ++onCount;
    } else if (e.face == 0 && std::min(std::abs(pa.x()), std::abs(pb.x())) > 6) {
      bigSum += Length(m, e), ++bigCount;
    }
  }
  ASSERT_GT(onCount, 0);
  ASSERT_GT(bigCount, 20);
  EXPECT_NEAR(onSum / onCount, hSmall, 0.2 * hSmall);
  EXPECT_NEAR(bigSum / bigCount, hBig, 0.2 * hBig);
  for (const auto& [edge, faces] : lineEdgeFaces) EXPECT_EQ(faces.size(), 2u);
  EXPECT_NEAR(m.report.smallestSize, hSmall, 1e-9);
  EXPECT_NEAR(m.report.largestSize, hBig, 1e-9);
}

TEST(SizeField, JointBaseSizesClampAndComeFromTheArrayByInputIndex) {
  JointNetwork net = CrossingSquares(1.0);                                  // diameters sqrt(200), sqrt(8)
  net.joints.insert(net.joints.begin(), MakeJoint(7, {0, 0, 0, 1, 0, 0}));  // invalid: skipped
  GeometryOptions go;
  go.skipBadJoints = true;
  const NetworkGeometry g = PrepareNetwork(net, go);
  ASSERT_EQ(g.joints.size(), 2u);
  SizeFieldOptions f;
  f.mode = SizeFieldMode::ByJointSize;
  f.elementsAcross = 2;
  f.maximumSize = 5;
  std::vector<double> h = JointBaseSizes(g, f, 0.1);
  EXPECT_DOUBLE_EQ(h[0], 5.0);
  EXPECT_DOUBLE_EQ(h[1], std::sqrt(8.0) / 2);
  f.mode = SizeFieldMode::FromArray;
  f.jointSizes = {99.0, 0.3, 0.01};  // indexed like net.joints: the invalid one first
  f.minimumSize = 0.05;
  h = JointBaseSizes(g, f, 0.1);
  EXPECT_DOUBLE_EQ(h[0], 0.3);
  EXPECT_DOUBLE_EQ(h[1], 0.05);
  f.jointSizes = {1.0, -1.0, 1.0};
  EXPECT_THROW(JointBaseSizes(g, f, 0.1), JointMeshError);
  f.jointSizes = {1.0};
  EXPECT_THROW(JointBaseSizes(g, f, 0.1), JointMeshError);
  f.mode = SizeFieldMode::Uniform;
  EXPECT_EQ(JointBaseSizes(g, f, 0.1), (std::vector<double>{0.2, 0.2}));
}

TEST(SizeField, BadOptionsAreRefusedByName) {
  const JointNetwork net = CrossingSquares();
  const auto refused = [&](const MeshOptions& o, const std::string& name) {
    try {
      MeshNetwork(net, o);
      ADD_FAILURE() << name << " accepted";
    } catch (const JointMeshError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  MeshOptions o;
  o.sizeField.elementsAcross = 0;
  refused(o, "ElementsAcross");
  o = MeshOptions{};
  o.sizeField.minimumSize = -1;
  refused(o, "MinimumSize");
  o = MeshOptions{};
  o.sizeField.minimumSize = 2;
  o.sizeField.maximumSize = 1;
  refused(o, "MaximumSize");
  o = MeshOptions{};
  o.sizeField.intersectionRefinement = 0.5;
  refused(o, "IntersectionRefinement");
  o = MeshOptions{};
  o.sizeField.gradation = 0;
  refused(o, "SizeGradation");
}

}  // namespace
}  // namespace jointmesh
