// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/ClipToBox.h"

#include "geometry/ClipPolygonToBox.h"
#include "jointmesh/geometry/PrepareNetwork.h"

namespace jointmesh {

bool ClipToBox(const PlanarPolygon& polygon, const Box& box, PlanarPolygon& clipped) {
  // One Sutherland-Hodgman implementation (ClipPolygonToBox); its new vertices lie on the polygon's
  // edges, so projecting them onto the polygon's own plane gives the plane coordinates.
  std::vector<Vec3> vertices = ClipPolygonToBox(polygon.vertices, box);
  if (vertices.size() < 3) return false;
  std::vector<Vec2> vertices2d;
  vertices2d.reserve(vertices.size());
  for (const Vec3& p : vertices) vertices2d.push_back(polygon.plane.Project(p));
  const double d = polygon.Diameter();
  if (SignedArea(vertices2d) <= 1e-12 * d * d) return false;
  clipped.plane = polygon.plane;
  clipped.vertices = std::move(vertices);
  clipped.vertices2d = std::move(vertices2d);
  return true;
}

}  // namespace jointmesh
