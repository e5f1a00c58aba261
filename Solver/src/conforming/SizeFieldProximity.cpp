// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SizeFieldProximity.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace jointmesh {

double DistanceToPolygon(const Vec3& p, const PlanarPolygon& polygon) {
  if (polygon.Contains2d(polygon.plane.Project(p))) return std::abs(polygon.plane.SignedDistance(p));
  double best = INFINITY;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 &a = polygon.vertices[i], &b = polygon.vertices[(i + 1) % n];
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

std::vector<std::vector<SizeSource>> ProximitySources(const NetworkGeometry& geometry,
                                                      const std::vector<double>& radii,
                                                      const SizeFieldOptions& field) {
  const std::size_t n = geometry.joints.size();
  std::vector<std::vector<SizeSource>> sources(n);
  if (!field.proximity) return sources;
  const double cosMax = std::cos(field.proximityAngleDeg * M_PI / 180.0);
  // Joints that touch or cross: between them, next to the line, the gap closes at their angle
  // whatever the size (refining there made more flat tetrahedra on dfn128, not fewer).
  std::set<std::pair<std::size_t, std::size_t>> touching;
  for (const IntersectionSegment& s : geometry.segments) {
    touching.emplace(static_cast<std::size_t>(s.jointA), static_cast<std::size_t>(s.jointB));
    touching.emplace(static_cast<std::size_t>(s.jointB), static_cast<std::size_t>(s.jointA));
  }
  std::vector<Box> bounds;
  for (const ValidJoint& j : geometry.joints) bounds.push_back(j.polygon.Bounds());
    // Per joint independent (each writes its own list), so the result does not depend on threads.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t j = 0; j < n; ++j) {
    const PlanarPolygon& pj = geometry.joints[j].polygon;
    const double h = 2 * radii[j];
    Box reach = bounds[j];
    reach.lo.array() -= h;
    reach.hi.array() += h;
    std::vector<std::size_t> near;
    for (std::size_t k = 0; k < n; ++k)
      if (k != j && reach.Overlaps(bounds[k]) && !touching.count({j, k}) &&
          std::abs(pj.plane.normal.dot(geometry.joints[k].polygon.plane.normal)) >= cosMax)
        near.push_back(k);
    if (near.empty()) continue;
    Vec2 lo = pj.vertices2d.front(), hi = lo;
    for (const Vec2& q : pj.vertices2d) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    const double step = 0.5 * h;
    for (double y = lo.y() + 0.5 * step; y < hi.y(); y += step)
      for (double x = lo.x() + 0.5 * step; x < hi.x(); x += step) {
        const Vec2 q(x, y);
        if (!pj.Contains2d(q)) continue;
        const Vec3 p = pj.plane.Lift(q);
        double d = INFINITY;
        for (std::size_t k : near) d = std::min(d, DistanceToPolygon(p, geometry.joints[k].polygon));
        const double size = std::max(d, field.proximityMinimum * h);
        if (size < 0.99 * h) sources[j].push_back({size, q});
      }
  }
  return sources;
}

}  // namespace jointmesh
