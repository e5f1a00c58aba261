// SPDX-License-Identifier: GPL-3.0-or-later
// Bad inputs through the filters: each gives its message naming the joint, RequestData fails
// without a crash, and SkipBadJoints meshes the valid joints and lists the skipped ones.
#include "FilterTestSupport.h"

#include "vtkJointParticleMesher.h"
#include "vtkJointSplitter.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>

#include <gtest/gtest.h>

#include <set>

using jointmesh_test::Contains;
using jointmesh_test::MessageLog;
using jointmesh_test::Network;

namespace {

struct Outcome {
  int ok = -1;
  vtkNew<MessageLog> log;
  vtkSmartPointer<vtkPolyData> mesh, nodes;
};

void Mesh(vtkPolyData* input, Outcome& out, bool skipBad = false) {
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(input);
  f->SetSkipBadJoints(skipBad);
  f->SetParticleRadius(0.25);  // few particles: the tests are about messages
  out.ok = jointmesh_test::Run(f, out.log);
  out.mesh = f->GetOutput(0);
  out.nodes = f->GetOutput(1);
}

}  // namespace

TEST(FilterBadInput, EmptyInputGivesEmptyOutputs) {
  Network n;
  Outcome out;
  Mesh(n.Build(), out);
  EXPECT_EQ(out.ok, 1);
  EXPECT_TRUE(out.log->errors.empty()) << out.log->AllErrors();
  EXPECT_EQ(out.mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(out.mesh->GetNumberOfPoints(), 0);
  EXPECT_EQ(out.nodes->GetNumberOfCells(), 0);

  vtkNew<vtkJointSplitter> s;
  s->SetInputData(n.Build());
  vtkNew<MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(s, log), 1);
  EXPECT_EQ(s->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_EQ(s->GetOutput(1)->GetNumberOfCells(), 0);
}

TEST(FilterBadInput, CellsThatAreNotPolygonsAreNamed) {
  struct Case {
    const char* what;
    int kind;  // 0 vertex, 1 line, 2 strip
  };
  for (const Case c : {Case{"a vertex", 0}, Case{"a line", 1}, Case{"a triangle strip", 2}}) {
    SCOPED_TRACE(c.what);
    Network n;
    const auto sq = n.Square(0, 0, 0, 1);
    Network::Add(n.polys, sq);
    if (c.kind == 0) Network::Add(n.verts, {sq[0]});
    if (c.kind == 1) Network::Add(n.lines, {sq[0], sq[2]});
    if (c.kind == 2) Network::Add(n.strips, {sq[0], sq[1], sq[3], sq[2]});
    // Cell order is verts, lines, polys, strips: the bad cell is 0 or 1.
    const int badCell = c.kind == 2 ? 1 : 0;
    n.jointIds = c.kind == 2 ? std::vector<int>{10, 42} : std::vector<int>{42, 10};
    Outcome out;
    Mesh(n.Build(), out);
    EXPECT_EQ(out.ok, 0);
    const std::string errors = out.log->AllErrors();
    EXPECT_TRUE(Contains(
        errors, "joint 42: input cell " + std::to_string(badCell) + " is " + c.what + ", not a polygon"))
        << errors;
    EXPECT_EQ(out.mesh->GetNumberOfCells(), 0);

    vtkNew<vtkJointSplitter> s;
    s->SetInputData(n.Build());
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(s, log), 0);
    EXPECT_TRUE(Contains(log->AllErrors(), std::string("is ") + c.what)) << log->AllErrors();
  }
}

TEST(FilterBadInput, MissingPointsAreNamed) {
  {
    Network n;
    auto sq = n.Square(0, 0, 0, 1);
    sq[2] = 17;  // no such point
    Network::Add(n.polys, sq);
    n.jointIds = {5};
    Outcome out;
    Mesh(n.Build(), out);
    EXPECT_EQ(out.ok, 0);
    EXPECT_TRUE(Contains(out.log->AllErrors(),
                         "joint 5: input cell 0 refers to point 17, which is missing "
                         "(the input has 4 points)"))
        << out.log->AllErrors();
  }
  {
    Network n;  // cells but no points at all
    Network::Add(n.polys, {0, 1, 2});
    Outcome out;
    Mesh(n.Build(false), out);
    EXPECT_EQ(out.ok, 0);
    EXPECT_TRUE(Contains(out.log->AllErrors(),
                         "joint 0: input cell 0 refers to point 0, which is missing "
                         "(the input has 0 points)"))
        << out.log->AllErrors();
  }
}

