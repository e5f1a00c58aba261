// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ConstraintGrid.h
/// @brief A joint's constraint pieces in a grid: the clearance checks of seeding, clean-up and
/// smoothing.

#include "conforming/DiscretizeGraphs.h"
#include "geometry/Grid2.h"
#include "geometry/Segment.h"

#include <array>
#include <cmath>
#include <vector>

namespace jointmesh {

/// The joint's constraint pieces (boundary, then inner) in a grid of cells 2r over `box`.
class ConstraintGrid {
 public:
  ConstraintGrid(const JointNodes1D& jn, const Box2& box, double r)
      : nodes2d_(jn.nodes2d),
        edges_(Pieces(jn)),
        grid_(box.lo, box.hi, 2 * r, edges_.size(), [&](std::size_t e) {
          return std::array<Vec2, 2>{nodes2d_[static_cast<std::size_t>(edges_[e][0])],
                                     nodes2d_[static_cast<std::size_t>(edges_[e][1])]};
        }) {}
  /// Distance from p to the nearest piece in the cells within `within` of p (every piece closer
  /// than `within` is among them); INFINITY when there is none.
  double Distance(const Vec2& p, double within) const {
    double best = INFINITY;
    grid_.Visit(p, within, [&](int e) {
      const auto& c = edges_[static_cast<std::size_t>(e)];
      best = std::min(best, DistanceToSegment2(p, nodes2d_[static_cast<std::size_t>(c[0])],
                                               nodes2d_[static_cast<std::size_t>(c[1])]));
    });
    return best;
  }
  /// True when no piece is closer than d to p: Distance(p, d) >= d, stopping at the first piece
  /// closer (the seeding's clearance tests, issue 18).
  bool Clear(const Vec2& p, double d) const {
    bool clear = true;
    grid_.VisitWhile(p, d, [&](int e) {
      const auto& c = edges_[static_cast<std::size_t>(e)];
      clear = DistanceToSegment2(p, nodes2d_[static_cast<std::size_t>(c[0])],
                                 nodes2d_[static_cast<std::size_t>(c[1])]) >= d;
      return clear;
    });
    return clear;
  }
  /// The pieces as local 1D node pairs: jn.boundaryEdges then jn.innerEdges.
  const std::vector<std::array<int, 2>>& Edges() const { return edges_; }

 private:
  static std::vector<std::array<int, 2>> Pieces(const JointNodes1D& jn) {
    std::vector<std::array<int, 2>> edges(jn.boundaryEdges);
    edges.insert(edges.end(), jn.innerEdges.begin(), jn.innerEdges.end());
    return edges;
  }
  const std::vector<Vec2>& nodes2d_;
  std::vector<std::array<int, 2>> edges_;
  SegmentGrid2 grid_;  // the pieces' cells (Grid2's order, one array)
};

}  // namespace jointmesh
