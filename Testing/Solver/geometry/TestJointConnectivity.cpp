// SPDX-License-Identifier: GPL-3.0-or-later
// ComputeConnectivity against an independent union-find over the exact intersection pairs
// (dfn128, a stochastic network), and on a hand-made chain whose answer is worked out by hand.
#include "TestSupport.h"
#include "jointmesh/geometry/JointConnectivity.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace jointmesh {
namespace {

using test::MakeJoint;

// The test's own union-find: a plain recursive find, no ranks, no path compression.
int Root(std::vector<int>& parent, int a) { return parent[a] == a ? a : Root(parent, parent[a]); }

// Every joint's cluster as a set of joint indices, from the segments that connect.
std::vector<std::set<int>> ReferenceClusters(const NetworkGeometry& g, bool pointsConnect) {
  std::vector<int> parent(g.joints.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const IntersectionSegment& s : g.segments) {
    const bool point = s.kind == ContactKind::Point;
    if (point && !pointsConnect) continue;
    parent[Root(parent, s.jointA)] = Root(parent, s.jointB);
  }
  std::map<int, std::set<int>> byRoot;
  for (int j = 0; j < static_cast<int>(g.joints.size()); ++j) byRoot[Root(parent, j)].insert(j);
  std::vector<std::set<int>> of(g.joints.size());
  for (const auto& entry : byRoot)
    for (int j : entry.second) of[j] = entry.second;
  return of;
}

// Same partition, sizes, isolation, and numbering by decreasing size, ties by smallest index.
void ExpectAgreesWithReference(const NetworkGeometry& g, bool pointsConnect) {
  ConnectivityOptions options;
  options.pointContactsConnect = pointsConnect;
  const JointConnectivity c = ComputeConnectivity(g, options);
  const std::vector<std::set<int>> ref = ReferenceClusters(g, pointsConnect);
  const std::size_t n = g.joints.size();
  ASSERT_EQ(c.clusterId.size(), n);
  std::set<std::set<int>> distinct(ref.begin(), ref.end());
  EXPECT_EQ(c.summary.numberOfClusters, static_cast<int>(distinct.size()));
  std::vector<int> touched(n, 0);
  for (const IntersectionSegment& s : g.segments) {
    if (s.kind == ContactKind::Point && !pointsConnect) continue;
    touched[s.jointA] = touched[s.jointB] = 1;
  }
  int largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(c.clusterSize[i], static_cast<int>(ref[i].size())) << "joint " << g.joints[i].id;
    EXPECT_EQ(c.isolated[i], touched[i] == 0) << "joint " << g.joints[i].id;
    largest = std::max(largest, c.clusterSize[i]);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(c.clusterId[i] == c.clusterId[k], ref[i].count(static_cast<int>(k)) == 1);
    }
  }
  EXPECT_EQ(c.summary.largestClusterSize, largest);
  // Not a trivial case: several clusters, one of them more than a few joints.
  EXPECT_GT(c.summary.numberOfClusters, 2);
  EXPECT_GT(largest, 5);
  // Cluster k's size and smallest member, in the order of the ids.
  std::vector<std::pair<int, int>> order(distinct.size(), {0, -1});
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_GE(c.clusterId[i], 0);
    ASSERT_LT(c.clusterId[i], static_cast<int>(order.size()));
    order[c.clusterId[i]] = {static_cast<int>(ref[i].size()), *ref[i].begin()};
  }
  for (std::size_t k = 1; k < order.size(); ++k) {
    EXPECT_TRUE(order[k - 1].first > order[k].first ||
                (order[k - 1].first == order[k].first && order[k - 1].second < order[k].second))
        << "cluster " << k;
  }
}

TEST(JointConnectivity, Dfn128AgreesWithUnionFindOverTheSegments) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("dfn128"), {});
  ASSERT_EQ(g.joints.size(), 128u);
  ASSERT_FALSE(g.segments.empty());
  ExpectAgreesWithReference(g, false);
  ExpectAgreesWithReference(g, true);
}

