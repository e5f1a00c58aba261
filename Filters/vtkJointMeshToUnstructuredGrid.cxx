// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointMeshToUnstructuredGrid.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"
#include "vtkJointOptionChecks.h"

#include "jointmesh/outputs/SharedEdgeLines.h"

#include <vtkAppendFilter.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkJointMeshToUnstructuredGrid);

namespace {

namespace names = vtkJointMeshArrayNames;

/// The one-component cell array `name`, or nullptr with `error` saying so.
vtkDataArray* IdArray(vtkPolyData* input, const char* name, std::string& error) {
  vtkDataArray* a = input->GetCellData()->GetArray(name);
  if (!a || a->GetNumberOfComponents() != 1) {
    error = std::string("the input has no one-component cell array ") + name;
    return nullptr;
  }
  return a;
}

/// An Int32 cell array of `values`, added to `cd` (replacing one of that name).
vtkIntArray* AddIntArray(vtkCellData* cd, const char* name, const std::vector<int>& values) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  cd->RemoveArray(name);
  cd->AddArray(a);
  return a;
}

/// Extends every cell array of `cd` by `count` tuples of "no value": NaN for floating point, -1
/// for integers, "" for strings.
void ExtendWithNoValue(vtkCellData* cd, vtkIdType count) {
  for (int k = 0; k < cd->GetNumberOfArrays(); ++k) {
    vtkAbstractArray* a = cd->GetAbstractArray(k);
    const vtkIdType n = a->GetNumberOfTuples();
    if (auto* d = vtkDataArray::SafeDownCast(a)) {
      const bool floating = d->GetDataType() == VTK_FLOAT || d->GetDataType() == VTK_DOUBLE;
      const double none = floating ? std::numeric_limits<double>::quiet_NaN() : -1.0;
      std::vector<double> tuple(d->GetNumberOfComponents(), none);
      for (vtkIdType i = 0; i < count; ++i) d->InsertTuple(n + i, tuple.data());
    } else if (auto* s = vtkStringArray::SafeDownCast(a)) {
      for (vtkIdType i = 0; i < count * s->GetNumberOfComponents(); ++i) s->InsertNextValue("");
    } else {
      a->Resize(n + count);
      a->SetNumberOfTuples(n + count);
    }
  }
}

/// Appends the intersection edges of the triangles of `grid` as VTK_LINE cells with JointA,
/// JointB, MaterialIDs -1 and one element block id after `blocks`' largest.
void AppendIntersectionBars(vtkUnstructuredGrid* grid, const std::vector<int>& jointIds,
                            std::vector<int>& materials, std::vector<int>& blocks) {
  const vtkIdType nTriangles = grid->GetNumberOfCells();
  std::vector<std::array<int, 3>> triangles(nTriangles);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nTriangles; ++c) {
    grid->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k) triangles[c][k] = static_cast<int>(ids->GetId(k));
  }
  const auto lines = jointmesh::SharedEdgeLines(triangles, jointIds);
  const int barBlock = (blocks.empty() ? 0 : *std::max_element(blocks.begin(), blocks.end())) + 1;
  std::vector<int> jointA(nTriangles, -1), jointB(nTriangles, -1);
  for (const auto& line : lines) {
    for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
      const vtkIdType edge[2] = {line.nodes[k], line.nodes[k + 1]};
      grid->InsertNextCell(VTK_LINE, 2, edge);
      jointA.push_back(line.jointIdA);
      jointB.push_back(line.jointIdB);
      materials.push_back(-1);
      blocks.push_back(barBlock);
    }
  }
  vtkCellData* cd = grid->GetCellData();
  ExtendWithNoValue(cd, grid->GetNumberOfCells() - nTriangles);
  AddIntArray(cd, names::JointA, jointA);
  AddIntArray(cd, names::JointB, jointB);
}

}  // namespace

void vtkJointMeshToUnstructuredGrid::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaterialIDsFrom: " << (this->MaterialIDsFrom == JOINT_ID ? "JointId" : "SetId") << "\n";
  os << indent << "IntersectionBars: " << this->IntersectionBars << "\n";
}

int vtkJointMeshToUnstructuredGrid::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkJointMeshToUnstructuredGrid::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                                vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro("Missing input or output data.");
    return 0;
  }
  jointmesh_vtk::OptionChecks checks;
  checks.Enumeration("MaterialIDsFrom", this->MaterialIDsFrom, {"SetId", "JointId"});
  if (!checks.Ok()) {
    vtkErrorMacro("Bad property:\n" << checks.Message() << "\nNothing is converted.");
    return 0;
  }
  const vtkIdType nCells = input->GetNumberOfCells();
  if (nCells == 0) {
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    return 1;
  }
  // Each id is read below: first checked to be one integer per cell (a short array would be
  // read past its end, a NaN become INT_MIN).
  std::string error;
  jointmesh_vtk::CheckInputArrays(input, error, /*idsRequired=*/true);
  vtkDataArray* jointIds = error.empty() ? IdArray(input, names::JointId, error) : nullptr;
  vtkDataArray* setIds = error.empty() ? IdArray(input, names::SetId, error) : nullptr;
  for (vtkIdType c = 0; c < nCells && error.empty(); ++c) {
    if (input->GetCellType(c) != VTK_TRIANGLE)
      error = "cell " + std::to_string(c) + " is not a triangle (VTK cell type " +
              std::to_string(input->GetCellType(c)) + ")";
  }
  if (!error.empty()) {
    vtkErrorMacro("Cannot convert the joint mesh: " << error
                                                    << " (the Mesh of Joint Particle Mesher is expected).");
    return 0;
  }

  vtkNew<vtkAppendFilter> append;
  append->AddInputData(input);
  append->Update();
  output->DeepCopy(append->GetOutput());  // deep: the bars extend the cell arrays
  output->GetFieldData()->ShallowCopy(input->GetFieldData());

  std::vector<int> joints(nCells), materials(nCells), blocks(nCells);
  vtkDataArray* from = this->MaterialIDsFrom == JOINT_ID ? jointIds : setIds;
  for (vtkIdType c = 0; c < nCells; ++c) {
    joints[c] = static_cast<int>(jointIds->GetComponent(c, 0));
    materials[c] = static_cast<int>(from->GetComponent(c, 0));
    blocks[c] = materials[c] + 1;
  }
  if (this->IntersectionBars) AppendIntersectionBars(output, joints, materials, blocks);
  AddIntArray(output->GetCellData(), MATERIAL_IDS, materials);
  AddIntArray(output->GetCellData(), ELEMENT_BLOCK_IDS, blocks);
  output->Squeeze();
  return 1;
}
