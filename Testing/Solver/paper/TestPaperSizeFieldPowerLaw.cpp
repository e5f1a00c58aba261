// SPDX-License-Identifier: GPL-3.0-or-later
// The Paper method's size field on the power-law network (issue 12): joints 0.5 to 25
// across from the stochastic source (a quarter of its joints), By Joint Size with N = 10, so every face of
// joint j has r_j = D_j / 20 (radii over a factor 50). The relaxation converges, every joint is meshed, the
// mean radius ratio is at least 0.97 (measured 0.977), and every joint is about 10 elements across its
// diameter: its mean edge at most D_j / 8.5 (measured: the fewest 8.9 across; the relaxed packing's
// spacing is 1.9 r_j to 2.2 r_j, longer on the boundary rows of the smallest faces), and at most
// D_j / 9.5 on the median joint (measured 9.7 across: the mean Delaunay edge of the packing is about
// 1.04 h_j, so 10 across on every joint is out of reach at N = 10).
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

namespace jointmesh {
namespace {

// The conforming test's network (TestSizeFieldPowerLaw: 1000 joints, the source's alpha 1.5, a
// box of side 30, seed 12) at a quarter of its joints in a box of the same joint density (side
// 30 / cbrt(4) = 19), so the test stays short on a shared machine.
constexpr int kJoints = 250;
constexpr double kSide = 19.0;

double Diameter(const Joint& j) {
  double d = 0;
  for (const Vec3& a : j.vertices)
    for (const Vec3& b : j.vertices) d = std::max(d, (a - b).norm());
  return d;
}

TEST(PaperSizeFieldPowerLaw, ByJointSizeTenAcrossEveryJoint) {
  const JointNetwork net = test::PowerLawNetwork(kJoints, 1.5, kSide);
  ASSERT_EQ(net.joints.size(), static_cast<std::size_t>(kJoints));
  MeshOptions o;
  o.method = Method::Paper;
  o.sizeField.mode = SizeFieldMode::ByJointSize;
  o.sizeField.elementsAcross = 10;
  const MeshResult m = MeshNetwork(net, o);
  const RunReport& rep = m.report;
  EXPECT_TRUE(rep.converged) << rep.maxOverlap;
  EXPECT_LT(rep.maxOverlap, 0.2);
  EXPECT_EQ(rep.meshedJointIds.size(), net.joints.size());
  EXPECT_GE(rep.quality.meanQ, 0.97);

  std::map<int, double> diameter;
  double smallest = 1e300, largest = 0;
  for (const Joint& j : net.joints) {
    diameter[j.id] = Diameter(j);
    smallest = std::min(smallest, diameter[j.id]);
    largest = std::max(largest, diameter[j.id]);
  }
  EXPECT_NEAR(rep.smallestSize, smallest / 10, 1e-9 * smallest);
  EXPECT_NEAR(rep.largestSize, largest / 10, 1e-9 * largest);
  // Each node's Size is its joint's D_j / 10.
  std::size_t wrongSize = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    wrongSize +=
        std::abs(m.nodeSize[i] - diameter[m.nodeJointId[i]] / 10) > 1e-9 * diameter[m.nodeJointId[i]];
  EXPECT_EQ(wrongSize, 0u);

  std::map<int, std::pair<double, int>> edgeSum;  // joint id -> (sum of edge lengths, count)
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const auto a = static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>(c)]);
      const auto b = static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>((c + 1) % 3)]);
      auto& s = edgeSum[m.triangleJointId[t]];
      s.first += (m.nodes[a] - m.nodes[b]).norm();
      ++s.second;
    }
  int coarse = 0;
  double worst = 0;
  std::vector<double> acrossAll;
  for (const auto& [id, s] : edgeSum) {
    const double across = diameter[id] / (s.first / s.second);
    acrossAll.push_back(across);
    worst = std::max(worst, 10.0 / across);
    if (across < 8.5) ++coarse;
  }
  EXPECT_EQ(coarse, 0) << "joints with fewer than 8.5 mean edges across; worst D_j / edge = " << 10.0 / worst;
  std::sort(acrossAll.begin(), acrossAll.end());
  const double median = acrossAll[acrossAll.size() / 2];
  EXPECT_GE(median, 9.5);
  std::printf(
      "paper power law: %zu joints, %zu faces, %zu nodes, %d steps, max overlap %.3f, q mean %.4f, "
      "edges across: fewest %.2f, median %.2f, %.2f s\n",
      net.joints.size(), rep.faces, m.nodes.size(), rep.steps, rep.maxOverlap, rep.quality.meanQ,
      10.0 / worst, median, rep.secondsTotal);
}

}  // namespace
}  // namespace jointmesh
