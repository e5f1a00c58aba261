// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshPaper.h
/// @brief The Paper method (paper §2, METHOD.md §1-§5): the joints split into faces along their
/// intersections, each face filled with equal particles (E1-E4), relaxed (E5-E16) and
/// triangulated per face by Delaunay; faces that meet keep the paper's gap.

#include "jointmesh/MeshOptions.h"
#include "jointmesh/MeshResult.h"
#include "jointmesh/geometry/PrepareNetwork.h"

namespace jointmesh {

/// The Paper method on prepared geometry (at least one joint) at particle radius `radius`;
/// `maxDiameter` is E13's D_max of the input joints. Nodes are the particles in face order,
/// nodeFace and triangleFace index the split faces. report.secondsGeometry holds the splitting
/// only (MeshNetwork adds the preparation). Throws JointMeshError on input it cannot mesh; an
/// abort from `progress` returns the relaxed state without triangles (report.aborted).
/// `progress` is called at every relaxation check with detail::PaperProgress's fraction (the max
/// overlap's approach to the criterion within the phases' shares), then, unless aborted, at the
/// end of the relaxation and with 1 when done (those two answers are not heeded).
/// `jointRadius` (issue 12, the size field): one radius per prepared joint, given to each of its
/// faces (E1-E4, E13-E15 per face, contacts at 2 min(r_i, r_j)); empty = `radius` everywhere.
MeshResult MeshPaper(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                     double maxDiameter, const std::vector<double>& jointRadius = {},
                     const ProgressCallback& progress = {});

}  // namespace jointmesh
