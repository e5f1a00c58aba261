// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SharedPieces.h
/// @brief 1D pieces several joints have: which boundary pieces are shared (the refinement must
/// not split them alone), and the splits every joint having a piece makes together
/// (docs/CONFORMING.md step 7).

#include "conforming/DiscretizeGraphs.h"
#include "conforming/JointContext.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// Per joint, per boundary piece (JointNodes1D::boundaryEdges): 1 when another joint uses the
/// piece too (a T-junction: one joint's boundary piece on the other's intersection or boundary).
std::vector<std::vector<char>> SharedBoundaryPieces(const Discretization1D& d);

/// Every joint's split requests as global node pairs {a < b}, sorted, without repeats.
std::vector<std::array<int, 2>> CollectRequests(const std::vector<JointMesh>& meshes);

/// Splits every requested piece (sorted, unique) once for all joints: one new 1D node at its 3D
/// midpoint, each joint that has the piece gets it at the midpoint of its own 2D ends (areas stay
/// exact), the intersection polylines too. Sets changed[k] for every joint that got a node;
/// returns the number of pieces split (a request no joint has is skipped).
std::size_t SplitSharedPieces(const std::vector<std::array<int, 2>>& requests, Discretization1D& d,
                              std::vector<char>& changed);

}  // namespace jointmesh
