// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file PolygonLocator.h
/// @brief Point in polygon in O(1) on average for polygons of many vertices.

#include "jointmesh/geometry/PlanarPolygon.h"

#include <cstddef>
#include <vector>

namespace jointmesh::detail {

/// PlanarPolygon::Contains2d with the same answer bit for bit (the same crossing test per edge,
/// whose toggles commute), but visiting only the edges whose y-range holds the query: edges are
/// filed in horizontal slabs. A joint of 2e4 vertices asked once per node made the conforming
/// method O(vertices x nodes). Small polygons keep the plain scan (no index).
class PolygonLocator {
 public:
  explicit PolygonLocator(const PlanarPolygon& poly);
  bool Contains2d(const Vec2& q) const;

 private:
  std::size_t Slab(double y) const;

  const PlanarPolygon* poly_;
  double y0_ = 0.0, inverseHeight_ = 0.0;
  std::size_t slabs_ = 0;
  std::vector<std::size_t> start_;  ///< per slab, into edges_ (CSR), slabs_ + 1 entries
  std::vector<int> edges_;          ///< edge i joins vertices i and (i + n - 1) % n, as Contains2d
};

}  // namespace jointmesh::detail
