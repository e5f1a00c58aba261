// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the solver: the diameter of a planar point set in O(n log n).

#include "jointmesh/core/Types.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace jointmesh::detail {

/// Longest distance between two of the points `p3` (#N by 3), given their coordinates `p2`
/// (#N by 2) in a plane they lie on (or within a tiny tolerance of). Up to 64 points: every
/// pair. Beyond: the convex hull of p2 (monotone chain) and its antipodal pairs (rotating
/// calipers), each measured in 3D. Exact, not a bounding approximation: the farthest pair of a
/// planar set is an antipodal pair of its hull (differences only in near-ties, by rounding).
double PlanarDiameter(const std::vector<Vec3>& p3, const std::vector<Vec2>& p2);

/// The indices (i < j) of that farthest pair; up to 64 points the first pair of the largest
/// squared distance in (i, j) order.
std::pair<std::size_t, std::size_t> FarthestPair(const std::vector<Vec3>& p3, const std::vector<Vec2>& p2);

}  // namespace jointmesh::detail
