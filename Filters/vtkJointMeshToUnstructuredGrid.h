// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointMeshToUnstructuredGrid
 * @brief   a joint mesh as a vtkUnstructuredGrid with MaterialIDs, for .vtu/.pvtu and Exodus II
 *
 * Input: vtkJointParticleMesher's Mesh (port 0), triangles with the cell arrays `JointId` and
 * `SetId` and the joints' properties, one point per node. Output: the same points, cells, point,
 * cell and field data as a vtkUnstructuredGrid (vtkAppendFilter does the conversion), so that
 * File > Save Data offers `.vtu`, `.pvtu` and ParaView's Exodus II writer, plus two Int32 cell
 * arrays:
 *
 * - `MaterialIDs` (OpenGeoSys's name): the triangle's `SetId` (MaterialIDsFrom SET_ID, the
 *   default) or `JointId` (JOINT_ID), as it is (no renumbering);
 * - `ElementBlockIds`: `MaterialIDs + 1` (Exodus element block ids are positive), the array
 *   ParaView's Exodus II writer (vtkExodusIIWriter) makes its element blocks from: one block per
 *   set, or per joint. The writer does not store the array itself (WriteOutBlockIdArray off).
 *
 * With IntersectionBars on, the intersection lines (the edges of triangles of two joints,
 * jointmesh::SharedEdgeLines, as vtkJointGmshWriter finds them) follow the triangles as 2-node
 * VTK_LINE cells (vtkExodusIIWriter writes them as the element type "edge"), one per intersection edge, in
 * one element block of their own
 * (`ElementBlockIds` = the largest triangle block id + 1), with `MaterialIDs` -1 and the cell
 * arrays `JointA` < `JointB` (the two joints; -1 on the triangles). The triangles' other cell
 * arrays are NaN (floating point), -1 (integer) or "" (string) on the bars. A Paper mesh has no
 * shared nodes, hence no bars.
 *
 * @warning A cell that is not a triangle, or a missing one-component `JointId` / `SetId` array, is
 * an error naming it (the output is empty). An empty input gives an empty output. Exodus II
 * keeps numeric arrays only (a string cell array is not in the file). Under MPI the mesher's
 * Mesh is on rank 0 only; saving Exodus from several ranks is not tested.
 *
 * @sa vtkJointParticleMesher vtkJointGmshWriter
 */
#ifndef vtkJointMeshToUnstructuredGrid_h
#define vtkJointMeshToUnstructuredGrid_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkUnstructuredGridAlgorithm.h>

class JOINTMESHFILTERS_EXPORT vtkJointMeshToUnstructuredGrid : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkJointMeshToUnstructuredGrid* New();
  vtkTypeMacro(vtkJointMeshToUnstructuredGrid, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What MaterialIDs (and the Exodus element blocks) are made from.
  enum MaterialSource { SET_ID = 0, JOINT_ID = 1 };

  /// Names of the arrays this filter adds.
  static constexpr const char* MATERIAL_IDS = "MaterialIDs";
  static constexpr const char* ELEMENT_BLOCK_IDS = "ElementBlockIds";

  ///@{
  /// MaterialIDs from SetId (SET_ID, the default: one Exodus block per set) or from JointId
  /// (JOINT_ID: one block per joint). Another value is kept, and RequestData refuses it with an
  /// error naming MaterialIDsFrom.
  vtkSetMacro(MaterialIDsFrom, int);
  vtkGetMacro(MaterialIDsFrom, int);
  ///@}

  ///@{
  /// Append the intersection lines as 2-node line cells (one Exodus block of bars). Default off.
  vtkSetClampMacro(IntersectionBars, int, 0, 1);
  vtkGetMacro(IntersectionBars, int);
  vtkBooleanMacro(IntersectionBars, int);
  ///@}

 protected:
  vtkJointMeshToUnstructuredGrid() = default;
  ~vtkJointMeshToUnstructuredGrid() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int MaterialIDsFrom = SET_ID;
  int IntersectionBars = 0;

 private:
  vtkJointMeshToUnstructuredGrid(const vtkJointMeshToUnstructuredGrid&) = delete;
  void operator=(const vtkJointMeshToUnstructuredGrid&) = delete;
};

#endif
