// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file PlanarPolygon.h
/// @brief A polygon lying exactly in a plane, with 2D coordinates in that plane.

#include "jointmesh/core/Types.h"

#include <vector>

namespace jointmesh {

/// A plane with an orthonormal frame: `x = origin + s u + t v`, normal `n = u x v`.
struct Plane {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 u = Vec3::UnitX();
  Vec3 v = Vec3::UnitY();

  /// A frame for the plane through `origin` with unit normal `normal` (u, v chosen stably).
  static Plane FromPointNormal(const Vec3& origin, const Vec3& normal);
  Vec2 Project(const Vec3& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
  Vec3 Lift(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
  double SignedDistance(const Vec3& p) const { return (p - origin).dot(normal); }
};

/// A planar polygon: 3D vertices on the plane and their 2D coordinates, counter-clockwise
/// around `plane.normal`.
struct PlanarPolygon {
  Plane plane;
  std::vector<Vec3> vertices;    ///< #V by 3, on the plane
  std::vector<Vec2> vertices2d;  ///< #V by 2, plane.Project(vertices[i]), counter-clockwise

  /// Builds from 2D coordinates in `plane`, lifting them to 3D.
  static PlanarPolygon FromPlaneCoordinates(const Plane& plane, std::vector<Vec2> pts);

  std::size_t Size() const { return vertices.size(); }
  double Area() const;  ///< > 0 (counter-clockwise)
  double Perimeter() const;
  Vec3 Centroid() const;    ///< area centroid
  double Diameter() const;  ///< longest distance between two vertices (the paper's D), O(n log n)
  double ShortestEdge() const;
  Box Bounds() const;
  /// Point in polygon, in plane coordinates; points on the boundary count as inside.
  bool Contains2d(const Vec2& q) const;
};

/// Signed area of a 2D polygon (positive when counter-clockwise).
double SignedArea(const std::vector<Vec2>& pts);

}  // namespace jointmesh