TEST(FilterBadInput, NonPlanarAndDegenerateJointsAreNamed) {
  {
    Network n;
    const auto sq = n.Square(0, 0, 0, 1);
    n.points->SetPoint(sq[2], 1, 1, 0.2);  // one corner lifted: not planar
    Network::Add(n.polys, sq);
    n.jointIds = {7};
    Outcome out;
    Mesh(n.Build(), out);
    EXPECT_EQ(out.ok, 0);
    EXPECT_TRUE(Contains(out.log->AllErrors(), "joint 7")) << out.log->AllErrors();
    EXPECT_TRUE(Contains(out.log->AllErrors(), "not planar")) << out.log->AllErrors();
  }
  {
    Network n;  // all vertices on one line
    Network::Add(n.polys, {n.Point(0, 0, 0), n.Point(1, 0, 0), n.Point(2, 0, 0), n.Point(3, 0, 0)});
    n.jointIds = {8};
    Outcome out;
    Mesh(n.Build(), out);
    EXPECT_EQ(out.ok, 0);
    EXPECT_TRUE(Contains(out.log->AllErrors(), "joint 8")) << out.log->AllErrors();
  }
  {
    Network n;  // two joints with one id
    Network::Add(n.polys, n.Square(0, 0, 0, 1));
    Network::Add(n.polys, n.Square(0, 0, 5, 1));
    n.jointIds = {3, 3};
    Outcome out;
    Mesh(n.Build(), out);
    EXPECT_EQ(out.ok, 0);
    EXPECT_TRUE(Contains(out.log->AllErrors(), "joint 3")) << out.log->AllErrors();
  }
}

TEST(FilterBadInput, SkipBadJointsMeshesTheOthersAndListsTheSkipped) {
  Network n;
  // Cell order: the line (id 11) first, then the polygons: valid square (id 1), lifted square
  // (id 7), valid square far away (id 2).
  const auto good1 = n.Square(0, 0, 0, 2);
  Network::Add(n.lines, {good1[0], good1[2]});
  Network::Add(n.polys, good1);
  auto bent = n.Square(0, 0, 4, 2);
  n.points->SetPoint(bent[2], 2, 2, 4.5);
  Network::Add(n.polys, bent);
  Network::Add(n.polys, n.Square(0, 0, 8, 2));
  n.jointIds = {11, 1, 7, 2};
  Outcome out;
  Mesh(n.Build(), out, /*skipBad=*/true);
  ASSERT_EQ(out.ok, 1) << out.log->AllErrors();
  ASSERT_GT(out.mesh->GetNumberOfCells(), 0);
  std::set<int> meshed;
  vtkDataArray* ids = out.mesh->GetCellData()->GetArray("JointId");
  ASSERT_NE(ids, nullptr);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i) meshed.insert(static_cast<int>(ids->GetTuple1(i)));
  EXPECT_EQ(meshed, (std::set<int>{1, 2}));
  vtkDataArray* skipped = out.mesh->GetFieldData()->GetArray("SkippedJointIds");
  ASSERT_NE(skipped, nullptr);
  ASSERT_EQ(skipped->GetNumberOfTuples(), 2);
  EXPECT_EQ(skipped->GetTuple1(0), 7);
  EXPECT_EQ(skipped->GetTuple1(1), 11);
  EXPECT_TRUE(Contains(out.log->AllWarnings(), "Skipped 2 bad joint(s): 7, 11")) << out.log->AllWarnings();
}

// A negative ParticleRadius is refused with an error naming it (it is not clamped to 0, which
// would mean "automatic"); 0 stays automatic.
TEST(FilterBadInput, NegativeParticleRadiusIsRefused) {
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(jointmesh_test::ReadCase("two_joints"));
  f->SetParticleRadius(-1);
  EXPECT_EQ(f->GetParticleRadius(), -1);
  vtkNew<jointmesh_test::MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(f, log), 0);
  EXPECT_TRUE(jointmesh_test::Contains(log->AllErrors(), "ParticleRadius is -1: give a radius above 0, or 0"))
      << log->AllErrors();
  EXPECT_EQ(f->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_EQ(f->GetParticleRadiusUsed(), 0.0);
  f->SetParticleRadius(0);  // automatic: E1 gives 0.1 on this case
  vtkNew<jointmesh_test::MessageLog> log2;
  ASSERT_EQ(jointmesh_test::Run(f, log2), 1) << log2->AllErrors();
  EXPECT_DOUBLE_EQ(f->GetParticleRadiusUsed(), 0.1);
}
