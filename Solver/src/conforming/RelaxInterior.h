// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RelaxInterior.h
/// @brief One joint's interior particles relaxed alone, its 1D nodes fixed, then the clean-up
/// of the particles pushed out (docs/CONFORMING.md step 3).

#include "conforming/ConstraintGrid.h"
#include "conforming/JointContext.h"
#include "conforming/SeedInterior.h"
#include "conforming/SizeField.h"
#include "jointmesh/relax/RelaxOptions.h"

#include <functional>
#include <vector>

namespace jointmesh {

/// The relaxer's settings for one joint of the conforming method: `relaxSteps` steps at most,
/// one thread (joints run in parallel), FIRE as on the paper path when asked.
RelaxOptions ConformingRelaxOptions(const MeshOptions& options, const ConformingOptions& conf, int relaxSteps,
                                    double dMax);

/// Relaxes the joint's seeded particles (seeds.pts from n1 on, moved in place) with its 1D nodes
/// and the pinned or refined particles (the relaxer knows one radius) held fixed: particles of
/// different joints never interact (docs/CONFORMING.md). Stops early on the stall criterion or
/// when keepGoing() says so. Fills out.relax and out.stalled; nothing when no particle was seeded
/// or the step limit is 0.
void RelaxInterior(const JointContext& ctx, const std::vector<char>& onJointBoundary,
                   const std::function<bool()>& keepGoing, Seeds& seeds, JointMesh& out);

/// The nodes that go on: the 1D nodes, the pinned ones, and the particles still inside the joint
/// and at least the clearance (edgeClearance times half the local size) from every constraint
/// piece; out.removed counts the others, out.interior gets the kept interior nodes.
JointNodes2D KeepInside(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                        const Seeds& seeds, JointMesh& out);

}  // namespace jointmesh
