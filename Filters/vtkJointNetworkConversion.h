// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointNetworkConversion.h
 * @brief Private helpers of JointMesh::Filters: vtkPolyData joints to jointmesh::JointNetwork,
 * the run report to field data, and the MPI gather of the input to rank 0.
 */
#ifndef vtkJointNetworkConversion_h
#define vtkJointNetworkConversion_h

#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

namespace jointmesh_vtk {

/// The joints read from a vtkPolyData, and what could not be read.
struct InputJoints {
  jointmesh::JointNetwork network;
  /// One error per cell that is not a joint (not a polygon, a point id out of range), naming the
  /// cell and its joint id.
  std::vector<jointmesh::Diagnostic> errors;
  /// Joint ids of the cells in `errors` (the cells skipped when skipping bad joints).
  std::vector<int> badJointIds;
};

/// Reads every polygon cell of `input` as a joint: joint id from the cell array JointId when
/// present (else the cell index), set id from SetId (else 0), a domain from the field array
/// DomainBounds (6 values) when present. Vertices, lines and strips are not joints: each one is
/// reported in `errors`, as is a polygon with a point id outside the points (or no points at all).
/// The joints are sorted by id (stable), so the mesh does not depend on the cell order.
InputJoints ReadJoints(vtkPolyData* input);

/// Checks the input arrays a filter reads before it reads them: the cell arrays JointId and SetId,
/// when present, must be one-component numeric arrays with one value per cell, every value an
/// integer in the int range (a NaN, 2.5 or 1e10 is refused); the field array DomainBounds, when
/// present, 6 finite numbers. `required` arrays must be present. Returns false with `error`
/// naming the array and the first bad cell.
bool CheckInputArrays(vtkPolyData* input, std::string& error, bool idsRequired = false);

/// Appends a one-value array `name` to `fd`.
void AddFieldValue(vtkFieldData* fd, const char* name, double value);
void AddFieldValue(vtkFieldData* fd, const char* name, int value);
/// Appends an integer array (one tuple per value) to `fd`.
void AddFieldValues(vtkFieldData* fd, const char* name, const std::vector<int>& values);

/// Under MPI with more than one rank: gathers every rank's `input` to rank 0 and returns the
/// union there (an empty vtkPolyData on the other ranks); `isRoot` tells the caller whether to
/// mesh. With one process it returns `input` itself. `contributingRanks` counts the ranks that
/// had at least one cell. The filters mesh on one rank because splitting needs every joint.
vtkSmartPointer<vtkPolyData> GatherToRoot(vtkPolyData* input, bool& isRoot, int& contributingRanks);

/// The box of a filter's DomainBounds (xmin, xmax, ymin, ymax, zmin, zmax); none when unset
/// (a min above its max).
std::optional<jointmesh::Box> DomainFromBounds(const double bounds[6]);

/// Joins the diagnostics, formatted ("error: joint 7: ..."), one per line; long lists are cut.
std::string JoinMessages(const std::vector<jointmesh::Diagnostic>& diagnostics);

}  // namespace jointmesh_vtk

#endif
