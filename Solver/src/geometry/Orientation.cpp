// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/Orientation.h"

#include "core/Constants.h"

#include <Eigen/Geometry>

#include <cmath>

namespace jointmesh {
namespace {
using detail::kPi;
constexpr double kDeg = kPi / 180.0;
}  // namespace

Vec3 PoleFromDip(double dipDirection, double dip) {
  const double a = dipDirection * kDeg;
  const double d = dip * kDeg;
  return {std::sin(d) * std::sin(a), std::sin(d) * std::cos(a), std::cos(d)};
}

void DipFromPole(const Vec3& normal, double& dipDirection, double& dip) {
  Vec3 n = normal.normalized();
  if (n.z() < 0) n = -n;
  dip = std::atan2(std::hypot(n.x(), n.y()), n.z()) / kDeg;
  // The horizontal projection of the upward pole points down-dip: azimuth = atan2(east, north).
  dipDirection = (n.x() == 0 && n.y() == 0) ? 0.0 : std::atan2(n.x(), n.y()) / kDeg;
  if (dipDirection < 0) dipDirection += 360.0;
  if (dipDirection >= 360.0) dipDirection -= 360.0;
}

void DipFrame(const Vec3& pole, Vec3& downDip, Vec3& strike) {
  const Vec3 n = pole.z() < 0 ? Vec3(-pole) : pole;
  const double h = std::hypot(n.x(), n.y());
  // Steepest descent: (cos d sin a, cos d cos a, -sin d), with sin d = h and cos d = n.z.
  Vec3 horizontal = h > 0 ? Vec3(n.x() / h, n.y() / h, 0.0) : Vec3(0.0, 1.0, 0.0);
  downDip = Vec3(n.z() * horizontal.x(), n.z() * horizontal.y(), -h).normalized();
  strike = n.cross(downDip).normalized();
}

std::vector<Vec3> EllipsePolygon(const Vec3& centre, const Vec3& pole, double alongDip, double alongStrike,
                                 int n) {
  Vec3 downDip, strike;
  DipFrame(pole, downDip, strike);
  std::vector<Vec3> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n;
    v.push_back(centre + alongDip * std::cos(t) * downDip + alongStrike * std::sin(t) * strike);
  }
  return v;
}

std::vector<Vec3> RectanglePolygon(const Vec3& centre, const Vec3& pole, double halfDip, double halfStrike) {
  Vec3 downDip, strike;
  DipFrame(pole, downDip, strike);
  const Vec3 a = halfDip * downDip;
  const Vec3 b = halfStrike * strike;
  return {centre + a - b, centre + a + b, centre - a + b, centre - a - b};
}

}  // namespace jointmesh
