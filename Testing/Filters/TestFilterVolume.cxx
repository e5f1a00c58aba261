// SPDX-License-Identifier: GPL-3.0-or-later
// vtkJointVolumeMesher: the XML defaults equal the C++ and the solver's; on two_joints meshed by
// the particle mesher (Conforming, clipped) every JointFaces triangle has its two tetrahedra,
// each of which has that triangle as a face; the report is in the field data; crossing triangles
// and an empty input are refused with an error.
#include "FilterTestSupport.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointParticleMesher.h"
#include "vtkJointVolumeMesher.h"

#include "jointmesh/volume/MeshVolume.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkIdList.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cstdlib>
#include <map>

namespace {

namespace names = vtkJointMeshArrayNames;

vtkXMLDataElement* FindProperty(vtkXMLDataElement* e, const std::string& name) {
  if (!e) return nullptr;
  if (e->GetAttribute("name") && name == e->GetAttribute("name") &&
      std::string(e->GetName()).find("Property") != std::string::npos)
    return e;
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i)
    if (vtkXMLDataElement* f = FindProperty(e->GetNestedElement(i), name)) return f;
  return nullptr;
}

double XmlDefault(vtkXMLDataElement* root, const std::string& name) {
  vtkXMLDataElement* p = FindProperty(root, name);
  EXPECT_NE(p, nullptr) << name;
  return p ? std::atof(p->GetAttribute("default_values")) : -1;
}

TEST(FilterVolume, XmlCxxAndSolverAgree) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(JOINTMESH_VOLUME_XML);
  ASSERT_TRUE(parser->Parse());
  vtkXMLDataElement* root = parser->GetRootElement();
  const jointmesh::VolumeOptions o;
  vtkNew<vtkJointVolumeMesher> f;
  EXPECT_EQ(XmlDefault(root, "Gradation"), o.gradation);
  EXPECT_EQ(f->GetGradation(), o.gradation);
  EXPECT_EQ(XmlDefault(root, "GradeInside"), o.gradeInside ? 1 : 0);
  EXPECT_EQ(f->GetGradeInside(), o.gradeInside ? 1 : 0);
  EXPECT_EQ(XmlDefault(root, "MaximumSize"), o.maximumSize);
  EXPECT_EQ(f->GetMaximumSize(), o.maximumSize);
  EXPECT_EQ(XmlDefault(root, "RadiusEdgeRatio"), o.radiusEdgeRatio);
  EXPECT_EQ(f->GetRadiusEdgeRatio(), o.radiusEdgeRatio);
  EXPECT_EQ(XmlDefault(root, "MinimumDihedralAngle"), o.minimumDihedralDeg);
  EXPECT_EQ(f->GetMinimumDihedralAngle(), o.minimumDihedralDeg);
  EXPECT_GT(f->GetDomainBounds()[0], f->GetDomainBounds()[1]);  // unset
  // Every property documented and in exactly one group; the proxy in the Joint Network menu.
  vtkXMLDataElement* group = root->FindNestedElementWithName("ProxyGroup");
  ASSERT_NE(group, nullptr);
  vtkXMLDataElement* proxy =
      group->FindNestedElementWithNameAndAttribute("SourceProxy", "name", "JointVolumeMesher");
  ASSERT_NE(proxy, nullptr);
  std::map<std::string, int> grouped;
  std::vector<std::string> properties;
  for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = proxy->GetNestedElement(i);
    const std::string tag = e->GetName();
    if (tag == "PropertyGroup") {
      for (int k = 0; k < e->GetNumberOfNestedElements(); ++k)
        ++grouped[e->GetNestedElement(k)->GetAttribute("name")];
    } else if (tag.find("VectorProperty") != std::string::npos) {
      properties.push_back(e->GetAttribute("name"));
      vtkXMLDataElement* doc = e->FindNestedElementWithName("Documentation");
      ASSERT_NE(doc, nullptr) << e->GetAttribute("name");
      EXPECT_GT(std::string(doc->GetCharacterData() ? doc->GetCharacterData() : "").size(), 20u);
    }
  }
  EXPECT_EQ(properties.size(), 6u);
  for (const auto& name : properties) EXPECT_EQ(grouped[name], 1) << name;
  vtkXMLDataElement* menu =
      proxy->FindNestedElementWithName("Hints")->FindNestedElementWithName("ShowInMenu");
  ASSERT_NE(menu, nullptr);
  EXPECT_STREQ(menu->GetAttribute("category"), "Joint Network");
}

