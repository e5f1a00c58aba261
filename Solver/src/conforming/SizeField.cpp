// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SizeField.h"

namespace jointmesh {

SizeField::SizeField(const JointContext& ctx) : h0_(2 * ctx.r), grading_(ctx.conf.grading) {
  for (std::size_t i = 0; i < ctx.jn.nodes.size(); ++i) {
    const double h = ctx.d.nodeSize[static_cast<std::size_t>(ctx.jn.nodes[i])];
    if (h < 0.99 * h0_) sources_.push_back({h, ctx.jn.nodes2d[i]});
  }
}

double SizeField::ExtraArea(const detail::PolygonLocator& poly, const Box2& box, double r) const {
  double extra = 0;
  for (double x = box.lo.x() + 0.5 * r; x < box.hi.x(); x += r)
    for (double y = box.lo.y() + 0.5 * r; y < box.hi.y(); y += r)
      if (poly.Contains2d(Vec2(x, y))) {
        const double f = h0_ / At(Vec2(x, y));
        extra += (f * f - 1.0) * r * r;
      }
  return extra;
}

}  // namespace jointmesh
