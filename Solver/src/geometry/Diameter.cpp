// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/Diameter.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace jointmesh::detail {
namespace {

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Indices of the convex hull of p, counter-clockwise, without collinear points (Andrew).
std::vector<std::size_t> Hull(const std::vector<Vec2>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  std::vector<std::size_t> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i : order) {  // lower hull
    while (k >= 2 && Cross(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0.0) --k;
    h[k++] = i;
  }
  for (std::size_t t = order.size() - 1, lower = k + 1; t-- > 0;) {  // upper hull
    const std::size_t i = order[t];
    while (k >= lower && Cross(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0.0) --k;
    h[k++] = i;
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

// The first pair (i, j), i < j, of the largest squared distance.
std::pair<std::size_t, std::size_t> BruteForce(const std::vector<Vec3>& p) {
  std::pair<std::size_t, std::size_t> pair{0, p.size() > 1 ? 1 : 0};
  double best = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = (p[i] - p[j]).squaredNorm();
      if (d > best) best = d, pair = {i, j};
    }
  return pair;
}

}  // namespace

std::pair<std::size_t, std::size_t> FarthestPair(const std::vector<Vec3>& p3, const std::vector<Vec2>& p2) {
  if (p3.size() <= 64 || p2.size() != p3.size()) return BruteForce(p3);
  const std::vector<std::size_t> h = Hull(p2);
  const std::size_t m = h.size();
  std::pair<std::size_t, std::size_t> pair{0, 1};
  double best = -1.0;
  auto consider = [&](std::size_t a, std::size_t b) {
    const double d = (p3[a] - p3[b]).squaredNorm();
    if (d > best) best = d, pair = {std::min(a, b), std::max(a, b)};
  };
  if (m < 3) {
    // All points on a line in the plane: the farthest pair has a hull end in it.
    for (std::size_t a : h)
      for (std::size_t q = 0; q < p3.size(); ++q) consider(a, q);
    return pair;
  }
  std::size_t j = 1;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t ni = (i + 1) % m;
    // Advance j while the next hull point is farther from the line of edge (i, ni).
    while (Cross(p2[h[i]], p2[h[ni]], p2[h[(j + 1) % m]]) > Cross(p2[h[i]], p2[h[ni]], p2[h[j]]))
      j = (j + 1) % m;
    consider(h[i], h[j]);
    consider(h[ni], h[j]);
  }
  return pair;
}

double PlanarDiameter(const std::vector<Vec3>& p3, const std::vector<Vec2>& p2) {
  if (p3.size() < 2) return 0.0;
  const auto [a, b] = FarthestPair(p3, p2);
  return (p3[a] - p3[b]).norm();
}

}  // namespace jointmesh::detail
