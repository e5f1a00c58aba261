// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshJointInterior.h
/// @brief One joint's interior, from its 1D nodes to its final triangles (docs/CONFORMING.md
/// steps 3-6 and 8): count, seeding, relaxation, constrained Delaunay, smoothing, refinement,
/// star smoothing.

#include "conforming/JointContext.h"

#include <functional>

namespace jointmesh {

/// Interior nodes of one joint: seeding, relaxation with the 1D nodes fixed, clean-up,
/// constrained Delaunay triangulation of the joint's graph, smoothing, then FinishJoint (when
/// refinement or star smoothing is on). keepGoing() is asked during the relaxation; false
/// aborts it.
JointMesh MeshJointInterior(const JointContext& ctx, const std::function<bool()>& keepGoing);

/// One joint's final triangulation from its smoothed interior nodes (out.smoothed) and its
/// current 1D nodes (ctx.jn, which the shared splits may have changed): constrained Delaunay,
/// local refinement, quality smoothing. Fills out.interior, out.interiorOnBoundary,
/// out.triangles and out.requests (sorted, unique), and out.smoothTriangles (with split
/// passes). The constrained Delaunay triangulation starts from out.triangles by flips where they
/// still fit (RetriangulateConstrained): the smoothing's last triangles, or after a shared split
/// the earlier out.smoothTriangles renumbered (MeshConforming's SplitPasses).
void FinishJoint(const JointContext& ctx, JointMesh& out);

}  // namespace jointmesh
