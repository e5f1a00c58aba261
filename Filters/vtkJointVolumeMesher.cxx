// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointVolumeMesher.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"

#include "jointmesh/volume/MeshVolume.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <set>
#include <utility>

vtkStandardNewMacro(vtkJointVolumeMesher);

namespace {

namespace names = vtkJointMeshArrayNames;
using jointmesh_vtk::AddFieldValue;

/// The input's triangles as the solver's joint mesh (JointId, SetId when present).
jointmesh::MeshResult ReadJointMesh(vtkPolyData* input, std::size_t& skippedCells) {
  jointmesh::MeshResult m;
  const vtkIdType np = input->GetNumberOfPoints();
  m.nodes.resize(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    input->GetPoint(i, p);
    m.nodes[static_cast<std::size_t>(i)] = jointmesh::Vec3(p[0], p[1], p[2]);
  }
  vtkDataArray* jointId = input->GetCellData()->GetArray(names::JointId);
  vtkDataArray* setId = input->GetCellData()->GetArray(names::SetId);
  vtkNew<vtkIdList> ids;
  skippedCells = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c) {
    input->GetCellPoints(c, ids);
    if (input->GetCellType(c) != VTK_TRIANGLE || ids->GetNumberOfIds() != 3) {
      ++skippedCells;
      continue;
    }
    m.triangles.push_back(
        {static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)), static_cast<int>(ids->GetId(2))});
    m.triangleJointId.push_back(jointId ? static_cast<int>(jointId->GetTuple1(c)) : 0);
    m.triangleSetId.push_back(setId ? static_cast<int>(setId->GetTuple1(c)) : 0);
  }
  return m;
}

jointmesh::Box ChooseBox(const double bounds[6], vtkPolyData* input) {
  if (auto box = jointmesh_vtk::DomainFromBounds(bounds)) return *box;
  if (vtkDataArray* b = input->GetFieldData()->GetArray(names::DomainBounds)) {
    if (b->GetNumberOfValues() == 6) {
      double v[6];
      for (int i = 0; i < 6; ++i)
        v[i] = b->GetComponent(i / b->GetNumberOfComponents(), i % b->GetNumberOfComponents());
      if (auto box = jointmesh_vtk::DomainFromBounds(v)) return *box;
    }
  }
  double v[6];
  input->GetBounds(v);
  jointmesh::Box box;
  box.lo = jointmesh::Vec3(v[0], v[2], v[4]);
  box.hi = jointmesh::Vec3(v[1], v[3], v[5]);
  return box;
}

void AddReport(vtkFieldData* fd, const jointmesh::VolumeReport& r) {
  AddFieldValue(fd, names::NumberOfTetrahedra, static_cast<int>(r.tetrahedra));
  AddFieldValue(fd, names::NumberOfNodes, static_cast<int>(r.nodes));
  AddFieldValue(fd, names::NumberOfInputNodes, static_cast<int>(r.inputNodes));
  AddFieldValue(fd, names::NumberOfBoxFaceNodes, static_cast<int>(r.boxFaceNodes));
  AddFieldValue(fd, names::NumberOfSteinerPoints, static_cast<int>(r.steinerPoints));
  AddFieldValue(fd, names::NumberOfSteinerPointsOnBox, static_cast<int>(r.steinerOnBox));
  vtkNew<vtkDoubleArray> where;
  where->SetName(names::SteinerPointsOnBox);
  where->SetNumberOfComponents(3);
  for (const auto& p : r.steinerOnBoxPositions) where->InsertNextTuple3(p.x(), p.y(), p.z());
  fd->AddArray(where);
  AddFieldValue(fd, names::NumberOfJointTrianglesLost, static_cast<int>(r.jointTrianglesLost));
  AddFieldValue(fd, names::WorstDihedralAngle, r.worstDihedralDeg);
  AddFieldValue(fd, names::WorstRadiusEdgeRatio, r.worstRadiusEdge);
  AddFieldValue(fd, names::FractionGood, r.fractionGood);
  AddFieldValue(fd, names::MaximumSize, r.maximumSize);
  AddFieldValue(fd, names::SecondsCheck, r.secondsCheck);
  AddFieldValue(fd, names::SecondsBoxFaces, r.secondsBoxFaces);
  AddFieldValue(fd, names::SecondsTetGen, r.secondsTetGen);
  AddFieldValue(fd, names::SecondsTotal, r.secondsTotal);
}

