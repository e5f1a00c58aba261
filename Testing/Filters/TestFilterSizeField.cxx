// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher's size field (issue 12) through plain VTK: From Array takes each joint's size from
// the named cell array (by JointId, whatever the cell order), the Mesh gets the point array Size
// and the report SmallestSize / LargestSize; a missing array, or a size <= 0, is refused naming
// SizeArrayName and the joint; the defaults give one size 2r.
#include "FilterTestSupport.h"

#include "vtkJointParticleMesher.h"

#include <vtkDoubleArray.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using jointmesh_test::Contains;
using jointmesh_test::Field;
using jointmesh_test::MessageLog;
using jointmesh_test::Network;

namespace {

// Two squares crossing on x = 5: joint 7 (z = 0, 10 x 10) and joint 3 (x = 5, 4 x 4), listed
// in that cell order, with the cell array MeshSize (1 for joint 7, `small` for joint 3).
vtkSmartPointer<vtkPolyData> Crossing(double small) {
  Network n;
  Network::Add(n.polys, n.Square(0, 0, 0, 10));
  Network::Add(n.polys, {n.Point(5, 3, -2), n.Point(5, 7, -2), n.Point(5, 7, 2), n.Point(5, 3, 2)});
  n.jointIds = {7, 3};
  vtkSmartPointer<vtkPolyData> pd = n.Build();
  vtkNew<vtkDoubleArray> size;
  size->SetName("MeshSize");
  size->InsertNextValue(1.0);
  size->InsertNextValue(small);
  pd->GetCellData()->AddArray(size);
  return pd;
}

TEST(FilterSizeField, FromArrayGivesEachJointItsSizeAndTheMeshASizeArray) {
  vtkNew<vtkJointParticleMesher> m;
  m->SetInputData(Crossing(0.25));
  m->SetSizeFieldMode(vtkJointParticleMesher::FROM_ARRAY);
  m->SetSizeArrayName("MeshSize");
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(m, log), 1) << log->AllErrors();
  vtkPolyData* mesh = m->GetOutput(0);
  auto* size =
      vtkDoubleArray::SafeDownCast(mesh->GetPointData()->GetArray(vtkJointParticleMesher::NODE_SIZE));
  ASSERT_NE(size, nullptr);
  ASSERT_EQ(size->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  double range[2];
  size->GetRange(range);
  EXPECT_DOUBLE_EQ(range[1], 1.0);
  EXPECT_DOUBLE_EQ(Field(mesh, vtkJointParticleMesher::LARGEST_SIZE), 1.0);
  // The small joint's size on the line it shares, perhaps half a piece split by the refinement.
  EXPECT_LE(Field(mesh, vtkJointParticleMesher::SMALLEST_SIZE), 0.25);
  EXPECT_GE(Field(mesh, vtkJointParticleMesher::SMALLEST_SIZE), 0.125);
  EXPECT_DOUBLE_EQ(Field(mesh, vtkJointParticleMesher::SMALLEST_SIZE), range[0]);
  // The large joint far from the line keeps its own size: nodes there at size 1.
  int far = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    double p[3];
    mesh->GetPoint(i, p);
    if (std::abs(p[0] - 5) > 4 && std::abs(p[2]) < 1e-12) {
      ++far;
      EXPECT_DOUBLE_EQ(size->GetValue(i), 1.0);
    }
  }
  EXPECT_GT(far, 10);
}

TEST(FilterSizeField, AMissingArrayOrABadSizeIsRefusedByName) {
  vtkNew<vtkJointParticleMesher> m;
  m->SetInputData(Crossing(-1.0));
  m->SetSizeFieldMode(vtkJointParticleMesher::FROM_ARRAY);
  m->SetSizeArrayName("MeshSize");
  vtkNew<MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(m, log), 0);
  EXPECT_TRUE(Contains(log->AllErrors(), "SizeArrayName: joint 3 has size -1")) << log->AllErrors();
  m->SetSizeArrayName("NoSuchArray");
  vtkNew<MessageLog> log2;
  EXPECT_EQ(jointmesh_test::Run(m, log2), 0);
  EXPECT_TRUE(Contains(log2->AllErrors(), "SizeArrayName: the input has no one-component numeric cell array"))
      << log2->AllErrors();
}

TEST(FilterSizeField, DefaultsGiveOneSize) {
  vtkNew<vtkJointParticleMesher> m;
  m->SetInputData(Crossing(0.25));
  m->SetParticleRadius(0.5);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(m, log), 1) << log->AllErrors();
  vtkPolyData* mesh = m->GetOutput(0);
  vtkDataArray* size = mesh->GetPointData()->GetArray(vtkJointParticleMesher::NODE_SIZE);
  ASSERT_NE(size, nullptr);
  double range[2];
  size->GetRange(range);
  EXPECT_DOUBLE_EQ(range[1], 1.0);
  EXPECT_DOUBLE_EQ(Field(mesh, vtkJointParticleMesher::LARGEST_SIZE), 1.0);
}

}  // namespace
