// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshConforming.h
/// @brief The conforming method (issue 5, METHOD.md §6): every joint meshed whole on its planar
/// straight-line graph, with one node shared by all joints on every intersection segment.
///
/// Pipeline (docs/CONFORMING.md gives the reasoning and the measurements):
/// 1. DiscretizeGraphs: graph vertices of all joints matched in 3D (kNodeMatchTolerance), then
///    nodes along every graph edge, each edge discretised once in 3D and shared by every joint
///    that has it (1D nodes).
/// 2. Interior particles per joint, started on a hexagonal lattice, relaxed briefly with the 1D
///    nodes held fixed.
/// 3. Constrained Delaunay triangulation per joint, every graph edge (split at its 1D nodes) a
///    constraint, DistMesh-style smoothing.
/// 4. Local Delaunay refinement of the triangles under 20 degrees at small features: boundary
///    pieces of one joint split at once, shared pieces split in every joint that has them between
///    passes; then a quality smoothing of the free nodes on the final connectivity.

#include "jointmesh/MeshOptions.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <array>
#include <cstdint>
#include <vector>

namespace jointmesh {

/// The conforming pipeline on prepared geometry, at particle radius `radius`. Nodes: the 1D
/// nodes (once each) then every joint's interior nodes; nodeFace = joint index (lowest joint for
/// a shared node), triangleFace = joint index. Fills MeshResult::nodeOnIntersection and
/// MeshResult::intersections, and report.diagnostics with the geometry's and every small
/// feature. report.secondsGeometry: pair search + intersections + graphs + 1D (wall);
/// secondsSeed, secondsRelax, secondsTriangulate (with the smoothing): summed over joints, which
/// run in parallel (thread-seconds). Per-joint results do not depend on the thread count.
MeshResult MeshConforming(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                          const ProgressCallback& progress = {});

}  // namespace jointmesh
