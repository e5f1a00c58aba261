// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SmoothInterior.h
/// @brief DistMesh-style smoothing of one joint's interior nodes on its constrained Delaunay
/// edges, re-triangulated when the nodes have drifted (docs/CONFORMING.md step 5).

#include "conforming/ConstraintGrid.h"
#include "conforming/JointContext.h"
#include "conforming/SizeField.h"

#include <array>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// The distinct edges {a < b} of the triangles, sorted lexicographically (what sorting every
/// triangle side and removing duplicates gives), by buckets of the smaller end: linear, where a
/// sort of the 3 #T sides was a noticeable part of the smoothing on a million nodes.
/// @param tris #T by 3 indices into [0, nNodes)
/// @param edges output #E by 2
void UniqueEdges(const std::vector<std::array<int, 3>>& tris, std::size_t nNodes,
                 std::vector<std::array<int, 2>>& edges);

/// Repulsive springs on the Delaunay edges (out.triangles, over nodes.pts) toward smoothingScale
/// times the local size (scaled so the springs' mean rest length matches the edges: the nodes
/// spread to fill the joint), moving the unpinned interior nodes by smoothingStep times their
/// force; a move is refused when it would leave the joint or come closer than the clearance to
/// a constraint piece. Re-triangulated once some node has drifted smoothingRetriangulate r since
/// the last triangulation; stops after a sweep moving no node smoothingTolerance r (the last
/// triangulation is left to FinishJoint when it runs). Fills out.sweeps, out.triangulations,
/// out.secondsSmooth and out.interior; nothing without sweeps or interior nodes.
void SmoothInterior(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                    JointNodes2D& nodes, JointMesh& out);

}  // namespace jointmesh
