// SPDX-License-Identifier: GPL-3.0-or-later
// vtkJointConnectivity on the hand-made chain of Testing/Solver/geometry/TestJointConnectivity.cpp:
// box [0,10] x [0,4] x [0,4], joints 1 - 2 - 3 a chain from x-min to x-max (intersection lengths
// 1 and 1.5), joint 10 isolated. Arrays, summary, edge table, the Keep/Remove options and their
// RemovedJointIds, an input property carried through, a mesh refused; skipped joints listed.
#include "FilterTestSupport.h"

#include "vtkJointConnectivity.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <map>

using jointmesh_test::MessageLog;

namespace {

vtkSmartPointer<vtkPolyData> Chain() {
  jointmesh_test::Network net;
  auto quad = [&net](std::initializer_list<double> xyz) {
    std::vector<vtkIdType> ids;
    const std::vector<double> c(xyz);
    for (std::size_t i = 0; i < c.size(); i += 3) ids.push_back(net.Point(c[i], c[i + 1], c[i + 2]));
    jointmesh_test::Network::Add(net.polys, ids);
  };
  quad({5, 0.2, 1, 5, 0.8, 1, 5, 0.8, 3, 5, 0.2, 3});  // 10, isolated
  quad({0, 1, 2, 4, 1, 2, 4, 3, 2, 0, 3, 2});          // 1, touches x-min
  quad({3, 2, 1, 7.5, 2, 1, 7.5, 2, 3, 3, 2, 3});      // 2
  quad({6, 1, 2, 10, 1, 2, 10, 3, 2, 6, 3, 2});        // 3, touches x-max
  net.jointIds = {10, 1, 2, 3};
  vtkSmartPointer<vtkPolyData> pd = net.Build();
  vtkNew<vtkDoubleArray> aperture;  // a property of the joints, to be carried to the output
  aperture->SetName("Aperture");
  for (double a : {1e-3, 2e-3, 3e-3, 4e-3}) aperture->InsertNextValue(a);
  pd->GetCellData()->AddArray(aperture);
  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName("DomainBounds");
  for (double b : {0, 10, 0, 4, 0, 4}) bounds->InsertNextValue(b);
  pd->GetFieldData()->AddArray(bounds);
  return pd;
}

/// Cell array `name` of `pd` by joint id.
std::map<int, double> ByJoint(vtkPolyData* pd, const char* name) {
  std::map<int, double> out;
  vtkDataArray* ids = pd->GetCellData()->GetArray("JointId");
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  for (vtkIdType c = 0; a && c < pd->GetNumberOfCells(); ++c) out[int(ids->GetTuple1(c))] = a->GetTuple1(c);
  return out;
}

std::vector<int> Ids(vtkPolyData* pd, const char* name) {
  std::vector<int> out;
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i) out.push_back(int(a->GetTuple1(i)));
  return out;
}

using M = std::map<int, double>;

}  // namespace

