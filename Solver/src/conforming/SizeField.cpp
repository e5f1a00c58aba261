// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SizeField.h"

#include "jointmesh/core/Diagnostics.h"

#include <cmath>
#include <string>

namespace jointmesh {

SizeField::SizeField(const JointContext& ctx)
    : h0_(2 * ctx.r),
      grading_(ctx.options.sizeField.Active() ? ctx.options.sizeField.gradation : ctx.conf.grading),
      subdivide_(ctx.options.sizeField.Active()) {
  for (std::size_t i = 0; i < ctx.jn.nodes.size(); ++i) {
    const double h = ctx.d.nodeSize[static_cast<std::size_t>(ctx.jn.nodes[i])];
    if (h < 0.99 * h0_) sources_.push_back({h, ctx.jn.nodes2d[i]});
  }
  // Beyond h0 / g from a source its h_i + g d exceeds h0: only the cells within that reach count.
  constexpr std::size_t kGridFrom = 32;
  if (sources_.size() >= kGridFrom && grading_ > 0) {
    reach_ = h0_ / grading_;
    const Box2 box = BoundingBox(ctx.joint.polygon.vertices2d);
    grid_ = std::make_unique<Grid2>(box.lo, box.hi, reach_);
    for (std::size_t i = 0; i < sources_.size(); ++i)
      grid_->Add(sources_[i].at, sources_[i].at, static_cast<int>(i));
  }
}

double SizeField::ExtraArea(const detail::PolygonLocator& poly, const Box2& box, double step) const {
  double extra = 0;
  for (double x = box.lo.x() + 0.5 * step; x < box.hi.x(); x += step)
    for (double y = box.lo.y() + 0.5 * step; y < box.hi.y(); y += step)
      if (poly.Contains2d(Vec2(x, y))) {
        const double hc = At(Vec2(x, y));
        // A cell where h is much smaller than the step (a fine intersection line on a coarse
        // joint) is integrated on m x m sub-cells: one midpoint there would be far off.
        const int m =
            hc < 0.5 * step && subdivide_ ? std::min(16, static_cast<int>(std::ceil(step / hc))) : 1;
        if (m == 1) {
          const double f = h0_ / hc;
          extra += (f * f - 1.0) * step * step;
          continue;
        }
        const double sub = step / m;
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) {
            const Vec2 q(x - 0.5 * step + (i + 0.5) * sub, y - 0.5 * step + (j + 0.5) * sub);
            if (!poly.Contains2d(q)) continue;
            const double f = h0_ / At(q);
            extra += (f * f - 1.0) * sub * sub;
          }
      }
  return extra;
}

std::vector<double> JointBaseSizes(const NetworkGeometry& geometry, const SizeFieldOptions& field, double r) {
  std::vector<double> h;
  h.reserve(geometry.joints.size());
  const double lo = field.minimumSize > 0 ? field.minimumSize : 0.0;
  const double hi = field.maximumSize > 0 ? field.maximumSize : INFINITY;
  for (const ValidJoint& j : geometry.joints) {
    double s = 2 * r;
    if (field.mode == SizeFieldMode::ByJointSize) {
      s = j.polygon.Diameter() / field.elementsAcross;
    } else if (field.mode == SizeFieldMode::FromArray) {
      const auto i = static_cast<std::size_t>(j.index);
      if (i >= field.jointSizes.size())
        throw JointMeshError("SizeArrayName: " + std::to_string(field.jointSizes.size()) +
                             " sizes for joint index " + std::to_string(j.index));
      s = field.jointSizes[i];
      if (!(s > 0) || !std::isfinite(s))
        throw JointMeshError("SizeArrayName: joint " + std::to_string(j.id) + " has size " +
                             std::to_string(s) + " (must be finite and > 0)");
    }
    if (field.mode != SizeFieldMode::Uniform) s = std::clamp(s, lo, std::max(lo, hi));
    h.push_back(s);
  }
  return h;
}

}  // namespace jointmesh
