// SPDX-License-Identifier: GPL-3.0-or-later
// The size field on the power-law network (issue 12): joints 0.5 to 25 across from the
// stochastic source, By Joint Size with N = 10. Every joint kept and at least 10 elements across
// its diameter, the mesh conforming on every intersection line, mean radius ratio >= 0.97, and
// far fewer nodes than the uniform mesh at the smallest joint's spacing.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace jointmesh {
namespace {

// kJoints joints in three sets of random orientation, radii 0.25 to 12.5 (0.5 to 25 across),
// a truncated power law of density r^-2.5 (the source's alpha = 1.5: its density is
// r^-(alpha + 1)), in a box of side 30, seed 12. With the source's alpha = 2.5 (density r^-3.5)
// the area is in the small joints, and no size field can beat the uniform mesh at the smallest
// joint's spacing by 8: about 2.8 here (docs/CONFORMING.md, "Size field").
constexpr int kJoints = 1000;

JointNetwork PowerLawNetwork() { return test::PowerLawNetwork(kJoints, 1.5, 30.0); }

double Diameter(const Joint& j) {
  double d = 0;
  for (const Vec3& a : j.vertices)
    for (const Vec3& b : j.vertices) d = std::max(d, (a - b).norm());
  return d;
}

double Area(const Joint& j) {
  Vec3 s = Vec3::Zero();
  for (std::size_t i = 0; i < j.vertices.size(); ++i)
    s += j.vertices[i].cross(j.vertices[(i + 1) % j.vertices.size()]);
  return 0.5 * s.norm();
}

TEST(SizeFieldPowerLaw, ByJointSizeTenAcrossEveryJointConformingAndFewNodes) {
  const JointNetwork net = PowerLawNetwork();
  ASSERT_EQ(net.joints.size(), static_cast<std::size_t>(kJoints));
  MeshOptions o;
  o.sizeField.mode = SizeFieldMode::ByJointSize;
  o.sizeField.elementsAcross = 10;
  const MeshResult m = MeshNetwork(net, o);
  const RunReport& rep = m.report;

  // Every joint kept.
  EXPECT_EQ(rep.meshedJointIds.size(), net.joints.size());
  EXPECT_TRUE(rep.skippedJoints.empty());
  EXPECT_TRUE(rep.removedJoints.empty());

  // At least N elements across: a joint's mean edge length is at most D_j / 10.
  std::map<int, double> diameter;
  double area = 0, smallest = 1e300;
  for (const Joint& j : net.joints) {
    diameter[j.id] = Diameter(j);
    area += Area(j);
    smallest = std::min(smallest, diameter[j.id]);
  }
  std::map<int, std::pair<double, int>> edgeSum;  // joint id -> (sum of lengths, count)
  std::map<std::array<int, 2>, std::set<int>> edgeJoints;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int a = m.triangles[t][static_cast<std::size_t>(c)],
                b = m.triangles[t][static_cast<std::size_t>((c + 1) % 3)];
      auto& s = edgeSum[m.triangleJointId[t]];
      s.first += (m.nodes[static_cast<std::size_t>(a)] - m.nodes[static_cast<std::size_t>(b)]).norm();
      ++s.second;
      edgeJoints[{std::min(a, b), std::max(a, b)}].insert(m.triangleJointId[t]);
    }
  int coarse = 0;
  for (const auto& [id, s] : edgeSum)
    if (s.first / s.second > diameter[id] / 10) ++coarse;
  EXPECT_EQ(coarse, 0) << "joints with fewer than 10 elements across";

  // Conforming: every piece of every intersection line is an edge of both joints.
  std::size_t pieces = 0, bad = 0;
  for (const IntersectionLine& line : m.intersections)
    for (std::size_t i = 0; i + 1 < line.nodes.size(); ++i) {
      ++pieces;
      const auto it = edgeJoints.find(
          {std::min(line.nodes[i], line.nodes[i + 1]), std::max(line.nodes[i], line.nodes[i + 1])});
      if (it == edgeJoints.end() || !it->second.count(line.jointIdA) || !it->second.count(line.jointIdB))
        ++bad;
    }
  EXPECT_GT(pieces, 300u);
  EXPECT_EQ(bad, 0u);

  EXPECT_GE(rep.quality.meanQ, 0.97);
  // The uniform mesh at the smallest joint's spacing, estimated as area / spacing^2.
  const double uniformNodes = area / ((smallest / 10) * (smallest / 10));
  EXPECT_LE(static_cast<double>(m.nodes.size()), uniformNodes / 8);
  // The smallest size: D_min / 10, or half a shared piece the refinement split.
  EXPECT_GT(rep.smallestSize, 0.0);
  EXPECT_LE(rep.smallestSize, smallest / 10 * (1 + 1e-9));
  std::printf(
      "power law: %zu joints, %zu nodes (uniform at the smallest spacing: %.3g), q mean %.4f p01 %.4f, "
      "sizes %.4g to %.4g, %.2f s\n",
      net.joints.size(), m.nodes.size(), uniformNodes, rep.quality.meanQ, rep.quality.p01Q, rep.smallestSize,
      rep.largestSize, rep.secondsTotal);
}

}  // namespace
}  // namespace jointmesh
