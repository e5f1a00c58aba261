// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Segment.h
/// @brief Distance from a point to a segment, in 2D and 3D.

#include "jointmesh/core/Types.h"

#include <algorithm>

namespace jointmesh {

/// Distance from p to the segment [a, b] (a point when a == b).
inline double DistanceToSegment2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

/// Distance from p to the segment [a, b] in 3D; the parameter in [0, 1] of the nearest point in
/// `param` when given.
inline double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b, double* param = nullptr) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  if (param) *param = t;
  return (p - (a + t * d)).norm();
}

}  // namespace jointmesh