vtkSmartPointer<vtkJointParticleMesher> Mesher(int method) {
  auto m = vtkSmartPointer<vtkJointParticleMesher>::New();
  m->SetInputData(jointmesh_test::ReadCase("two_joints"));
  m->SetMethod(method);
  m->SetParticleRadius(0.25);
  m->SetClipToDomain(true);
  m->SetDomainBounds(-2, 2, -2, 2, -2, 2);
  return m;
}

TEST(FilterVolume, TwoJointsConforming) {
  auto mesher = Mesher(vtkJointParticleMesher::CONFORMING);
  vtkNew<vtkJointVolumeMesher> volume;
  volume->SetInputConnection(0, mesher->GetOutputPort(0));
  volume->SetIntersectionsConnection(mesher->GetOutputPort(2));
  volume->SetDomainBounds(-2, 2, -2, 2, -2, 2);
  vtkNew<jointmesh_test::MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(volume, log), 1) << log->AllErrors();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(volume->GetOutputDataObject(0));
  auto* faces = vtkPolyData::SafeDownCast(volume->GetOutputDataObject(1));
  ASSERT_NE(grid, nullptr);
  ASSERT_NE(faces, nullptr);
  vtkPolyData* joints = mesher->GetOutput(0);
  ASSERT_GT(grid->GetNumberOfCells(), 0);
  EXPECT_EQ(faces->GetNumberOfCells(), joints->GetNumberOfCells());
  for (vtkIdType i = 0; i < joints->GetNumberOfPoints(); ++i) {
    double a[3], b[3];
    joints->GetPoint(i, a);
    grid->GetPoint(i, b);
    ASSERT_TRUE(std::equal(a, a + 3, b)) << "point " << i;
  }
  vtkDataArray* tetA = faces->GetCellData()->GetArray(names::TetA);
  vtkDataArray* tetB = faces->GetCellData()->GetArray(names::TetB);
  ASSERT_NE(tetA, nullptr);
  ASSERT_NE(tetB, nullptr);
  ASSERT_NE(faces->GetCellData()->GetArray(names::JointId), nullptr);
  ASSERT_NE(grid->GetCellData()->GetArray(names::Quality), nullptr);
  vtkNew<vtkIdList> tri, tet;
  for (vtkIdType c = 0; c < faces->GetNumberOfCells(); ++c) {
    faces->GetCellPoints(c, tri);
    for (vtkDataArray* side : {tetA, tetB}) {
      const auto t = static_cast<vtkIdType>(side->GetTuple1(c));
      ASSERT_GE(t, 0);
      grid->GetCellPoints(t, tet);
      for (vtkIdType k = 0; k < 3; ++k) ASSERT_GE(tet->IsId(tri->GetId(k)), 0) << "face " << c;
    }
    EXPECT_NE(tetA->GetTuple1(c), tetB->GetTuple1(c));
  }
  vtkFieldData* fd = grid->GetFieldData();
  ASSERT_NE(fd->GetArray(names::NumberOfTetrahedra), nullptr);
  EXPECT_EQ(fd->GetArray(names::NumberOfTetrahedra)->GetTuple1(0), grid->GetNumberOfCells());
  EXPECT_EQ(fd->GetArray(names::NumberOfJointTrianglesLost)->GetTuple1(0), 0);
  ASSERT_NE(fd->GetArray(names::IntersectionEdgesMissing), nullptr);
  EXPECT_EQ(fd->GetArray(names::IntersectionEdgesMissing)->GetTuple1(0), 0);
  EXPECT_GT(fd->GetArray(names::NumberOfIntersectionEdges)->GetTuple1(0), 0);
  EXPECT_GT(fd->GetArray(names::WorstDihedralAngle)->GetTuple1(0), 0);
}

