// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointGmshWriter.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"

#include "jointmesh/outputs/SharedEdgeLines.h"
#include "jointmesh/outputs/WriteGmsh.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>
#include <string>

vtkStandardNewMacro(vtkJointGmshWriter);

namespace {

namespace names = vtkJointMeshArrayNames;

/// The triangles of `input` with their joint and set ids, as a MeshResult; an empty string, or
/// what is wrong with the input.
std::string ToMeshResult(vtkPolyData* input, jointmesh::MeshResult& mesh) {
  vtkDataArray* jointIds = input->GetCellData()->GetArray(names::JointId);
  vtkDataArray* setIds = input->GetCellData()->GetArray(names::SetId);
  if (!jointIds || jointIds->GetNumberOfComponents() != 1)
    return std::string("the input has no one-component cell array ") + names::JointId;
  if (!setIds || setIds->GetNumberOfComponents() != 1)
    return std::string("the input has no one-component cell array ") + names::SetId;
  // Each id read below is checked first: one integer per cell (a shorter array would be read
  // past its end).
  std::string idError;
  if (!jointmesh_vtk::CheckInputArrays(input, idError, /*idsRequired=*/true)) return idError;
  const vtkIdType nPoints = input->GetNumberOfPoints(), nCells = input->GetNumberOfCells();
  mesh.nodes.resize(nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i) {
    double p[3];
    input->GetPoint(i, p);
    mesh.nodes[i] = jointmesh::Vec3(p[0], p[1], p[2]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nCells; ++c) {
    if (input->GetCellType(c) != VTK_TRIANGLE)
      return "cell " + std::to_string(c) + " is not a triangle (VTK cell type " +
             std::to_string(input->GetCellType(c)) + ")";
    input->GetCellPoints(c, ids);
    mesh.triangles.push_back(
        {static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)), static_cast<int>(ids->GetId(2))});
    mesh.triangleJointId.push_back(static_cast<int>(jointIds->GetComponent(c, 0)));
    mesh.triangleSetId.push_back(static_cast<int>(setIds->GetComponent(c, 0)));
  }
  mesh.intersections = jointmesh::SharedEdgeLines(mesh.triangles, mesh.triangleJointId);
  return {};
}

}  // namespace

vtkJointGmshWriter::vtkJointGmshWriter() = default;
vtkJointGmshWriter::~vtkJointGmshWriter() = default;

void vtkJointGmshWriter::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GroupBySet: " << (this->GroupBySet ? "On" : "Off") << "\n";
  os << indent << "Binary: " << (this->Binary ? "On" : "Off") << "\n";
  os << indent << "WriteGroupsCsv: " << (this->WriteGroupsCsv ? "On" : "Off") << "\n";
}

vtkPolyData* vtkJointGmshWriter::GetInput() {
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkJointGmshWriter::FillInputPortInformation(int port, vtkInformation* info) {
  if (port != 0) return 0;
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkJointGmshWriter::WriteData() {
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no FileName");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkPolyData* input = this->GetInput();
  if (!input) {
    vtkErrorMacro(<< "the input is not vtkPolyData");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try {
    jointmesh::MeshResult mesh;
    const std::string problem = ToMeshResult(input, mesh);
    if (!problem.empty()) {
      vtkErrorMacro(<< "cannot write " << this->FileName << ": " << problem);
      this->SetErrorCode(vtkErrorCode::UnknownError);
      return;
    }
    jointmesh::GmshOptions options;
    if (this->GroupBySet) options.grouping = jointmesh::GmshOptions::Grouping::Set;
    options.binary = this->Binary != 0;
    jointmesh::WriteGmsh(mesh, options, this->FileName);
    if (this->WriteGroupsCsv) jointmesh::WriteGmshGroupsCsv(mesh, options, this->FileName + ".csv");
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}
