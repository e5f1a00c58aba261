// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/volume/MeshVolume.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace jointmesh {

std::array<double, 2> TetQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const std::array<Vec3, 4> p{a, b, c, d};
  // Outward-independent face normals: the dihedral angle at edge (i, j) is pi minus the angle
  // between the outward normals of the two faces sharing it.
  std::array<Vec3, 4> n;  // n[k]: normal of the face opposite vertex k, pointing away from it
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3& x = p[(k + 1) % 4];
    const Vec3& y = p[(k + 2) % 4];
    const Vec3& z = p[(k + 3) % 4];
    Vec3 m = (y - x).cross(z - x);
    if (m.dot(p[k] - x) > 0) m = -m;
    n[k] = m.normalized();
  }
  double minDihedral = M_PI;
  double shortest = 1e300;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      // Edge (i, j) is shared by the faces opposite the two other vertices k, l.
      std::size_t k = 0;
      while (k == i || k == j) ++k;
      std::size_t l = 6 - i - j - k;
      const double cosine = std::clamp(-n[k].dot(n[l]), -1.0, 1.0);
      minDihedral = std::min(minDihedral, std::acos(cosine));
      shortest = std::min(shortest, (p[i] - p[j]).norm());
    }
  // Circumcentre: solve 2 (p_i - a) . x = |p_i - a|^2 for x = centre - a.
  Eigen::Matrix3d m;
  Vec3 rhs;
  for (int r = 0; r < 3; ++r) {
    const Vec3 e = p[static_cast<std::size_t>(r + 1)] - a;
    m.row(r) = 2.0 * e.transpose();
    rhs[r] = e.squaredNorm();
  }
  const double radius = m.fullPivLu().solve(rhs).norm();
  return {minDihedral * 180.0 / M_PI, radius / shortest};
}

}  // namespace jointmesh
