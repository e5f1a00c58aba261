// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SizeField.h
/// @brief The interior's local size: 2r, smaller near the 1D nodes DiscretizeGraphs graded at
/// small features (ConformingOptions::grading > 0, off by default).

#include "conforming/JointContext.h"
#include "geometry/Grid2.h"

#include <algorithm>
#include <vector>

namespace jointmesh {

/// h(q) = min(2r, h_i + grading |q - x_i|) over the joint's 1D nodes x_i of size h_i < 0.99 * 2r.
class SizeField {
 public:
  explicit SizeField(const JointContext& ctx);
  /// 2r, the size away from graded nodes.
  double Full() const { return h0_; }
  /// True when no node is graded: h = 2r everywhere.
  bool Uniform() const { return sources_.empty(); }
  double At(const Vec2& q) const {
    double h = h0_;
    for (const Source& s : sources_) h = std::min(h, s.size + grading_ * (q - s.at).norm());
    return h;
  }
  /// The area the count adds for the smaller sizes: the integral of (2r / h)^2 - 1 over the
  /// joint, by the midpoint rule on a grid of step r over `box`.
  double ExtraArea(const detail::PolygonLocator& poly, const Box2& box, double r) const;

 private:
  struct Source {
    double size;
    Vec2 at;
  };
  double h0_, grading_;
  std::vector<Source> sources_;
};

}  // namespace jointmesh
