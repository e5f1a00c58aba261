// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Triangulation.h
/// @brief Triangle meshes from nodes: per-face 2D Delaunay with trimming of the triangles that
/// bridge outside the node cloud (Paper method), and the constrained Delaunay triangulation of a
/// planar straight-line graph inside its boundary (Conforming method).

#include "jointmesh/Particles.h"
#include "jointmesh/PlanarPolygon.h"
#include "jointmesh/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// Triangles over a node set: `triangles[t]` are node indices, counter-clockwise around the
/// normal of the face `face[t]`.
struct TriangleMesh {
  std::vector<std::array<int, 3>> triangles;  ///< #T by 3 node (particle) indices
  std::vector<int> face;                      ///< #T face index of each triangle
};

struct TriangulationOptions {
  /// Trimming rule. The Delaunay triangulation of a face's nodes covers their convex hull, so
  /// thin triangles close its boundary over nodes that drifted inward, and large ones bridge a
  /// concave part of the face. Triangles are peeled from the hull inward: a triangle with an edge
  /// on the current boundary longer than `maxBoundaryEdgeFactor * 2r` is removed, unless that
  /// would pinch the mesh (its third vertex is already on the boundary while its other two edges
  /// are interior). Only triangles that touch the outside are ever removed, so no hole opens
  /// inside the node cloud and each face stays one simply connected piece (when its node cloud
  /// is). Adjacent nodes of a relaxed packing are about 1.9r-2.1r apart; an edge that skips one
  /// boundary node is at least about 3.3r, hence the default 1.5 (3r). 0 disables trimming: the
  /// triangles then cover the convex hull of each face's nodes.
  double maxBoundaryEdgeFactor = 1.5;
  /// Second peeling rule, for concave faces: a triangle on the current boundary whose centroid
  /// lies outside the face polygon by more than `maxCentroidOutsideFactor * r` is removed (same
  /// pinch guard). It removes the triangles that close a reflex corner across the outside with
  /// short edges (at a 90 degree notch their centroid is about 0.9r outside), while the slivers
  /// of boundary nodes drifting up to 0.3r out of a straight edge stay (centroid <= 0.3r out).
  /// A negative value disables it (the polygon is then used for its plane only).
  double maxCentroidOutsideFactor = 0.5;
  /// Third peeling rule, for short edges: a triangle with one edge on the current boundary is
  /// removed when its angle opposite that edge exceeds this (same pinch guard). Such a triangle
  /// closes the boundary over a node that drifted inward (two consecutive boundary gaps of 1-2r
  /// bridged by an edge shorter than the edge rule's 3r, as near corners and on short polygon
  /// edges); in a packing a boundary edge faces an angle of about 60 degrees. 180 disables it.
  double maxBoundaryAngleDeg = 120.0;
  int numberOfThreads = 0;  ///< OpenMP threads over faces; 0: the OpenMP default (all cores)
};

/// What TriangulateFaces did, summed over faces.
struct TriangulationReport {
  std::size_t trimmedTriangles = 0;  ///< triangles removed by the trimming rule
  std::size_t unusedNodes = 0;  ///< nodes in no triangle (duplicates, peeled-off outliers, degenerate faces)
  std::size_t duplicateNodes = 0;    ///< nodes at the same 2D position as an earlier node of their face
  std::vector<int> degenerateFaces;  ///< faces with nodes but no triangle (fewer than 3 nodes, or collinear)
};

/// Paper method (METHOD.md §5): triangulates each face's nodes in the face's own plane.
///
/// The nodes of face f are the particles with `particles.face[i] == f`. They are projected onto
/// `faces[f].plane` (its u, v frame), triangulated by 2D Delaunay (CGAL, exact predicates), the
/// triangles oriented counter-clockwise around `faces[f].plane.normal`, then trimmed by the rules
/// of TriangulationOptions with r = `particles.radius`. Paper-mode boundary particles drift off
/// the polygon edges, and the mesh follows the nodes: the polygon only serves for its plane and
/// the centroid rule. Faces are processed in parallel; the output lists the faces in order,
/// each face's triangles sorted (each rotated to start at its smallest node index, then
/// lexicographically), so it is identical for any thread count.
/// @param faces #F faces
/// @param particles nodes with face indices in [0, #F) (throws JointMeshError otherwise)
/// @param options trimming and threads
/// @param mesh output triangles over the particle indices
TriangulationReport TriangulateFaces(const std::vector<PlanarPolygon>& faces, const Particles& particles,
                                     const TriangulationOptions& options, TriangleMesh& mesh);

/// What TriangulateConstrained found in its input.
struct ConstrainedReport {
  std::size_t duplicatePoints = 0;  ///< points equal to an earlier point (triangles use the earlier index)
  std::size_t splitConstraints =
      0;  ///< constraint edges passing through another input point: present as a chain of mesh edges
  std::size_t constraintsOutside =
      0;                         ///< inner constraint edges with no triangle of the domain on either side
  std::size_t unusedPoints = 0;  ///< points in no output triangle: outside the domain, or duplicates
};

/// Conforming method (issue 5): constrained Delaunay triangulation of a planar straight-line
/// graph, keeping only the triangles inside the domain bounded by `boundaryEdges`.
///
/// Every boundary and inner edge is a constraint, so it is a mesh edge of the result (or, if an
/// input point lies exactly on it, a chain of collinear mesh edges through that point). The
/// domain is marked by nesting level: the faces reached from the unbounded outside without
/// crossing a boundary edge have level 0, crossing one boundary edge adds one; faces of odd
/// level are kept. Inner edges do not change the level, so a joint's intersection segments,
/// T-junctions and triple points may be given as inner edges, and a hole as an inner boundary
/// loop. Constraints may share end points but must not cross or overlap each other (throws
/// JointMeshError naming the offending edge index). Triangles are counter-clockwise, each
/// rotated to start at its smallest index, sorted lexicographically.
/// @param points #P by 2 point coordinates
/// @param boundaryEdges #B by 2 point indices: closed loop(s) bounding the domain, any order and orientation
/// @param innerEdges #I by 2 point indices: constraints inside the domain
/// @param triangles output #T by 3 point indices
ConstrainedReport TriangulateConstrained(const std::vector<Vec2>& points,
                                         const std::vector<std::array<int, 2>>& boundaryEdges,
                                         const std::vector<std::array<int, 2>>& innerEdges,
                                         std::vector<std::array<int, 3>>& triangles);

}  // namespace jointmesh
