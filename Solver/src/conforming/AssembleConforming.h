// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file AssembleConforming.h
/// @brief The conforming method's MeshResult from the 1D nodes and every joint's interior mesh.

#include "conforming/DiscretizeGraphs.h"
#include "conforming/JointContext.h"
#include "jointmesh/MeshOptions.h"
#include "jointmesh/MeshResult.h"

#include <cstddef>
#include <vector>

namespace jointmesh {

/// Global numbering: the 1D nodes once each (nodeFace the lowest joint having the node), then
/// per joint its interior nodes; every joint's triangles in global ids, the intersection
/// polylines. The report gets the
/// per-joint relaxation outcomes (an Info diagnostic for every joint whose relaxation did not
/// converge, and `converged` false), each joint's diagnostics, the summed thread-seconds and one
/// summary line; `sharedSplits` is the number of shared pieces split between passes. Every
/// joint's JointMesh is released (left empty) once it is in the result, to keep the peak memory
/// low.
void AssembleConforming(const NetworkGeometry& geometry, const Discretization1D& d,
                        std::vector<JointMesh>& meshes, const MeshOptions& options, std::size_t sharedSplits,
                        MeshResult& result);

/// The triangles' radius ratios (MeshResult::triangleQuality) and the report's quality figures,
/// once the nodes and triangles are assembled. Separate from AssembleConforming so that it can
/// run after the 1D discretisation's memory is released (its working lists are the run's peak).
void AddQuality(const MeshOptions& options, MeshResult& result);

}  // namespace jointmesh
