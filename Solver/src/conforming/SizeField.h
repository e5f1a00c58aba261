// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file SizeField.h
/// @brief The interior's local size: the joint's spacing 2r, smaller near the 1D nodes that
/// DiscretizeGraphs gave a smaller size (small features with ConformingOptions::grading > 0;
/// intersection lines and finer joints' shared pieces with the size field, issue 12), and the
/// size field's per-joint base sizes.

#include "conforming/JointContext.h"
#include "geometry/Grid2.h"
#include "jointmesh/MeshOptions.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace jointmesh {

/// h(q) = min(2r, h_i + g |q - x_i|) over the joint's 1D nodes x_i of size h_i < 0.99 * 2r, with
/// g = SizeFieldOptions::gradation when the size field is active, ConformingOptions::grading
/// otherwise. Sources are looked up in a grid of cells 2r / g, so a joint crossed by many finer
/// ones stays cheap (the result is the same minimum).
class SizeField {
 public:
  explicit SizeField(const JointContext& ctx);
  /// 2r, the size away from graded nodes.
  double Full() const { return h0_; }
  /// True when no node is graded: h = 2r everywhere.
  bool Uniform() const { return sources_.empty(); }
  double At(const Vec2& q) const {
    double h = h0_;
    if (!grid_) {
      for (const Source& s : sources_) h = std::min(h, s.size + grading_ * (q - s.at).norm());
      return h;
    }
    grid_->Visit(q, reach_, [&](int i) {
      const Source& s = sources_[static_cast<std::size_t>(i)];
      h = std::min(h, s.size + grading_ * (q - s.at).norm());
    });
    return h;
  }
  /// The area the count adds for the smaller sizes: the integral of (2r / h)^2 - 1 over the
  /// joint, by the midpoint rule on a grid of step `step` over `box`.
  double ExtraArea(const detail::PolygonLocator& poly, const Box2& box, double step) const;

 private:
  struct Source {
    double size;
    Vec2 at;
  };
  double h0_, grading_;
  bool subdivide_;  // ExtraArea refines its cells where h is small (the size field only)
  double reach_ = 0;
  std::vector<Source> sources_;
  std::unique_ptr<Grid2> grid_;  // over the sources, when there are many
};

/// The size field's base size h_j of every prepared joint (issue 12): 2r (Uniform), D_j / N
/// (ByJointSize) or the caller's value for the joint's input index (FromArray), the last two
/// clamped to [minimumSize, maximumSize] (0: no limit). Throws JointMeshError for a FromArray
/// vector of the wrong length or a value that is not finite and > 0.
std::vector<double> JointBaseSizes(const NetworkGeometry& geometry, const SizeFieldOptions& field, double r);

}  // namespace jointmesh
