// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Quality.h
/// @brief Triangle quality (radius ratio, minimum angle) and the run's quality and node-spacing
/// statistics.

#include "jointmesh/core/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// Quality figures of a triangle mesh and its nodes.
struct QualityStats {
  std::size_t triangles = 0;                         ///< number of triangles measured
  double minQ = 0, p01Q = 0, meanQ = 0;              ///< radius ratio 2 r_in / r_circ (1 for equilateral)
  double minAngleDeg = 0;                            ///< smallest angle of any triangle
  std::size_t anglesUnder20 = 0, anglesUnder10 = 0;  ///< triangles with an angle below 20 / 10 degrees
  std::size_t spacingNodes = 0;           ///< nodes that have a nearest neighbour (spacing sample size)
  double spacingMean = 0, spacingCV = 0;  ///< node nearest-neighbour distance: mean, std / mean
  /// Conforming method (issue 12): per joint, the coefficient of variation of its nodes'
  /// nearest-neighbour distance (among the joint's own nodes) over the local size there; the
  /// median over the joints (JointSpacingVariation). 0 for the Paper method.
  double spacingCVJointMedian = 0;
};

/// Radius ratio q = 2 r_in / r_circ of the triangle (a, b, c), in [0, 1]: 1 for an equilateral
/// triangle, 0 for a degenerate one. Computed from the edge lengths as
/// (b+c-a)(c+a-b)(a+b-c) / (a b c), which needs no area and is exact for zero-length edges.
double RadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c);

/// Smallest interior angle of the triangle (a, b, c) in degrees, in [0, 60]; 0 if degenerate.
double MinimumAngleDeg(const Vec3& a, const Vec3& b, const Vec3& c);

/// Radius ratio of every triangle.
/// @param nodes #N by 3 node positions
/// @param triangles #T by 3 node indices
/// @return #T radius ratios
std::vector<double> RadiusRatios(const std::vector<Vec3>& nodes,
                                 const std::vector<std::array<int, 3>>& triangles);

/// Mesh quality and node spacing.
/// - q statistics over all triangles; p01Q is the 1st percentile by nearest rank (the value at
///   sorted position ceil(0.01 T) - 1, so at least 1% of the triangles have q <= p01Q).
/// - spacing: for every node the distance to its nearest other node, found with a uniform
///   cell grid (cells 1.5 mean triangle edge lengths wide, search grown shell by shell, so
///   the result is the exact nearest neighbour). When `nodeGroup` is empty the neighbour is
///   searched over all nodes (3D distance, what the relaxation sees: particles of all faces
///   interact); otherwise only among nodes with the same group value (e.g. the face index).
///   Nodes without any candidate neighbour are left out. Coincident nodes count as distance 0.
/// Triangles are not required to reference every node. Deterministic for any thread count.
/// @param nodes #N by 3 node positions
/// @param triangles #T by 3 node indices
/// @param nodeGroup empty, or #N group ids
QualityStats ComputeQuality(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<int>& nodeGroup = {});

/// Node spacing per group (issue 12): for every group of triangles (e.g. the joint index), the
/// nodes of its triangles, each one's distance to its nearest other node of the group divided by
/// `nodeSize` there (the local size), and the coefficient of variation (std / mean) of those
/// ratios; returns the median over the groups with at least 2 nodes (the lower middle one for an
/// even count), 0 when there is none. Deterministic.
/// @param triangleGroup #T group ids >= 0
/// @param nodeSize #N local sizes > 0
double JointSpacingVariation(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 3>>& triangles,
                             const std::vector<int>& triangleGroup, const std::vector<double>& nodeSize);

/// Distance from every node to its nearest other node (same group when `nodeGroup` is given),
/// -1 for a node with no candidate. See ComputeQuality. `cellSize` <= 0 picks one from the
/// bounding box and node count.
/// @return #N distances
std::vector<double> NearestNeighbourDistances(const std::vector<Vec3>& nodes,
                                              const std::vector<int>& nodeGroup = {}, double cellSize = 0.0);

}  // namespace jointmesh
