// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/FindOverlappingBoxes.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace jointmesh {

std::vector<std::array<int, 2>> FindOverlappingBoxes(const std::vector<Box>& boxes) {
  std::vector<std::array<int, 2>> pairs;
  const int n = static_cast<int>(boxes.size());
  if (n < 2) return pairs;

  Box all = Box::Empty();
  double meanSize = 0.0;
  for (const Box& b : boxes) {
    all.Extend(b.lo);
    all.Extend(b.hi);
    meanSize += (b.hi - b.lo).maxCoeff();
  }
  meanSize /= n;
  const double extent = (all.hi - all.lo).maxCoeff();
  // Cells about the mean box size; at most ~2^20 cells a side so keys fit in 64 bits.
  const double cell = std::max({meanSize, extent / (1 << 20), 1e-300});

  auto cellOf = [&](double x, int axis) {
    return static_cast<std::int64_t>(std::floor((x - all.lo[axis]) / cell));
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<std::uint64_t>((i << 42) | (j << 21) | k);
  };

  // A box goes into every cell it touches; a box touching too many cells is "big" and is
  // tested against all boxes instead (keeps memory linear for a few huge joints).
  constexpr std::int64_t kMaxCellsPerBox = 512;
  std::vector<std::pair<std::uint64_t, int>> entries;
  entries.reserve(static_cast<std::size_t>(n) * 4);
  std::vector<int> big;
  std::vector<char> isBig(static_cast<std::size_t>(n), 0);
  for (int b = 0; b < n; ++b) {
    std::int64_t lo[3], hi[3], count = 1;
    for (int a = 0; a < 3; ++a) {
      lo[a] = cellOf(boxes[b].lo[a], a);
      hi[a] = cellOf(boxes[b].hi[a], a);
      count *= hi[a] - lo[a] + 1;
    }
    if (count > kMaxCellsPerBox) {
      big.push_back(b);
      isBig[static_cast<std::size_t>(b)] = 1;
      continue;
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) entries.emplace_back(key(i, j, k), b);
  }
  std::sort(entries.begin(), entries.end());

  for (std::size_t s = 0; s < entries.size();) {
    std::size_t e = s;
    while (e < entries.size() && entries[e].first == entries[s].first) ++e;
    for (std::size_t x = s; x < e; ++x) {
      for (std::size_t y = x + 1; y < e; ++y) {
        const Box& bx = boxes[static_cast<std::size_t>(entries[x].second)];
        const Box& by = boxes[static_cast<std::size_t>(entries[y].second)];
        if (!bx.Overlaps(by)) continue;
        // Report the pair only from the cell holding the low corner of the boxes' overlap, so
        // each pair is found once without a hash set.
        const Vec3 corner = bx.lo.cwiseMax(by.lo);
        if (key(cellOf(corner.x(), 0), cellOf(corner.y(), 1), cellOf(corner.z(), 2)) != entries[s].first)
          continue;
        const int i = entries[x].second, j = entries[y].second;
        pairs.push_back({std::min(i, j), std::max(i, j)});
      }
    }
    s = e;
  }
  for (int b : big) {
    for (int o = 0; o < n; ++o) {
      if (o == b || (isBig[static_cast<std::size_t>(o)] && o < b)) continue;
      if (boxes[static_cast<std::size_t>(b)].Overlaps(boxes[static_cast<std::size_t>(o)]))
        pairs.push_back({std::min(b, o), std::max(b, o)});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace jointmesh
