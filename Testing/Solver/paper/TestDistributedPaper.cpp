// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 15, the Paper method on several ranks, simulated in one process (RankHub.h): every rank
// relaxes the joints of its spatial share with a halo of the others' particles, and the union of
// the pieces merged by global id is the one-rank mesh bit for bit (so the one-rank invariants,
// E14, E15, planarity and no overlap between a joint's faces, hold on every rank count); and the
// spatial partition on hand-made points.
#include "RankHub.h"
#include "TestSupport.h"
#include "jointmesh/Distributed.h"
#include "jointmesh/MeshNetwork.h"
#include "paper/PaperDistributed.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>
#include <string>
#include <thread>

namespace jointmesh {
namespace {

MeshOptions PaperOptions() {
  MeshOptions o;
  o.method = Method::Paper;
  o.numberOfThreads = 1;
  return o;
}

bool SameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

void ExpectUnionIsOneRank(const MeshResult& one, const std::vector<MeshResult>& pieces) {
  std::map<std::int64_t, int> copies;
  std::set<std::int64_t> triangleIds;
  std::map<int, int> jointRank;  // every joint on one rank
  for (std::size_t rank = 0; rank < pieces.size(); ++rank) {
    const MeshResult& p = pieces[rank];
    SCOPED_TRACE("rank " + std::to_string(rank));
    // The report is the whole run's on every rank.
    EXPECT_EQ(p.report.steps, one.report.steps);
    EXPECT_EQ(p.report.converged, one.report.converged);
    EXPECT_EQ(p.report.maxOverlap, one.report.maxOverlap);
    EXPECT_EQ(p.report.awakeParticleSteps, one.report.awakeParticleSteps);
    EXPECT_EQ(p.report.particles, one.nodes.size());
    // The other ranks' joints are meshed there, not removed as too small here.
    EXPECT_EQ(p.report.meshedJointIds, one.report.meshedJointIds);
    EXPECT_EQ(p.report.removedJoints.size(), one.report.removedJoints.size());
    EXPECT_EQ(p.globalNodes, one.nodes.size());
    EXPECT_EQ(p.globalTriangles, one.triangles.size());
    // The halo's figures, one Info line of this rank.
    std::size_t haloLines = 0;
    for (const Diagnostic& d : p.report.diagnostics) haloLines += d.message.rfind("halo on rank ", 0) == 0;
    EXPECT_EQ(haloLines, 1u);
    ASSERT_EQ(p.nodeGlobalId.size(), p.nodes.size());
    ASSERT_EQ(p.triangleGlobalId.size(), p.triangles.size());
    EXPECT_GT(p.nodes.size(), 0u);
    EXPECT_LT(p.nodes.size(), one.nodes.size());
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const std::int64_t g = p.nodeGlobalId[i];
      ASSERT_GE(g, 0);
      ASSERT_LT(g, static_cast<std::int64_t>(one.nodes.size()));
      const std::size_t ug = static_cast<std::size_t>(g);
      EXPECT_TRUE(SameBits(p.nodes[i], one.nodes[ug])) << "node " << g;
      EXPECT_EQ(p.nodeFace[i], one.nodeFace[ug]);
      EXPECT_EQ(p.nodeOwnerRank[i], static_cast<int>(rank));
      ++copies[g];
      const auto [it, fresh] = jointRank.emplace(p.nodeJointId[i], static_cast<int>(rank));
      EXPECT_EQ(it->second, static_cast<int>(rank)) << "joint " << p.nodeJointId[i] << " on two ranks";
    }
    for (std::size_t t = 0; t < p.triangles.size(); ++t) {
      const std::int64_t tg = p.triangleGlobalId[t];
      ASSERT_GE(tg, 0);
      ASSERT_LT(tg, static_cast<std::int64_t>(one.triangles.size()));
      EXPECT_TRUE(triangleIds.insert(tg).second) << "triangle " << tg << " on two ranks";
      const auto& ref = one.triangles[static_cast<std::size_t>(tg)];
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_EQ(p.nodeGlobalId[static_cast<std::size_t>(p.triangles[t][c])], ref[c]) << "triangle " << tg;
    }
  }
  EXPECT_EQ(copies.size(), one.nodes.size());
  for (const auto& [g, n] : copies) EXPECT_EQ(n, 1) << "node " << g;
  EXPECT_EQ(triangleIds.size(), one.triangles.size());
}

TEST(DistributedPaper, Dfn128OnTwoAndThreeRanksIsTheOneRankMeshBitForBit) {
  const JointNetwork net = test::LoadCase("dfn128");
  const MeshResult one = MeshNetwork(net, PaperOptions());
  ASSERT_TRUE(one.report.converged);
  ASSERT_GT(one.nodes.size(), 10000u);
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    ExpectUnionIsOneRank(one, test::MeshOnRanks(net, ranks, PaperOptions()));
  }
}

// A radius per face (issue 12's size field) through the halo: the pieces still merge into the
// one-rank mesh, whose particles have several radii.
TEST(DistributedPaper, GradedDfn128OnTwoRanksIsTheOneRankMeshBitForBit) {
  const JointNetwork net = test::LoadCase("dfn128");
  MeshOptions o = PaperOptions();
  o.sizeField.mode = SizeFieldMode::ByJointSize;
  o.sizeField.elementsAcross = 15.0;
  o.sizeField.minimumSize = 0.1;
  const MeshResult one = MeshNetwork(net, o);
  ASSERT_TRUE(one.report.converged);
  ASSERT_LT(one.report.smallestSize, one.report.largestSize);
  ExpectUnionIsOneRank(one, test::MeshOnRanks(net, 2, o));
}

TEST(DistributedPaper, SpatialPartitionCutsTheLongestSideAtTheWeightShare) {
  // Four joints on a line along x: two a rank; a heavy first joint alone against three.
  const std::vector<std::array<double, 3>> line = {{0, 0, 0}, {1, 0.1, 0}, {2, 0, 0.1}, {3, 0, 0}};
  EXPECT_EQ(detail::PartitionJointsSpatially(line, {1, 1, 1, 1}, 2), (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(detail::PartitionJointsSpatially(line, {3, 1, 1, 1}, 2), (std::vector<int>{0, 1, 1, 1}));
  EXPECT_EQ(detail::PartitionJointsSpatially(line, {1, 1, 1, 1}, 1), (std::vector<int>{0, 0, 0, 0}));
  // Along y (the longest side), listed out of order: the lower two to rank 0.
  const std::vector<std::array<double, 3>> column = {{0, 5, 0}, {0.5, 0, 0}, {0, 7, 0}, {0.2, 1, 0}};
  EXPECT_EQ(detail::PartitionJointsSpatially(column, {1, 1, 1, 1}, 2), (std::vector<int>{1, 0, 1, 0}));
  // Three ranks on six: one rank's third on the left, then the rest halved.
  std::vector<std::array<double, 3>> six;
  for (int k = 0; k < 6; ++k) six.push_back({static_cast<double>(k), 0, 0});
  EXPECT_EQ(detail::PartitionJointsSpatially(six, std::vector<double>(6, 1.0), 3),
            (std::vector<int>{0, 0, 1, 1, 2, 2}));
  // Ties on the axis go by index.
  const std::vector<std::array<double, 3>> tied = {{1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(detail::PartitionJointsSpatially(tied, {1, 1, 1, 1}, 2), (std::vector<int>{0, 1, 0, 1}));
}

}  // namespace
}  // namespace jointmesh
