// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file TetGenCall.h
/// @brief The one place that calls TetGen: a piecewise linear complex of triangles in, tetrahedra out.

#include "jointmesh/core/Types.h"

#include <array>
#include <string>
#include <vector>

namespace jointmesh {

/// TetGen's result: its nodes (the input points first, unchanged) and its tetrahedra.
struct TetGenResult {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 4>> tets;
};

/// A background mesh for TetGen's -m: tetrahedra over the box with a target size at each node
/// (TetGen splits a tetrahedron whose circumradius exceeds the size interpolated at its nodes).
struct TetGenBackground {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 4>> tets;
  std::vector<double> sizes;  ///< #nodes
};

/// Runs TetGen (-pYq...) on the closed box surface plus the joint triangles. `switches` are TetGen's without
/// the leading '-'. Throws JointMeshError with TetGen's reason (self-intersection, ...). Beware: Debian's
/// TetGen 1.5 crashes (frees its memory twice) after an error it meets while meshing, which is why MeshVolume
/// finds crossing joint triangles itself first (FindCrossings).
/// With `background` (and 'm' in the switches) the sizes come from it.
TetGenResult RunTetGen(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& facets,
                       const std::string& switches, const TetGenBackground* background = nullptr);

}  // namespace jointmesh
