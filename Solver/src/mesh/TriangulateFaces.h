// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file TriangulateFaces.h
/// @brief Triangle meshes from nodes (Paper method): per-face 2D Delaunay with trimming of the
/// triangles that bridge outside the node cloud.

#include "core/Particles.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PlanarPolygon.h"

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
  /// Trimming. The Delaunay triangulation of a face's nodes covers their convex hull; paper-mode
  /// boundary particles drift in and out of the face polygon (E15 allows 10r in plane) and a few
  /// are thrown out of the node cloud, so the hull bridges concave stretches of the cloud and
  /// reaches out to outliers. The mesh follows the relaxed node cloud, not the polygon:
  ///
  /// Cloud rule (an alpha shape by edge length): a Delaunay triangle is "long" when one of its
  /// edges is longer than `cloudEdgeFactor * r`. Every long triangle reachable from the outside
  /// of the hull across the edges of long triangles is removed (a flood fill); the triangles whose
  /// three edges are all short are never removed, and neither are the long ones they enclose
  /// (a vacancy inside the packing), so a face never gets a hole and every boundary edge of the
  /// mesh is at most `cloudEdgeFactor * r`. A face whose short triangles form separate clusters
  /// keeps them all (each cluster a piece of the mesh; two may touch at a vertex). A node in no
  /// short triangle (an outlier more than the factor from its face's cloud, or a pair or chain of
  /// such nodes) is in no triangle: it is counted per face in TriangulationReport::isolated and
  /// MeshNetwork warns about it. 0 disables the rule: the triangles cover the convex hull.
  ///
  /// Default 3: relaxed neighbours are 1.9r-2.1r apart and an edge that skips a node is about
  /// 3.3r-4r. Measured on dfn128 (Paper, 67,996 relaxed nodes; docs/RELAXATION.md,
  /// "Triangulation"): at 3r mean q 0.9926, p01 q 0.83, no angle under 20 degrees, 1,192 nodes in
  /// no triangle (boundary rows pushed across an intersection line, loose small faces); at 3.5r
  /// and 4r the boundary slivers over inward-drifted nodes stay (p01 q 0.47), at 4r also the
  /// degenerate triangles of faces thinner than r.
  double cloudEdgeFactor = 3.0;
  /// Edge rule, off by default (0), after the cloud rule: a triangle whose exposed edge is longer
  /// than `maxBoundaryEdgeFactor * r` goes, boundary inward, except where that would pinch the
  /// mesh (see the angle rule); an ear goes only when both its exposed edges are long, and its apex
  /// node then leaves the mesh. Only useful with a cloud rule above it (e.g. cloud 4r, edge 3r, as
  /// the former default peel did at 3r); with the default cloud rule every boundary edge is already
  /// at most 3r.
  double maxBoundaryEdgeFactor = 0.0;
  /// Polygon rule, off by default: a boundary triangle whose centroid lies outside the face
  /// polygon by more than `maxCentroidOutsideFactor * r` goes. It removes the triangles that close
  /// a reflex corner of a concave face across the outside with short edges (at a 90 degree notch
  /// their centroid is about 0.9r out) when the boundary nodes stay close to the polygon (0.5 is
  /// right for nodes within 0.3r of it). In paper mode the relaxed boundary particles wander up to
  /// several r in and out (measured: -3.7r..+7.9r on two_joints), and the rule would peel the
  /// mesh off them (on dfn128 with 0.5: 8,571 of 67,996 nodes in no triangle), so it is off
  /// (negative) unless asked for.
  double maxCentroidOutsideFactor = -1.0;
  /// Angle rule, after the cloud rule: a triangle with one exposed edge goes when its angle
  /// opposite that edge exceeds this. Such a triangle closes the boundary over a node that drifted
  /// inward where the boundary gaps are short (1-2r, near corners and on short polygon edges: the
  /// cloud rule keeps it); in a packing a boundary edge faces an angle of about 60 degrees. A
  /// triangle whose removal would pinch the mesh (its opposite vertex already on the boundary) is
  /// kept, and ears are never removed by this rule, so no node leaves the mesh. 180 disables it.
  double maxBoundaryAngleDeg = 120.0;
  /// A radius per face (the Paper method's size field; #faces entries): the rules' r of face f
  /// is `faceRadius[f]`, so a small face of a graded run is trimmed at its own 3 r_f and not
  /// bridged by triangles up to 3 r_max long. Empty (the default): `particles.radius` for all.
  std::vector<double> faceRadius;
  int numberOfThreads = 0;  ///< OpenMP threads over faces; 0: the OpenMP default (all cores)
};

/// Nodes of one face left out of the mesh by the trimming (the cloud rule's outliers).
struct IsolatedNodes {
  int face = 0;           ///< face index
  std::size_t nodes = 0;  ///< how many
};

/// What TriangulateFaces did, summed over faces.
struct TriangulationReport {
  /// Triangles removed by the trimming rules.
  std::size_t trimmedTriangles = 0;
  /// Nodes in no triangle: duplicates, isolated nodes, nodes of degenerate faces.
  std::size_t unusedNodes = 0;
  /// Nodes at the same 2D position as an earlier node of their face.
  std::size_t duplicateNodes = 0;
  /// Faces with nodes but no triangle (fewer than 3 nodes, or all collinear).
  std::vector<int> degenerateFaces;
  /// Per face (increasing face index, faces with none left out): nodes that the trimming left out
  /// of the mesh (not duplicates, not on degenerate faces). With the default rules: the nodes in no
  /// Delaunay triangle of their face with all edges within cloudEdgeFactor * r.
  std::vector<IsolatedNodes> isolated;
};

/// Paper method (METHOD.md §5): triangulates each face's nodes in the face's own plane.
///
/// The nodes of face f are the particles with `particles.face[i] == f`. They are projected onto
/// `faces[f].plane` (its u, v frame), triangulated by 2D Delaunay (CGAL, exact predicates), the
/// triangles oriented counter-clockwise around `faces[f].plane.normal`, then trimmed by the rules
/// of TriangulationOptions with r = `particles.radius` (or the face's `faceRadius`). Paper-mode boundary
/// particles drift off the polygon edges, and the mesh follows the nodes: the polygon only serves for its
/// plane and the (opt-in) polygon rule. Faces of different joints meet without sharing nodes (the paper's
/// gap) and lie in different planes; faces of one joint are coplanar and are triangulated each on
/// its own, so where the relaxation lets their clouds overlap their triangles overlap too (the
/// triangulation does not look across faces; docs/RELAXATION.md, "Known limits"). Faces are
/// processed in parallel; the output lists the faces in order, each face's triangles sorted (each
/// rotated to start at its smallest node index, then lexicographically), so it is identical for
/// any thread count.
/// @param faces #F faces
/// @param particles nodes with face indices in [0, #F) and finite positions (throws JointMeshError otherwise)
/// @param options trimming and threads
/// @param mesh output triangles over the particle indices
TriangulationReport TriangulateFaces(const std::vector<PlanarPolygon>& faces, const Particles& particles,
                                     const TriangulationOptions& options, TriangleMesh& mesh);

}  // namespace jointmesh
