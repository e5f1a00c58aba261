// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file PrepareNetwork.h
/// @brief Network geometry: validated and clipped joints and their pairwise intersections.

#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PlanarPolygon.h"
#include "jointmesh/geometry/Validation.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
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

/// The part of the line where two joint planes meet that lies in both joints. Which side of a
/// plane a vertex lies on is decided exactly; positions along the line closer than 1e-11 times
/// the larger joint diameter are taken as one point (they come from different constructions,
/// e.g. a vertex of one joint and an edge crossing of the other). A pair whose contact changes
/// kind along the line (say crossing, then T-junction) gives one segment per kind; a non-convex
/// joint crossed in several intervals gives one segment per interval. Two coplanar joints side
/// by side give SharedEdge segments; coplanar joints touching only at a point give none.
struct IntersectionSegment {
  int jointA = 0;  ///< index into NetworkGeometry::joints, jointA < jointB
  int jointB = 0;
  Vec3 p0 = Vec3::Zero();
  Vec3 p1 = Vec3::Zero();  ///< equal to p0 for ContactKind::Point
  ContactKind kind = ContactKind::Crossing;
  bool onBoundaryA = false;  ///< the segment lies on joint A's boundary
  bool onBoundaryB = false;
};

/// Maps from MeshOptions: validation.planarityTolerance, clipToDomain, domain, skipBadJoints.
struct GeometryOptions {
  ValidationOptions validation;
  bool clipToDomain = false;  ///< clip to `domain` (or JointNetwork::domain when unset)
  std::optional<Box> domain;
  bool skipBadJoints = false;  ///< invalid joints become diagnostics instead of an exception
};

/// Validated, clipped joints and every pairwise intersection.
struct NetworkGeometry {
  std::vector<ValidJoint> joints;             ///< valid joints inside the domain, in input order
  std::vector<IntersectionSegment> segments;  ///< ordered by (jointA, jointB), then along the line
  std::vector<Diagnostic> diagnostics;  ///< rejected joints, joints clipped (away), as Error/Warning/Info
  double secondsPairSearch = 0.0;       ///< wall time of FindOverlappingBoxes
  double secondsIntersection = 0.0;     ///< wall time of the pairwise intersections
  /// The domain box in use (GeometryOptions::domain, else JointNetwork::domain), whether the
  /// joints were clipped to it or not; none when neither is set.
  std::optional<Box> domain;
};

/// Validates, clips and intersects a network. Throws JointMeshError naming the joint(s) on an
/// invalid joint or a coplanar overlap (what() names every one). With skipBadJoints, invalid
/// joints become Error diagnostics instead, and of each coplanar-overlapping pair the later joint
/// is left out (two Error diagnostics: the pair, and the joint left out); the rest goes on.
/// Joints wholly outside the clipping domain are left out with a Warning naming them; clipped
/// joints get an Info with the areas before and after. `progress`, when given, is told the
/// fraction done (0..1, never decreasing, from the calling thread): 0.2 once the joints are
/// validated and clipped, then up to 1 as the candidate pairs are intersected (some 50 calls).
/// Observation only (the geometry is quick next to the meshing; abort is asked there).
NetworkGeometry PrepareNetwork(const JointNetwork& network, const GeometryOptions& options,
                               const std::function<void(double fraction)>& progress = {});

}  // namespace jointmesh
