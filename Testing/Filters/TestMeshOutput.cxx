// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher's output conversion (vtkJointMeshOutput, issue 15's memory): the VTK arrays take
// the solver's buffers instead of copying them. On two_joints and three_orthogonal: the
// triangles and vertices in 32-bit cell arrays, one vtkPoints (double, named "Points") for the
// three outputs, one OnIntersection array for Mesh and Nodes, every id a valid point, 0/1 flags;
// the buffers outlive the mesher that made them and survive its re-execution (the second run's
// outputs equal a deep copy of the first, and the first run's outputs, kept by shallow copy,
// are unchanged after the mesher is gone).
#include "FilterTestSupport.h"

#include "vtkJointParticleMesher.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <string>

using jointmesh_test::ReadCase;

namespace {

// Every array of `a` (by name) equals the one of `b`, value for value.
void ExpectSameArrays(vtkDataSetAttributes* a, vtkDataSetAttributes* b, const std::string& where) {
  ASSERT_EQ(a->GetNumberOfArrays(), b->GetNumberOfArrays()) << where;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i) {
    vtkDataArray* x = a->GetArray(i);
    if (!x) continue;
    vtkDataArray* y = b->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << where << " " << x->GetName();
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << where << " " << x->GetName();
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
      ASSERT_EQ(x->GetVariantValue(v), y->GetVariantValue(v))
          << where << " " << x->GetName() << " value " << v;
  }
}

void ExpectSame(vtkPolyData* a, vtkPolyData* b, const std::string& where) {
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << where;
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << where;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i) {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(p[c], q[c]) << where << " point " << i;
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c) {
    vtkIdType na, nb;
    const vtkIdType *pa, *pb;
    a->GetCellPoints(c, na, pa);
    b->GetCellPoints(c, nb, pb);
    ASSERT_EQ(na, nb) << where << " cell " << c;
    for (vtkIdType k = 0; k < na; ++k) ASSERT_EQ(pa[k], pb[k]) << where << " cell " << c;
  }
  ExpectSameArrays(a->GetPointData(), b->GetPointData(), where + " point data");
  ExpectSameArrays(a->GetCellData(), b->GetCellData(), where + " cell data");
}

void ExpectFlags(vtkDataArray* a) {
  ASSERT_NE(a, nullptr);
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) {
    const double v = a->GetTuple1(i);
    ASSERT_TRUE(v == 0.0 || v == 1.0) << a->GetName() << " " << i << ": " << v;
  }
}

void CheckLayout(vtkJointParticleMesher* mesher) {
  vtkPolyData* mesh = mesher->GetOutput(0);
  vtkPolyData* nodes = mesher->GetOutput(1);
  vtkPolyData* lines = mesher->GetOutput(2);
  const vtkIdType n = mesh->GetNumberOfPoints();
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  // One vtkPoints of doubles for the three outputs.
  EXPECT_EQ(mesh->GetPoints(), nodes->GetPoints());
  EXPECT_EQ(mesh->GetPoints(), lines->GetPoints());
  EXPECT_EQ(mesh->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_STREQ(mesh->GetPoints()->GetData()->GetName(), "Points");
  // 32-bit cell arrays; triangles and vertices of valid points.
  EXPECT_FALSE(mesh->GetPolys()->IsStorage64Bit());
  EXPECT_FALSE(nodes->GetVerts()->IsStorage64Bit());
  EXPECT_EQ(mesh->GetPolys()->GetNumberOfConnectivityIds(), 3 * mesh->GetNumberOfCells());
  EXPECT_EQ(nodes->GetNumberOfCells(), n);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(c, npts, pts);
    ASSERT_EQ(npts, 3);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(pts[k] >= 0 && pts[k] < n) << "triangle " << c;
  }
  for (vtkIdType c = 0; c < n; ++c) {
    vtkIdType npts;
    const vtkIdType* pts;
    nodes->GetCellPoints(c, npts, pts);
    ASSERT_EQ(npts, 1);
    ASSERT_EQ(pts[0], c);
  }
  // One OnIntersection array for Mesh and Nodes; flags are 0 or 1; every array one value a
  // point or cell.
  EXPECT_EQ(mesh->GetPointData()->GetArray("OnIntersection"),
            nodes->GetPointData()->GetArray("OnIntersection"));
  ExpectFlags(nodes->GetPointData()->GetArray("OnIntersection"));
  ExpectFlags(nodes->GetPointData()->GetArray("Boundary"));
  for (const char* name : {"JointId", "SetId", "FaceId", "Quality", "GlobalCellIds"}) {
    vtkDataArray* a = mesh->GetCellData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), mesh->GetNumberOfCells()) << name;
  }
  for (const char* name : {"JointId", "FaceId", "Boundary", "GlobalNodeIds"}) {
    vtkDataArray* a = nodes->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), n) << name;
  }
  auto* size = vtkDoubleArray::SafeDownCast(mesh->GetPointData()->GetArray("Size"));
  ASSERT_NE(size, nullptr);
  EXPECT_EQ(size->GetNumberOfTuples(), n);
}

void CheckCase(const char* name) {
  SCOPED_TRACE(name);
  auto mesher = vtkSmartPointer<vtkJointParticleMesher>::New();
  mesher->SetInputData(ReadCase(name));
  mesher->SetMethod(vtkJointParticleMesher::CONFORMING);
  mesher->Update();
  CheckLayout(mesher);
  // The first run's outputs, deep (own buffers) and shallow (the mesher's buffers).
  vtkSmartPointer<vtkPolyData> deep[3], kept[3];
  for (int port = 0; port < 3; ++port) {
    deep[port] = vtkSmartPointer<vtkPolyData>::New();
    deep[port]->DeepCopy(mesher->GetOutput(port));
    kept[port] = vtkSmartPointer<vtkPolyData>::New();
    kept[port]->ShallowCopy(mesher->GetOutput(port));
  }
  // Re-executed: new outputs, the same values; the kept ones unchanged.
  mesher->Modified();
  mesher->Update();
  CheckLayout(mesher);
  for (int port = 0; port < 3; ++port) {
    ExpectSame(mesher->GetOutput(port), deep[port], "second run, port " + std::to_string(port));
  }
  mesher = nullptr;  // its outputs and the second run's buffers go
  for (int port = 0; port < 3; ++port) {
    ExpectSame(kept[port], deep[port], "kept first run, port " + std::to_string(port));
  }
}

}  // namespace

TEST(MeshOutput, TwoJoints) { CheckCase("two_joints"); }

TEST(MeshOutput, ThreeOrthogonal) { CheckCase("three_orthogonal"); }
