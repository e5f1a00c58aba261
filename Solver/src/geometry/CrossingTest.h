// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file CrossingTest.h
/// @brief One edge's step of the crossing-number point-in-polygon test.

#include "jointmesh/core/Types.h"

namespace jointmesh::detail {

enum class EdgeCrossing { None, Toggles, OnEdge };

/// What edge (a, b) does to the crossing number of q (a ray towards +x); q on the edge is
/// OnEdge. PlanarPolygon::Contains2d and PolygonLocator share it so they agree bit for bit.
inline EdgeCrossing CrossEdge(const Vec2& a, const Vec2& b, const Vec2& q) {
  const Vec2 ab = b - a;
  const Vec2 aq = q - a;
  const double cross = ab.x() * aq.y() - ab.y() * aq.x();
  if (cross == 0.0 && aq.dot(q - b) <= 0.0) return EdgeCrossing::OnEdge;
  if ((a.y() > q.y()) != (b.y() > q.y())) {
    const double x = a.x() + (q.y() - a.y()) * ab.x() / ab.y();
    if (q.x() < x) return EdgeCrossing::Toggles;
  }
  return EdgeCrossing::None;
}

}  // namespace jointmesh::detail
