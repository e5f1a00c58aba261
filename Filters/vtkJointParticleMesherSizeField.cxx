// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointParticleMesherSizeField.h"

#include "vtkJointMeshArrayNames.h"

#include "jointmesh/MeshResult.h"
#include "jointmesh/core/Types.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkPolyData.h>

#include <cmath>

namespace jointmesh_vtk {

bool JointSizesFromArray(vtkPolyData* input, const std::string& name,
                         const std::map<int, vtkIdType>& cellOfJoint, const jointmesh::JointNetwork& network,
                         std::vector<double>& sizes, std::string& error) {
  sizes.clear();
  vtkDataArray* a = name.empty() ? nullptr : input->GetCellData()->GetArray(name.c_str());
  if (!a || a->GetNumberOfComponents() != 1) {
    error = "SizeArrayName: the input has no one-component numeric cell array \"" + name +
            "\" (SizeFieldMode From Array needs one)";
    return false;
  }
  sizes.reserve(network.joints.size());
  for (const jointmesh::Joint& j : network.joints) {
    const auto it = cellOfJoint.find(j.id);
    const double h = it == cellOfJoint.end() ? NAN : a->GetComponent(it->second, 0);
    if (!(h > 0) || !std::isfinite(h)) {
      error = "SizeArrayName: joint " + std::to_string(j.id) + " has size " + std::to_string(h) + " in \"" +
              name + "\" (every size must be finite and > 0)";
      return false;
    }
    sizes.push_back(h);
  }
  return true;
}

}  // namespace jointmesh_vtk
