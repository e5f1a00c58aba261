// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file InsertInBadTriangles.h
/// @brief A last per-bad-triangle pass on a joint's final connectivity: one node inserted in a
/// triangle that node moves cannot mend (issue 12, docs/CONFORMING.md step 8).

#include "jointmesh/core/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// For each triangle under q `below` (in triangle order, the slots of the input triangles), a
/// trial: a new free node at its centroid splits it in three, each of its three edges that is
/// neither a boundary edge (one triangle) nor in `innerEdges` is flipped when that raises the
/// smaller radius ratio of the two triangles on it, then the new node and its free neighbours
/// are smoothed (ImproveStars with the search, `sweeps` passes). The trial is kept only when,
/// over the triangles at the nodes it changed, the number under `below` falls and the smallest
/// ratio does not; otherwise everything is put back. Constraint edges and fixed nodes never
/// change; the connectivity stays a valid triangulation of the same domain.
/// @param pts #P by 2 positions (new nodes appended)
/// @param move #P StarMove flags (extended with kStarFree for each new node)
/// @param tris #T by 3 counter-clockwise triangles (changed in place, new ones appended)
/// @return the number of nodes inserted
std::size_t InsertInBadTriangles(std::vector<Vec2>& pts, std::vector<char>& move,
                                 std::vector<std::array<int, 3>>& tris,
                                 const std::vector<std::array<int, 2>>& innerEdges, int sweeps, double below);

}  // namespace jointmesh
