// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RefineBoxFace.h
/// @brief Quality refinement of one box face's constrained Delaunay triangulation.

#include "jointmesh/core/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// One box face in its plane: points, the constraints (the face's border chains and the joints'
/// traces, neither of which may be split: they are shared with the neighbouring face or the
/// joint mesh) and the triangles (indices into xy).
struct FaceMesh2 {
  std::vector<Vec2> xy;
  std::vector<std::array<int, 2>> boundary, traces;
  std::vector<std::array<int, 3>> triangles;
};

/// Chew's refinement without segment splits: in rounds, the circumcentre of every triangle whose
/// circumradius / shortest edge exceeds `ratio` is added when it lies inside the face (at least
/// half its circumradius from the border), in no constraint's diametral circle (so no constraint
/// would have to be split; those triangles stay as they are), and at least half its
/// circumradius from every node and every point added in the round; then the face is
/// triangulated again. Stops after `rounds` rounds or when no point was added. New points are
/// appended to `mesh.xy`; returns how many.
std::size_t RefineBoxFace(FaceMesh2& mesh, const Vec2& lo, const Vec2& hi, double ratio, int rounds);

/// Circumradius / shortest edge of the triangle abc (infinite for a flat one).
double RadiusEdge2(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace jointmesh
