// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointSplitter.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"
#include "vtkJointOptionChecks.h"
#include "vtkJointProperties.h"

#include "jointmesh/paper/SplitPaper.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkJointSplitter);

namespace {

namespace names = vtkJointMeshArrayNames;
vtkSmartPointer<vtkIntArray> NamedIntArray(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

void FillFaces(const jointmesh::NetworkGeometry& geometry, const jointmesh::SplitResult& split,
               vtkPolyData* out) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  const auto n = static_cast<vtkIdType>(split.faces.size());
  auto jointId = NamedIntArray(names::JointId, n);
  auto setId = NamedIntArray(names::SetId, n);
  auto faceId = NamedIntArray(names::FaceId, n);
  std::vector<vtkIdType> ids;
  for (vtkIdType f = 0; f < n; ++f) {
    const jointmesh::Face& face = split.faces[f];
    ids.clear();
    for (const auto& p : face.polygon.vertices) ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    const jointmesh::ValidJoint& joint = geometry.joints[face.joint];
    jointId->SetValue(f, joint.id);
    setId->SetValue(f, joint.setId);
    faceId->SetValue(f, static_cast<int>(f));
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(jointId);
  out->GetCellData()->AddArray(setId);
  out->GetCellData()->SetScalars(faceId);
}

void FillSegments(const jointmesh::NetworkGeometry& geometry, vtkPolyData* out) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const auto n = static_cast<vtkIdType>(geometry.segments.size());
  auto jointA = NamedIntArray(names::JointA, n);
  auto jointB = NamedIntArray(names::JointB, n);
  auto kind = NamedIntArray(names::Kind, n);
  for (vtkIdType s = 0; s < n; ++s) {
    const jointmesh::IntersectionSegment& seg = geometry.segments[s];
    const vtkIdType ids[2] = {points->InsertNextPoint(seg.p0.x(), seg.p0.y(), seg.p0.z()),
                              points->InsertNextPoint(seg.p1.x(), seg.p1.y(), seg.p1.z())};
    lines->InsertNextCell(2, ids);
    jointA->SetValue(s, geometry.joints[seg.jointA].id);
    jointB->SetValue(s, geometry.joints[seg.jointB].id);
    kind->SetValue(s, static_cast<int>(seg.kind));
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(jointA);
  out->GetCellData()->AddArray(jointB);
  out->GetCellData()->AddArray(kind);
}

/// The input's per-joint cell arrays on the faces (by joint) and on the segments (`<name>A`,
/// `<name>B`); returns the names not added because the splitter writes an array of that name.
std::vector<std::string> CarryJointProperties(const jointmesh::NetworkGeometry& geometry,
                                              const jointmesh::SplitResult& split,
                                              const jointmesh_vtk::JointProperties& properties,
                                              vtkPolyData* faces, vtkPolyData* segments) {
  std::vector<std::string> clashes = properties.shadowed;
  std::vector<int> faceJoint, jointA, jointB;
  for (const jointmesh::Face& face : split.faces) faceJoint.push_back(geometry.joints[face.joint].id);
  for (const jointmesh::IntersectionSegment& seg : geometry.segments) {
    jointA.push_back(geometry.joints[seg.jointA].id);
    jointB.push_back(geometry.joints[seg.jointB].id);
  }
  jointmesh_vtk::AddJointProperties(properties, faceJoint, "", faces->GetCellData(), clashes);
  jointmesh_vtk::AddJointProperties(properties, jointA, "A", segments->GetCellData(), clashes);
  jointmesh_vtk::AddJointProperties(properties, jointB, "B", segments->GetCellData(), clashes);
  return clashes;
}

}  // namespace

vtkJointSplitter::vtkJointSplitter() {
  this->SetNumberOfOutputPorts(2);
  this->SmallFaceEdgeLength = jointmesh::SplitOptions{}.smallFaceEdge;
}

vtkJointSplitter::~vtkJointSplitter() = default;

void vtkJointSplitter::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmallFaceEdgeLength: " << this->SmallFaceEdgeLength << "\n";
}

int vtkJointSplitter::FillOutputPortInformation(int port, vtkInformation* info) {
  if (port > 1) return 0;
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

int vtkJointSplitter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector) {
  vtkPolyData* localInput = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* faces = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* segments = vtkPolyData::GetData(outputVector, 1);
  if (!localInput || !faces || !segments) {
    vtkErrorMacro("Missing input or output poly data.");
    return 0;
  }
  jointmesh_vtk::OptionChecks checks;
  checks.Number("SmallFaceEdgeLength", this->SmallFaceEdgeLength, 0.0, VTK_DOUBLE_MAX);
  if (!this->CheckProperties(checks, "split")) return 0;
  bool isRoot = true;
  int ranks = 0;
  vtkSmartPointer<vtkPolyData> input = jointmesh_vtk::GatherToRoot(localInput, isRoot, ranks);
  if (!isRoot || input->GetNumberOfCells() == 0) return 1;

  if (!this->CheckArrays(input, "split")) return 0;
  jointmesh_vtk::InputJoints joints = jointmesh_vtk::ReadJoints(input);
  if (!this->ReportCellsThatAreNotJoints(jointmesh_vtk::JoinMessages(joints.errors), "split")) {
    return 0;
  }

  jointmesh_vtk::JointProperties properties;
  std::string propertyError;
  if (!jointmesh_vtk::CollectJointProperties(
          input, {names::FaceId, names::JointA, names::JointB, names::Kind}, properties, propertyError)) {
    vtkErrorMacro(<< propertyError << ". Nothing is split.");
    return 0;
  }

  const jointmesh::GeometryOptions options = this->GeometryOptionsFromProperties();
  jointmesh::SplitOptions splitOptions;
  splitOptions.smallFaceEdge = this->SmallFaceEdgeLength;

  try {
    // The geometry (validation, pairwise intersections) is the first half of the progress.
    const jointmesh::NetworkGeometry geometry = jointmesh::PrepareNetwork(
        joints.network, options, [this](double f) { this->UpdateProgress(0.5 * f); });
    const jointmesh::SplitResult split = jointmesh::SplitPaper(geometry, splitOptions);
    if (!geometry.diagnostics.empty()) {
      vtkWarningMacro(<< jointmesh_vtk::JoinMessages(geometry.diagnostics));
    }
    if (!split.removed.empty()) {
      vtkWarningMacro("Removed " << split.removed.size() << " face(s) with an edge shorter than "
                                 << this->SmallFaceEdgeLength << ".");
    }
    FillFaces(geometry, split, faces);
    FillSegments(geometry, segments);
    for (vtkPolyData* pd : {faces, segments})
      jointmesh_vtk::PassFieldData(input->GetFieldData(), pd->GetFieldData());
    for (const auto& name : CarryJointProperties(geometry, split, properties, faces, segments)) {
      vtkWarningMacro("The input cell array \"" << name
                                                << "\" is not carried to the outputs: the splitter writes an "
                                                   "array of that name itself.");
    }
  } catch (const jointmesh::JointMeshError& e) {
    vtkErrorMacro("Cannot split the network: " << e.what());
    return 0;
  } catch (const std::exception& e) {
    vtkErrorMacro("Internal error of the solver: " << e.what());
    return 0;
  }
  faces->Squeeze();
  segments->Squeeze();
  return 1;
}
