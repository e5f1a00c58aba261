// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MatchVertices.h
/// @brief Graph vertices of different joints matched in 3D: the same point computed in different
/// planes (a triple point, a segment end on a shared boundary) becomes one node.

#include "conforming/BuildJointGraphs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace jointmesh {

/// 3D points matched within `tol`: a hash of cells of side `tol`, the 27 cells around a point.
class PointMatcher {
 public:
  explicit PointMatcher(double tol) : tol_(tol) {}
  /// The first point inserted within `tol` of p (cells in a fixed order), -1 if none.
  int Find(const Vec3& p) const {
    const auto c = Cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if ((points_[static_cast<std::size_t>(id)] - p).norm() <= tol_) return id;
        }
    return -1;
  }
  int Insert(const Vec3& p) {
    const int id = static_cast<int>(points_.size());
    points_.push_back(p);
    cells_[Key(Cell(p))].push_back(id);
    return id;
  }
  const std::vector<Vec3>& Points() const { return points_; }

 private:
  // Cell indices clamped to +-2^62 before the conversion: coordinates far beyond tol * 2^63
  // (1e154-1e308 at any tolerance) made the conversion and the neighbour offsets overflow
  // (undefined behaviour, found by UBSan). Clamping is monotone, so points within tol stay in
  // neighbouring cells; clamped far points share a cell and are told apart by their distance.
  static long long ClampedCell(double v) {
    constexpr double kLimit = 4611686018427387904.0;  // 2^62
    return static_cast<long long>(std::clamp(std::floor(v), -kLimit, kLimit));
  }
  std::array<long long, 3> Cell(const Vec3& p) const {
    return {ClampedCell(p.x() / tol_), ClampedCell(p.y() / tol_), ClampedCell(p.z() / tol_)};
  }
  static std::uint64_t Key(const std::array<long long, 3>& c) {
    std::uint64_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  double tol_;
  std::vector<Vec3> points_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

/// Matches the vertices of all graphs, joint by joint in vertex order, in `matcher`: a vertex
/// within the matcher's tolerance of one seen before gets that one's id (the first occurrence
/// keeps its position), else a new id. Returns, per joint, the id of each of its vertices;
/// matcher.Points() holds the positions by id.
std::vector<std::vector<int>> MatchVertices(const std::vector<JointGraph>& graphs, PointMatcher& matcher);

}  // namespace jointmesh
