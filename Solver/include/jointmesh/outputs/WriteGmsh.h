// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file WriteGmsh.h
/// @brief A MeshResult as a gmsh MSH 4.1 file (ASCII or binary), and the CSV of its physical
/// groups.
///
/// What is written (gmsh reads it with `gmsh.open`, or `Merge "x.msh";`):
/// - `$MeshFormat 4.1 0 8` (ASCII) or `4.1 1 8` (GmshOptions::binary).
/// - `$PhysicalNames`: one 2D group per joint (`joint_<id>`, tags 1..J) or per set (`set_<id>`,
///   tags 1..S), in increasing id order; then one 1D group per pair of intersecting joints,
///   `intersection_<a>_<b>` with a < b, numbered after the 2D groups, so that a physical tag names
///   one group of the file whatever its dimension. Listed by dimension (1D first), as gmsh does.
/// - `$Entities`: no points; one curve per intersection line of MeshResult::intersections (with
///   at least two nodes), tags 1..C in the order of that list, each in its pair's 1D group; one
///   surface per joint (tags 1..J in increasing joint id, also when grouping by set), in its
///   joint's or set's 2D group. Bounding boxes are those of the entity's nodes; no entity lists
///   bounding entities (the intersection curves are embedded in the joints, not their boundary).
/// - `$Nodes`: node i of the result has tag i + 1. Every node is written once, in the block of the
///   first entity whose elements use it, entities taken in gmsh's order (curves, then surfaces,
///   each by tag): a node on an intersection sits in that curve's block (gmsh classifies a node of
///   an embedded curve so), the others in their joint's surface block. A node no element uses
///   goes to its joint's surface (MeshResult::nodeJointId). Blocks without nodes are left out.
/// - `$Elements`: 2-node lines (type 1) per curve, tags T + 1 ... in the order of the curves and
///   their nodes; 3-node triangles (type 2) per surface, triangle i of the result with tag i + 1.
///
/// Joint properties (set, aperture, transmissivity, ...) are not part of the MSH format: the
/// CSV of WriteGmshGroupsCsv maps each physical tag to its joints, to join them by.

#include "jointmesh/MeshResult.h"

#include <iosfwd>
#include <string>

namespace jointmesh {

/// How the triangles are put in physical groups.
struct GmshOptions {
  enum class Grouping {
    Joint,  ///< one 2D physical group per joint, `joint_<JointId>` (default)
    Set     ///< one 2D physical group per set, `set_<SetId>`
  };
  Grouping grouping = Grouping::Joint;
  /// MSH 4.1 binary (`4.1 1 8`): the same sections with their numbers as raw size_t (8 bytes),
  /// int and double in this machine's byte order (gmsh reads either order); $PhysicalNames
  /// stays ASCII, as the format says. Default false (ASCII).
  bool binary = false;
};

/// Writes @p mesh as MSH 4.1 (ASCII unless options.binary). Throws JointMeshError if the result is
/// inconsistent (array lengths, node indices out of range, nodes but no triangles).
/// @param mesh nodes (#N by 3), triangles (#T by 3) with triangleJointId and triangleSetId (#T),
///   nodeJointId (#N, or empty), intersections as node chains
void WriteGmsh(const MeshResult& mesh, const GmshOptions& options, std::ostream& out);

/// Same, to a file; throws JointMeshError naming the file if it cannot be written.
void WriteGmsh(const MeshResult& mesh, const GmshOptions& options, const std::string& path);

/// The 2D physical groups of WriteGmsh as CSV, header `tag,name,joint_id,set_id`, one line per
/// joint in increasing joint id: its group's physical tag and name, its JointId and SetId (when
/// grouping by set, a tag has one line per joint of its set). The 1D groups are not listed: their
/// names carry their two joint ids.
void WriteGmshGroupsCsv(const MeshResult& mesh, const GmshOptions& options, std::ostream& out);

/// Same, to a file (e.g. `x.msh.csv` or `x_groups.csv` beside `x.msh`).
void WriteGmshGroupsCsv(const MeshResult& mesh, const GmshOptions& options, const std::string& path);

}  // namespace jointmesh
