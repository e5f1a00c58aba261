// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 17, accounting: every input joint is in exactly one of RunReport's meshedJointIds,
// skippedJoints and removedJoints, on every bundled case (Examples/Data, Testing/Data) with both
// methods, and on the cases that lost joints silently: a tiny joint next to / crossing a huge
// one, a joint clipped away by a flat domain box, a bad joint with a negative id under
// SkipBadJoints, and two identical joints (the one meshed is not listed as skipped).
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace jointmesh {
namespace {

// Each input id exactly once over the three lists; returns id -> "meshed" / "skipped: why" /
// "removed: why".
std::map<int, std::string> CheckAccounting(const JointNetwork& net, const RunReport& r) {
  std::map<int, std::string> fate;
  std::vector<int> all;
  for (int id : r.meshedJointIds) all.push_back(id), fate[id] = "meshed";
  for (const DroppedJoint& d : r.skippedJoints)
    all.push_back(d.jointId), fate[d.jointId] = "skipped: " + d.why;
  for (const DroppedJoint& d : r.removedJoints)
    all.push_back(d.jointId), fate[d.jointId] = "removed: " + d.why;
  std::vector<int> input;
  for (const Joint& j : net.joints) input.push_back(j.id);
  std::sort(all.begin(), all.end());
  std::sort(input.begin(), input.end());
  EXPECT_EQ(all, input) << "the union of the three lists is the input's ids, each once";
  return fate;
}

MeshOptions Options(Method method, double r) {
  MeshOptions o;
  o.method = method;
  o.particleRadius = r;
  o.maximumNumberOfSteps = 50;
  o.geometry.skipBadJoints = true;
  return o;
}

TEST(JointAccounting, EveryBundledCaseBothMethods) {
  std::vector<std::pair<std::string, JointNetwork>> cases;
  for (const char* name : {"two_joints", "three_orthogonal", "dfn128"})
    cases.emplace_back(name, test::LoadCase(name));
  for (const char* file :
       {"dfnworks_user_polygons.dat", "porepy_benchmark_3d_case_3.csv", "porepy_example2.fab"})
    cases.emplace_back(file, ReadNetworkFile(test::TestDataPath(file)).network);
  for (const auto& [name, net] : cases)
    for (Method method : {Method::Conforming, Method::Paper}) {
      SCOPED_TRACE(name + (method == Method::Paper ? " Paper" : " Conforming"));
      MeshOptions o = Options(method, 0.0);
      o.geometry.clipToDomain = true;
      o.paper.removeSmallFaces = method == Method::Paper;
      const MeshResult m = MeshNetwork(net, o);
      CheckAccounting(net, m.report);
      EXPECT_FALSE(m.report.meshedJointIds.empty());
    }
}

JointNetwork HugeAndTiny(double tinyX) {
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(1, {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}));
  // 1e-9 across, in the plane x = tinyX (crossing the huge joint's plane z = 0 at z in +-5e-10).
  const double h = 5e-10;
  net.joints.push_back(test::MakeJoint(2, {tinyX, -h, -h, tinyX, h, -h, tinyX, h, h, tinyX, -h, h}));
  return net;
}

TEST(JointAccounting, TinyJointCrossingOrNextToAHugeOneIsListed) {
  for (double x : {0.0, 6.0}) {  // crossing it, beside it
    for (Method method : {Method::Conforming, Method::Paper}) {
      SCOPED_TRACE(std::to_string(x) + (method == Method::Paper ? " Paper" : " Conforming"));
      const JointNetwork net = HugeAndTiny(x);
      const MeshResult m = MeshNetwork(net, Options(method, 0.5));
      const auto fate = CheckAccounting(net, m.report);
      EXPECT_EQ(fate.at(1), "meshed");
      if (fate.at(2) != "meshed") {
        EXPECT_EQ(fate.at(2).rfind("removed: too small for ParticleRadius", 0), 0u) << fate.at(2);
      }
    }
  }
}

TEST(JointAccounting, JointClippedAwayByAFlatDomainIsRemovedByClipToDomain) {
  JointNetwork net;
  net.joints.push_back(test::MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 0, 2, 0, 0, 2}));  // y = 0, crosses z = 1
  net.joints.push_back(test::MakeJoint(2, {0, 0, 3, 2, 0, 3, 2, 2, 3, 0, 2, 3}));  // z = 3, above the box
  MeshOptions o = Options(Method::Conforming, 0.1);
  o.geometry.clipToDomain = true;
  o.geometry.domain = Box{Vec3(-1, -1, 0), Vec3(3, 3, 2)};
  const MeshResult m = MeshNetwork(net, o);
  const auto fate = CheckAccounting(net, m.report);
  EXPECT_EQ(fate.at(1), "meshed");
  EXPECT_EQ(fate.at(2).rfind("removed: ClipToDomain: ", 0), 0u) << fate.at(2);
  // A flat box (zero height): nothing left of either joint with an area, both accounted for.
  o.geometry.domain = Box{Vec3(-1, -1, 1), Vec3(3, 3, 1)};
  try {
    CheckAccounting(net, MeshNetwork(net, o).report);
  } catch (const JointMeshError& e) {
    SUCCEED() << "refused: " << e.what();
  }
}

TEST(JointAccounting, NegativeIdSkippedAndIdenticalJointsNotBothSkipped) {
  JointNetwork net = test::LoadCase("two_joints");
  net.joints.push_back(test::MakeJoint(-4, {0, 0, 0, 1, 1, 1, 2, 2, 2}));  // collinear: invalid
  Joint copy = net.joints.front();
  copy.id = 50;
  net.joints.push_back(copy);  // identical to the first joint: a coplanar overlap
  const MeshResult m = MeshNetwork(net, Options(Method::Conforming, 0.0));
  const auto fate = CheckAccounting(net, m.report);
  EXPECT_EQ(fate.at(-4).rfind("skipped: ", 0), 0u) << fate.at(-4);
  EXPECT_EQ(fate.at(net.joints.front().id), "meshed");
  EXPECT_EQ(fate.at(50).rfind("skipped: ", 0), 0u) << fate.at(50);
}

}  // namespace
}  // namespace jointmesh
