// SPDX-License-Identifier: GPL-3.0-or-later
// vtkJointMeshToUnstructuredGrid without ParaView on a hand-made Mesh: two triangles of joints 7
// (set 1) and 4 (set 2) sharing the edge 0-1, with a double and a string property. The grid has
// the same points and triangles, MaterialIDs and ElementBlockIds as documented, the bar of the
// shared edge with JointA < JointB, "no value" on the bar for the triangles' arrays; bad input is
// an error naming what is wrong.
#include "FilterTestSupport.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointMeshToUnstructuredGrid.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

using jointmesh_test::Contains;
using jointmesh_test::MessageLog;

namespace {

namespace names = vtkJointMeshArrayNames;
using Grid = vtkJointMeshToUnstructuredGrid;

// The shared two-triangle mesh with a double and a string property, and the field Method.
vtkSmartPointer<vtkPolyData> TwoTriangles(bool withSetId = true, bool quad = false) {
  vtkSmartPointer<vtkPolyData> pd = jointmesh_test::TwoTriangleMesh(withSetId, quad);
  vtkNew<vtkDoubleArray> t;
  t->SetName("Transmissivity");
  vtkNew<vtkStringArray> label;
  label->SetName("Label");
  for (int c = 0; c < (quad ? 3 : 2); ++c) {
    t->InsertNextValue(c == 0 ? 1e-6 : 2e-6);
    label->InsertNextValue(c == 0 ? "seven" : "four");
  }
  pd->GetCellData()->AddArray(t);
  pd->GetCellData()->AddArray(label);
  vtkNew<vtkStringArray> method;
  method->SetName("Method");
  method->InsertNextValue("Conforming");
  pd->GetFieldData()->AddArray(method);
  return pd;
}

int Value(vtkUnstructuredGrid* g, const char* name, vtkIdType cell) {
  auto* a = vtkIntArray::SafeDownCast(g->GetCellData()->GetArray(name));
  EXPECT_NE(a, nullptr) << name << " is an Int32 cell array";
  return a ? a->GetValue(cell) : -999;
}

}  // namespace

TEST(MeshToUnstructuredGrid, MaterialIDsFromSetIdOrJointId) {
  for (const int from : {Grid::SET_ID, Grid::JOINT_ID}) {
    vtkNew<Grid> f;
    f->SetInputData(TwoTriangles());
    f->SetMaterialIDsFrom(from);
    vtkNew<MessageLog> log;
    ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
    vtkUnstructuredGrid* g = f->GetOutput();
    ASSERT_EQ(g->GetNumberOfPoints(), 4);
    ASSERT_EQ(g->GetNumberOfCells(), 2);
    vtkNew<vtkIdList> ids;
    g->GetCellPoints(1, ids);
    EXPECT_EQ(g->GetCellType(1), VTK_TRIANGLE);
    EXPECT_EQ((std::array<vtkIdType, 3>{ids->GetId(0), ids->GetId(1), ids->GetId(2)}),
              (std::array<vtkIdType, 3>{0, 3, 1}));
    double p[3];
    g->GetPoint(3, p);
    EXPECT_EQ((std::array<double, 3>{p[0], p[1], p[2]}), (std::array<double, 3>{0, 0, 1}));
    const std::array<int, 2> expected =
        from == Grid::SET_ID ? std::array<int, 2>{1, 2} : std::array<int, 2>{7, 4};
    for (vtkIdType c = 0; c < 2; ++c) {
      EXPECT_EQ(Value(g, Grid::MATERIAL_IDS, c), expected[c]);
      EXPECT_EQ(Value(g, Grid::ELEMENT_BLOCK_IDS, c), expected[c] + 1);
    }
    EXPECT_EQ(g->GetCellData()->GetArray("Transmissivity")->GetTuple1(1), 2e-6);
    EXPECT_EQ(vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("Label"))->GetValue(0),
              "seven");
    EXPECT_NE(g->GetFieldData()->GetAbstractArray("Method"), nullptr) << "field data passed";
    EXPECT_EQ(g->GetCellData()->GetArray(names::JointA), nullptr) << "no bars, no JointA";
  }
}

TEST(MeshToUnstructuredGrid, IntersectionBarsFollowTheTriangles) {
  vtkNew<Grid> f;
  f->SetInputData(TwoTriangles());
  f->SetIntersectionBars(1);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkUnstructuredGrid* g = f->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 4) << "the bar uses the triangles' nodes";
  ASSERT_EQ(g->GetNumberOfCells(), 3);
  EXPECT_EQ(g->GetCellType(2), VTK_LINE);
  vtkNew<vtkIdList> ids;
  g->GetCellPoints(2, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 2);
  EXPECT_EQ(std::min(ids->GetId(0), ids->GetId(1)), 0);
  EXPECT_EQ(std::max(ids->GetId(0), ids->GetId(1)), 1);
  EXPECT_EQ(Value(g, names::JointA, 2), 4);
  EXPECT_EQ(Value(g, names::JointB, 2), 7);
  EXPECT_EQ(Value(g, names::JointA, 0), -1);
  EXPECT_EQ(Value(g, Grid::MATERIAL_IDS, 2), -1);
  EXPECT_EQ(Value(g, Grid::ELEMENT_BLOCK_IDS, 2), 4) << "the largest triangle block (3) + 1";
  EXPECT_TRUE(std::isnan(g->GetCellData()->GetArray("Transmissivity")->GetTuple1(2)));
  EXPECT_EQ(g->GetCellData()->GetArray(names::SetId)->GetTuple1(2), -1);
  EXPECT_EQ(vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("Label"))->GetValue(2), "");
  for (int k = 0; k < g->GetCellData()->GetNumberOfArrays(); ++k)
    EXPECT_EQ(g->GetCellData()->GetAbstractArray(k)->GetNumberOfTuples(), 3)
        << g->GetCellData()->GetArrayName(k);
}

TEST(MeshToUnstructuredGrid, BadInputIsAnErrorNamingIt) {
  {
    vtkNew<Grid> f;
    f->SetInputData(TwoTriangles(false));
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 0);
    EXPECT_TRUE(Contains(log->AllErrors(), "SetId")) << log->AllErrors();
  }
  {
    vtkNew<Grid> f;
    f->SetInputData(TwoTriangles(true, true));
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 0);
    EXPECT_TRUE(Contains(log->AllErrors(), "cell 2 is not a triangle")) << log->AllErrors();
  }
  {
    vtkNew<Grid> f;
    f->SetInputData(vtkSmartPointer<vtkPolyData>::New());
    vtkNew<MessageLog> log;
    EXPECT_EQ(jointmesh_test::Run(f, log), 1) << "an empty input gives an empty output";
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
  }
}