TEST(JointConnectivity, StochasticNetworkAgreesWithUnionFindOverTheSegments) {
  NetworkSpec spec;
  spec.domain = Box{Vec3::Zero(), Vec3::Constant(10.0)};
  JointSetSpec a;
  a.count = 80;
  a.size.value = 2.0;
  a.meanDip = 80;
  a.spread = 30;
  JointSetSpec b = a;
  b.meanDipDirection = 90;
  b.size.value = 1.5;
  spec.sets = {a, b};
  spec.seed = 7;
  GeometryOptions geo;
  geo.clipToDomain = true;
  const NetworkGeometry g = PrepareNetwork(GenerateNetwork(spec), geo);
  ASSERT_EQ(g.joints.size(), 160u);
  ExpectAgreesWithReference(g, false);
  ExpectAgreesWithReference(g, true);

  // Boundary connection against the clusters' bounding boxes (the joints are clipped, so a
  // cluster touches x-min exactly when its smallest x is 0).
  ConnectivityOptions options;
  options.boundaryFaces = kXMin | kXMax;
  const JointConnectivity c = ComputeConnectivity(g, options);
  std::map<int, Box> bounds;
  for (std::size_t i = 0; i < g.joints.size(); ++i) {
    auto it = bounds.emplace(c.clusterId[i], Box::Empty()).first;
    for (const Vec3& p : g.joints[i].polygon.vertices) it->second.Extend(p);
  }
  int connected = 0;
  for (std::size_t i = 0; i < g.joints.size(); ++i) {
    const Box& box = bounds.at(c.clusterId[i]);
    EXPECT_EQ(c.boundaryConnected[i], box.lo.x() <= 1e-8 && box.hi.x() >= 10.0 - 1e-8) << "joint " << i;
    connected += c.boundaryConnected[i] ? 1 : 0;
  }
  EXPECT_DOUBLE_EQ(c.summary.boundaryConnectedJointFraction, connected / 160.0);
  EXPECT_GT(connected, 0) << "a cluster spans x, so the check above is not vacuous";
  EXPECT_LT(connected, 160);
}

// Box [0,10] x [0,4] x [0,4]. Joint 10 (listed first) is isolated at x = 5; the chain is
// 1 (z = 2, x in [0,4]), 2 (y = 2, x in [3,7.5]), 3 (z = 2, x in [6,10]): 1 and 2 meet on
// y = z = 2 for x in [3,4] (length 1), 2 and 3 for x in [6,7.5] (length 1.5); 1 and 3 are coplanar
// and apart. Areas: 10: 0.6 * 2, 1: 4 * 2, 2: 4.5 * 2, 3: 4 * 2.
NetworkGeometry Chain() {
  JointNetwork net;
  net.joints = {
      MakeJoint(10, {5, 0.2, 1, 5, 0.8, 1, 5, 0.8, 3, 5, 0.2, 3}),
      MakeJoint(1, {0, 1, 2, 4, 1, 2, 4, 3, 2, 0, 3, 2}),
      MakeJoint(2, {3, 2, 1, 7.5, 2, 1, 7.5, 2, 3, 3, 2, 3}),
      MakeJoint(3, {6, 1, 2, 10, 1, 2, 10, 3, 2, 6, 3, 2}),
  };
  net.domain = Box{Vec3(0, 0, 0), Vec3(10, 4, 4)};
  return PrepareNetwork(net, {});
}

TEST(JointConnectivity, ChainFromXMinToXMaxPlusAnIsolatedJoint) {
  const NetworkGeometry g = Chain();
  ASSERT_EQ(g.joints.size(), 4u);
  ConnectivityOptions options;
  options.boundaryFaces = kXMin | kXMax;
  const JointConnectivity c = ComputeConnectivity(g, options);
  EXPECT_EQ(c.jointIds, (std::vector<int>{10, 1, 2, 3}));
  EXPECT_EQ(c.clusterId, (std::vector<int>{1, 0, 0, 0}));  // the chain is the larger cluster: 0
  EXPECT_EQ(c.clusterSize, (std::vector<int>{1, 3, 3, 3}));
  EXPECT_EQ(c.isolated, (std::vector<bool>{true, false, false, false}));
  EXPECT_EQ(c.boundaryConnected, (std::vector<bool>{false, true, true, true}));
  EXPECT_EQ(c.summary.numberOfClusters, 2);
  EXPECT_EQ(c.summary.largestClusterSize, 3);
  EXPECT_EQ(c.summary.numberOfIsolated, 1);
  EXPECT_EQ(c.summary.numberOfBoundaryConnectedClusters, 1);
  EXPECT_DOUBLE_EQ(c.summary.boundaryConnectedJointFraction, 0.75);
  EXPECT_NEAR(c.summary.boundaryConnectedAreaFraction, 25.0 / 26.2, 1e-14);

  ASSERT_EQ(c.edges.size(), 2u);
  EXPECT_EQ(c.edges[0].jointA, 1);
  EXPECT_EQ(c.edges[0].jointB, 2);
  EXPECT_NEAR(c.edges[0].length, 1.0, 1e-14);
  EXPECT_EQ(c.edges[1].jointA, 2);
  EXPECT_EQ(c.edges[1].jointB, 3);
  EXPECT_NEAR(c.edges[1].length, 1.5, 1e-14);
}

