// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit of the geometry core that includes CGAL.
#include "geometry/ExactPredicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace jointmesh::detail {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
Kernel::Point_3 P3(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
Kernel::Point_2 P2(const Vec2& p) { return {p.x(), p.y()}; }
}  // namespace

int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // CGAL::orientation(p, q, r, s) is the sign of det[q - p, r - p, s - p].
  return static_cast<int>(CGAL::orientation(P3(a), P3(b), P3(c), P3(d)));
}

int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return static_cast<int>(CGAL::orientation(P2(a), P2(b), P2(c)));
}

}  // namespace jointmesh::detail
