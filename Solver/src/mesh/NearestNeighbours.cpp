// SPDX-License-Identifier: GPL-3.0-or-later
// The exact nearest-neighbour distances of the quality report (issue 18: a per-group 2D cell
// grid in place of one 3D grid searched by binary search, same distances).
#include "jointmesh/mesh/Quality.h"

#include "core/ParallelErrors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace jointmesh {
namespace {

// One group's nodes binned in a 2D grid over two axes of its bounding box (the two longest: a
// joint's nodes lie on a plane, so these are the axes its nodes spread over). The projection
// onto two axes only shortens distances, so a node k + 1 or more cells away (in either grid axis)
// is farther than k cells in 3D too: the shell search stays exact for any point set.
struct Bucket {
  std::size_t first = 0, count = 0;  // the group's nodes in `members`
  int ax = 0, ay = 1;                // the two grid axes
  double lox = 0, loy = 0, h = 1;
  std::int64_t nx = 1, ny = 1;
  std::size_t cellStart = 0;  // the bucket's nx * ny + 1 offsets in `starts` (from `first`)
};

class NearestSearch {
 public:
  NearestSearch(const std::vector<Vec3>& nodes, const std::vector<int>& nodeGroup, double cellSize)
      : nodes_(nodes) {
    Group(nodeGroup);
    // Every bucket's grid first, then one exact allocation of the offsets: growing `starts_`
    // bucket by bucket doubled it at times, which made this report the peak of a million-node
    // run (+12 MB, 171 against 160 bytes a node above the baseline on hexagons:1800, r 0.04).
    std::size_t cells = 0;
    for (Bucket& b : buckets_) cells += Shape(b, cellSize);
    starts_.assign(cells, 0);
    binned_.resize(nodes_.size());
    for (Bucket& b : buckets_) Bin(b);
    std::vector<int>().swap(members_);
  }

  std::vector<double> Distances() const {
    std::vector<double> nearest(nodes_.size(), -1.0);
    detail::ParallelErrors errors;
    const auto nb = static_cast<std::int64_t>(buckets_.size());
    for (std::int64_t k = 0; k < nb; ++k) {
      const Bucket& b = buckets_[static_cast<std::size_t>(k)];
      if (b.count < 2) continue;
      const auto m = static_cast<std::int64_t>(b.count);
#pragma omp parallel for schedule(dynamic, 256)
      for (std::int64_t s = 0; s < m; ++s)
        errors.Run([&] {
          const int i = binned_[b.first + static_cast<std::size_t>(s)];
          const double d2 = Nearest2(b, i);
          if (std::isfinite(d2)) nearest[static_cast<std::size_t>(i)] = std::sqrt(d2);
        });
      errors.Rethrow();
    }
    return nearest;
  }