TEST(FilterVolume, VolumeWithJointFacesForSolvers) {
  // Port 2: port 0's tetrahedra then port 1's triangles on the same points, the element block of
  // each (1 the rock, JointId + 2 a joint) and JointId / SetId (-1 on the tetrahedra).
  auto mesher = Mesher(vtkJointParticleMesher::CONFORMING);
  vtkNew<vtkJointVolumeMesher> volume;
  volume->SetInputConnection(0, mesher->GetOutputPort(0));
  volume->SetDomainBounds(-2, 2, -2, 2, -2, 2);
  vtkNew<jointmesh_test::MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(volume, log), 1) << log->AllErrors();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(volume->GetOutputDataObject(0));
  auto* faces = vtkPolyData::SafeDownCast(volume->GetOutputDataObject(1));
  auto* both = vtkUnstructuredGrid::SafeDownCast(volume->GetOutputDataObject(2));
  ASSERT_NE(both, nullptr);
  const vtkIdType nTets = grid->GetNumberOfCells(), nFaces = faces->GetNumberOfCells();
  ASSERT_EQ(both->GetNumberOfCells(), nTets + nFaces);
  EXPECT_EQ(both->GetPoints(), grid->GetPoints());
  vtkDataArray* block = both->GetCellData()->GetArray(names::ElementBlockIds);
  vtkDataArray* joint = both->GetCellData()->GetArray(names::JointId);
  vtkDataArray* set = both->GetCellData()->GetArray(names::SetId);
  ASSERT_NE(block, nullptr);
  ASSERT_NE(joint, nullptr);
  ASSERT_NE(set, nullptr);
  vtkDataArray* faceJoint = faces->GetCellData()->GetArray(names::JointId);
  vtkDataArray* faceSet = faces->GetCellData()->GetArray(names::SetId);
  vtkNew<vtkIdList> a, b;
  for (vtkIdType c = 0; c < nTets; ++c) {
    ASSERT_EQ(both->GetCellType(c), VTK_TETRA) << c;
    EXPECT_EQ(block->GetTuple1(c), 1);
    EXPECT_EQ(joint->GetTuple1(c), -1);
    both->GetCellPoints(c, a);
    grid->GetCellPoints(c, b);
    for (vtkIdType k = 0; k < 4; ++k) ASSERT_EQ(a->GetId(k), b->GetId(k)) << "tetrahedron " << c;
  }
  for (vtkIdType c = 0; c < nFaces; ++c) {
    ASSERT_EQ(both->GetCellType(nTets + c), VTK_TRIANGLE) << c;
    EXPECT_EQ(joint->GetTuple1(nTets + c), faceJoint->GetTuple1(c));
    EXPECT_EQ(set->GetTuple1(nTets + c), faceSet->GetTuple1(c));
    EXPECT_EQ(block->GetTuple1(nTets + c), faceJoint->GetTuple1(c) + 2);
    both->GetCellPoints(nTets + c, a);
    faces->GetCellPoints(c, b);
    for (vtkIdType k = 0; k < 3; ++k) ASSERT_EQ(a->GetId(k), b->GetId(k)) << "triangle " << c;
  }
  ASSERT_NE(both->GetFieldData()->GetArray(names::NumberOfTetrahedra), nullptr);
}

TEST(FilterVolume, CrossingTrianglesAreNotConforming) {
  // Two triangles crossing along a segment that is an edge of neither.
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  for (const auto& p : std::vector<std::array<double, 3>>{{0.2, 0.2, 0.5},
                                                          {0.8, 0.2, 0.5},
                                                          {0.5, 0.8, 0.5},
                                                          {0.5, 0.1, 0.2},
                                                          {0.5, 0.9, 0.2},
                                                          {0.5, 0.5, 0.8}})
    pts->InsertNextPoint(p.data());
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> tris;
  const vtkIdType a[3] = {0, 1, 2}, b[3] = {3, 4, 5};
  tris->InsertNextCell(3, a);
  tris->InsertNextCell(3, b);
  pd->SetPolys(tris);
  vtkNew<vtkJointVolumeMesher> volume;
  volume->SetInputData(pd);
  volume->SetDomainBounds(0, 1, 0, 1, 0, 1);
  vtkNew<jointmesh_test::MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(volume, log), 0);
  EXPECT_NE(log->AllErrors().find("not conforming"), std::string::npos) << log->AllErrors();
}

TEST(FilterVolume, EmptyInputIsAnError) {
  vtkNew<vtkJointVolumeMesher> volume;
  vtkNew<vtkPolyData> empty;
  volume->SetInputData(empty);
  vtkNew<jointmesh_test::MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(volume, log), 0);
  EXPECT_NE(log->AllErrors().find("empty"), std::string::npos) << log->AllErrors();
}

}  // namespace
