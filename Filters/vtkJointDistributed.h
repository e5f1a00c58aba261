// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointDistributed.h
 * @brief Private helpers of JointMesh::Filters for distributed meshing (issue 15): the input
 * gathered to every rank, the solver's collectives over vtkMultiProcessController, and the
 * global ids, ghost points and per-rank report of a rank's piece.
 */
#ifndef vtkJointDistributed_h
#define vtkJointDistributed_h

#include "jointmesh/Distributed.h"
#include "jointmesh/MeshResult.h"

#include <vtkIdTypeArray.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

class vtkFieldData;
class vtkPolyData;

namespace jointmesh_vtk {

/// Every rank's `input` appended, returned on every rank (in rank order: the solver sorts the
/// joints by id, so the order does not matter). With one process: `input` itself.
vtkSmartPointer<vtkPolyData> GatherToAll(vtkPolyData* input);

/// The rank, the rank count and the solver's collectives over the global controller (one rank
/// and no collectives without one).
jointmesh::RankExchange ControllerExchange();

/// The global ids and ghost marks of a rank's piece: GlobalNodeIds and vtkGhostType
/// (DUPLICATEPOINT on the nodes another rank owns) for the points, GlobalCellIds for the
/// triangles. A result without a global numbering (the Paper method) gets the identity (it is
/// meshed on one rank). TakeGlobalIds releases the result's nodeGlobalId, nodeOwnerRank and
/// triangleGlobalId as it converts them (the outputs' memory, issue 15).
struct GlobalIdArrays {
  vtkSmartPointer<vtkIdTypeArray> nodeIds, cellIds;
  vtkSmartPointer<vtkUnsignedCharArray> ghosts;
};
GlobalIdArrays TakeGlobalIds(jointmesh::MeshResult& r, int rank);

/// On the mesh and nodes outputs (which share their points): GlobalNodeIds as the point data's
/// global ids and the ghost marks; GlobalCellIds as the mesh's global cell ids.
void AttachGlobalIds(const GlobalIdArrays& ids, vtkPolyData* mesh, vtkPolyData* nodes);

/// The run report's rank figures: NumberOfRanks, Rank, NumberOfTriangles (whole network),
/// RankNumberOfParticles and RankNumberOfTriangles (this piece), RankSeconds{Geometry, Seed, Relax,
/// Triangulate, Total} (one value per rank) and the Seconds* figures as their maximum. With several
/// ranks the quality, step, overlap and intersection figures FillReport wrote from this piece
/// become the whole network's (min, max and counts exactly, QualityMean from the summed radius
/// ratios, QualityP01 exactly by nearest rank), this piece's kept under Rank<name>. Collective
/// when there are several ranks.
void AddRankReport(const jointmesh::MeshResult& r, const jointmesh::RankExchange& ex, vtkFieldData* fd);

}  // namespace jointmesh_vtk

#endif
