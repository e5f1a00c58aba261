// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/Geometry.h"

#include <cmath>

namespace jointmesh {

bool ClipToBox(const PlanarPolygon& polygon, const Box& box, PlanarPolygon& clipped) {
  // Sutherland-Hodgman against the six half-spaces, carrying 3D and plane coordinates together
  // so new vertices are interpolated consistently in both.
  std::vector<Vec3> p3 = polygon.vertices;
  std::vector<Vec2> p2 = polygon.vertices2d;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double bound = side == 0 ? box.lo[axis] : box.hi[axis];
      const double sign = side == 0 ? 1.0 : -1.0;  // inside when sign * (x - bound) >= 0
      std::vector<Vec3> o3;
      std::vector<Vec2> o2;
      const std::size_t n = p3.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        const double fi = sign * (p3[i][axis] - bound), fj = sign * (p3[j][axis] - bound);
        if (fi >= 0.0) o3.push_back(p3[i]), o2.push_back(p2[i]);
        if ((fi > 0.0 && fj < 0.0) || (fi < 0.0 && fj > 0.0)) {
          const double f = fi / (fi - fj);
          Vec3 q = p3[i] + f * (p3[j] - p3[i]);
          q[axis] = bound;  // exactly on the box face
          o3.push_back(q);
          o2.push_back(p2[i] + f * (p2[j] - p2[i]));
        }
      }
      p3 = std::move(o3);
      p2 = std::move(o2);
      if (p3.size() < 3) return false;
    }
  }
  // Drop repeated vertices (a vertex exactly on a box face is kept once).
  std::vector<Vec3> q3;
  std::vector<Vec2> q2;
  for (std::size_t i = 0; i < p3.size(); ++i) {
    if (!q3.empty() && p3[i] == q3.back()) continue;
    q3.push_back(p3[i]);
    q2.push_back(p2[i]);
  }
  while (q3.size() > 1 && q3.front() == q3.back()) q3.pop_back(), q2.pop_back();
  if (q3.size() < 3) return false;
  const double d = polygon.Diameter();
  if (SignedArea(q2) <= 1e-12 * d * d) return false;
  clipped.plane = polygon.plane;
  clipped.vertices = std::move(q3);
  clipped.vertices2d = std::move(q2);
  return true;
}

}  // namespace jointmesh
