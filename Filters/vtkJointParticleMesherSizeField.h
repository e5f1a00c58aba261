// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointParticleMesherSizeField.h
 * @brief The mesher's size field (issue 12) between VTK and the solver: each joint's size from
 * the input cell array SizeArrayName (FROM_ARRAY), and the Mesh's point array `Size`.
 */
#ifndef vtkJointParticleMesherSizeField_h
#define vtkJointParticleMesherSizeField_h

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <map>
#include <string>
#include <vector>

class vtkDoubleArray;
class vtkPolyData;

namespace jointmesh {
struct JointNetwork;
struct MeshResult;
}  // namespace jointmesh

namespace jointmesh_vtk {

/// One size per joint of `network` (its order): the value of the cell array `name` of `input`
/// at the joint's cell (`cellOfJoint`, by joint id). False with `error` naming the property and
/// the array when the array is missing, not numeric with one component, or a value is not
/// finite and > 0 (naming the joint).
bool JointSizesFromArray(vtkPolyData* input, const std::string& name,
                         const std::map<int, vtkIdType>& cellOfJoint, const jointmesh::JointNetwork& network,
                         std::vector<double>& sizes, std::string& error);

}  // namespace jointmesh_vtk

#endif
