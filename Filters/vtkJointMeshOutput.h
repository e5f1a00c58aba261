// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointMeshOutput.h
 * @brief Private helper of vtkJointParticleMesher: the solver's MeshResult handed over to the
 * three outputs (Mesh, Nodes, Intersections) without a second copy of the mesh in memory.
 */
#ifndef vtkJointMeshOutput_h
#define vtkJointMeshOutput_h

#include "vtkJointDistributed.h"

#include "jointmesh/MeshResult.h"

class vtkPolyData;

namespace jointmesh_vtk {

/// The mesher's three output ports.
struct MeshOutputs {
  vtkPolyData* mesh;
  vtkPolyData* nodes;
  vtkPolyData* intersections;
};

/// Fills the outputs' geometry and arrays from `result` (the run report, field data, is the
/// caller's): one vtkPoints shared by the three outputs; Mesh: the triangles, cell arrays
/// JointId, SetId (active scalars), FaceId, Quality, GlobalCellIds (global ids), point arrays
/// OnIntersection, NodeSize, GlobalNodeIds (global ids), vtkGhostType; Nodes: one vertex cell a
/// node, point arrays JointId, FaceId, Boundary, OnIntersection and the same global ids and
/// ghosts (one array object shared by both outputs); Intersections: one polyline a line of two
/// or more nodes, cell arrays JointA, JointB.
///
/// Memory (issue 15: the whole process at most 200 bytes a node): the node and triangle arrays
/// of `result` are not copied but handed over, the VTK arrays take their buffers (a buffer is
/// released when its VTK array is), and the connectivity is stored in 32 bits when the ids fit.
/// `result` keeps its report and intersection lines; its node and triangle arrays are left
/// empty. `ids` are the global id arrays (TakeGlobalIds), made by the caller before.
void MoveResultToOutputs(jointmesh::MeshResult& result, const GlobalIdArrays& ids, const MeshOutputs& out);

}  // namespace jointmesh_vtk

#endif
