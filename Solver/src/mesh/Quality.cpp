// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/mesh/Quality.h"

#include "core/Constants.h"
#include "core/ParallelErrors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace jointmesh {

namespace {

using detail::kPi;

// Angle at vertex p between the edges to q and r, in radians, robust near 0 and pi.
double AngleAt(const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 e1 = q - p;
  const Vec3 e2 = r - p;
  return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
}

}  // namespace

double RadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = (b - c).norm();  // edge opposite a
  const double lb = (c - a).norm();
  const double lc = (a - b).norm();
  const double denom = la * lb * lc;
  if (!(denom > 0.0)) return 0.0;
  // 2 r_in / R = 8 A^2 / (s a b c) with Heron's 16 A^2 = (a+b+c)(b+c-a)(c+a-b)(a+b-c).
  const double q = (lb + lc - la) * (lc + la - lb) * (la + lb - lc) / denom;
  return std::clamp(q, 0.0, 1.0);
}

double MinimumAngleDeg(const Vec3& a, const Vec3& b, const Vec3& c) {
  if ((a - b).squaredNorm() == 0.0 || (b - c).squaredNorm() == 0.0 || (c - a).squaredNorm() == 0.0)
    return 0.0;
  const double m = std::min({AngleAt(a, b, c), AngleAt(b, c, a), AngleAt(c, a, b)});
  return m * 180.0 / kPi;
}

std::vector<double> RadiusRatios(const std::vector<Vec3>& nodes,
                                 const std::vector<std::array<int, 3>>& triangles) {
  std::vector<double> q(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    q[t] = RadiusRatio(nodes[tri[0]], nodes[tri[1]], nodes[tri[2]]);
  }
  return q;
}

QualityStats ComputeQuality(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<int>& nodeGroup) {
  QualityStats s;
  s.triangles = triangles.size();
  double edgeSum = 0.0;
  if (!triangles.empty()) {
    // Per triangle in parallel, a block at a time, summed in triangle order: the same sums for any
    // thread count, and no per-triangle arrays (they were 24 bytes a triangle, about 48 a node, at
    // the conforming method's peak). The 1st percentile is the top of a max-heap of the smallest
    // ratios (1% of the triangles), which is the value std::nth_element picks.
    const std::size_t nTri = triangles.size(), block = std::size_t{1} << 15;
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.01 * static_cast<double>(nTri))) - 1;
    std::vector<double> q(std::min(nTri, block)), angle(q.size()), edges(q.size()), smallest;
    smallest.reserve(rank + 1);
    double qSum = 0.0;
    s.minAngleDeg = 180.0;
    s.minQ = std::numeric_limits<double>::infinity();
    for (std::size_t first = 0; first < nTri; first += block) {
      const std::int64_t nb = static_cast<std::int64_t>(std::min(block, nTri - first));
      detail::ParallelErrors errors;
#pragma omp parallel for schedule(static)
      for (std::int64_t k = 0; k < nb; ++k)
        errors.Run([&] {
          const std::size_t t = first + static_cast<std::size_t>(k), i = static_cast<std::size_t>(k);
          const Vec3& a = nodes[triangles[t][0]];
          const Vec3& b = nodes[triangles[t][1]];
          const Vec3& c = nodes[triangles[t][2]];
          q[i] = RadiusRatio(a, b, c);
          angle[i] = MinimumAngleDeg(a, b, c);
          edges[i] = (a - b).norm() + (b - c).norm() + (c - a).norm();
        });
      errors.Rethrow();
      for (std::size_t i = 0; i < static_cast<std::size_t>(nb); ++i) {
        qSum += q[i];
        s.minQ = std::min(s.minQ, q[i]);
        if (smallest.size() <= rank) {
          smallest.push_back(q[i]);
          std::push_heap(smallest.begin(), smallest.end());
        } else if (q[i] < smallest.front()) {
          std::pop_heap(smallest.begin(), smallest.end());
          smallest.back() = q[i];
          std::push_heap(smallest.begin(), smallest.end());
        }
        s.minAngleDeg = std::min(s.minAngleDeg, angle[i]);
        if (angle[i] < 20.0) ++s.anglesUnder20;
        if (angle[i] < 10.0) ++s.anglesUnder10;
        edgeSum += edges[i];
      }
    }
    s.meanQ = qSum / static_cast<double>(nTri);
    s.p01Q = smallest.front();
  }

  // Cells 1.5 mean edges wide: the nearest neighbour is almost always in the 3 x 3 x 3 block.
  const double cell = triangles.empty() ? 0.0 : 1.5 * edgeSum / (3.0 * static_cast<double>(triangles.size()));
  const std::vector<double> nearest = NearestNeighbourDistances(nodes, nodeGroup, cell);
  double sum = 0.0, sum2 = 0.0;
  for (double d : nearest) {
    if (d < 0.0) continue;
    ++s.spacingNodes;
    sum += d;
  }
  if (s.spacingNodes > 0) {
    s.spacingMean = sum / static_cast<double>(s.spacingNodes);
    for (double d : nearest)
      if (d >= 0.0) sum2 += (d - s.spacingMean) * (d - s.spacingMean);
    const double sd = std::sqrt(sum2 / static_cast<double>(s.spacingNodes));
    s.spacingCV = s.spacingMean > 0.0 ? sd / s.spacingMean : 0.0;
  }
  return s;
}

