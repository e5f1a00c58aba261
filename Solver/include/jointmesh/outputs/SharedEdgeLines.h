// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SharedEdgeLines.h
/// @brief The intersection lines of a conforming mesh found again from its triangles alone, for
/// a writer that is given triangles with joint ids but not MeshResult::intersections.

#include "jointmesh/MeshResult.h"

#include <array>
#include <vector>

namespace jointmesh {

/// Every edge used by triangles of two different joints a < b, chained into polylines per pair:
/// a chain runs between nodes where the pair's edges do not continue as one line (an end, or a
/// node of three or more of the pair's edges); a closed loop starts at its smallest node. Pairs in
/// increasing (a, b), chains by their first node. An edge of three joints is in each pair's lines.
/// On a Paper mesh (no shared nodes) the result is empty.
/// @param triangles #T by 3 node indices
/// @param triangleJointId #T user joint ids
/// @return lines with jointIdA = a < jointIdB = b and their nodes in order along the line
std::vector<IntersectionLine> SharedEdgeLines(const std::vector<std::array<int, 3>>& triangles,
                                              const std::vector<int>& triangleJointId);

}  // namespace jointmesh
