// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/PolygonLocator.h"

#include "geometry/CrossingTest.h"

#include <algorithm>
#include <cmath>

namespace jointmesh::detail {

namespace {
constexpr std::size_t kPlainScanBelow = 64;  // vertices: the scan is as fast as the index
constexpr std::size_t kMaxSlabs = std::size_t{1} << 20;
constexpr std::size_t kEntriesPerEdge = 16;  // fewer slabs when edges span many of them
}  // namespace

PolygonLocator::PolygonLocator(const PlanarPolygon& poly) : poly_(&poly) {
  const std::size_t n = poly.Size();
  if (n < kPlainScanBelow) return;
  double y1 = poly.vertices2d[0].y();
  y0_ = y1;
  for (const Vec2& p : poly.vertices2d) {
    y0_ = std::min(y0_, p.y());
    y1 = std::max(y1, p.y());
  }
  if (!(y1 > y0_) || !std::isfinite(y1 - y0_)) return;
  for (slabs_ = std::min(n, kMaxSlabs); slabs_ >= 2; slabs_ /= 2) {
    inverseHeight_ = static_cast<double>(slabs_) / (y1 - y0_);
    start_.assign(slabs_ + 1, 0);
    std::size_t entries = 0;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const auto [lo, hi] = std::minmax(poly.vertices2d[i].y(), poly.vertices2d[j].y());
      const std::size_t a = Slab(lo), b = Slab(hi);
      entries += b - a + 1;
      for (std::size_t s = a; s <= b; ++s) ++start_[s + 1];
    }
    if (entries <= kEntriesPerEdge * n) break;
  }
  if (slabs_ < 2) {
    slabs_ = 0;
    return;
  }
  for (std::size_t s = 0; s < slabs_; ++s) start_[s + 1] += start_[s];
  edges_.resize(start_[slabs_]);
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto [lo, hi] = std::minmax(poly.vertices2d[i].y(), poly.vertices2d[j].y());
    for (std::size_t s = Slab(lo), b = Slab(hi); s <= b; ++s) edges_[fill[s]++] = static_cast<int>(i);
  }
}

std::size_t PolygonLocator::Slab(double y) const {
  // Monotone in y, so an edge spanning y is filed in y's slab.
  const double s = std::floor((y - y0_) * inverseHeight_);
  if (!(s > 0.0)) return 0;
  if (s >= static_cast<double>(slabs_ - 1)) return slabs_ - 1;
  return static_cast<std::size_t>(s);
}

bool PolygonLocator::Contains2d(const Vec2& q) const {
  if (slabs_ == 0) return poly_->Contains2d(q);
  if (!std::isfinite(q.y())) return false;
  const std::size_t n = poly_->Size();
  const std::size_t s = Slab(q.y());
  bool inside = false;
  for (std::size_t k = start_[s]; k < start_[s + 1]; ++k) {
    const std::size_t i = static_cast<std::size_t>(edges_[k]);
    const detail::EdgeCrossing c = CrossEdge(poly_->vertices2d[i], poly_->vertices2d[(i + n - 1) % n], q);
    if (c == EdgeCrossing::OnEdge) return true;
    if (c == EdgeCrossing::Toggles) inside = !inside;
  }
  return inside;
}

}  // namespace jointmesh::detail
