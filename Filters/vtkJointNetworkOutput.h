// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointNetworkOutput.h
 * @brief Private helpers of JointMesh::Filters shared by vtkJointNetworkReader and
 * vtkJointNetworkSource: a jointmesh::JointNetwork and its per-joint properties to vtkPolyData,
 * and the one-piece rule of sources that have no input.
 */
#ifndef vtkJointNetworkOutput_h
#define vtkJointNetworkOutput_h

#include "jointmesh/core/Types.h"

#include <map>
#include <string>
#include <vector>

class vtkInformation;
class vtkPolyData;

namespace jointmesh_vtk {

/// Fills `output` with one polygon cell per joint (its own points, in the joint's vertex order),
/// the Int32 cell arrays JointId and SetId, every entry of `properties` (name -> one value per
/// joint, in the order of network.joints) as a double cell array of that name, and, when the
/// network has a domain, the field array DomainBounds (6 doubles xmin, xmax, ymin, ymax, zmin,
/// zmax) that vtkJointParticleMesher reads for ClipToDomain. A property named like JointId or
/// SetId, or with the wrong number of values, is not added: its name is returned so that the
/// caller can warn.
std::vector<std::string> NetworkToPolyData(const jointmesh::JointNetwork& network,
                                           const std::map<std::string, std::vector<double>>& properties,
                                           vtkPolyData* output);

/// True when the piece requested in `outInfo` is not piece 0. A reader or a source without
/// input gives the whole network as piece 0 and empty pieces elsewhere, so that under MPI the
/// ranks together hold each joint once (the mesher gathers them to every rank).
bool IsOtherPiece(vtkInformation* outInfo);

}  // namespace jointmesh_vtk

#endif
