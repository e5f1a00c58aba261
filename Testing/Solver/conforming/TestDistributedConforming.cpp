// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 15, conforming method on several ranks, simulated in one process (one thread per rank,
// the collectives through a barrier): the union of the rank pieces merged by global node id is
// the one-rank mesh exactly (same coordinates bit for bit, same triangles as global-id triples),
// every node has one owner, and the one-rank numbering is the identity.
#include "RandomHexagons.h"
#include "RankHub.h"
#include "TestSupport.h"
#include "jointmesh/Distributed.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/core/Diagnostics.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace jointmesh {
namespace {

using test::Hub;

MeshOptions Options(double r) {
  MeshOptions o;
  o.method = Method::Conforming;
  o.particleRadius = r;
  o.numberOfThreads = 1;
  return o;
}

bool SameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

// The union of `pieces` by global id against the one-rank mesh `one`.
void ExpectUnionIsOneRank(const MeshResult& one, const std::vector<MeshResult>& pieces) {
  const int ranks = static_cast<int>(pieces.size());
  std::map<std::int64_t, Vec3> position;
  std::map<std::int64_t, int> owners, copies;
  std::set<std::array<std::int64_t, 3>> triangles;
  std::set<std::int64_t> triangleIds;
  std::size_t sharedIntersectionNodes = 0;
  for (int rank = 0; rank < ranks; ++rank) {
    const MeshResult& p = pieces[static_cast<std::size_t>(rank)];
    ASSERT_EQ(p.nodeGlobalId.size(), p.nodes.size());
    ASSERT_EQ(p.triangleGlobalId.size(), p.triangles.size());
    EXPECT_EQ(p.globalNodes, one.nodes.size());
    EXPECT_EQ(p.globalTriangles, one.triangles.size());
    EXPECT_EQ(p.report.particles, one.nodes.size());
    EXPECT_LT(p.nodes.size(), one.nodes.size()) << "rank " << rank << " holds the whole mesh";
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const std::int64_t g = p.nodeGlobalId[i];
      ASSERT_GE(g, 0);
      ASSERT_LT(g, static_cast<std::int64_t>(one.nodes.size()));
      const auto [it, fresh] = position.emplace(g, p.nodes[i]);
      if (!fresh) {
        EXPECT_TRUE(SameBits(it->second, p.nodes[i])) << "node " << g << " differs between ranks";
        if (p.nodeOnIntersection[i]) ++sharedIntersectionNodes;
      }
      EXPECT_TRUE(SameBits(one.nodes[static_cast<std::size_t>(g)], p.nodes[i])) << "node " << g;
      ++copies[g];
      if (p.nodeOwnerRank[i] == rank) ++owners[g];
    }
    for (std::size_t t = 0; t < p.triangles.size(); ++t) {
      std::array<std::int64_t, 3> ids{};
      for (std::size_t c = 0; c < 3; ++c)
        ids[c] = p.nodeGlobalId[static_cast<std::size_t>(p.triangles[t][c])];
      EXPECT_TRUE(triangles.insert(ids).second) << "triangle on two ranks";
      const std::int64_t tg = p.triangleGlobalId[t];
      EXPECT_TRUE(triangleIds.insert(tg).second);
      const auto& ref = one.triangles[static_cast<std::size_t>(tg)];
      EXPECT_EQ(ids, (std::array<std::int64_t, 3>{ref[0], ref[1], ref[2]})) << "triangle " << tg;
    }
  }
  EXPECT_EQ(position.size(), one.nodes.size());
  EXPECT_EQ(triangles.size(), one.triangles.size());
  for (const auto& [g, n] : owners) EXPECT_EQ(n, 1) << "node " << g << " has " << n << " owners";
  EXPECT_EQ(owners.size(), one.nodes.size());
  // The split is real: some intersection nodes are held by two ranks (with one id).
  EXPECT_GT(sharedIntersectionNodes, 0u);
}