TEST(FilterConnectivity, ChainArraysSummaryAndEdges) {
  vtkNew<vtkJointConnectivity> f;
  f->SetInputData(Chain());
  f->BoundaryXMinOn();
  f->BoundaryXMaxOn();
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  EXPECT_TRUE(log->warnings.empty()) << log->AllWarnings();
  vtkPolyData* out = f->GetOutput(0);
  ASSERT_EQ(out->GetNumberOfCells(), 4);
  EXPECT_EQ(ByJoint(out, "ClusterId"), (M{{1, 0}, {2, 0}, {3, 0}, {10, 1}}));
  EXPECT_EQ(ByJoint(out, "ClusterSize"), (M{{1, 3}, {2, 3}, {3, 3}, {10, 1}}));
  EXPECT_EQ(ByJoint(out, "Isolated"), (M{{1, 0}, {2, 0}, {3, 0}, {10, 1}}));
  EXPECT_EQ(ByJoint(out, "BoundaryConnected"), (M{{1, 1}, {2, 1}, {3, 1}, {10, 0}}));
  EXPECT_EQ(ByJoint(out, "SetId"), (M{{1, 1}, {2, 2}, {3, 0}, {10, 1}}));  // the builder's id % 3
  EXPECT_EQ(ByJoint(out, "Aperture"), (M{{1, 2e-3}, {2, 3e-3}, {3, 4e-3}, {10, 1e-3}}));
  EXPECT_EQ(jointmesh_test::Field(out, "NumberOfClusters"), 2);
  EXPECT_EQ(jointmesh_test::Field(out, "LargestClusterSize"), 3);
  EXPECT_EQ(jointmesh_test::Field(out, "NumberOfIsolated"), 1);
  EXPECT_EQ(jointmesh_test::Field(out, "NumberOfBoundaryConnectedClusters"), 1);
  EXPECT_EQ(jointmesh_test::Field(out, "BoundaryConnectedJointFraction"), 0.75);
  // The builder's points are float: 0.2 and 0.8 of joint 10 are not exact.
  EXPECT_NEAR(jointmesh_test::Field(out, "BoundaryConnectedAreaFraction"), 25.0 / 26.2, 1e-8);
  EXPECT_EQ(jointmesh_test::Field(out, "NumberOfRemovedJoints"), 0);
  EXPECT_TRUE(Ids(out, "RemovedJointIds").empty());
  EXPECT_TRUE(Ids(out, "SkippedJointIds").empty());
  EXPECT_NE(out->GetFieldData()->GetArray("DomainBounds"), nullptr) << "the input's field data passes";

  vtkTable* edges = vtkTable::SafeDownCast(f->GetOutputDataObject(1));
  ASSERT_NE(edges, nullptr);
  ASSERT_EQ(edges->GetNumberOfRows(), 2);
  EXPECT_EQ(edges->GetValueByName(0, "joint_a").ToInt(), 1);
  EXPECT_EQ(edges->GetValueByName(0, "joint_b").ToInt(), 2);
  EXPECT_NEAR(edges->GetValueByName(0, "length").ToDouble(), 1.0, 1e-14);
  EXPECT_EQ(edges->GetValueByName(1, "joint_a").ToInt(), 2);
  EXPECT_EQ(edges->GetValueByName(1, "joint_b").ToInt(), 3);
  EXPECT_NEAR(edges->GetValueByName(1, "length").ToDouble(), 1.5, 1e-14);
}

TEST(FilterConnectivity, RemovedJointsAreListedAndCounted) {
  struct Case {
    const char* what;
    bool largest, boundary, isolated, zMax;
    std::vector<int> removed;
  };
  const std::vector<Case> cases = {
      {"remove isolated", false, false, true, false, {10}},
      {"keep largest", true, false, false, false, {10}},
      {"keep boundary-connected", false, true, false, false, {10}},
      {"keep boundary-connected to x-min, x-max and z-max", false, true, false, true, {1, 2, 3, 10}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.what);
    vtkNew<vtkJointConnectivity> f;
    f->SetInputData(Chain());
    f->BoundaryXMinOn();
    f->BoundaryXMaxOn();
    f->SetBoundaryZMax(k.zMax);
    f->SetKeepLargestCluster(k.largest);
    f->SetKeepBoundaryConnected(k.boundary);
    f->SetRemoveIsolated(k.isolated);
    vtkNew<MessageLog> log;
    ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
    vtkPolyData* out = f->GetOutput(0);
    EXPECT_EQ(Ids(out, "RemovedJointIds"), k.removed);
    EXPECT_EQ(jointmesh_test::Field(out, "NumberOfRemovedJoints"), double(k.removed.size()));
    EXPECT_EQ(out->GetNumberOfCells(), vtkIdType(4 - k.removed.size()));
    ASSERT_EQ(log->warnings.size(), 1u) << "the removal is reported";
    EXPECT_TRUE(jointmesh_test::Contains(log->warnings[0], "Removed " + std::to_string(k.removed.size())));
    for (const auto& [id, cluster] : ByJoint(out, "ClusterId")) {
      EXPECT_EQ(std::count(k.removed.begin(), k.removed.end(), id), 0) << "joint " << id << " kept";
      (void)cluster;
    }
  }
}

