// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointSplitter
 * @brief   splits a rock-joint network into faces along the joints' intersections
 *
 * The first step of vtkJointParticleMesher on its own, to look at the geometry: the input is the
 * same (polygon cells are joints; cell arrays `JointId` and `SetId` when present).
 *
 * Output port 0 ("Faces"): one polygon per face after the paper's splitting, with cell arrays
 * `JointId`, `SetId` and `FaceId` (the face's index in the split).
 *
 * Output port 1 ("Intersections"): one line per pair of joints that touch, the part of the line
 * where their planes meet that lies in both, with cell arrays `JointA` and `JointB` (the two
 * joints' ids) and `Kind` (jointmesh::ContactKind: 0 crossing, 1 T-junction, 2 shared edge,
 * 3 point, 4 coplanar overlap). A point contact is a line of length zero.
 *
 * The input's other cell arrays (per-joint properties) are copied as vtkJointParticleMesher
 * copies them: to the faces of each joint, and to the intersections as `<name>A` and `<name>B`;
 * arrays named FaceId, JointA, JointB or Kind are not copied (a warning), a cell array of the
 * wrong length is an error naming it. The input's field data are passed to both outputs.
 *
 * @warning Under MPI the joints are gathered to rank 0, which does the work (see
 * vtkJointParticleMesher).
 *
 * The geometry properties (DomainBounds, ClipToDomain, SkipBadJoints, PlanarityTolerance) are
 * vtkJointNetworkAlgorithm's.
 *
 * @sa vtkJointParticleMesher vtkJointNetworkAlgorithm
 */
#ifndef vtkJointSplitter_h
#define vtkJointSplitter_h

#include "JointMeshFiltersModule.h"  // for export macro

#include "vtkJointNetworkAlgorithm.h"

class JOINTMESHFILTERS_EXPORT vtkJointSplitter : public vtkJointNetworkAlgorithm {
 public:
  static vtkJointSplitter* New();
  vtkTypeMacro(vtkJointSplitter, vtkJointNetworkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Remove faces with an edge shorter than this (the paper's 4r); 0 keeps every face.
  /// Default 0.
  vtkSetClampMacro(SmallFaceEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmallFaceEdgeLength, double);
  ///@}

 protected:
  vtkJointSplitter();
  ~vtkJointSplitter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  double SmallFaceEdgeLength;

 private:
  vtkJointSplitter(const vtkJointSplitter&) = delete;
  void operator=(const vtkJointSplitter&) = delete;
};

#endif
