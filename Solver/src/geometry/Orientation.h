// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Orientation.h
/// @brief Joint orientations as dip direction and dip, and the polygons that stand for disks.
///
/// Convention (geology's, used by every input of the project): x east, y north, z up; the dip
/// direction `a` is the azimuth of the steepest descent, clockwise from north, in [0, 360); the dip
/// `d` in [0, 90] is the angle below the horizontal. The upward unit normal (pole) is
/// `(sin d sin a, sin d cos a, cos d)`. Angles are in degrees.

#include "jointmesh/core/Types.h"

#include <vector>

namespace jointmesh {

/// The upward unit normal of a plane of dip direction `dipDirection` and dip `dip` (degrees).
Vec3 PoleFromDip(double dipDirection, double dip);

/// Dip direction in [0, 360) and dip in [0, 90] (degrees) of a plane of normal `normal` (any
/// length > 0, either sense). A horizontal plane gets dip direction 0.
void DipFromPole(const Vec3& normal, double& dipDirection, double& dip);

/// The in-plane frame of a plane of upward unit normal `pole`: `downDip`, the unit vector of
/// steepest descent (for a horizontal plane, north), and `strike = pole x downDip`, horizontal, so
/// that (downDip, strike, pole) is right-handed.
void DipFrame(const Vec3& pole, Vec3& downDip, Vec3& strike);

/// A polygon of `n` vertices (>= 3) inscribed in the ellipse of centre `centre`, semi-axis
/// `alongDip` in the down-dip direction and `alongStrike` in the strike direction, in the plane of
/// upward unit normal `pole`. Vertex k is at angle 2 pi k / n from the down-dip direction, turning
/// toward the strike direction, i.e. counter-clockwise seen from above (around the pole): vertex 0
/// lies down-dip of the centre. A disk of radius r is `EllipsePolygon(c, pole, r, r, n)`; every
/// vertex is then at distance r from the centre. Returns #n by 3 vertices.
std::vector<Vec3> EllipsePolygon(const Vec3& centre, const Vec3& pole, double alongDip, double alongStrike,
                                 int n);

/// The rectangle of centre `centre`, half-length `halfStrike` along strike and `halfDip` along the
/// dip direction, counter-clockwise around `pole`, starting at the down-dip, strike-negative corner.
/// Returns #4 by 3 vertices.
std::vector<Vec3> RectanglePolygon(const Vec3& centre, const Vec3& pole, double halfDip, double halfStrike);

}  // namespace jointmesh
