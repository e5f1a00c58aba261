// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume/SizeGrid.h"

#include <algorithm>
#include <cmath>

namespace jointmesh {

SizeGrid::SizeGrid(const Box& box, const std::vector<Vec3>& seeds, const std::vector<double>& sizes,
                   double gradation, double maximumSize)
    : box_(box), gradation_(gradation) {
  const Vec3 extent = box.hi - box.lo;
  const double longest = extent.maxCoeff();
  for (int a = 0; a < 3; ++a) {
    n_[static_cast<std::size_t>(a)] =
        std::max(1, static_cast<int>(std::ceil(64.0 * extent[a] / std::max(longest, 1e-300))));
    cell_[a] = extent[a] / n_[static_cast<std::size_t>(a)];
  }
  h_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], maximumSize);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const int na = n_[static_cast<std::size_t>(a)];
      c[static_cast<std::size_t>(a)] =
          std::clamp(static_cast<int>(std::floor((seeds[s][a] - box.lo[a]) / cell_[a])), 0, na - 1);
    }
    double& h = h_[static_cast<std::size_t>(Index(c[0], c[1], c[2]))];
    h = std::min(h, sizes[s]);
  }
  if (gradation_ > 0) {
    Sweep(+1);
    Sweep(-1);
  }
}

void SizeGrid::Sweep(int direction) {
  // The 13 neighbours before a cell in the sweep order (forward) or after it (backward).
  std::vector<std::array<int, 3>> offsets;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int order = (dk * 3 + dj) * 3 + di;
        if (order * direction < 0) offsets.push_back({di, dj, dk});
      }
  const int total = n_[0] * n_[1] * n_[2];
  for (int step = 0; step < total; ++step) {
    const int id = direction > 0 ? step : total - 1 - step;
    const int i = id % n_[0], j = (id / n_[0]) % n_[1], k = id / (n_[0] * n_[1]);
    double best = h_[static_cast<std::size_t>(id)];
    for (const auto& o : offsets) {
      const int ni = i + o[0], nj = j + o[1], nk = k + o[2];
      if (ni < 0 || nj < 0 || nk < 0 || ni >= n_[0] || nj >= n_[1] || nk >= n_[2]) continue;
      const double d = Vec3(o[0] * cell_[0], o[1] * cell_[1], o[2] * cell_[2]).norm();
      best = std::min(best, h_[static_cast<std::size_t>(Index(ni, nj, nk))] + gradation_ * d);
    }
    h_[static_cast<std::size_t>(id)] = best;
  }
}

double SizeGrid::At(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const int na = n_[static_cast<std::size_t>(a)];
    c[static_cast<std::size_t>(a)] =
        std::clamp(static_cast<int>(std::floor((p[a] - box_.lo[a]) / cell_[a])), 0, na - 1);
  }
  return h_[static_cast<std::size_t>(Index(c[0], c[1], c[2]))];
}

TetGenBackground BackgroundLattice(const Box& box, const SizeGrid& size, int cells, double scale) {
  const Vec3 extent = box.hi - box.lo;
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a)
    n[static_cast<std::size_t>(a)] =
        std::max(1, static_cast<int>(std::ceil(cells * extent[a] / extent.maxCoeff())));
  const auto id = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  TetGenBackground b;
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const Vec3 p = box.lo + Vec3(extent[0] * i / n[0], extent[1] * j / n[1], extent[2] * k / n[2]);
        b.nodes.push_back(p);
        b.sizes.push_back(scale * size.At(p));
      }
  // The 6 tetrahedra of a cube: corner 0 to corner 7 along the 3 axes in each order.
  static const int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& order : kOrders) {
          std::array<int, 3> c{i, j, k};
          std::array<int, 4> tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (std::size_t s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(order[s])];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          b.tets.push_back(tet);
        }
  return b;
}

std::vector<double> NodeSpacing(const std::vector<Vec3>& nodes,
                                const std::vector<std::array<int, 3>>& triangles) {
  std::vector<double> sum(nodes.size(), 0.0);
  std::vector<int> count(nodes.size(), 0);
  for (const auto& t : triangles)
    for (std::size_t c = 0; c < 3; ++c) {
      const int a = t[c], b = t[(c + 1) % 3];
      const double l = (nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).norm();
      sum[static_cast<std::size_t>(a)] += l;
      sum[static_cast<std::size_t>(b)] += l;
      ++count[static_cast<std::size_t>(a)];
      ++count[static_cast<std::size_t>(b)];
    }
  for (std::size_t i = 0; i < nodes.size(); ++i) sum[i] = count[i] ? sum[i] / count[i] : 0.0;
  return sum;
}

}  // namespace jointmesh
