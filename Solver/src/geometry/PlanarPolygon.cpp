// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/geometry/PlanarPolygon.h"

#include "geometry/CrossingTest.h"
#include "geometry/Diameter.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointmesh {

Plane Plane::FromPointNormal(const Vec3& origin, const Vec3& normal) {
  Plane p;
  p.origin = origin;
  p.normal = normal.normalized();
  // Start u from the axis least aligned with the normal, so the frame is well conditioned.
  Eigen::Index axis = 0;
  p.normal.cwiseAbs().minCoeff(&axis);
  Vec3 e = Vec3::Zero();
  e[axis] = 1.0;
  p.u = (e - e.dot(p.normal) * p.normal).normalized();
  p.v = p.normal.cross(p.u);
  return p;
}

double SignedArea(const std::vector<Vec2>& pts) {
  double a = 0.0;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = pts[i];
    const Vec2& q = pts[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

PlanarPolygon PlanarPolygon::FromPlaneCoordinates(const Plane& plane, std::vector<Vec2> pts) {
  PlanarPolygon poly;
  poly.plane = plane;
  if (SignedArea(pts) < 0.0) std::reverse(pts.begin(), pts.end());
  poly.vertices2d = std::move(pts);
  poly.vertices.reserve(poly.vertices2d.size());
  for (const Vec2& q : poly.vertices2d) poly.vertices.push_back(plane.Lift(q));
  return poly;
}

double PlanarPolygon::Area() const { return SignedArea(vertices2d); }

double PlanarPolygon::Perimeter() const {
  double len = 0.0;
  for (std::size_t i = 0; i < Size(); ++i) len += (vertices2d[(i + 1) % Size()] - vertices2d[i]).norm();
  return len;
}

Vec3 PlanarPolygon::Centroid() const {
  // Area centroid by the shoelace decomposition, about the first vertex for accuracy.
  const Vec2 o = vertices2d.front();
  double a = 0.0;
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < Size(); ++i) {
    const Vec2 p = vertices2d[i] - o;
    const Vec2 q = vertices2d[(i + 1) % Size()] - o;
    const double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) < std::numeric_limits<double>::min()) return plane.Lift(o);
  return plane.Lift(o + c / (3.0 * a));
}

double PlanarPolygon::Diameter() const { return detail::PlanarDiameter(vertices, vertices2d); }

double PlanarPolygon::ShortestEdge() const {
  double e = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < Size(); ++i)
    e = std::min(e, (vertices2d[(i + 1) % Size()] - vertices2d[i]).norm());
  return e;
}

Box PlanarPolygon::Bounds() const {
  Box b = Box::Empty();
  for (const Vec3& p : vertices) b.Extend(p);
  return b;
}

bool PlanarPolygon::Contains2d(const Vec2& q) const {
  // Crossing number; a point on an edge counts as inside.
  bool inside = false;
  const std::size_t n = Size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const detail::EdgeCrossing c = detail::CrossEdge(vertices2d[i], vertices2d[j], q);
    if (c == detail::EdgeCrossing::OnEdge) return true;
    if (c == detail::EdgeCrossing::Toggles) inside = !inside;
  }
  return inside;
}

}  // namespace jointmesh
