// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointGmshWriter
 * @brief   writes a joint mesh as a gmsh MSH 4.1 file (ASCII, or binary)
 *
 * The input is vtkJointParticleMesher's Mesh (port 0): triangles with the cell arrays `JointId`
 * and `SetId`, one point per node. It is written with jointmesh::WriteGmsh (see
 * jointmesh/outputs/WriteGmsh.h for the file's layout): one surface entity per joint, in a 2D
 * physical group `joint_<JointId>` or, with GroupBySet, `set_<SetId>`; the intersection lines
 * as 2-node line elements in 1D groups `intersection_<a>_<b>`. The intersection lines are found
 * again from the triangles (jointmesh::SharedEdgeLines: the edges of triangles of two joints),
 * so the Mesh alone is enough; a Paper mesh (no shared nodes) has none. Every point is one node
 * (tag = point id + 1), every triangle one element (tag = cell id + 1).
 *
 * With WriteGroupsCsv (default on), `<FileName>.csv` beside lists the 2D groups (`tag,name,
 * joint_id,set_id`, one line per joint): joint properties are not part of the MSH format.
 *
 * @warning A cell that is not a triangle, or a missing JointId / SetId array, is an error
 * (nothing is written). A serial writer: it writes the data it is given; saving from a
 * several-rank pvbatch/pvserver session is not tested.
 *
 * @sa vtkJointParticleMesher
 */
#ifndef vtkJointGmshWriter_h
#define vtkJointGmshWriter_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkWriter.h>

#include <string>  // for FileName

class vtkPolyData;

class JOINTMESHFILTERS_EXPORT vtkJointGmshWriter : public vtkWriter {
 public:
  static vtkJointGmshWriter* New();
  vtkTypeMacro(vtkJointGmshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .msh file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// One 2D physical group per set (`set_<SetId>`) instead of one per joint (`joint_<JointId>`).
  /// Default off.
  vtkSetClampMacro(GroupBySet, int, 0, 1);
  vtkGetMacro(GroupBySet, int);
  vtkBooleanMacro(GroupBySet, int);
  ///@}

  ///@{
  /// MSH 4.1 binary (`4.1 1 8`, this machine's byte order) instead of ASCII. Default off.
  vtkSetClampMacro(Binary, int, 0, 1);
  vtkGetMacro(Binary, int);
  vtkBooleanMacro(Binary, int);
  ///@}

  ///@{
  /// Also write `<FileName>.csv`, the physical groups' joints and sets. Default on.
  vtkSetClampMacro(WriteGroupsCsv, int, 0, 1);
  vtkGetMacro(WriteGroupsCsv, int);
  vtkBooleanMacro(WriteGroupsCsv, int);
  ///@}

  /// The input, once set.
  vtkPolyData* GetInput();

 protected:
  vtkJointGmshWriter();
  ~vtkJointGmshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  int GroupBySet = 0;
  int Binary = 0;
  int WriteGroupsCsv = 1;

 private:
  vtkJointGmshWriter(const vtkJointGmshWriter&) = delete;
  void operator=(const vtkJointGmshWriter&) = delete;
};

#endif