double JointSpacingVariation(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 3>>& triangles,
                             const std::vector<int>& triangleGroup, const std::vector<double>& nodeSize) {
  if (triangles.empty()) return 0.0;
  // Each group's triangles by a counting sort on the group (no sort of every (group, node) pair:
  // a third of the function's time), then the group's nodes once each in order of first use.
  int groups = 0;
  for (int g : triangleGroup) groups = std::max(groups, g + 1);
  std::vector<std::size_t> first(static_cast<std::size_t>(groups) + 1, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) ++first[static_cast<std::size_t>(triangleGroup[t]) + 1];
  for (std::size_t g = 0; g < static_cast<std::size_t>(groups); ++g) first[g + 1] += first[g];
  std::vector<std::size_t> byGroup(triangles.size()), fill(first.begin(), first.end() - 1);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    byGroup[fill[static_cast<std::size_t>(triangleGroup[t])]++] = t;
  std::vector<int> seen(nodes.size(), -1);
  std::vector<double> cv;
  std::vector<Vec3> pts;
  std::vector<double> sizes;
  for (int g = 0; g < groups; ++g) {
    pts.clear();
    sizes.clear();
    for (std::size_t i = first[static_cast<std::size_t>(g)]; i < first[static_cast<std::size_t>(g) + 1]; ++i)
      for (int v : triangles[byGroup[i]]) {
        if (seen[static_cast<std::size_t>(v)] == g) continue;
        seen[static_cast<std::size_t>(v)] = g;
        pts.push_back(nodes[static_cast<std::size_t>(v)]);
        sizes.push_back(nodeSize[static_cast<std::size_t>(v)]);
      }
    if (pts.size() < 2) continue;
    // Cells 1.5 mean local sizes wide (the nearest neighbour is then almost always in the
    // 3 x 3 x 3 block; the automatic cell from the bounding box cost half as much again on dfn128).
    double sizeSum = 0.0;
    for (double h : sizes) sizeSum += h;
    const std::vector<double> nearest =
        NearestNeighbourDistances(pts, {}, 1.5 * sizeSum / static_cast<double>(sizes.size()));
    double sum = 0.0, sum2 = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (nearest[i] < 0.0 || !(sizes[i] > 0.0)) continue;
      const double x = nearest[i] / sizes[i];
      sum += x;
      sum2 += x * x;
      ++n;
    }
    if (n < 2) continue;
    const double mean = sum / static_cast<double>(n);
    const double var = std::max(0.0, sum2 / static_cast<double>(n) - mean * mean);
    if (mean > 0.0) cv.push_back(std::sqrt(var) / mean);
  }
  if (cv.empty()) return 0.0;
  const std::size_t mid = (cv.size() - 1) / 2;
  std::nth_element(cv.begin(), cv.begin() + static_cast<std::ptrdiff_t>(mid), cv.end());
  return cv[mid];
}

}  // namespace jointmesh