TEST(JointConnectivity, BoundaryConnectedNeedsEveryChosenFace) {
  const NetworkGeometry g = Chain();
  ConnectivityOptions options;
  options.boundaryFaces = kXMin;  // the chain touches it
  EXPECT_EQ(ComputeConnectivity(g, options).summary.numberOfBoundaryConnectedClusters, 1);
  options.boundaryFaces = kXMin | kXMax | kZMax;  // nothing reaches z = 4
  const JointConnectivity c = ComputeConnectivity(g, options);
  EXPECT_EQ(c.boundaryConnected, (std::vector<bool>(4, false)));
  EXPECT_EQ(c.summary.boundaryConnectedAreaFraction, 0.0);
  options.boundaryFaces = kYMin;  // joint 10 has no vertex at y = 0 (it starts at 0.2)
  EXPECT_EQ(ComputeConnectivity(g, options).summary.numberOfBoundaryConnectedClusters, 0);
  options.boundaryFaces = 0;  // none chosen: none connected
  EXPECT_EQ(ComputeConnectivity(g, options).boundaryConnected, (std::vector<bool>(4, false)));
}

TEST(JointConnectivity, ChosenFaceWithoutABoxIsAnError) {
  NetworkGeometry g = Chain();
  g.domain.reset();
  ConnectivityOptions options;
  EXPECT_NO_THROW(ComputeConnectivity(g, options));  // no face chosen, no box needed
  options.boundaryFaces = kXMax;
  EXPECT_THROW(ComputeConnectivity(g, options), JointMeshError);
  options.domain = Box{Vec3::Zero(), Vec3(7.5, 4, 4)};  // a box of the caller's: joint 2 reaches x-max
  EXPECT_EQ(ComputeConnectivity(g, options).summary.numberOfBoundaryConnectedClusters, 1);
}

TEST(JointConnectivity, PointContactConnectsOnlyWhenAsked) {
  // Two triangles meeting at the single point (1, 0, 0): a vertex of the second on the first's edge.
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, 0, 0, 2, 0, 0, 1, 1, 0}), MakeJoint(2, {1, 0, 0, 1, -1, 1, 1, -1, -1})};
  const NetworkGeometry g = PrepareNetwork(net, {});
  ASSERT_EQ(g.segments.size(), 1u);
  ASSERT_EQ(g.segments[0].kind, ContactKind::Point);
  ConnectivityOptions options;
  JointConnectivity c = ComputeConnectivity(g, options);
  EXPECT_EQ(c.summary.numberOfClusters, 2);
  EXPECT_TRUE(c.edges.empty());
  options.pointContactsConnect = true;
  c = ComputeConnectivity(g, options);
  EXPECT_EQ(c.summary.numberOfClusters, 1);
  ASSERT_EQ(c.edges.size(), 1u);
  EXPECT_EQ(c.edges[0].length, 0.0);
}

TEST(JointConnectivity, EdgesCsvExactText) {
  JointConnectivity c;
  c.jointIds = {10, 1, 2, 3};
  c.edges = {{1, 2, 1.0}, {2, 3, 1.5}, {0, 3, 0.1}};
  std::ostringstream out;
  WriteConnectivityEdgesCsv(c, out);
  EXPECT_EQ(out.str(), "joint_a,joint_b,length\n1,2,1\n2,3,1.5\n10,3,0.1\n");

  ConnectivityOptions options;
  std::ostringstream chain;
  WriteConnectivityEdgesCsv(ComputeConnectivity(Chain(), options), chain);
  EXPECT_EQ(chain.str(), "joint_a,joint_b,length\n1,2,1\n2,3,1.5\n");
}

}  // namespace
}  // namespace jointmesh
