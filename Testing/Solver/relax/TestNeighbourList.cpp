// SPDX-License-Identifier: GPL-3.0-or-later
// The Verlet list against a brute-force O(N^2) pair search: exactly the pairs closer than the
// cutoff, both ways, each once; the `listed` flags; the same list for 1 and 2 threads; a sparse
// planar cloud (cells enlarged) still exact.

#include "relax/NeighbourList.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

using namespace jointmesh::detail;

namespace {

struct Cloud {
  std::vector<double> x, y, z;
};

// n points uniform in the box [0, sx] x [0, sy] x [0, sz] (splitmix64, reproducible).
Cloud RandomCloud(std::size_t n, double sx, double sy, double sz, std::uint64_t seed) {
  auto next = [&seed]() {
    std::uint64_t v = (seed += 0x9e3779b97f4a7c15ull);
    v = (v ^ (v >> 30)) * 0xbf58476d1ce4e5b9ull;
    v = (v ^ (v >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((v ^ (v >> 31)) >> 11) * 0x1.0p-53;
  };
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back(sx * next());
    c.y.push_back(sy * next());
    c.z.push_back(sz * next());
  }
  return c;
}

using Pairs = std::set<std::pair<int, int>>;

Pairs BruteForce(const Cloud& c, double cutoff, const std::vector<char>* listed = nullptr) {
  Pairs out;
  const int n = static_cast<int>(c.x.size());
  for (int i = 0; i < n; ++i) {
    if (listed != nullptr && !(*listed)[static_cast<std::size_t>(i)]) continue;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      const double dx = c.x[b] - c.x[a], dy = c.y[b] - c.y[a], dz = c.z[b] - c.z[a];
      if (dx * dx + dy * dy + dz * dz < cutoff * cutoff) out.insert({i, j});
    }
  }
  return out;
}

// The list's pairs (i, j); fails on a duplicate.
Pairs Listed(const NeighbourList& list, std::size_t n) {
  Pairs out;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = list.Start()[i]; k < list.Start()[i + 1]; ++k) {
      const bool fresh = out.insert({static_cast<int>(i), list.Index()[static_cast<std::size_t>(k)]}).second;
      EXPECT_TRUE(fresh) << "pair listed twice: " << i;
    }
  return out;
}

}  // namespace

TEST(NeighbourList, RandomCloudMatchesBruteForce) {
  // r = 0.1, skin 1.5 r: cutoff (2 + 1.5) r. 3000 points in 4 x 3 x 1: about 17 neighbours each.
  const double cutoff = 3.5 * 0.1;
  const Cloud c = RandomCloud(3000, 4.0, 3.0, 1.0, 42);
  NeighbourList list;
  list.Build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), cutoff, 1);
  ASSERT_GE(list.CellSize(), cutoff);
  const Pairs expected = BruteForce(c, cutoff);
  EXPECT_GT(expected.size(), 3000u * 10);
  EXPECT_EQ(Listed(list, c.x.size()), expected);  // every pair within the cutoff, none farther
  std::size_t longest = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    longest = std::max(longest, static_cast<std::size_t>(list.Start()[i + 1] - list.Start()[i]));
  EXPECT_EQ(list.Longest(), longest);

  // The same list, in the same order, on 2 threads.
  NeighbourList two;
  two.Build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), cutoff, 2);
  EXPECT_EQ(two.Start(), list.Start());
  EXPECT_EQ(two.Index(), list.Index());
}

TEST(NeighbourList, OnlyFlaggedParticlesGetAListButAllAppear) {
  const double cutoff = 0.35;
  const Cloud c = RandomCloud(1500, 2.0, 2.0, 1.0, 7);
  std::vector<char> listed(c.x.size());
  for (std::size_t i = 0; i < listed.size(); ++i) listed[i] = i % 3 == 0;
  NeighbourList list;
  list.Build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), cutoff, 2, listed.data());
  const Pairs got = Listed(list, c.x.size());
  EXPECT_EQ(got, BruteForce(c, cutoff, &listed));
  bool unflaggedNeighbour = false;
  for (const auto& [i, j] : got) unflaggedNeighbour |= listed[static_cast<std::size_t>(j)] == 0;
  EXPECT_TRUE(unflaggedNeighbour);
}

TEST(NeighbourList, SparsePlanarCloudWithEnlargedCellsIsExact) {
  // 2000 points on a 200 x 200 square (z = 0): the dense grid of 0.35-cells would hold
  // 570^2 cells, more than 4 N + 4096, so the cells are enlarged; the list stays exact.
  const double cutoff = 0.35;
  Cloud c = RandomCloud(2000, 200.0, 200.0, 0.0, 3);
  // Clusters so that some pairs are close: every fourth point gets a partner nearby.
  for (std::size_t i = 0; i < 2000; i += 4) {
    c.x.push_back(c.x[i] + 0.2);
    c.y.push_back(c.y[i] + 0.1);
    c.z.push_back(0.05);
  }
  NeighbourList list;
  list.Build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), cutoff, 1);
  EXPECT_GT(list.CellSize(), cutoff);
  const Pairs expected = BruteForce(c, cutoff);
  EXPECT_GE(expected.size(), 2u * 500);
  EXPECT_EQ(Listed(list, c.x.size()), expected);
}
