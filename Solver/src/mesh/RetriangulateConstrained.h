// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RetriangulateConstrained.h
/// @brief TriangulateConstrained again after points moved: by edge flips on the previous
/// triangles where they are still a triangulation of the domain, else from scratch.

#include "mesh/TriangulateConstrained.h"

namespace jointmesh {

/// Issue 18: the conforming method re-triangulated every joint from scratch after each smoothing
/// stage, where the nodes had moved a fraction of an edge and the connectivity was nearly right.
///
/// `triangles` holds a triangulation of the domain of an earlier call (TriangulateConstrained's
/// output for the same boundary and inner edges) whose points have moved since. When it is still
/// a triangulation of the domain at the new positions, it is made constrained Delaunay by Lawson
/// edge flips (exact in-circle tests; constraint edges never flip) and returned in
/// TriangulateConstrained's canonical order. That is the same set of triangles as
/// TriangulateConstrained's for points in general position (the constrained Delaunay
/// triangulation is unique when no four points of a triangle pair are cocircular; on such a
/// tie either diagonal is Delaunay, and the flips keep the one they have).
///
/// It is still a triangulation when (all checked, exactly where it matters): every index is in
/// range, every point is used, every triangle is counter-clockwise (exact orientation), every
/// boundary edge is the edge of exactly one triangle and every other edge of exactly two with
/// opposite orientations, and every inner edge is a mesh edge. Since the boundary points do not
/// move, such a set of triangles covers the domain exactly once (its winding number is 1 inside
/// and every triangle counts +1). Otherwise, or when `triangles` is empty, it calls
/// TriangulateConstrained.
///
/// Points that no earlier triangle uses are put in first: one strictly inside a triangle splits
/// it in three; one that splits a boundary edge a-b into (a, p), (p, b) splits the triangle on
/// a-b in two; one that splits an inner edge that way splits both triangles on a-b (the
/// conforming method's shared splits); any other unused point makes it start from scratch.
/// @param points #P by 2, the new positions (boundary and inner edge end points where they were)
/// @param boundaryEdges, innerEdges as for TriangulateConstrained, the same as in the earlier call
/// @param triangles in: #T by 3, the earlier triangles; out: the constrained Delaunay triangles
/// @return true when the flips did it, false when it was triangulated from scratch
bool RetriangulateConstrained(const std::vector<Vec2>& points,
                              const std::vector<std::array<int, 2>>& boundaryEdges,
                              const std::vector<std::array<int, 2>>& innerEdges,
                              std::vector<std::array<int, 3>>& triangles);

}  // namespace jointmesh