/// Intersection segments (the lines' cells, consecutive point pairs) and how many of them are
/// not an edge of the joint mesh.
std::pair<int, int> CheckIntersections(vtkPolyData* lines, const jointmesh::MeshResult& m) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const int a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  int segments = 0, missing = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
    lines->GetCellPoints(c, ids);
    for (vtkIdType k = 1; k < ids->GetNumberOfIds(); ++k) {
      const int a = static_cast<int>(ids->GetId(k - 1)), b = static_cast<int>(ids->GetId(k));
      ++segments;
      if (!edges.count({std::min(a, b), std::max(a, b)})) ++missing;
    }
  }
  return {segments, missing};
}

void FillOutputs(const jointmesh::MeshResult& m, const jointmesh::VolumeMesh& v, vtkUnstructuredGrid* grid,
                 vtkPolyData* faces) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(v.nodes.size()));
  for (std::size_t i = 0; i < v.nodes.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), v.nodes[i].data());
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(v.tets.size()));
  vtkNew<vtkDoubleArray> quality, ratio;
  quality->SetName(names::Quality);
  ratio->SetName(names::RadiusEdgeRatio);
  quality->SetNumberOfValues(static_cast<vtkIdType>(v.tets.size()));
  ratio->SetNumberOfValues(static_cast<vtkIdType>(v.tets.size()));
  for (std::size_t t = 0; t < v.tets.size(); ++t) {
    const vtkIdType ids[4] = {v.tets[t][0], v.tets[t][1], v.tets[t][2], v.tets[t][3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    quality->SetValue(static_cast<vtkIdType>(t), v.tetMinDihedralDeg[t]);
    ratio->SetValue(static_cast<vtkIdType>(t), v.tetRadiusEdge[t]);
  }
  grid->GetCellData()->AddArray(quality);
  grid->GetCellData()->AddArray(ratio);
  grid->GetCellData()->SetActiveScalars(names::Quality);

  faces->SetPoints(points);
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> jointId, setId, tetA, tetB;
  jointId->SetName(names::JointId);
  setId->SetName(names::SetId);
  tetA->SetName(names::TetA);
  tetB->SetName(names::TetB);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const vtkIdType ids[3] = {m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]};
    tris->InsertNextCell(3, ids);
    jointId->InsertNextValue(m.triangleJointId[t]);
    setId->InsertNextValue(m.triangleSetId[t]);
    tetA->InsertNextValue(v.jointFaceTets[t][0]);
    tetB->InsertNextValue(v.jointFaceTets[t][1]);
  }
  faces->SetPolys(tris);
  faces->GetCellData()->AddArray(jointId);
  faces->GetCellData()->AddArray(setId);
  faces->GetCellData()->AddArray(tetA);
  faces->GetCellData()->AddArray(tetB);
  faces->GetCellData()->SetActiveScalars(names::SetId);
}

/// Output 2: the tetrahedra, then the joint triangles, on port 0's points; ElementBlockIds (1 the
/// rock, JointId + 2 a joint's triangles), JointId and SetId (-1 on the tetrahedra).
void FillCombined(const jointmesh::MeshResult& m, vtkUnstructuredGrid* grid, vtkUnstructuredGrid* both) {
  both->SetPoints(grid->GetPoints());
  const vtkIdType nTets = grid->GetNumberOfCells();
  const vtkIdType nAll = nTets + static_cast<vtkIdType>(m.triangles.size());
  both->Allocate(nAll);
  vtkNew<vtkIntArray> block, jointId, setId;
  block->SetName(names::ElementBlockIds);
  jointId->SetName(names::JointId);
  setId->SetName(names::SetId);
  for (vtkIntArray* a : {block.Get(), jointId.Get(), setId.Get()}) a->SetNumberOfValues(nAll);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nTets; ++c) {
    grid->GetCellPoints(c, ids);
    both->InsertNextCell(VTK_TETRA, ids);
    block->SetValue(c, 1);
    jointId->SetValue(c, -1);
    setId->SetValue(c, -1);
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const vtkIdType tri[3] = {m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]};
    const vtkIdType c = both->InsertNextCell(VTK_TRIANGLE, 3, tri);
    block->SetValue(c, m.triangleJointId[t] + 2);
    jointId->SetValue(c, m.triangleJointId[t]);
    setId->SetValue(c, m.triangleSetId[t]);
  }
  for (vtkIntArray* a : {block.Get(), jointId.Get(), setId.Get()}) both->GetCellData()->AddArray(a);
  both->GetCellData()->SetActiveScalars(names::ElementBlockIds);
  both->GetFieldData()->ShallowCopy(grid->GetFieldData());
}

}  // namespace

