// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshResult.h
/// @brief What MeshNetwork returns: nodes and triangles as structures of arrays, the
/// intersection lines, and the run report.

#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/mesh/Quality.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jointmesh {

/// An input joint that is not in the mesh, and why.
struct DroppedJoint {
  int jointId = 0;  ///< the user's joint id (Joint::id)
  std::string why;  ///< skipped: the validation error; removed: the rule that removed it
};

struct RunReport {
  double radius = 0;
  std::size_t particles = 0;
  std::size_t faces = 0;
  int steps = 0;
  bool converged = false;
  bool aborted = false;
  bool stalled = false;   ///< Paper: stopped on MeshOptions::stallSteps (not converged)
  double maxOverlap = 0;  ///< max overlap / r at the end
  /// Paper: particle-steps integrated; below particles x steps when faces slept
  /// (RelaxOptions::Speed::sleepingFaces). 0 for the conforming method.
  double awakeParticleSteps = 0;
  /// Per phase. Paper: wall seconds. Conforming: geometry in wall seconds; seed, relax and
  /// triangulate (with the smoothing) summed over the joints, which run in parallel
  /// (thread-seconds, so they can exceed secondsTotal).
  double secondsGeometry = 0, secondsSeed = 0, secondsRelax = 0, secondsTriangulate = 0;
  double secondsTotal = 0;  ///< wall seconds of the whole MeshNetwork call
  QualityStats quality;
  /// The smallest and largest local size (about 2r) at a node of the mesh: MeshResult::nodeSize's
  /// range (2r both for the Paper method; with the uniform field the conforming refinement's
  /// shared split nodes have half their piece).
  double smallestSize = 0, largestSize = 0;
  /// Conforming method: the small features by kind and the triangles under 25 degrees they
  /// explain (issue 12).
  SmallFeatureCounts smallFeatures;
  std::vector<RemovedFace> removedFaces;
  std::vector<Diagnostic> diagnostics;
  /// Accounting: every input joint, in input order, is in exactly one of these three lists.
  /// Meshed: it has triangles. Skipped: rejected by validation (SkipBadJoints), a duplicate id, or
  /// the later joint of a coplanar overlap; `why` is its error. Removed by a documented rule:
  /// "ClipToDomain" (wholly outside the domain box), "RemoveSmallFaces" (every face of it fell to
  /// the paper's small-face rule), "too small for ParticleRadius" (valid, but no triangle at this
  /// radius, e.g. a joint 1e-9 across next to a huge one; also reported as a Warning).
  std::vector<int> meshedJointIds;
  std::vector<DroppedJoint> skippedJoints;
  std::vector<DroppedJoint> removedJoints;
};

/// An intersection line of the conforming method as a chain of mesh nodes.
struct IntersectionLine {
  int jointIdA = 0, jointIdB = 0;  ///< user joint ids of the two joints
  std::vector<int> nodes;          ///< node indices in order along the line
};

/// Structure of arrays: node i is (position[i], face[i], joint[i], ...).
struct MeshResult {
  std::vector<Vec3> nodes;
  std::vector<int> nodeFace;       ///< face index
  std::vector<int> nodeJointId;    ///< user joint id
  std::vector<char> nodeBoundary;  ///< 1 for a boundary particle
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleFace;
  std::vector<int> triangleJointId;
  std::vector<int> triangleSetId;
  std::vector<double> triangleQuality;  ///< radius ratio
  /// The local size (spacing, about 2r) at every node: the size field's value for the conforming
  /// method (issue 12; a shared split node of the refinement: half its piece), 2r everywhere for
  /// the Paper method.
  std::vector<double> nodeSize;
  /// Conforming method: 1 for a node on an intersection (empty for the Paper method).
  std::vector<char> nodeOnIntersection;
  /// Conforming method: every intersection segment as a polyline of nodes (empty for Paper).
  std::vector<IntersectionLine> intersections;
  /// Conforming method: the numbering of the whole network, the same for every rank count (the
  /// one-rank run's node and triangle indices): the 1D nodes in their discretisation order, then
  /// every joint's interior nodes, joint after joint; triangles joint after joint. With one rank
  /// node i has global id i. Empty for the Paper method.
  std::vector<std::int64_t> nodeGlobalId, triangleGlobalId;
  /// Conforming method: the rank owning each node, the owner of the lowest joint index that has
  /// the node (a shared node is in the piece of every rank owning one of its joints).
  std::vector<int> nodeOwnerRank;
  /// Conforming method: the owner rank of every prepared joint (BalanceJoints), and the whole
  /// network's node and triangle counts (the union of the pieces, each shared node once).
  std::vector<int> jointOwnerRank;
  std::size_t globalNodes = 0, globalTriangles = 0;
  RunReport report;
};

}  // namespace jointmesh
