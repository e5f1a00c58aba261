// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshNetwork.h
/// @brief The one entry point of the solver: a joint network and options in, nodes, triangles
/// and a run report out.

#include "jointmesh/MeshOptions.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/core/Types.h"

namespace jointmesh {

/// Meshes a network. Throws JointMeshError (naming the joint) on input it cannot mesh;
/// an abort from `progress` returns the state reached with report.aborted set.
MeshResult MeshNetwork(const JointNetwork& network, const MeshOptions& options,
                       const ProgressCallback& progress = {});

/// The resource guard's estimate of the nodes a run at radius r makes on the prepared joints:
/// the sum over joints of S / (pi r^2) + P / (2 r) (area S, perimeter P).
double EstimateNumberOfNodes(const NetworkGeometry& geometry, double r);

/// E1: D_max / 60 rounded down to one significant digit (0.1273 -> 0.1).
double AutomaticRadius(double dMax);

}  // namespace jointmesh