vtkJointVolumeMesher::vtkJointVolumeMesher() {
  const jointmesh::VolumeOptions defaults;
  this->Gradation = defaults.gradation;
  this->GradeInside = defaults.gradeInside ? 1 : 0;
  this->MaximumSize = defaults.maximumSize;
  this->RadiusEdgeRatio = defaults.radiusEdgeRatio;
  this->MinimumDihedralAngle = defaults.minimumDihedralDeg;
  for (int i = 0; i < 3; ++i) {
    this->DomainBounds[2 * i] = 0.0;
    this->DomainBounds[2 * i + 1] = -1.0;
  }
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
}

void vtkJointVolumeMesher::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "GradeInside: " << this->GradeInside << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MinimumDihedralAngle: " << this->MinimumDihedralAngle << "\n";
  os << indent << "DomainBounds: (" << this->DomainBounds[0] << ", " << this->DomainBounds[1] << ", "
     << this->DomainBounds[2] << ", " << this->DomainBounds[3] << ", " << this->DomainBounds[4] << ", "
     << this->DomainBounds[5] << ")\n";
}

int vtkJointVolumeMesher::FillInputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1) info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkJointVolumeMesher::FillOutputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

int vtkJointVolumeMesher::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* lines = vtkPolyData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* faces = vtkPolyData::GetData(outputVector, 1);
  vtkUnstructuredGrid* both = vtkUnstructuredGrid::GetData(outputVector, 2);
  if (!input || !grid || !faces || !both) {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  std::size_t skipped = 0;
  const jointmesh::MeshResult joints = ReadJointMesh(input, skipped);
  if (skipped > 0) vtkWarningMacro(<< skipped << " input cell(s) that are not triangles were ignored.");
  jointmesh::VolumeOptions options;
  options.gradation = this->Gradation;
  options.gradeInside = this->GradeInside != 0;
  options.maximumSize = this->MaximumSize;
  options.radiusEdgeRatio = this->RadiusEdgeRatio;
  options.minimumDihedralDeg = this->MinimumDihedralAngle;
  const jointmesh::Box box = ChooseBox(this->DomainBounds, input);
  auto progress = [this](double fraction, double) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };
  try {
    const jointmesh::VolumeMesh v = jointmesh::MeshVolume(joints, box, options, progress);
    FillOutputs(joints, v, grid, faces);
    vtkFieldData* fd = grid->GetFieldData();
    AddReport(fd, v.report);
    if (lines && lines->GetNumberOfCells() > 0) {
      const auto [segments, missing] = CheckIntersections(lines, joints);
      AddFieldValue(fd, names::NumberOfIntersectionEdges, segments);
      AddFieldValue(fd, names::IntersectionEdgesMissing, missing);
      if (missing > 0)
        vtkWarningMacro(<< missing << " intersection segment(s) are not edges of the joint mesh (the "
                        << "Intersections input does not belong to this Mesh?)");
    }
    faces->GetFieldData()->ShallowCopy(fd);
    FillCombined(joints, grid, both);
  } catch (const jointmesh::JointMeshError& e) {
    if (this->GetAbortExecute()) {
      vtkWarningMacro("Aborted: no volume mesh.");
      AddFieldValue(grid->GetFieldData(), names::Aborted, 1);
      return 1;
    }
    vtkErrorMacro(<< e.what());
    return 0;
  }
  grid->Squeeze();
  faces->Squeeze();
  both->Squeeze();
  return 1;
}
