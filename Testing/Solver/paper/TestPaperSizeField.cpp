// SPDX-License-Identifier: GPL-3.0-or-later
// The Paper method's size field (issue 12): a radius per face, r_f = h_j / 2 for every face of
// joint j. Two crossing squares at two sizes (From Array): E1-E4 per face by hand, convergence,
// no pair of particles (of equal or different radii) overlapping beyond the criterion relative to
// half their contact distance 2 min(r_i, r_j), every joint's nodes on one plane within E14 of its input
// plane; equal sizes From Array reproduce the uniform mesh bit for bit; the power-law network By Joint Size
// N = 10 with every joint about 10 elements across.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace jointmesh {
namespace {

using test::MakeJoint;

// A: the 4 x 4 square z = 0, first, so the splitting cuts it along the y axis into two 2 x 4
// halves; B: the 4 x 4 square x = 0, whole, crossed by the halves' shared chord.
JointNetwork CrossingSquares() {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0}));
  net.joints.push_back(MakeJoint(2, {0, -2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2}));
  return net;
}

MeshOptions PaperFromArray(double hA, double hB) {
  MeshOptions o;
  o.method = Method::Paper;
  o.sizeField.mode = SizeFieldMode::FromArray;
  o.sizeField.jointSizes = {hA, hB};
  return o;
}

// Largest distance of a node set from its least-squares plane, and that plane's normal.
std::pair<double, Vec3> PlaneResidual(const std::vector<Vec3>& pts) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Vec3 n = eig.eigenvectors().col(0);
  double worst = 0.0;
  for (const Vec3& p : pts) worst = std::max(worst, std::abs((p - c).dot(n)));
  return {worst, n};
}

TEST(PaperSizeField, TwoJointsTwoSizesCountsConvergenceOverlapPlanes) {
  // h_A = 0.2 (r = 0.1), h_B = 0.4 (r = 0.2).
  const MeshResult m = MeshNetwork(CrossingSquares(), PaperFromArray(0.2, 0.4));
  const RunReport& rep = m.report;
  ASSERT_EQ(rep.faces, 3u);
  // E2-E3 by hand. A half: L = 12, S = 8 at r = 0.1: n_edge = ceil(12 / 0.2) = 60,
  // n = ceil(8 / (0.01 pi) + 30) = ceil(254.65 + 30) = 285. B: L = 16, S = 16 at r = 0.2:
  // n_edge = ceil(16 / 0.4) = 40, n = ceil(16 / (0.04 pi) + 20) = ceil(127.32 + 20) = 148.
  std::map<int, std::size_t> perFace;
  std::map<int, int> jointOfFace;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    ++perFace[m.nodeFace[i]];
    jointOfFace[m.nodeFace[i]] = m.nodeJointId[i];
  }
  ASSERT_EQ(perFace.size(), 3u);
  for (const auto& [face, count] : perFace) EXPECT_EQ(count, jointOfFace[face] == 1 ? 285u : 148u) << face;
  EXPECT_EQ(m.nodes.size(), 2u * 285u + 148u);
  EXPECT_EQ(rep.particles, m.nodes.size());

  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.maxOverlap, 0.2);
  EXPECT_DOUBLE_EQ(rep.smallestSize, 0.2);
  EXPECT_DOUBLE_EQ(rep.largestSize, 0.4);
  ASSERT_EQ(m.nodeSize.size(), m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    EXPECT_EQ(m.nodeSize[i], m.nodeJointId[i] == 1 ? 0.2 : 0.4);

  // No pair closer than s (1 - 0.2 / 2), s = 2 min(r_i, r_j) the contact distance: overlap
  // below 0.2 of s / 2; pairs of different radii in contact exist (the chord lies on B).
  std::size_t mixedContacts = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (std::size_t j = i + 1; j < m.nodes.size(); ++j) {
      const double ri = 0.5 * m.nodeSize[i], rj = 0.5 * m.nodeSize[j];
      const double d = (m.nodes[i] - m.nodes[j]).norm();
      const double s = 2 * std::min(ri, rj);
      const double overlap = (s - d) / (0.5 * s);
      worst = std::max(worst, overlap);
      if (ri != rj && overlap > 0.0) ++mixedContacts;
    }
  EXPECT_LT(worst, 0.2);
  EXPECT_NEAR(worst, rep.maxOverlap, 1e-9);  // the report measures what the test measures
  EXPECT_GT(mixedContacts, 0u);

  // Every joint's nodes on one plane (E16 per joint), within 3 degrees of and E14's 2 r_j from
  // the input plane (z = 0 for A, x = 0 for B).
  std::vector<Vec3> a, b;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) (m.nodeJointId[i] == 1 ? a : b).push_back(m.nodes[i]);
  const auto [resA, nA] = PlaneResidual(a);
  const auto [resB, nB] = PlaneResidual(b);
  EXPECT_LT(resA, 1e-9);
  EXPECT_LT(resB, 1e-9);
  EXPECT_GT(std::abs(nA.z()), std::cos(3.01 * M_PI / 180));
  EXPECT_GT(std::abs(nB.x()), std::cos(3.01 * M_PI / 180));
  for (const Vec3& p : a) EXPECT_LT(std::abs(p.z()), 2 * 0.1);
  for (const Vec3& p : b) EXPECT_LT(std::abs(p.x()), 2 * 0.2);
  EXPECT_GT(m.triangles.size(), 0u);
  for (const Diagnostic& d : rep.diagnostics)
    EXPECT_EQ(d.message.find("ignores the size"), std::string::npos);
}

