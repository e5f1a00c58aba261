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

/// Runs TetGen (-pYq...) on the closed box surface plus the joint triangles, with one target
/// size per input point (-m) and a volume bound (-a). `switches` are TetGen's without the
/// leading '-'. Throws JointMeshError with TetGen's reason (self-intersection, ...).
TetGenResult RunTetGen(const std::vector<Vec3>& points, const std::vector<double>& sizes,
                       const std::vector<std::array<int, 3>>& facets, const std::string& switches);

/// The facets (indices into `facets`) that intersect another one other than at shared vertices
/// or edges, by TetGen's detection (-d). TetGen 1.5 crashes when it meets a self-intersection
/// while meshing (it frees its memory twice after its error), so MeshVolume checks first.
std::vector<int> FindIntersectingFacets(const std::vector<Vec3>& points,
                                        const std::vector<std::array<int, 3>>& facets);

}  // namespace jointmesh
