// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ExactPredicates.h
/// @brief Internal: exact orientation tests on double coordinates (CGAL's filtered exact
/// predicates behind a plain interface, so CGAL stays in ExactPredicates.cpp).

#include "jointmesh/core/Types.h"

namespace jointmesh::detail {

/// Sign (-1, 0, +1) of det[b - a, c - a, d - a] = ((b - a) x (c - a)) . (d - a), exactly.
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Sign (-1, 0, +1) of (b - a) x (c - a), exactly: +1 when c is left of the line a -> b.
int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace jointmesh::detail