 private:
  // The nodes by group (counting sort on the rank of the group id; ungrouped: one group).
  void Group(const std::vector<int>& nodeGroup) {
    const std::size_t n = nodes_.size();
    members_.resize(n);
    if (nodeGroup.empty()) {
      for (std::size_t i = 0; i < n; ++i) members_[i] = static_cast<int>(i);
      buckets_.push_back(Bucket{0, n});
      return;
    }
    // The group ids' ranks: by offset from the smallest id when the ids are dense (face indices),
    // else by binary search in the sorted distinct ids.
    const auto [gLo, gHi] = std::minmax_element(nodeGroup.begin(), nodeGroup.end());
    const bool dense = static_cast<std::int64_t>(*gHi) - *gLo <= static_cast<std::int64_t>(n);
    std::vector<int> ids;
    if (dense) {
      for (std::int64_t g = *gLo; g <= *gHi; ++g) ids.push_back(static_cast<int>(g));
    } else {
      ids = nodeGroup;
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    }
    const int base = *gLo;
    const auto rankOf = [&](int g) {
      return dense ? static_cast<std::size_t>(static_cast<std::int64_t>(g) - base)
                   : static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), g) - ids.begin());
    };
    std::vector<std::size_t> start(ids.size() + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++start[rankOf(nodeGroup[i]) + 1];
    for (std::size_t g = 0; g < ids.size(); ++g) start[g + 1] += start[g];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members_[fill[rankOf(nodeGroup[i])]++] = static_cast<int>(i);
    for (std::size_t g = 0; g < ids.size(); ++g)
      buckets_.push_back(Bucket{start[g], start[g + 1] - start[g]});
  }

  // Picks the bucket's axes and cell; returns the number of offsets its grid needs.
  std::size_t Shape(Bucket& b, double cellSize) {
    if (b.count == 0) return 0;
    Vec3 lo = nodes_[static_cast<std::size_t>(members_[b.first])], hi = lo;
    for (std::size_t s = b.first; s < b.first + b.count; ++s) {
      lo = lo.cwiseMin(nodes_[static_cast<std::size_t>(members_[s])]);
      hi = hi.cwiseMax(nodes_[static_cast<std::size_t>(members_[s])]);
    }
    const Vec3 extent = hi - lo;
    int axes[3] = {0, 1, 2};
    std::sort(axes, axes + 3,
              [&](int a, int c) { return extent[a] > extent[c] || (extent[a] == extent[c] && a < c); });
    b.ax = axes[0];
    b.ay = axes[1];
    b.lox = lo[b.ax];
    b.loy = lo[b.ay];
    const double ex = extent[b.ax], ey = extent[b.ay], m = static_cast<double>(b.count);
    double h = cellSize > 0.0 ? cellSize : std::sqrt(std::max(ex * ey, ex * ex / m) / m);
    // At most about one cell per node (coarser cells only cost more candidates).
    h = std::max(h, std::sqrt(ex * ey / m));
    h = std::max(h, std::max(ex, ey) / (m + 1.0));
    if (!(h > 0.0) || !std::isfinite(h)) h = 1.0;
    b.h = h;
    b.nx = static_cast<std::int64_t>(std::floor(ex / h)) + 1;
    b.ny = static_cast<std::int64_t>(std::floor(ey / h)) + 1;
    return static_cast<std::size_t>(b.nx * b.ny) + 1;
  }

  // Sorts the bucket's nodes by cell into `binned_` (offsets within the bucket: 32 bits).
  void Bin(Bucket& b) {
    if (b.count == 0) return;
    b.cellStart = nextStart_;
    const std::size_t cells = static_cast<std::size_t>(b.nx * b.ny);
    nextStart_ += cells + 1;
    std::uint32_t* start = starts_.data() + b.cellStart;
    for (std::size_t s = b.first; s < b.first + b.count; ++s)
      ++start[Cell(b, nodes_[static_cast<std::size_t>(members_[s])]) + 1];
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> fill(start, start + cells);
    for (std::size_t s = b.first; s < b.first + b.count; ++s) {
      const int i = members_[s];
      binned_[b.first + fill[Cell(b, nodes_[static_cast<std::size_t>(i)])]++] = i;
    }
  }

  std::int64_t Cx(const Bucket& b, const Vec3& p) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((p[b.ax] - b.lox) / b.h)), 0,
                                    b.nx - 1);
  }
  std::int64_t Cy(const Bucket& b, const Vec3& p) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((p[b.ay] - b.loy) / b.h)), 0,
                                    b.ny - 1);
  }
  std::size_t Cell(const Bucket& b, const Vec3& p) const {
    return static_cast<std::size_t>(Cy(b, p) * b.nx + Cx(b, p));
  }

  // The squared distance from node i to its nearest other node of the bucket (infinity: none).
  double Nearest2(const Bucket& b, int i) const {
    const Vec3& p = nodes_[static_cast<std::size_t>(i)];
    const std::int64_t cx = Cx(b, p), cy = Cy(b, p);
    const std::uint32_t* start = starts_.data() + b.cellStart;
    double best2 = std::numeric_limits<double>::infinity();
    // The cells x0..x1 of row y are consecutive: one range per row.
    const auto row = [&](std::int64_t y, std::int64_t x0, std::int64_t x1) {
      if (y < 0 || y >= b.ny) return;
      x0 = std::max<std::int64_t>(x0, 0);
      x1 = std::min<std::int64_t>(x1, b.nx - 1);
      if (x0 > x1) return;
      const std::size_t c0 = static_cast<std::size_t>(y * b.nx + x0),
                        c1 = static_cast<std::size_t>(y * b.nx + x1);
      for (std::size_t s = start[c0]; s < start[c1 + 1]; ++s) {
        const int j = binned_[b.first + s];
        if (j != i) best2 = std::min(best2, (nodes_[static_cast<std::size_t>(j)] - p).squaredNorm());
      }
    };
    const std::int64_t maxShell = std::max<std::int64_t>(std::max(b.nx, b.ny), 1);
    for (std::int64_t k = 1; k <= maxShell; ++k) {
      if (k == 1) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) row(cy + dy, cx - 1, cx + 1);
      } else {
        row(cy - k, cx - k, cx + k);
        row(cy + k, cx - k, cx + k);
        for (std::int64_t dy = -k + 1; dy <= k - 1; ++dy) {
          row(cy + dy, cx - k, cx - k);
          row(cy + dy, cx + k, cx + k);
        }
      }
      // A node k + 1 or more cells away is farther than k h along some axis.
      const double reach = static_cast<double>(k) * b.h;
      if (best2 <= reach * reach) break;
    }
    return best2;
  }

  const std::vector<Vec3>& nodes_;
  std::vector<int> members_;  // node indices by group
  std::vector<int> binned_;   // node indices by group, then cell
  std::vector<std::uint32_t> starts_;
  std::size_t nextStart_ = 0;
  std::vector<Bucket> buckets_;
};

}  // namespace

std::vector<double> NearestNeighbourDistances(const std::vector<Vec3>& nodes,
                                              const std::vector<int>& nodeGroup, double cellSize) {
  if (nodes.size() < 2) return std::vector<double>(nodes.size(), -1.0);
  return NearestSearch(nodes, nodeGroup, cellSize).Distances();
}

}  // namespace jointmesh