TEST(PaperSizeField, EqualSizesFromArrayAreTheUniformMesh) {
  // The paper's equal-particle faces are the special case: one size 2r From Array gives the
  // uniform mesh (r = 0.1) bit for bit, through the per-particle radius path.
  MeshOptions uniform;
  uniform.method = Method::Paper;
  uniform.particleRadius = 0.1;
  const MeshResult u = MeshNetwork(CrossingSquares(), uniform);
  MeshOptions graded = PaperFromArray(0.2, 0.2);
  graded.particleRadius = 0.1;
  const MeshResult g = MeshNetwork(CrossingSquares(), graded);
  ASSERT_EQ(u.nodes.size(), g.nodes.size());
  EXPECT_EQ(u.report.steps, g.report.steps);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < u.nodes.size(); ++i) differ += u.nodes[i] != g.nodes[i];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(u.triangles, g.triangles);
}

// A small joint crossing a large one 20 times coarser (the cause of the power-law network's
// stall, docs/METHOD.md "Size field: a radius per face"): A the 10 x 10 square z = 0 at h = 1
// (r = 0.5), B the 0.5 x 0.5 square x = 0 at h = 0.05 (r = 0.025) through A's interior. With contacts at r_i
// + r_j, A's particles on the line reach 0.525 into B, which has 0.25 on each side and may move 10 r_B = 0.25
// (E15): B loses a ball around every particle of A that comes near (in the full network, where the coarse
// joints' particles cannot yield, that crushed the small joints: overlaps about 1 r_B between their own
// particles, and the stall). At 2 min(r_i, r_j) B keeps its own spacing 2 r_B from A's nodes.
TEST(PaperSizeField, SmallJointCrossingACoarseOneKeepsItsSpacing) {
  JointNetwork net;
  net.joints.push_back(MakeJoint(1, {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}));
  net.joints.push_back(MakeJoint(2, {0, -0.25, -0.25, 0, 0.25, -0.25, 0, 0.25, 0.25, 0, -0.25, 0.25}));
  MeshOptions o = PaperFromArray(1.0, 0.05);
  o.maximumNumberOfSteps = 3000;
  const MeshResult m = MeshNetwork(net, o);
  const RunReport& rep = m.report;
  EXPECT_TRUE(rep.converged) << rep.maxOverlap << " after " << rep.steps << " steps";
  EXPECT_LT(rep.maxOverlap, 0.2);
  EXPECT_EQ(rep.meshedJointIds.size(), 2u);
  // No pair of B's particles closer than 2 r_B (1 - 0.2 / 2) = 0.045, none of B's closer than
  // that to one of A's, and A's particles no longer clear a ball of r_A + r_B = 0.525 in B (at
  // r_i + r_j the closest was 0.53; at 2 min(r_i, r_j) it is 0.27: B's nodes sit between A's).
  std::vector<Vec3> a, b;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) (m.nodeJointId[i] == 1 ? a : b).push_back(m.nodes[i]);
  ASSERT_GT(b.size(), 100u);
  double closestB = 1e300, closestAB = 1e300;
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (std::size_t j = i + 1; j < b.size(); ++j) closestB = std::min(closestB, (b[i] - b[j]).norm());
    for (const Vec3& p : a) closestAB = std::min(closestAB, (b[i] - p).norm());
  }
  EXPECT_GT(closestB, 0.045);
  EXPECT_GT(closestAB, 0.045);
  EXPECT_LT(closestAB, 0.8 * 0.525);
  // B's nodes reach within 3 r_B of its edges z = +-0.25 and within 2 r_B of the line z = 0.
  double top = -1, bottom = 1, nearLine = 1;
  for (const Vec3& p : b) {
    top = std::max(top, p.z());
    bottom = std::min(bottom, p.z());
    nearLine = std::min(nearLine, std::abs(p.z()));
  }
  EXPECT_GT(top, 0.25 - 3 * 0.025);
  EXPECT_LT(bottom, -0.25 + 3 * 0.025);
  EXPECT_LT(nearLine, 2 * 0.025);
  std::printf("small joint crossing a coarse one: %d steps, max overlap %.3f, closest B-B %.4f, A-B %.4f\n",
              rep.steps, rep.maxOverlap, closestB, closestAB);
}

TEST(PaperSizeField, RefusesABadArray) {
  EXPECT_THROW(MeshNetwork(CrossingSquares(), PaperFromArray(0.2, -1)), JointMeshError);
  MeshOptions o = PaperFromArray(0.2, 0.4);
  o.sizeField.jointSizes.pop_back();
  EXPECT_THROW(MeshNetwork(CrossingSquares(), o), JointMeshError);
}

}  // namespace
}  // namespace jointmesh
