// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file JointConnectivity.h
/// @brief The connectivity graph of a joint network: clusters of intersecting joints, isolated
/// joints, clusters that connect chosen faces of the domain box (dfnWorks' boundary faces), and
/// the edge list (joint A, joint B, intersection length) for graph-based flow tools.

#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <optional>
#include <ostream>
#include <vector>

namespace jointmesh {

/// The faces of the domain box, as bits of ConnectivityOptions::boundaryFaces.
enum BoxFace : unsigned {
  kXMin = 1u << 0,
  kXMax = 1u << 1,
  kYMin = 1u << 2,
  kYMax = 1u << 3,
  kZMin = 1u << 4,
  kZMax = 1u << 5,
};

struct ConnectivityOptions {
  /// The chosen faces of the box, an OR of BoxFace bits (e.g. kXMin | kXMax); 0 (the default)
  /// chooses none, and then no joint is boundary-connected.
  unsigned boundaryFaces = 0;
  /// The box whose faces are meant; unset (the default) uses NetworkGeometry::domain. Choosing a
  /// face without either is an error.
  std::optional<Box> domain;
  /// A joint touches a face when one of its vertices lies on the face's plane or beyond it
  /// (e.g. x <= xmin + tolerance * L, L the box's longest edge). Clipped joints have vertices
  /// exactly on the faces they were cut by; "beyond" also counts joints of an unclipped network
  /// that cross the face. Relative, >= 0; default 1e-9.
  double faceTolerance = 1e-9;
  /// Whether two joints touching at a single point (ContactKind::Point) are connected. Default
  /// false: flow needs an intersection of positive length, so a point contact connects nothing
  /// and gives no edge.
  bool pointContactsConnect = false;
};

/// One edge of the graph: a pair of connected joints.
struct ConnectivityEdge {
  int jointA = 0;  ///< index into NetworkGeometry::joints, jointA < jointB
  int jointB = 0;
  double length = 0.0;  ///< the summed length of the pair's intersection segments
};

struct ConnectivitySummary {
  int numberOfClusters = 0;  ///< isolated joints are clusters of one
  int largestClusterSize = 0;
  int numberOfIsolated = 0;
  int numberOfBoundaryConnectedClusters = 0;
  double boundaryConnectedJointFraction = 0.0;  ///< joints in boundary-connected clusters / joints
  double boundaryConnectedAreaFraction = 0.0;   ///< their area / the area of all joints
};

/// Per joint (arrays of #joints, in the order of NetworkGeometry::joints), the edges and a summary.
struct JointConnectivity {
  /// Two joints are in one cluster when a chain of intersection segments of positive length
  /// (and point contacts, with pointContactsConnect) joins them. Clusters are numbered 0.. by
  /// decreasing size; ties by the smallest joint index in the cluster.
  std::vector<int> clusterId;
  std::vector<int> clusterSize;  ///< the size of the joint's cluster
  std::vector<bool> isolated;    ///< connected to no other joint (clusterSize 1)
  /// The joint's cluster touches EVERY chosen face (dfnWorks keeps clusters connecting, say,
  /// x-min and x-max); false for every joint when no face is chosen.
  std::vector<bool> boundaryConnected;
  std::vector<ConnectivityEdge> edges;  ///< one per connected pair, ordered by (jointA, jointB)
  std::vector<int> jointIds;            ///< the user's id of each joint (Joint::id), for output
  ConnectivitySummary summary;
};

/// Computes the connectivity of `geometry` (PrepareNetwork's result). Throws JointMeshError when a
/// face is chosen and there is no box, or the box is invalid.
JointConnectivity ComputeConnectivity(const NetworkGeometry& geometry, const ConnectivityOptions& options);

/// Writes the edge list as CSV: the header `joint_a,joint_b,length`, then one line per edge with
/// the user's joint ids and the length as the shortest text that reads back to the same double
/// (std::to_chars), e.g. `1,2,0.5`.
void WriteConnectivityEdgesCsv(const JointConnectivity& connectivity, std::ostream& out);

}  // namespace jointmesh
