// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SizeFieldProximity.h
/// @brief The size field's proximity sources (issue 14): where two nearly parallel joints come
/// closer than the spacing, the size drops to their distance, so the tetrahedra that bridge the
/// gap in the volume mesh are not flat.

#include "jointmesh/MeshOptions.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <vector>

namespace jointmesh {

/// A point of a joint's plane (2D, the joint's frame) with a size below the spacing.
struct SizeSource {
  double size = 0.0;
  Vec2 at = Vec2::Zero();
};

/// Per joint of `geometry`: on a lattice of step h_j / 2 over the joint (h_j = 2 radii[j]), every
/// point whose distance d to another joint less than `field.proximityAngleDeg` from this one's
/// plane, and not touching or crossing it (no intersection segment between them), is below h_j
/// becomes a source of size max(d, field.proximityMinimum * h_j). Empty lists when
/// `field.proximity` is off. The distance is to the other polygon (inside it: to its plane;
/// outside: to its nearest edge).
std::vector<std::vector<SizeSource>> ProximitySources(const NetworkGeometry& geometry,
                                                      const std::vector<double>& radii,
                                                      const SizeFieldOptions& field);

/// Distance from p to the polygon (a point of the polygon, interior included).
double DistanceToPolygon(const Vec3& p, const PlanarPolygon& polygon);

}  // namespace jointmesh
