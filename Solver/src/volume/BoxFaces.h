// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file BoxFaces.h
/// @brief The box's six faces triangulated around the joints' traces on them.

#include "jointmesh/core/Types.h"
#include "volume/SizeGrid.h"

#include <array>
#include <vector>

namespace jointmesh {

/// The box surface: new nodes (numbered after the joint mesh's nodes) and triangles.
struct BoxSurface {
  std::vector<Vec3> nodes;                    ///< nodes added on the box, index N + i
  std::vector<double> sizes;                  ///< their target sizes
  std::vector<std::array<int, 3>> triangles;  ///< node indices (joint nodes < N)
};

/// Triangulates the six faces of `box`: every joint node on a face (within `tolerance`) is a node
/// of the face's mesh and every joint-mesh edge on a face is a mesh edge (a constraint); the box
/// edges are split at the joint nodes on them and at the size; the faces are filled with points
/// at least 0.8 h apart (h from `size`), triangulated by constrained Delaunay and refined
/// (RefineBoxFace: circumcentres of triangles above radius-edge 1.1 that split no constraint),
/// since TetGen may split no box-face triangle and no tetrahedron on one is better than it.
/// Throws JointMeshError when a node is outside the box or a joint triangle lies in a box face.
BoxSurface TriangulateBoxFaces(const std::vector<Vec3>& nodes,
                               const std::vector<std::array<int, 3>>& triangles, const Box& box,
                               const SizeGrid& size, double tolerance);

}  // namespace jointmesh
