// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/ClipPolygonToBox.h"

namespace jointmesh {
namespace {

/// Keeps the part of `in` where sign * (p[axis] - bound) <= 0.
std::vector<Vec3> ClipHalfSpace(const std::vector<Vec3>& in, int axis, double bound, double sign) {
  std::vector<Vec3> out;
  if (in.empty()) return out;
  out.reserve(in.size() + 2);
  const auto dist = [&](const Vec3& p) { return sign * (p[axis] - bound); };
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % in.size()];
    const double da = dist(a), db = dist(b);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double t = da / (da - db);
      Vec3 p = a + t * (b - a);
      p[axis] = bound;  // exactly on the face, whatever the rounding of t
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

std::vector<Vec3> ClipPolygonToBox(const std::vector<Vec3>& polygon, const Box& box, double mergeDistance) {
  std::vector<Vec3> p = polygon;
  for (int axis = 0; axis < 3 && !p.empty(); ++axis) {
    p = ClipHalfSpace(p, axis, box.lo[axis], -1.0);
    p = ClipHalfSpace(p, axis, box.hi[axis], +1.0);
  }
  std::vector<Vec3> out;
  out.reserve(p.size());
  for (const Vec3& q : p) {
    if (out.empty() || (q - out.back()).norm() > mergeDistance) out.push_back(q);
  }
  while (out.size() > 1 && (out.front() - out.back()).norm() <= mergeDistance) out.pop_back();
  if (out.size() < 3) out.clear();
  return out;
}

}  // namespace jointmesh
