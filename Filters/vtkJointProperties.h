// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointProperties.h
 * @brief Private helper of JointMesh::Filters: carries the per-joint cell arrays of a joint
 * network (any name, any type, any number of components) to the cells and points of an output,
 * by joint id.
 */
#ifndef vtkJointProperties_h
#define vtkJointProperties_h

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <map>
#include <set>
#include <string>
#include <vector>

class vtkAbstractArray;
class vtkDataSetAttributes;
class vtkFieldData;
class vtkPolyData;

namespace jointmesh_vtk {

/// The per-joint arrays of an input network and the input cell of each joint id.
struct JointProperties {
  /// The input's cell arrays to carry, in the input's order: every cell array but JointId,
  /// SetId, the ghost array and the names in `reserved` (which the filter writes itself).
  std::vector<vtkSmartPointer<vtkAbstractArray>> arrays;
  /// Joint id -> input cell (the first polygon cell of that id). The id is the cell array JointId
  /// when present, else the cell index, as jointmesh_vtk::ReadJoints reads it.
  std::map<int, vtkIdType> cellOfJoint;
  /// The input arrays not carried because the filter writes an array of that name itself.
  std::vector<std::string> shadowed;
};

/// Collects the per-joint cell arrays of `input`. Numeric arrays of any type and number of
/// components are carried as they are; so are string (and other non-numeric) arrays, tuple by
/// tuple. A cell array whose number of tuples is not the number of input cells is an error:
/// returns false and sets `error` to a message naming the array.
bool CollectJointProperties(vtkPolyData* input, const std::vector<std::string>& reserved,
                            JointProperties& out, std::string& error);

/// Adds to `attributes` one array per carried input array, named `<name><suffix>`, of the same
/// type and components, with tuple i the input tuple of joint `jointIds[i]` (an id with no
/// input cell, e.g. -1, gets zeros or empty strings). An array whose name is already in
/// `attributes` is not added: its name is appended to `clashes`.
void AddJointProperties(const JointProperties& properties, const std::vector<int>& jointIds,
                        const char* suffix, vtkDataSetAttributes* attributes,
                        std::vector<std::string>& clashes);

/// Joint id -> input cell (the first polygon cell of that id), the id read as
/// jointmesh_vtk::ReadJoints reads it: the cell array JointId when it has one component and one
/// tuple per cell, else the cell index. Ids found on several cells go into `repeated` if given.
std::map<int, vtkIdType> InputCellOfJoint(vtkPolyData* input, std::set<int>* repeated = nullptr);

/// Copies every field array of `from` to `to` (a shallow copy of each), so that the network's
/// field data (SetNames, NetworkFormat, Metadata, DomainBounds, ...) reach a filter's
/// outputs; arrays the filter writes later under the same name replace them.
void PassFieldData(vtkFieldData* from, vtkFieldData* to);

}  // namespace jointmesh_vtk

#endif
