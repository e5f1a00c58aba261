// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Geometry.h
/// @brief Network geometry: validated and clipped joints, their pairwise intersections, the
/// paper's splitting into faces, and each joint's planar straight-line graph.

#include "jointmesh/Diagnostics.h"
#include "jointmesh/PlanarPolygon.h"
#include "jointmesh/Types.h"
#include "jointmesh/Validation.h"

#include <array>
#include <vector>

namespace jointmesh {

/// How two joints touch (METHOD.md §1). Decided with exact predicates on the double input.
enum class ContactKind {
  Crossing,         ///< the segment runs through the interior of both joints
  TJunction,        ///< the segment lies on the boundary of one joint, in the interior of the other
  SharedEdge,       ///< the segment lies on the boundary of both joints
  Point,            ///< the joints touch at a single point
  CoplanarOverlap,  ///< the joints lie in one plane and their areas overlap (an error)
};

const char* ToString(ContactKind kind);

/// The part of the line where two joint planes meet that lies in both joints.
struct IntersectionSegment {
  int jointA = 0;  ///< index into NetworkGeometry::joints, jointA < jointB
  int jointB = 0;
  Vec3 p0 = Vec3::Zero();
  Vec3 p1 = Vec3::Zero();  ///< equal to p0 for ContactKind::Point
  ContactKind kind = ContactKind::Crossing;
  bool onBoundaryA = false;  ///< the segment lies on joint A's boundary
  bool onBoundaryB = false;
};

struct GeometryOptions {
  ValidationOptions validation;
  bool clipToDomain = false;  ///< clip to `domain` (or JointNetwork::domain when unset)
  std::optional<Box> domain;
  bool skipBadJoints = false;  ///< invalid joints become diagnostics instead of an exception
};

/// Validated, clipped joints and every pairwise intersection.
struct NetworkGeometry {
  std::vector<ValidJoint> joints;
  std::vector<IntersectionSegment> segments;
  std::vector<Diagnostic> diagnostics;  ///< rejected joints, joints clipped away, coplanar overlaps
};

/// Validates, clips and intersects a network. Throws JointMeshError naming the joint(s) on an
/// invalid joint (unless skipBadJoints) or a coplanar overlap.
NetworkGeometry PrepareNetwork(const JointNetwork& network, const GeometryOptions& options);

/// Candidate pairs (i < j) whose boxes overlap, found with a grid/tree, never all-pairs.
std::vector<std::array<int, 2>> FindOverlappingBoxes(const std::vector<Box>& boxes);

/// One face after splitting: a piece of a joint.
struct Face {
  int joint = 0;  ///< index into NetworkGeometry::joints
  PlanarPolygon polygon;
};

struct RemovedFace {
  int jointId = 0;
  double area = 0.0;
  std::string reason;
};

struct SplitOptions {
  /// Paper rule: remove faces that have an edge shorter than this (4r); 0 keeps every face.
  double smallFaceEdge = 0.0;
};

struct SplitResult {
  std::vector<Face> faces;
  std::vector<RemovedFace> removed;  ///< every face removed by the small-face rule
};

/// Paper-mode splitting (METHOD.md §1): split the first face of every crossing pair along the
/// full chord, until no two faces cross.
SplitResult SplitPaper(const NetworkGeometry& geometry, const SplitOptions& options);

/// A joint's planar straight-line graph: boundary plus every intersection segment inside it,
/// cut where they meet, with coincident endpoints merged.
struct JointGraph {
  int joint = 0;                           ///< index into NetworkGeometry::joints
  std::vector<Vec3> vertices;              ///< #V by 3
  std::vector<Vec2> vertices2d;            ///< #V by 2, in the joint's plane frame
  std::vector<std::array<int, 2>> edges;   ///< #E by 2 vertex indices
  std::vector<int> edgeSegment;            ///< #E: -1 for a boundary edge, else the segment index
};

std::vector<JointGraph> BuildJointGraphs(const NetworkGeometry& geometry);

}  // namespace jointmesh
