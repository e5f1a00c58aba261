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
};

/// Validates, clips and intersects a network. Throws JointMeshError naming the joint(s) on an
/// invalid joint or a coplanar overlap (what() names every one). With skipBadJoints, invalid
/// joints become Error diagnostics instead, and of each coplanar-overlapping pair the later joint
/// is left out (two Error diagnostics: the pair, and the joint left out); the rest goes on.
/// Joints wholly outside the clipping domain are left out with a Warning naming them; clipped
/// joints get an Info with the areas before and after.
NetworkGeometry PrepareNetwork(const JointNetwork& network, const GeometryOptions& options);

/// Candidate pairs (i < j) whose boxes overlap (closed boxes: touching counts), sorted, each
/// once. A uniform grid with cells about the mean box size; boxes spanning very many cells are
/// tested against every box instead. Expected time O(N + pairs) for boxes of similar size.
std::vector<std::array<int, 2>> FindOverlappingBoxes(const std::vector<Box>& boxes);

/// The part of `polygon` inside the closed box `box` (the paper's boundary truncation), by
/// clipping against the six box planes. Vertices inside the box are kept bit for bit; new
/// vertices lie on the box faces. Returns false when nothing of positive area is left (the
/// polygon is wholly outside or only touches the box). A non-convex polygon that the box cuts
/// into several pieces comes back as one ring joined along the box face (zero-width bridges).
bool ClipToBox(const PlanarPolygon& polygon, const Box& box, PlanarPolygon& clipped);

/// One face after splitting: a piece of a joint.
struct Face {
  int joint = 0;  ///< index into NetworkGeometry::joints
  PlanarPolygon polygon;
};

struct RemovedFace {
  int jointId = 0;  ///< the user's joint id
  double area = 0.0;
  std::string reason;
};

/// Maps from MeshOptions: smallFaceEdge = removeSmallFaces ? 4 r : 0.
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
///
/// Faces are ordered by joint index, so "first" is the face of the lower joint index; two faces
/// cross when a stretch of positive length of their planes' line runs through the interior of
/// both. The first face is cut along the whole chord of that line through it (the interval
/// containing the crossing), and the pieces are checked again against every face, old and new.
/// Joints are processed from the last to the first: a joint is only ever cut by faces of higher
/// joints, which are final by then. Faces of one joint never split each other. Deterministic.
/// Output faces are in joint order, and each face's polygon lies in its joint's plane.
SplitResult SplitPaper(const NetworkGeometry& geometry, const SplitOptions& options);

/// A joint's planar straight-line graph: boundary plus every intersection segment inside it,
/// cut where they meet, with coincident endpoints merged.
struct JointGraph {
  int joint = 0;                          ///< index into NetworkGeometry::joints
  std::vector<Vec3> vertices;             ///< #V by 3
  std::vector<Vec2> vertices2d;           ///< #V by 2, in the joint's plane frame
  std::vector<std::array<int, 2>> edges;  ///< #E by 2 vertex indices
  std::vector<int> edgeSegment;           ///< #E: -1 for a boundary edge, else the segment index
};

/// One graph per joint of `geometry`, in joint order. Boundary edges are cut at every segment
/// end point that lies on them; segments (of every kind except Point) are cut where they cross
/// each other or the boundary; a Point contact adds a vertex (cutting an edge it lies on).
/// Vertices closer than kGraphMergeTolerance times the joint's diameter are merged (the same
/// triple point computed in two different planes differs by rounding). An edge both on the
/// boundary and on a segment is reported once, as a boundary edge (-1).
std::vector<JointGraph> BuildJointGraphs(const NetworkGeometry& geometry);

/// Relative merge distance of BuildJointGraphs (times the joint's diameter).
constexpr double kGraphMergeTolerance = 1e-10;

}  // namespace jointmesh
