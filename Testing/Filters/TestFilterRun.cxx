// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher (method PAPER) on the paper's two-joint case through plain VTK: outputs consistent with each
// other and with the input, the run report in the field data, abort honoured, progress reported.
#include "FilterTestSupport.h"

#include "vtkJointParticleMesher.h"
#include "vtkJointSplitter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <map>
#include <string>

using jointmesh_test::Contains;
using jointmesh_test::Field;
using jointmesh_test::FieldString;
using jointmesh_test::MessageLog;
using jointmesh_test::ReadCase;

namespace {

/// Counts ProgressEvents and aborts at the first one when asked.
class ProgressWatch : public vtkCommand {
 public:
  static ProgressWatch* New() { return new ProgressWatch; }
  void Execute(vtkObject* caller, unsigned long, void* data) override {
    const double p = *static_cast<double*>(data);
    if (p < last) decreasing = true;
    last = p;
    ++events;
    if (abortAt > 0 && p >= abortAt) static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
  int events = 0;
  double last = 0;
  bool decreasing = false;
  double abortAt = 0;
};

}  // namespace

TEST(FilterRun, TwoJointsOutputsAgreeWithInputAndReport) {
  vtkSmartPointer<vtkPolyData> input = ReadCase("two_joints");
  ASSERT_EQ(input->GetNumberOfCells(), 2);
  std::map<int, int> setOf;
  for (vtkIdType c = 0; c < 2; ++c) {
    setOf[static_cast<int>(input->GetCellData()->GetArray("JointId")->GetTuple1(c))] =
        static_cast<int>(input->GetCellData()->GetArray("SetId")->GetTuple1(c));
  }
  vtkNew<vtkJointParticleMesher> f;
  f->SetMethod(vtkJointParticleMesher::PAPER);  // the paper's faces and counts (default: CONFORMING)
  f->SetInputData(input);
  vtkNew<ProgressWatch> watch;
  f->AddObserver(vtkCommand::ProgressEvent, watch);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  vtkPolyData* nodes = f->GetOutput(1);

  // The paper's E1 on this case: D_max = 6 sqrt(2) = 8.49, / 60 = 0.141, rounded down to 0.1.
  EXPECT_DOUBLE_EQ(Field(mesh, "ParticleRadius"), 0.1);
  EXPECT_DOUBLE_EQ(f->GetParticleRadiusUsed(), 0.1);  // ParaView's ParticleRadiusUsed
  EXPECT_EQ(Field(mesh, "Converged"), 1);
  const std::string relaxation = FieldString(mesh, vtkJointParticleMesher::RELAXATION);
  EXPECT_EQ(
      relaxation.rfind("converged after " + std::to_string(int(Field(mesh, "NumberOfSteps"))) + " steps", 0),
      0u)
      << relaxation;
  EXPECT_TRUE(log->warnings.empty()) << log->AllWarnings();
  EXPECT_EQ(Field(mesh, "Aborted"), 0);
  EXPECT_EQ(Field(mesh, "NumberOfFaces"), 3);  // the paper's §3.1: joint A split in two
  EXPECT_EQ(Field(mesh, "NumberOfParticles"), nodes->GetNumberOfPoints());
  EXPECT_LT(Field(mesh, "MaximumOverlap"), 0.2);
  EXPECT_EQ(Field(mesh, "NumberOfRanks"), 1);
  EXPECT_EQ(Field(mesh, "Rank"), 0);
  EXPECT_EQ(Field(mesh, "RankNumberOfParticles"), nodes->GetNumberOfPoints());
  EXPECT_EQ(Field(mesh, "NumberOfTriangles"), mesh->GetNumberOfCells());
  // One rank: the global ids are the point and cell indices, no ghost point.
  vtkDataArray* gids = mesh->GetPointData()->GetGlobalIds();
  vtkDataArray* cids = mesh->GetCellData()->GetGlobalIds();
  ASSERT_TRUE(gids && cids);
  EXPECT_STREQ(gids->GetName(), "GlobalNodeIds");
  EXPECT_EQ(nodes->GetPointData()->GetGlobalIds(), gids);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) ASSERT_EQ(gids->GetTuple1(i), i);
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i) ASSERT_EQ(cids->GetTuple1(i), i);
  vtkDataArray* ghosts = mesh->GetPointData()->GetArray("vtkGhostType");
  ASSERT_TRUE(ghosts);
  EXPECT_EQ(ghosts->GetRange()[1], 0.0);

  EXPECT_EQ(mesh->GetNumberOfPoints(), nodes->GetNumberOfPoints());
  EXPECT_EQ(nodes->GetNumberOfVerts(), nodes->GetNumberOfPoints());
  EXPECT_EQ(mesh->GetNumberOfPolys(), mesh->GetNumberOfCells());
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  vtkDataArray* triJoint = mesh->GetCellData()->GetArray("JointId");
  vtkDataArray* triSet = mesh->GetCellData()->GetScalars();
  vtkDataArray* triFace = mesh->GetCellData()->GetArray("FaceId");
  vtkDataArray* quality = mesh->GetCellData()->GetArray("Quality");
  vtkDataArray* nodeJoint = nodes->GetPointData()->GetArray("JointId");
  vtkDataArray* nodeFace = nodes->GetPointData()->GetArray("FaceId");
  ASSERT_TRUE(triJoint && triSet && triFace && quality && nodeJoint && nodeFace);
  ASSERT_NE(nodes->GetPointData()->GetArray("Boundary"), nullptr);
  EXPECT_STREQ(triSet->GetName(), "SetId");  // the active scalars: displays colour by set
  std::map<int, int> trianglesPerJoint;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t) {
    const int joint = static_cast<int>(triJoint->GetTuple1(t));
    ++trianglesPerJoint[joint];
    ASSERT_TRUE(setOf.count(joint));
    EXPECT_EQ(triSet->GetTuple1(t), setOf[joint]);
    EXPECT_GT(quality->GetTuple1(t), 0.0);
    EXPECT_LE(quality->GetTuple1(t), 1.0 + 1e-12);
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(t, npts, pts);
    ASSERT_EQ(npts, 3);
    for (int k = 0; k < 3; ++k) {  // a triangle's nodes belong to its face and joint
      EXPECT_EQ(nodeJoint->GetTuple1(pts[k]), joint);
      EXPECT_EQ(nodeFace->GetTuple1(pts[k]), triFace->GetTuple1(t));
    }
  }
  EXPECT_EQ(trianglesPerJoint.size(), 2u);
  // Progress went up to 1 and never back.
  EXPECT_GT(watch->events, 1);
  EXPECT_FALSE(watch->decreasing);
  EXPECT_DOUBLE_EQ(watch->last, 1.0);
}

