// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file CornerNodes.h
/// @brief Fixed interior nodes splitting the wide angles at graph vertices
/// (ConformingOptions::cornerNodes; measured slightly worse on dfn128, so off by default).

#include "conforming/ConstraintGrid.h"
#include "conforming/JointContext.h"
#include "conforming/SeedInterior.h"

namespace jointmesh {

/// At every graph vertex, each angle phi >= 75 degrees between consecutive constraint pieces
/// (opening into the joint) is split into round(phi / 60) sectors by nodes at the mean length of
/// the two pieces, so a right angle (a segment meeting the boundary, two segments crossing) gets
/// two 45-degree triangles (q 0.94) instead of one right triangle (q 0.83), and a 120-degree
/// corner two equilateral ones. A node is kept inside the joint, half its length from the
/// constraints and 0.75 of it from the nodes so far; added to `seeds` pinned, at size 2r.
void AddCornerNodes(const JointContext& ctx, const ConstraintGrid& edges, Seeds& seeds);

}  // namespace jointmesh