TEST(FilterConnectivity, ErrorsNameTheProblem) {
  {  // KeepBoundaryConnected without a face
    vtkNew<vtkJointConnectivity> f;
    f->SetInputData(Chain());
    f->KeepBoundaryConnectedOn();
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 0);
    EXPECT_TRUE(jointmesh_test::Contains(log->AllErrors(), "at least one boundary face"));
  }
  {  // a face without a box
    vtkSmartPointer<vtkPolyData> pd = Chain();
    pd->GetFieldData()->RemoveArray("DomainBounds");
    vtkNew<vtkJointConnectivity> f;
    f->SetInputData(pd);
    f->BoundaryYMinOn();
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 0);
    EXPECT_TRUE(jointmesh_test::Contains(log->AllErrors(), "no domain box")) << log->AllErrors();
  }
  {  // a mesh: two triangles of one joint
    jointmesh_test::Network net;
    jointmesh_test::Network::Add(net.polys, {net.Point(0, 0, 0), net.Point(1, 0, 0), net.Point(0, 1, 0)});
    jointmesh_test::Network::Add(net.polys, {net.Point(1, 0, 0), net.Point(1, 1, 0), net.Point(0, 1, 0)});
    net.jointIds = {7, 7};
    vtkNew<vtkJointConnectivity> f;
    f->SetInputData(net.Build());
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 0);
    EXPECT_TRUE(jointmesh_test::Contains(log->AllErrors(), "before the mesher")) << log->AllErrors();
  }
}

TEST(FilterConnectivity, EmptyInputGivesEmptyOutput) {
  vtkNew<vtkJointConnectivity> f;
  vtkNew<vtkPolyData> empty;
  f->SetInputData(empty);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  EXPECT_EQ(f->GetOutput(0)->GetNumberOfCells(), 0);
}

TEST(FilterConnectivity, SkippedJointsAreListed) {
  // Box [0,1]^3: joints 1 (z = 0.5) and 2 (x = 0.5) cross; joint 3 lies above the box and is
  // clipped away; cell 9 is a line, not a joint. With SkipBadJoints both are listed, not lost.
  jointmesh_test::Network net;
  jointmesh_test::Network::Add(net.lines, {net.Point(0, 0, 0), net.Point(1, 1, 1)});
  jointmesh_test::Network::Add(net.polys, net.Square(0, 0, 0.5, 1));
  jointmesh_test::Network::Add(
      net.polys, {net.Point(0.5, 0, 0), net.Point(0.5, 1, 0), net.Point(0.5, 1, 1), net.Point(0.5, 0, 1)});
  jointmesh_test::Network::Add(net.polys, net.Square(0, 0, 5, 1));
  net.jointIds = {9, 1, 2, 3};
  vtkNew<vtkJointConnectivity> f;
  f->SetInputData(net.Build());
  f->SkipBadJointsOn();
  f->ClipToDomainOn();
  f->SetDomainBounds(0, 1, 0, 1, 0, 1);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* out = f->GetOutput(0);
  EXPECT_EQ(out->GetNumberOfCells(), 2);
  EXPECT_EQ(Ids(out, "SkippedJointIds"), (std::vector<int>{3, 9}));
  EXPECT_TRUE(Ids(out, "RemovedJointIds").empty());
  EXPECT_EQ(ByJoint(out, "ClusterSize"), (M{{1, 2}, {2, 2}}));
  EXPECT_FALSE(log->warnings.empty()) << "the skipped cell and the joint left out are reported";
}
