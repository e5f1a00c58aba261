// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file WriteVolumeGmsh.h
/// @brief A volume mesh and its joint faces as a gmsh MSH 4.1 ASCII file.
///
/// What is written: `$MeshFormat 4.1 0 8`; `$PhysicalNames`: one 2D group per joint,
/// `joint_<id>` (tags 1..J in increasing joint id), and the 3D group `rock` (tag J + 1);
/// `$Entities`: one surface per joint (tags 1..J, in its joint's group) and one volume (tag 1, in
/// `rock`), without bounding entities; `$Nodes`: every node once (node i has tag i + 1), in the
/// volume's block; `$Elements`: the joint triangles (type 2, tags 1..F in the joint mesh's
/// order) per surface, then the tetrahedra (type 4, tags F + 1 ...).

#include "jointmesh/MeshResult.h"
#include "jointmesh/volume/MeshVolume.h"

#include <string>

namespace jointmesh {

/// Writes `volume` (from MeshVolume on `joints`) to `path`; throws JointMeshError when the file
/// cannot be written.
void WriteVolumeGmsh(const MeshResult& joints, const VolumeMesh& volume, const std::string& path);

}  // namespace jointmesh
