// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/CornerNodes.h"

#include "core/Constants.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace jointmesh {
namespace {

// The constraint pieces at 1D node v as (angle, piece length), by increasing angle.
std::vector<std::pair<double, double>> Directions(const JointNodes1D& jn, std::size_t v,
                                                  const std::vector<int>& neighbours) {
  std::vector<std::pair<double, double>> dirs;
  for (int w : neighbours) {
    const Vec2 dv = jn.nodes2d[static_cast<std::size_t>(w)] - jn.nodes2d[v];
    dirs.emplace_back(std::atan2(dv.y(), dv.x()), dv.norm());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

// The corner nodes splitting the wide angles at 1D node v.
void AddAt(const JointContext& ctx, const ConstraintGrid& edges, std::size_t v,
           const std::vector<int>& neighbours, Seeds& seeds) {
  const double h0 = 2 * ctx.r;
  const std::vector<std::pair<double, double>> dirs = Directions(ctx.jn, v, neighbours);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const auto [a0, l0] = dirs[i];
    const double a1 = i + 1 < dirs.size() ? dirs[i + 1].first : dirs[0].first + 2 * detail::kPi;
    const double l1 = dirs[(i + 1) % dirs.size()].second;
    const double phi = a1 - a0;
    if (phi < 75.0 * detail::kPi / 180.0) continue;
    const int k = static_cast<int>(std::lround(phi / (detail::kPi / 3)));
    const double len = 0.5 * (l0 + l1);
    for (int j = 1; j < k; ++j) {
      const double a = a0 + phi * j / k;
      const Vec2 q = ctx.jn.nodes2d[v] + len * Vec2(std::cos(a), std::sin(a));
      if (!ctx.locator.Contains2d(q) || edges.Distance(q, h0) < 0.5 * len) continue;
      bool ok = true;
      seeds.grid.Visit(q, h0, [&](int o) {
        ok = ok && (seeds.pts[static_cast<std::size_t>(o)] - q).norm() >= 0.75 * len;
      });
      if (!ok) continue;
      seeds.Add(q, h0, 1);
    }
  }
}

}  // namespace

void AddCornerNodes(const JointContext& ctx, const ConstraintGrid& edges, Seeds& seeds) {
  const std::size_t n1 = ctx.jn.nodes.size();
  std::vector<std::vector<int>> incident(n1);
  for (const auto& e : edges.Edges()) {
    incident[static_cast<std::size_t>(e[0])].push_back(e[1]);
    incident[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  for (std::size_t v = 0; v < n1; ++v) {
    if (!ctx.d.isVertex[static_cast<std::size_t>(ctx.jn.nodes[v])] || incident[v].size() < 2) continue;
    AddAt(ctx, edges, v, incident[v], seeds);
  }
}

}  // namespace jointmesh
