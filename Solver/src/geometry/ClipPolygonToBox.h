// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ClipPolygonToBox.h
/// @brief Clips a planar polygon to an axis-aligned box (Sutherland-Hodgman, one box face at a time).

#include "jointmesh/core/Types.h"

#include <vector>

namespace jointmesh {

/// The part of the planar polygon `polygon` (#V by 3, in order) inside `box`. Each of the six box
/// faces clips in turn; new vertices lie on the polygon's edges, so the result stays in the
/// polygon's plane and keeps its orientation. Exact for convex polygons; for a non-convex one the
/// result may contain zero-width bridges along a box face (Sutherland-Hodgman's known limit).
/// Consecutive vertices closer than `mergeDistance` are merged. Returns #W by 3 vertices, empty when
/// fewer than 3 remain (the polygon misses the box or only touches it).
std::vector<Vec3> ClipPolygonToBox(const std::vector<Vec3>& polygon, const Box& box,
                                   double mergeDistance = 0.0);

}  // namespace jointmesh
