// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointConnectivity
 * @brief   clusters of intersecting joints, isolated joints, boundary-connected clusters
 *
 * The connectivity of a joint network (jointmesh::ComputeConnectivity): two joints are connected
 * when they intersect along a segment of positive length (and, with PointContactsConnect, when
 * they touch at a point); a cluster is a connected set of joints.
 *
 * Input: a joint network as the mesher takes it (polygon cells are joints; cell arrays JointId
 * and SetId when present; field array DomainBounds when present). It works on joint networks,
 * i.e. before meshing (the reader's, the source's output); a mesh (several triangles per JointId)
 * is refused with an error saying so.
 *
 * Output port 0 ("Joints"): one polygon per joint (validated; clipped when ClipToDomain is on),
 * ordered by joint id, with every cell array of the input copied from the joint's input cell,
 * and the Int32 cell arrays `JointId`, `SetId`, `ClusterId` (0 the largest cluster; by decreasing
 * size, ties by the smallest joint id), `ClusterSize`, `Isolated` (1: connected to no other
 * joint) and `BoundaryConnected` (1: the joint's cluster touches EVERY chosen boundary face).
 * Field data: the input's, plus `NumberOfClusters`, `LargestClusterSize`, `NumberOfIsolated`,
 * `NumberOfBoundaryConnectedClusters`, `BoundaryConnectedJointFraction`,
 * `BoundaryConnectedAreaFraction` (of the whole network, before any removal),
 * `RemovedJointIds` (the joints KeepLargestCluster / KeepBoundaryConnected / RemoveIsolated took
 * out), `NumberOfRemovedJoints`, and `SkippedJointIds` (input joints that are not in the output
 * for another reason: invalid with SkipBadJoints, or outside the domain when clipping).
 *
 * Output port 1 ("Edges"): a vtkTable, one row per connected pair: `joint_a`, `joint_b` (joint
 * ids) and `length` (the summed intersection length), the graph for graph-based flow tools
 * (File > Save Data as CSV gives jointmesh::WriteConnectivityEdgesCsv's columns). Never filtered.
 *
 * A joint touches a face of the domain box when one of its vertices lies on the face's plane or
 * beyond it, within FaceTolerance times the box's longest edge. The box is DomainBounds when set,
 * else the input's field array DomainBounds; choosing a face without a box is an error.
 *
 * @warning Under MPI the joints are gathered to rank 0, which does the work.
 *
 * @sa vtkJointSplitter vtkJointNetworkAlgorithm jointmesh::ComputeConnectivity
 */
#ifndef vtkJointConnectivity_h
#define vtkJointConnectivity_h

#include "JointMeshFiltersModule.h"  // for export macro

#include "vtkJointNetworkAlgorithm.h"

class JOINTMESHFILTERS_EXPORT vtkJointConnectivity : public vtkJointNetworkAlgorithm {
 public:
  static vtkJointConnectivity* New();
  vtkTypeMacro(vtkJointConnectivity, vtkJointNetworkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The boundary faces of the domain box a cluster must ALL touch to be boundary-connected
  /// (dfnWorks' boundary faces, e.g. x-min and x-max). Default: none.
  vtkSetMacro(BoundaryXMin, bool);
  vtkGetMacro(BoundaryXMin, bool);
  vtkBooleanMacro(BoundaryXMin, bool);
  vtkSetMacro(BoundaryXMax, bool);
  vtkGetMacro(BoundaryXMax, bool);
  vtkBooleanMacro(BoundaryXMax, bool);
  vtkSetMacro(BoundaryYMin, bool);
  vtkGetMacro(BoundaryYMin, bool);
  vtkBooleanMacro(BoundaryYMin, bool);
  vtkSetMacro(BoundaryYMax, bool);
  vtkGetMacro(BoundaryYMax, bool);
  vtkBooleanMacro(BoundaryYMax, bool);
  vtkSetMacro(BoundaryZMin, bool);
  vtkGetMacro(BoundaryZMin, bool);
  vtkBooleanMacro(BoundaryZMin, bool);
  vtkSetMacro(BoundaryZMax, bool);
  vtkGetMacro(BoundaryZMax, bool);
  vtkBooleanMacro(BoundaryZMax, bool);
  ///@}

  ///@{
  /// How close to a face's plane a vertex must be to touch it, relative to the box's longest
  /// edge. Default 1e-9 (jointmesh::ConnectivityOptions::faceTolerance).
  vtkSetClampMacro(FaceTolerance, double, 0.0, 1.0);
  vtkGetMacro(FaceTolerance, double);
  ///@}

  ///@{
  /// Whether joints touching at a single point are connected. Default off.
  vtkSetMacro(PointContactsConnect, bool);
  vtkGetMacro(PointContactsConnect, bool);
  vtkBooleanMacro(PointContactsConnect, bool);
  ///@}

  ///@{
  /// Keep only the largest cluster (cluster 0). Default off.
  vtkSetMacro(KeepLargestCluster, bool);
  vtkGetMacro(KeepLargestCluster, bool);
  vtkBooleanMacro(KeepLargestCluster, bool);
  ///@}

  ///@{
  /// Keep only the boundary-connected clusters (needs a chosen face). Default off.
  vtkSetMacro(KeepBoundaryConnected, bool);
  vtkGetMacro(KeepBoundaryConnected, bool);
  vtkBooleanMacro(KeepBoundaryConnected, bool);
  ///@}

  ///@{
  /// Remove the isolated joints. Default off.
  vtkSetMacro(RemoveIsolated, bool);
  vtkGetMacro(RemoveIsolated, bool);
  vtkBooleanMacro(RemoveIsolated, bool);
  ///@}

 protected:
  vtkJointConnectivity();
  ~vtkJointConnectivity() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  /// The chosen faces as a jointmesh::BoxFace mask.
  unsigned BoundaryFaceMask() const;

  bool BoundaryXMin;
  bool BoundaryXMax;
  bool BoundaryYMin;
  bool BoundaryYMax;
  bool BoundaryZMin;
  bool BoundaryZMax;
  double FaceTolerance;
  bool PointContactsConnect;
  bool KeepLargestCluster;
  bool KeepBoundaryConnected;
  bool RemoveIsolated;

 private:
  vtkJointConnectivity(const vtkJointConnectivity&) = delete;
  void operator=(const vtkJointConnectivity&) = delete;
};

#endif