void CheckNetwork(const JointNetwork& net, double r) {
  const MeshResult one = MeshNetwork(net, Options(r));
  ASSERT_GT(one.nodes.size(), 1000u);
  for (std::size_t i = 0; i < one.nodes.size(); ++i)
    ASSERT_EQ(one.nodeGlobalId[i], static_cast<std::int64_t>(i));
  for (std::size_t t = 0; t < one.triangles.size(); ++t)
    ASSERT_EQ(one.triangleGlobalId[t], static_cast<std::int64_t>(t));
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    ExpectUnionIsOneRank(one, test::MeshOnRanks(net, ranks, Options(r)));
  }
}

TEST(DistributedConforming, Dfn128UnionIsOneRankMesh) { CheckNetwork(test::LoadCase("dfn128"), 0.2); }

TEST(DistributedConforming, HexagonsUnionIsOneRankMesh) {
  CheckNetwork(bench::RandomHexagons(200, bench::DefaultSide(200), 7), 0.1);
}

// Issue 15: a joint whose meshing throws on its owner rank only. Every rank must throw (none may
// wait at the next collective: this test would hang), with the same message naming the rank and
// the joint; one rank throws the joint's own error.
TEST(DistributedConforming, FailureOnOneRankReachesEveryRank) {
  const JointNetwork net = test::LoadCase("dfn128");
  const int failing = net.joints[net.joints.size() / 2].id;
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    Hub hub(ranks);
    std::vector<std::string> errors(static_cast<std::size_t>(ranks));
    std::vector<std::thread> threads;
    for (int k = 0; k < ranks; ++k)
      threads.emplace_back([&, k] {
        MeshOptions o = Options(0.2);
        o.distributed = hub.Exchange(k);
        o.distributed.failJointIdForTesting = failing;
        try {
          MeshNetwork(net, o);
        } catch (const JointMeshError& e) {
          errors[static_cast<std::size_t>(k)] = e.what();
        }
      });
    for (std::thread& t : threads) t.join();
    const std::string expected = "joint " + std::to_string(failing) + ": failed on purpose";
    for (int k = 0; k < ranks; ++k) {
      EXPECT_EQ(errors[static_cast<std::size_t>(k)], errors[0]) << "rank " << k;
      EXPECT_NE(errors[static_cast<std::size_t>(k)].find(expected), std::string::npos)
          << "rank " << k << ": " << errors[static_cast<std::size_t>(k)];
    }
    EXPECT_EQ(errors[0].rfind("meshing failed on rank ", 0), 0u) << errors[0];
    EXPECT_EQ(errors[0].find("; on rank"), std::string::npos) << "one rank only: " << errors[0];
  }
  // One rank: the joint's own error, unchanged.
  MeshOptions o = Options(0.2);
  o.distributed.failJointIdForTesting = failing;
  EXPECT_THROW(MeshNetwork(net, o), std::runtime_error);
}

// AgreeOnFailure on its own: nothing when no rank failed; every failing rank's message, in rank
// order, on every rank.
TEST(DistributedConforming, AgreeOnFailure) {
  for (const std::vector<std::string>& failures :
       {std::vector<std::string>{"", "", ""}, std::vector<std::string>{"a", "", "bc"}}) {
    Hub hub(3);
    std::vector<std::string> got(3, "none");
    std::vector<std::thread> threads;
    for (int k = 0; k < 3; ++k)
      threads.emplace_back([&, k] {
        try {
          AgreeOnFailure(hub.Exchange(k), failures[static_cast<std::size_t>(k)]);
        } catch (const JointMeshError& e) {
          got[static_cast<std::size_t>(k)] = e.what();
        }
      });
    for (std::thread& t : threads) t.join();
    const std::string expected = failures[0].empty() ? "none" : "meshing failed on rank 0: a; on rank 2: bc";
    for (const std::string& g : got) EXPECT_EQ(g, expected);
  }
}

// Hand-made weights: heaviest first to the lightest rank, ties to the lowest rank and index.
TEST(DistributedConforming, BalanceJoints) {
  EXPECT_EQ(BalanceJoints({5, 1, 4, 2, 2}, 2), (std::vector<int>{0, 1, 1, 1, 0}));
  EXPECT_EQ(BalanceJoints({1, 1, 1}, 1), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(BalanceJoints({3, 3, 3}, 3), (std::vector<int>{0, 1, 2}));
}

}  // namespace
}  // namespace jointmesh
