// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume/FindCrossings.h"

#include "geometry/ExactPredicates.h"
#include "geometry/FindOverlappingBoxes.h"

#include <algorithm>

namespace jointmesh {
namespace {

using detail::Orient3d;

// True when segment pq passes through the interior of triangle abc (strictly on both sides of
// its plane and strictly inside its three edges).
bool SegmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const int op = Orient3d(a, b, c, p), oq = Orient3d(a, b, c, q);
  if (op == 0 || oq == 0 || op == oq) return false;
  const int s1 = Orient3d(p, q, a, b), s2 = Orient3d(p, q, b, c), s3 = Orient3d(p, q, c, a);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

}  // namespace

std::vector<std::array<int, 2>> FindCrossings(const std::vector<Vec3>& nodes,
                                              const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Box> boxes(triangles.size(), Box::Empty());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t]) boxes[t].Extend(nodes[static_cast<std::size_t>(v)]);
  std::vector<std::array<int, 2>> crossings;
  for (const auto& pair : FindOverlappingBoxes(boxes)) {
    const auto& s = triangles[static_cast<std::size_t>(pair[0])];
    const auto& t = triangles[static_cast<std::size_t>(pair[1])];
    int shared = 0;
    for (int u : s) shared += static_cast<int>(std::count(t.begin(), t.end(), u));
    if (shared >= 2) continue;
    bool cross = false;
    // Edge (i, i+1) of x against triangle y, skipping edges through a shared node.
    auto edgesOf = [&](const std::array<int, 3>& x, const std::array<int, 3>& y) {
      const Vec3 &a = nodes[static_cast<std::size_t>(y[0])], &b = nodes[static_cast<std::size_t>(y[1])],
                 &c = nodes[static_cast<std::size_t>(y[2])];
      for (std::size_t i = 0; i < 3 && !cross; ++i) {
        const int p = x[i], q = x[(i + 1) % 3];
        if (std::count(y.begin(), y.end(), p) || std::count(y.begin(), y.end(), q)) continue;
        cross = SegmentCrossesTriangle(nodes[static_cast<std::size_t>(p)], nodes[static_cast<std::size_t>(q)],
                                       a, b, c);
      }
    };
    edgesOf(s, t);
    if (!cross) edgesOf(t, s);
    if (cross) crossings.push_back(pair);
  }
  return crossings;
}

}  // namespace jointmesh
