// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ImproveStars.h
/// @brief Quality smoothing of the free nodes on a joint's final connectivity
/// (docs/CONFORMING.md step 8).

#include "jointmesh/core/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// Radius ratio of the 2D triangle (a, b, c), negative (-1) when it is not counter-clockwise.
double SignedQuality(const Vec2& a, const Vec2& b, const Vec2& c);

/// Quality smoothing on a fixed connectivity: every free node (index >= n1 and not
/// fixed[index - n1]) whose incident triangles have a radius ratio under `below` moves to the
/// best of a few candidate positions (the mean of its neighbours, the area-weighted mean of its
/// triangles' centroids, and halfway to each) when that raises the smallest radius ratio of its
/// incident triangles; no triangle can fold. `sweeps` passes in node order (deterministic),
/// fewer when a pass moves nothing.
/// @param pts #P by 2 positions (moved in place)
/// @param tris #T by 3 counter-clockwise triangles over pts
void ImproveStars(std::vector<Vec2>& pts, std::size_t n1, const std::vector<char>& fixed,
                  const std::vector<std::array<int, 3>>& tris, int sweeps, double below);

/// How a node may move in ImproveStars.
enum StarMove : char {
  kStarFixed = 0,
  kStarFree = 1,
  /// a node on the domain's boundary between two boundary neighbours on one straight line (a
  /// boundary 1D node that no other joint has, not a graph vertex; a boundary split node): it
  /// moves along that line only, between 15% and 85% of the way from one neighbour to the other,
  /// so the boundary and the joint's area stay as they are (to rounding)
  kStarSlide = 2,
};

/// The same with every node's freedom given (move: #P, a StarMove each). A sliding node's
/// candidates are the free node's ones projected on its line, and the midpoint of its two
/// boundary neighbours (found from tris: the edges of one triangle); a sliding node without
/// exactly two boundary neighbours on a line (relative deviation over 1e-9) stays. Nodes in
/// index order, `sweeps` passes at most.
/// With `search`, each treated node also tries the apex that makes its star's worst triangle
/// equilateral over its opposite edge, halfway to it, and a compass search of its star's smallest
/// ratio from the best position (steps from 0.1 of its mean edge, halved down to 0.001).
void ImproveStars(std::vector<Vec2>& pts, const std::vector<char>& move,
                  const std::vector<std::array<int, 3>>& tris, int sweeps, double below, bool search = false);

}  // namespace jointmesh
