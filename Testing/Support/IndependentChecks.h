// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Independent checks shared by the solver tests and the benchmarks that measure the same
// invariants (bench/BenchPaperTrim, bench/BenchPaperRelax): close particle pairs, least-squares
// planes, convex hull area and overlapping triangles, by brute force and without the solver's or
// CGAL's code.

#include "core/Particles.h"
#include "jointmesh/core/Types.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace jointmesh::test {

/// Calls f(i, j, d) once for every pair i < j of particles closer than `dist` (d their distance),
/// from a hashed 3D cell grid independent of the solver's.
template <class F>
void ForPairsCloser(const Particles& p, double dist, F&& f) {
  using CellKey = std::tuple<long, long, long>;
  std::map<CellKey, std::vector<std::size_t>> cells;
  auto key = [&](std::size_t i) {
    return CellKey{static_cast<long>(std::floor(p.x[i] / dist)), static_cast<long>(std::floor(p.y[i] / dist)),
                   static_cast<long>(std::floor(p.z[i] / dist))};
  };
  for (std::size_t i = 0; i < p.Size(); ++i) cells[key(i)].push_back(i);
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const auto [cx, cy, cz] = key(i);
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long c = -1; c <= 1; ++c) {
          const auto it = cells.find({cx + a, cy + b, cz + c});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const double d = (p.Position(i) - p.Position(j)).norm();
            if (d < dist) f(i, j, d);
          }
        }
  }
}

/// Least-squares plane of points: mean point and the eigenvector of the smallest eigenvalue.
struct FittedPlane {
  Vec3 mean, normal;
};
inline FittedPlane FitPlane(const std::vector<Vec3>& pts) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& q : pts) cov += (q - mean) * (q - mean).transpose();
  return {mean, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0)};
}

inline double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Area of the convex hull of `p` (Andrew's monotone chain); 0 for fewer than 3 points.
inline double ConvexHullArea(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return 0.0;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) a += h[i].x() * h[i + 1].y() - h[i + 1].x() * h[i].y();
  return 0.5 * std::abs(a);
}

/// Whether the interiors of two triangles overlap by more than `eps` along every candidate
/// separating axis (the 6 edge normals). Triangles sharing an edge or a vertex only touch.
inline bool TrianglesOverlap(const std::array<Vec2, 3>& a, const std::array<Vec2, 3>& b, double eps) {
  const std::array<Vec2, 3>* tri[2] = {&a, &b};
  for (int s = 0; s < 2; ++s)
    for (std::size_t e = 0; e < 3; ++e) {
      const Vec2 d = (*tri[s])[(e + 1) % 3] - (*tri[s])[e];
      const Vec2 nrm(-d.y(), d.x());
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int t = 0; t < 2; ++t)
        for (const Vec2& v : *tri[t]) {
          const double x = nrm.dot(v);
          lo[t] = std::min(lo[t], x);
          hi[t] = std::max(hi[t], x);
        }
      if (std::min(hi[0], hi[1]) - std::max(lo[0], lo[1]) <= eps * nrm.norm()) return false;
    }
  return true;
}

/// Calls onPair(i, j) once for every pair i < j of `triangles` for which consider(i, j) holds and
/// whose interiors overlap by more than `eps`; candidates come from a grid of cells of size `cell`
/// (at least the longest edge keeps the candidate lists short). Returns the number of pairs.
template <class Consider, class OnPair>
std::size_t ForEachOverlappingPair(const std::vector<std::array<Vec2, 3>>& triangles, double cell, double eps,
                                   Consider consider, OnPair onPair) {
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Vec2& v : triangles[k]) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (long a = static_cast<long>(std::floor(lo.x() / cell));
         a <= static_cast<long>(std::floor(hi.x() / cell)); ++a)
      for (long b = static_cast<long>(std::floor(lo.y() / cell));
           b <= static_cast<long>(std::floor(hi.y() / cell)); ++b)
        grid[{a, b}].push_back(k);
  }
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (const auto& cellList : grid) {
    const std::vector<std::size_t>& list = cellList.second;
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const std::size_t i = std::min(list[a], list[b]), j = std::max(list[a], list[b]);
        if (!consider(i, j) || seen.count({i, j})) continue;
        if (TrianglesOverlap(triangles[i], triangles[j], eps)) {
          seen.insert({i, j});
          onPair(i, j);
        }
      }
  }
  return seen.size();
}

/// Pairs of triangles of different faces of one joint that overlap in the joint's plane (the
/// halves of a split joint must cover it once). `nodes` #N, `triangles` #T with `triangleFace`
/// and `triangleJoint` (#T); `planeOfJoint(joint)` gives the plane to project onto. Calls
/// onTriangle(t) for every triangle in such a pair (possibly more than once).
template <class PlaneOf, class OnTriangle>
std::size_t CountSameJointOverlaps(const std::vector<Vec3>& nodes,
                                   const std::vector<std::array<int, 3>>& triangles,
                                   const std::vector<int>& triangleFace,
                                   const std::vector<int>& triangleJoint, double radius, PlaneOf planeOfJoint,
                                   OnTriangle onTriangle) {
  std::map<int, std::vector<std::size_t>> byJoint;
  for (std::size_t t = 0; t < triangles.size(); ++t) byJoint[triangleJoint[t]].push_back(t);
  std::size_t count = 0;
  for (const auto& [joint, tris] : byJoint) {
    const Plane& plane = planeOfJoint(joint);
    std::vector<std::array<Vec2, 3>> t2(tris.size());
    for (std::size_t k = 0; k < tris.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c)
        t2[k][c] = plane.Project(nodes[static_cast<std::size_t>(triangles[tris[k]][c])]);
    count += ForEachOverlappingPair(
        t2, 4.0 * radius, 1e-9 * radius,
        [&](std::size_t i, std::size_t j) { return triangleFace[tris[i]] != triangleFace[tris[j]]; },
        [&](std::size_t i, std::size_t j) {
          onTriangle(tris[i]);
          onTriangle(tris[j]);
        });
  }
  return count;
}

}  // namespace jointmesh::test
