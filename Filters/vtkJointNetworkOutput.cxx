// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkOutput.h"

#include "vtkJointMeshArrayNames.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

namespace jointmesh_vtk {

namespace names = vtkJointMeshArrayNames;

std::vector<std::string> NetworkToPolyData(const jointmesh::JointNetwork& network,
                                           const std::map<std::string, std::vector<double>>& properties,
                                           vtkPolyData* output) {
  const auto nJoints = static_cast<vtkIdType>(network.joints.size());
  vtkIdType nPoints = 0;
  for (const auto& joint : network.joints) nPoints += static_cast<vtkIdType>(joint.vertices.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nPoints);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(nJoints, nPoints);
  vtkNew<vtkIntArray> jointIds;
  jointIds->SetName(names::JointId);
  jointIds->SetNumberOfValues(nJoints);
  vtkNew<vtkIntArray> setIds;
  setIds->SetName(names::SetId);
  setIds->SetNumberOfValues(nJoints);

  vtkIdType p = 0;
  for (vtkIdType j = 0; j < nJoints; ++j) {
    const jointmesh::Joint& joint = network.joints[static_cast<std::size_t>(j)];
    polys->InsertNextCell(static_cast<int>(joint.vertices.size()));
    for (const auto& v : joint.vertices) {
      points->SetPoint(p, v.x(), v.y(), v.z());
      polys->InsertCellPoint(p++);
    }
    jointIds->SetValue(j, joint.id);
    setIds->SetValue(j, joint.setId);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(jointIds);
  cd->AddArray(setIds);

  std::vector<std::string> skipped;
  for (const auto& [name, values] : properties) {
    if (name == names::JointId || name == names::SetId || name.empty() ||
        static_cast<vtkIdType>(values.size()) != nJoints) {
      skipped.push_back(name);
      continue;
    }
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(nJoints);
    for (vtkIdType j = 0; j < nJoints; ++j) a->SetValue(j, values[static_cast<std::size_t>(j)]);
    cd->AddArray(a);
  }

  if (network.domain) {
    const jointmesh::Box& b = *network.domain;
    vtkNew<vtkDoubleArray> bounds;
    bounds->SetName(names::DomainBounds);
    for (int axis = 0; axis < 3; ++axis) {
      bounds->InsertNextValue(b.lo[axis]);
      bounds->InsertNextValue(b.hi[axis]);
    }
    output->GetFieldData()->AddArray(bounds);
  }
  return skipped;
}

bool IsOtherPiece(vtkInformation* outInfo) {
  return outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
         outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0;
}

}  // namespace jointmesh_vtk
