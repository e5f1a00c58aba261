// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file BuildJointGraphs.h
/// @brief Each joint's planar straight-line graph: its boundary and the intersection segments in it.

#include "jointmesh/geometry/PrepareNetwork.h"

#include <array>
#include <vector>

namespace jointmesh {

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
