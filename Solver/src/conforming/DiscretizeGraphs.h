// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file DiscretizeGraphs.h
/// @brief The conforming method's 1D discretisation: nodes along every joint-graph edge, each
/// edge discretised once and shared by every joint that has it.

#include "conforming/BuildJointGraphs.h"
#include "conforming/SmallFeatures.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Graph vertices of different joints closer than this times the network's largest joint
/// diameter are one node (the same triple point computed in different planes differs by
/// rounding only, ~1e-15 relative; BuildJointGraphs merges within one joint at 1e-10 times the
/// joint's diameter).
constexpr double kNodeMatchTolerance = 1e-9;

/// One joint's share of the 1D discretisation.
struct JointNodes1D {
  std::vector<int> nodes;                         ///< #n global 1D node ids on this joint's graph
  std::vector<Vec2> nodes2d;                      ///< #n positions in the joint's plane frame
  std::vector<std::array<int, 2>> boundaryEdges;  ///< local indices (into nodes), boundary pieces
  std::vector<std::array<int, 2>> innerEdges;     ///< local indices, intersection segment pieces
};

/// An intersection segment as a chain of 1D nodes, p0 to p1.
struct IntersectionPolyline {
  int segment = 0;  ///< index into NetworkGeometry::segments
  int jointA = 0;   ///< joint indices (NetworkGeometry::joints), as in the segment
  int jointB = 0;
  std::vector<int> nodes;  ///< global 1D node ids in order from p0 to p1
};

struct Discretization1D {
  std::vector<Vec3> nodes;           ///< #N global 1D node positions
  std::vector<char> onIntersection;  ///< #N: 1 when on an intersection segment
  std::vector<char> onBoundary;      ///< #N: 1 when on the boundary of some joint
  std::vector<char> isVertex;        ///< #N: 1 for a graph vertex (corner, segment end, triple point)
  std::vector<double> nodeSize;  ///< #N: local spacing at the node (spacing, or less near a small feature)
  std::vector<JointNodes1D> joints;             ///< one per NetworkGeometry joint
  std::vector<IntersectionPolyline> polylines;  ///< one per segment of positive length
  std::vector<SmallFeature> features;
  std::vector<Diagnostic> diagnostics;
  double matchTolerance = 0.0;  ///< absolute 3D matching distance used
};

/// The size field's share of the 1D discretisation (SizeFieldOptions, MeshConforming fills it).
struct GradedSizes {
  std::vector<double> jointSpacing;     ///< #joints: each joint's base size h_j (replaces `spacing`)
  double intersectionRefinement = 1.0;  ///< k: an intersection edge gets min(h_j of its joints) / k
  double gradation = 0.5;               ///< g: the size grows by g per unit length from an end
};

/// 1D discretisation of all joint graphs at target spacing `spacing` (2r): a node at every
/// graph vertex, matched across joints in 3D within kNodeMatchTolerance * D_max; every distinct
/// edge (a pair of matched vertices) split into max(1, round(L / spacing)) equal pieces once, in
/// 3D, so joints sharing the edge share its nodes. Each joint's 2D node positions interpolate its
/// own graph's 2D vertices (boundary nodes lie on the polygon's edges to rounding). Edges shorter
/// than `smallFeatureFactor * spacing`, and vertex pairs of one joint closer than that without an
/// edge between them, and angles below `acuteAngleDeg` between two edges at a vertex, are
/// reported as small features. With `grading` > 0 the spacing is refined near every vertex or
/// vertex-to-edge distance shorter than `spacing`: local size h(t) = min(spacing, h_i + grading
/// |t - t_i|) (the size grows by `grading` per unit length away from the feature), and an edge
/// gets round(integral of 1 / h) pieces at equal steps of that integral. Deterministic.
/// @param geometry the network (joints, segments)
/// @param graphs one graph per joint, BuildJointGraphs(geometry)
/// With `sizes` (the size field, issue 12) an edge's base size is the smallest h_j of the joints
/// that have it (over k on an intersection), so every joint sharing it gets the same nodes at
/// the finer joint's spacing; every vertex gets the smallest base size of its edges, and along an
/// edge h(t) = min(base, h_v + g |t - t_v|) over its two end vertices v (combined by minimum with
/// the small-feature grading above); each joint's small features are found at its own h_j.
/// @param spacing target node spacing along edges (> 0); with `sizes`, the joints' spacings
/// are sizes->jointSpacing instead
Discretization1D DiscretizeGraphs(const NetworkGeometry& geometry, const std::vector<JointGraph>& graphs,
                                  double spacing, double smallFeatureFactor = 0.5,
                                  double acuteAngleDeg = 20.0, double grading = 0.0,
                                  const GradedSizes* sizes = nullptr);

}  // namespace jointmesh