TEST(FilterRun, AbortStopsTheRelaxation) {
  vtkNew<vtkJointParticleMesher> f;
  f->SetMethod(vtkJointParticleMesher::PAPER);  // the relaxation to convergence of the paper
  f->SetInputData(ReadCase("two_joints"));
  f->SetConvergenceOverlap(0.001);  // out of reach (about 0.1 at balance): only the abort stops it
  f->SetMaximumNumberOfSteps(1000000);
  vtkNew<ProgressWatch> watch;
  watch->abortAt = 1e-9;
  f->AddObserver(vtkCommand::ProgressEvent, watch);
  vtkNew<MessageLog> log;
  jointmesh_test::Run(f, log);
  EXPECT_TRUE(log->errors.empty()) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  EXPECT_EQ(Field(mesh, "Aborted"), 1);
  EXPECT_LT(Field(mesh, "NumberOfSteps"), 1000000);
  EXPECT_EQ(Field(mesh, "Converged"), 0);
  EXPECT_EQ(FieldString(mesh, vtkJointParticleMesher::RELAXATION).rfind("aborted after ", 0), 0u);
  EXPECT_TRUE(Contains(log->AllWarnings(), "Relaxation: aborted after")) << log->AllWarnings();
}

// The Paper method's relaxation stopped by its step limit and by its stall criterion: each says
// so in words (and warns), with Converged = 0.
TEST(FilterRun, PaperRelaxationReportsStepLimitAndStallInWords) {
  for (const bool stall : {false, true}) {
    SCOPED_TRACE(stall ? "stall" : "step limit");
    vtkNew<vtkJointParticleMesher> f;
    f->SetMethod(vtkJointParticleMesher::PAPER);
    f->SetInputData(ReadCase("two_joints"));
    f->SetConvergenceOverlap(0.001);  // out of reach (about 0.1 at balance)
    f->SetMaximumNumberOfSteps(stall ? 100000 : 30);
    f->SetStallSteps(stall ? 50 : 0);
    vtkNew<MessageLog> log;
    ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
    vtkPolyData* mesh = f->GetOutput(0);
    EXPECT_EQ(Field(mesh, "Converged"), 0);
    const std::string relaxation = FieldString(mesh, vtkJointParticleMesher::RELAXATION);
    const std::string steps = std::to_string(int(Field(mesh, "NumberOfSteps")));
    if (stall) {
      EXPECT_EQ(relaxation.rfind("stalled after " + steps + " steps, not converged", 0), 0u) << relaxation;
      EXPECT_LT(Field(mesh, "NumberOfSteps"), 100000);
    } else {
      EXPECT_EQ(relaxation.rfind("step limit 30 reached, not converged", 0), 0u) << relaxation;
      EXPECT_EQ(steps, "30");
    }
    EXPECT_TRUE(Contains(log->AllWarnings(), "Relaxation: " + relaxation)) << log->AllWarnings();
  }
}

TEST(FilterRun, SplitterGivesThePapersThreeFacesAndOneSegment) {
  vtkNew<vtkJointSplitter> s;
  s->SetInputData(ReadCase("two_joints"));
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(s, log), 1) << log->AllErrors();
  vtkPolyData* faces = s->GetOutput(0);
  vtkPolyData* segments = s->GetOutput(1);
  ASSERT_EQ(faces->GetNumberOfCells(), 3);
  // Joint A (id 1, plane x = 0, 6 x 6) is split in two 6 x 3 halves; joint B (id 2) stays whole.
  std::map<int, int> facesPerJoint;
  for (vtkIdType c = 0; c < 3; ++c)
    ++facesPerJoint[static_cast<int>(faces->GetCellData()->GetArray("JointId")->GetTuple1(c))];
  EXPECT_EQ(facesPerJoint, (std::map<int, int>{{1, 2}, {2, 1}}));
  // The segment where they meet: x = 0, z = 0, y from 0 to 3.
  ASSERT_EQ(segments->GetNumberOfCells(), 1);
  EXPECT_EQ(segments->GetCellData()->GetArray("JointA")->GetTuple1(0), 1);
  EXPECT_EQ(segments->GetCellData()->GetArray("JointB")->GetTuple1(0), 2);
  ASSERT_NE(segments->GetCellData()->GetArray("Kind"), nullptr);
  double b[6];
  segments->GetBounds(b);
  EXPECT_NEAR(b[0], 0, 1e-12);
  EXPECT_NEAR(b[1], 0, 1e-12);
  EXPECT_NEAR(b[2], 0, 1e-12);
  EXPECT_NEAR(b[3], 3, 1e-12);
  EXPECT_NEAR(b[4], 0, 1e-12);
  EXPECT_NEAR(b[5], 0, 1e-12);
}
