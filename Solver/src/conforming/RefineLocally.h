// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file RefineLocally.h
/// @brief Local Delaunay refinement (Ruppert-like) of the thin triangles the 1D discretisation
/// leaves at small features (docs/CONFORMING.md step 6).

#include "conforming/JointContext.h"
#include "conforming/SmallFeatures.h"

#include <vector>

namespace jointmesh {

/// Per joint, its acute graph angles (AcuteAngle features, at least 0.5 degrees taken): the
/// apex in the joint's frame and the distance 2r / tan(theta) within which the wedge is narrower
/// than 2r. Refinement leaves those wedges alone.
std::vector<std::vector<AcuteWedge>> AcuteWedges(const NetworkGeometry& geometry,
                                                 const std::vector<SmallFeature>& features, double radius);
/// The same with each joint's own radius (the size field: radii[k] = h_k / 2).
std::vector<std::vector<AcuteWedge>> AcuteWedges(const NetworkGeometry& geometry,
                                                 const std::vector<SmallFeature>& features,
                                                 const std::vector<double>& radii);

/// Refines one joint's constrained triangulation (out.triangles over `pts`) for the triangles
/// with an angle under conf.refineAngleDeg. The circumcentre of each such triangle (worst first)
/// is inserted unless it encroaches a constraint piece (lies inside its diametral circle); an
/// encroached boundary piece that no other joint uses is split at its midpoint instead (the new
/// node belongs to this joint only), and an encroached shared piece (an intersection, or a
/// boundary piece another joint has too) cancels the insertion and, for a triangle under
/// conf.splitAngleDeg, is added to out.requests (MeshConforming splits it in every joint that
/// has it), so every shared 1D node, and every graph vertex, stays as it is here. Left alone:
/// the triangle at an acute angle of the graph (both its edges at the smallest angle are
/// constraints: no point inside the joint improves it) and circumcentres in an acute wedge
/// where it is narrower than 2r (ctx.acute). `pts`: the joint's 1D nodes then its interior
/// nodes (new nodes appended, out.interiorOnBoundary extended); out.triangles is
/// re-triangulated after every round that changed something, at most conf.refineRounds.
void RefineLocally(const JointContext& ctx, std::vector<Vec2>& pts, JointMesh& out);

}  // namespace jointmesh
