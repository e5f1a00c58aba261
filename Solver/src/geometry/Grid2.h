// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Grid2.h
/// @brief A uniform 2D grid of cells over a box, each cell listing items (points or segments),
/// for the conforming method's distance and encroachment queries.

#include "jointmesh/core/Types.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace jointmesh {

/// Cells of side `cell` over [lo, hi] (one more in each direction, positions outside clamp to
/// the border cells). Items are visited cell by cell, rows of x within y, each cell in insertion
/// order, so a query's candidates come in a fixed order (the results depend on it).
/// The cell arithmetic Grid2 and SegmentGrid2 share: cells of side `cell` over [lo, hi], one
/// more in each direction, positions outside clamped to the border cells.
class GridShape2 {
 public:
  GridShape2(const Vec2& lo, const Vec2& hi, double cell) : lo_(lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)) + 1);
  }
  int Cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / cell_)), 0, nx_ - 1);
  }
  int Cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / cell_)), 0, ny_ - 1);
  }

 protected:
  std::size_t Cells() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }
  std::size_t Index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }

 private:
  Vec2 lo_;
  double cell_;
  int nx_ = 1, ny_ = 1;
};

class Grid2 : public GridShape2 {
 public:
  Grid2(const Vec2& lo, const Vec2& hi, double cell) : GridShape2(lo, hi, cell) { cells_.resize(Cells()); }
  /// Adds `item` to every cell the box of the segment (a, b) touches (a == b: a point).
  void Add(const Vec2& a, const Vec2& b, int item) {
    for (int i = Cx(std::min(a.x(), b.x())); i <= Cx(std::max(a.x(), b.x())); ++i)
      for (int j = Cy(std::min(a.y(), b.y())); j <= Cy(std::max(a.y(), b.y())); ++j)
        cells_[Index(i, j)].push_back(item);
  }
  /// Calls f(item) for every item in the cells within `radius` of p (items may repeat).
  template <class F>
  void Visit(const Vec2& p, double radius, F&& f) const {
    for (int i = Cx(p.x() - radius); i <= Cx(p.x() + radius); ++i)
      for (int j = Cy(p.y() - radius); j <= Cy(p.y() + radius); ++j)
        for (int item : cells_[Index(i, j)]) f(item);
  }
  /// Visit's cells and items while f(item) returns true; false when f stopped it.
  template <class F>
  bool VisitWhile(const Vec2& p, double radius, F&& f) const {
    for (int i = Cx(p.x() - radius); i <= Cx(p.x() + radius); ++i)
      for (int j = Cy(p.y() - radius); j <= Cy(p.y() + radius); ++j)
        for (int item : cells_[Index(i, j)])
          if (!f(item)) return false;
    return true;
  }

 private:
  std::vector<std::vector<int>> cells_;
};

/// Grid2's cells, clamping and visiting order for a fixed set of segments given at once, in one
/// array per grid (cells as offsets, CSR) instead of one vector per cell: no allocation per cell
/// or item, a cell's items side by side (issue 18). `count` segments, seg(e) their end points;
/// Visit and VisitWhile give the items of Grid2 built by Add(seg(e)) for e = 0, 1, ... in order.
class SegmentGrid2 : public GridShape2 {
 public:
  template <class Seg>
  SegmentGrid2(const Vec2& lo, const Vec2& hi, double cell, std::size_t count, Seg&& seg)
      : GridShape2(lo, hi, cell) {
    start_.assign(Cells() + 1, 0);
    const auto cells = [&](std::size_t e, auto&& f) {
      const auto [a, b] = seg(e);
      for (int i = Cx(std::min(a.x(), b.x())); i <= Cx(std::max(a.x(), b.x())); ++i)
        for (int j = Cy(std::min(a.y(), b.y())); j <= Cy(std::max(a.y(), b.y())); ++j) f(Index(i, j));
    };
    for (std::size_t e = 0; e < count; ++e) cells(e, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    items_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < count; ++e)
      cells(e, [&](std::size_t c) { items_[static_cast<std::size_t>(fill[c]++)] = static_cast<int>(e); });
  }
  /// Grid2::Visit.
  template <class F>
  void Visit(const Vec2& p, double radius, F&& f) const {
    VisitWhile(p, radius, [&](int item) {
      f(item);
      return true;
    });
  }
  /// Grid2::VisitWhile.
  template <class F>
  bool VisitWhile(const Vec2& p, double radius, F&& f) const {
    const int j0 = Cy(p.y() - radius), j1 = Cy(p.y() + radius);
    for (int i = Cx(p.x() - radius); i <= Cx(p.x() + radius); ++i)
      for (int j = j0; j <= j1; ++j) {
        const std::size_t c = Index(i, j);
        for (int k = start_[c]; k < start_[c + 1]; ++k)
          if (!f(items_[static_cast<std::size_t>(k)])) return false;
      }
    return true;
  }

 private:
  std::vector<int> start_, items_;
};

/// An axis-aligned box.
struct Box2 {
  Vec2 lo, hi;
};

/// The bounding box of `points` (not empty).
inline Box2 BoundingBox(const std::vector<Vec2>& points) {
  Box2 box{points[0], points[0]};
  for (const Vec2& q : points) {
    box.lo = box.lo.cwiseMin(q);
    box.hi = box.hi.cwiseMax(q);
  }
  return box;
}

}  // namespace jointmesh
