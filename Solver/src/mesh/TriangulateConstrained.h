// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file TriangulateConstrained.h
/// @brief Constrained Delaunay triangulation of a joint's planar straight-line graph.

#include "jointmesh/core/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// What TriangulateConstrained found in its input.
struct ConstrainedReport {
  /// Points equal to an earlier point (triangles use the earlier index).
  std::size_t duplicatePoints = 0;
  /// Constraint edges passing through another input point: present as a chain of mesh edges.
  std::size_t splitConstraints = 0;
  /// Inner constraint edges (unsplit) with no triangle of the domain on either side.
  std::size_t constraintsOutside = 0;
  /// Points in no output triangle: outside the domain, or duplicates.
  std::size_t unusedPoints = 0;
};

/// Conforming method (issue 5): constrained Delaunay triangulation of a planar straight-line
/// graph, keeping only the triangles inside the domain bounded by `boundaryEdges`.
///
/// Every boundary and inner edge is a constraint, so it is a mesh edge of the result (or, if an
/// input point lies exactly on it, a chain of collinear mesh edges through that point). The domain
/// is marked by nesting level: the faces reached from the unbounded outside without crossing a
/// boundary edge have level 0, crossing one boundary edge adds one; faces of odd level are kept.
/// Inner edges do not change the level, so a joint's intersection segments, T-junctions and triple
/// points may be given as inner edges, and a hole as an inner boundary loop. Constraints may share
/// end points (repeated or overlapping collinear edges are merged) but must not cross each other
/// (throws JointMeshError naming the offending edge index). Triangles are counter-clockwise, each
/// rotated to start at its smallest index, sorted lexicographically.
/// @param points #P by 2 point coordinates, finite (throws JointMeshError otherwise)
/// @param boundaryEdges #B by 2 point indices: closed loop(s) bounding the domain, any order and orientation
/// @param innerEdges #I by 2 point indices: constraints inside the domain
/// @param triangles output #T by 3 point indices
ConstrainedReport TriangulateConstrained(const std::vector<Vec2>& points,
                                         const std::vector<std::array<int, 2>>& boundaryEdges,
                                         const std::vector<std::array<int, 2>>& innerEdges,
                                         std::vector<std::array<int, 3>>& triangles);

}  // namespace jointmesh
