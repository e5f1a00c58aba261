// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointVolumeGmshWriter.h"

#include "vtkJointMeshArrayNames.h"

#include "jointmesh/volume/WriteVolumeGmsh.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

#include <exception>
#include <string>

vtkStandardNewMacro(vtkJointVolumeGmshWriter);

namespace {

namespace names = vtkJointMeshArrayNames;

/// The input's triangles (with their JointId) and tetrahedra; an empty string, or what is wrong.
std::string ToVolume(vtkUnstructuredGrid* input, jointmesh::MeshResult& joints,
                     jointmesh::VolumeMesh& volume) {
  vtkDataArray* jointIds = input->GetCellData()->GetArray(names::JointId);
  if (!jointIds || jointIds->GetNumberOfComponents() != 1 ||
      jointIds->GetNumberOfTuples() != input->GetNumberOfCells())
    return std::string("the input has no one-component cell array ") + names::JointId +
           " (use the Joint Volume Mesher's VolumeWithJointFaces output)";
  const vtkIdType nPoints = input->GetNumberOfPoints();
  volume.nodes.resize(static_cast<std::size_t>(nPoints));
  for (vtkIdType i = 0; i < nPoints; ++i) {
    double p[3];
    input->GetPoint(i, p);
    volume.nodes[static_cast<std::size_t>(i)] = jointmesh::Vec3(p[0], p[1], p[2]);
  }
  joints.nodes = volume.nodes;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c) {
    const int type = input->GetCellType(c);
    input->GetCellPoints(c, ids);
    if (type == VTK_TETRA) {
      volume.tets.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                             static_cast<int>(ids->GetId(2)), static_cast<int>(ids->GetId(3))});
    } else if (type == VTK_TRIANGLE) {
      joints.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                                  static_cast<int>(ids->GetId(2))});
      joints.triangleJointId.push_back(static_cast<int>(jointIds->GetComponent(c, 0)));
    } else {
      return "cell " + std::to_string(c) + " is neither a tetrahedron nor a triangle (VTK cell type " +
             std::to_string(type) + ")";
    }
  }
  if (volume.tets.empty()) return "the input has no tetrahedra";
  return {};
}

}  // namespace

vtkJointVolumeGmshWriter::vtkJointVolumeGmshWriter() = default;
vtkJointVolumeGmshWriter::~vtkJointVolumeGmshWriter() = default;

void vtkJointVolumeGmshWriter::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

vtkUnstructuredGrid* vtkJointVolumeGmshWriter::GetInput() {
  return vtkUnstructuredGrid::SafeDownCast(this->Superclass::GetInput());
}

int vtkJointVolumeGmshWriter::FillInputPortInformation(int port, vtkInformation* info) {
  if (port != 0) return 0;
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkJointVolumeGmshWriter::WriteData() {
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no FileName");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkUnstructuredGrid* input = this->GetInput();
  if (!input) {
    vtkErrorMacro(<< "the input is not a vtkUnstructuredGrid");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try {
    jointmesh::MeshResult joints;
    jointmesh::VolumeMesh volume;
    const std::string problem = ToVolume(input, joints, volume);
    if (!problem.empty()) {
      vtkErrorMacro(<< "cannot write " << this->FileName << ": " << problem);
      this->SetErrorCode(vtkErrorCode::UnknownError);
      return;
    }
    jointmesh::WriteVolumeGmsh(joints, volume, this->FileName);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}
