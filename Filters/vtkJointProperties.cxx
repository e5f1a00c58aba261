// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointProperties.h"

#include "vtkJointMeshArrayNames.h"

#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <sstream>

namespace jointmesh_vtk {

namespace names = vtkJointMeshArrayNames;

bool CollectJointProperties(vtkPolyData* input, const std::vector<std::string>& reserved,
                            JointProperties& out, std::string& error) {
  out = JointProperties{};
  if (!input) return true;
  vtkCellData* cd = input->GetCellData();
  const vtkIdType nCells = input->GetNumberOfCells();
  for (int i = 0; i < cd->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* a = cd->GetAbstractArray(i);
    const std::string name = a && a->GetName() ? a->GetName() : "";
    if (a && a->GetNumberOfTuples() != nCells) {
      std::ostringstream msg;
      msg << "the input cell array \"" << name << "\" has " << a->GetNumberOfTuples() << " tuples for "
          << nCells << " cells: a per-joint property needs one tuple per input cell";
      error = msg.str();
      return false;
    }
    if (!a || name == names::JointId || name == names::SetId ||
        name == vtkDataSetAttributes::GhostArrayName()) {
      continue;
    }
    if (name.empty() || std::find(reserved.begin(), reserved.end(), name) != reserved.end()) {
      out.shadowed.push_back(name.empty() ? "(unnamed)" : name);
      continue;
    }
    out.arrays.emplace_back(a);
  }
  out.cellOfJoint = InputCellOfJoint(input);
  return true;
}

std::map<int, vtkIdType> InputCellOfJoint(vtkPolyData* input, std::set<int>* repeated) {
  std::map<int, vtkIdType> cellOf;
  vtkDataArray* ids = input->GetCellData()->GetArray(names::JointId);
  if (ids && (ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != input->GetNumberOfCells())) {
    ids = nullptr;  // as ReadJoints: not a usable id array
  }
  // Polygon cells only: vtkPolyData numbers verts, lines, polys, strips.
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (vtkIdType c = first; c < first + input->GetNumberOfPolys(); ++c) {
    const int id = ids ? static_cast<int>(ids->GetTuple1(c)) : static_cast<int>(c);
    if (!cellOf.emplace(id, c).second && repeated) repeated->insert(id);  // keeps the first cell
  }
  return cellOf;
}

void AddJointProperties(const JointProperties& properties, const std::vector<int>& jointIds,
                        const char* suffix, vtkDataSetAttributes* attributes,
                        std::vector<std::string>& clashes) {
  const auto n = static_cast<vtkIdType>(jointIds.size());
  for (const auto& source : properties.arrays) {
    const std::string name = std::string(source->GetName()) + suffix;
    if (attributes->GetAbstractArray(name.c_str())) {
      clashes.push_back(name);
      continue;
    }
    auto a = vtk::TakeSmartPointer(source->NewInstance());
    a->SetName(name.c_str());
    a->SetNumberOfComponents(source->GetNumberOfComponents());
    a->CopyComponentNames(source);
    a->SetNumberOfTuples(n);
    if (auto* numeric = vtkDataArray::SafeDownCast(a)) numeric->Fill(0.0);
    for (vtkIdType i = 0; i < n; ++i) {
      const auto it = properties.cellOfJoint.find(jointIds[static_cast<std::size_t>(i)]);
      if (it != properties.cellOfJoint.end()) a->SetTuple(i, it->second, source);
    }
    attributes->AddArray(a);
  }
}

void PassFieldData(vtkFieldData* from, vtkFieldData* to) {
  if (!from || !to) return;
  for (int i = 0; i < from->GetNumberOfArrays(); ++i) {
    if (vtkAbstractArray* a = from->GetAbstractArray(i)) to->AddArray(a);
  }
}

}  // namespace jointmesh_vtk
