// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SplitPaper.h
/// @brief The paper's splitting of the joints into faces along their intersections.

#include "jointmesh/geometry/PrepareNetwork.h"

#include <string>
#include <vector>

namespace jointmesh {

/// One face after splitting: a piece of a joint.
struct Face {
  int joint = 0;  ///< index into NetworkGeometry::joints
  PlanarPolygon polygon;
};

/// Maps from MeshOptions: smallFaceEdge = removeSmallFaces ? 4 r : 0 (4 r_j per joint with the
/// size field).
struct SplitOptions {
  /// Paper rule: remove faces that have an edge shorter than this (4r); 0 keeps every face.
  double smallFaceEdge = 0.0;
  /// The same rule per joint (index into NetworkGeometry::joints; empty = smallFaceEdge for all).
  std::vector<double> jointSmallFaceEdge;
};

struct SplitResult {
  std::vector<Face> faces;
  std::vector<RemovedFace> removed;  ///< every face removed by the small-face rule
};

/// Paper-mode splitting (METHOD.md §1): split the first face of every crossing pair along the
/// full chord, until no two faces cross.
///
/// Faces are ordered by joint index, so "first" is the face of the lower joint index; two faces
/// cross when a stretch of positive length of their planes' line runs through the interior of
/// both. The first face is cut along the whole chord of that line through it (the interval
/// containing the crossing), and the pieces are checked again against every face, old and new.
/// Joints are processed from the last to the first: a joint is only ever cut by faces of higher
/// joints, which are final by then. Faces of one joint never split each other. Deterministic.
/// Output faces are in joint order, and each face's polygon lies in its joint's plane.
SplitResult SplitPaper(const NetworkGeometry& geometry, const SplitOptions& options);

}  // namespace jointmesh
