// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointVolumeGmshWriter
 * @brief   writes a volume mesh with its joint faces as a gmsh MSH 4.1 file
 *
 * The input is vtkJointVolumeMesher's VolumeWithJointFaces (port 2): a vtkUnstructuredGrid of
 * tetrahedra and of the joint triangles on the same points, with the cell array `JointId` (its
 * value on the tetrahedra is not read). It is written by jointmesh::WriteVolumeGmsh (see
 * jointmesh/volume/WriteVolumeGmsh.h for the layout): one 2D physical group `joint_<JointId>`
 * per joint holding its triangles, the 3D group `rock` holding the tetrahedra; every point is one
 * node (tag = point id + 1), the triangles are elements 1..F in their order, then the tetrahedra.
 *
 * @warning A cell that is neither a tetrahedron nor a triangle, or no `JointId` array, is an error
 * (nothing is written). A serial writer, like vtkJointGmshWriter.
 *
 * @sa vtkJointVolumeMesher vtkJointGmshWriter
 */
#ifndef vtkJointVolumeGmshWriter_h
#define vtkJointVolumeGmshWriter_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkWriter.h>

#include <string>  // for FileName

class vtkUnstructuredGrid;

class JOINTMESHFILTERS_EXPORT vtkJointVolumeGmshWriter : public vtkWriter {
 public:
  static vtkJointVolumeGmshWriter* New();
  vtkTypeMacro(vtkJointVolumeGmshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .msh file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// The input, once set.
  vtkUnstructuredGrid* GetInput();

 protected:
  vtkJointVolumeGmshWriter();
  ~vtkJointVolumeGmshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;

 private:
  vtkJointVolumeGmshWriter(const vtkJointVolumeGmshWriter&) = delete;
  void operator=(const vtkJointVolumeGmshWriter&) = delete;
};

#endif
