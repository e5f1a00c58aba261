// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file FindCrossings.h
/// @brief Pairs of triangles of a surface mesh that cross each other (a non-conforming mesh).

#include "jointmesh/core/Types.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Pairs (i < j) of triangles where an edge of one passes through the interior of the other,
/// with exact orientation tests: for triangles sharing no node every edge is tested, for
/// triangles sharing one node the edge opposite it; triangles sharing an edge are not tested.
/// A conforming joint mesh (joints that meet share the nodes and edges of their intersection)
/// has none. Coplanar overlaps are not looked for (the conforming mesher rejects coplanar joints).
/// Candidates from the triangles' bounding boxes (FindOverlappingBoxes).
std::vector<std::array<int, 2>> FindCrossings(const std::vector<Vec3>& nodes,
                                              const std::vector<std::array<int, 3>>& triangles);

}  // namespace jointmesh
