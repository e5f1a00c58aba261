// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/InsertInBadTriangles.h"

#include "conforming/ImproveStars.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace jointmesh {

namespace {

std::uint64_t EdgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

double Q(const std::vector<Vec2>& pts, const std::array<int, 3>& t) {
  return SignedQuality(pts[static_cast<std::size_t>(t[0])], pts[static_cast<std::size_t>(t[1])],
                       pts[static_cast<std::size_t>(t[2])]);
}

class Inserter {
 public:
  Inserter(std::vector<Vec2>& pts, std::vector<char>& move, std::vector<std::array<int, 3>>& tris,
           const std::vector<std::array<int, 2>>& innerEdges, int sweeps, double below)
      : pts_(pts), move_(move), tris_(tris), sweeps_(sweeps), below_(below) {
    for (const auto& e : innerEdges) constraints_.push_back(EdgeKey(e[0], e[1]));
    std::sort(constraints_.begin(), constraints_.end());
  }

  bool Try(std::size_t t) {
    if (!(Q(pts_, tris_[t]) < below_)) return false;
    const std::vector<Vec2> keepPts = pts_;
    const std::vector<std::array<int, 3>> keepTris = tris_;
    const std::array<int, 3> abc = tris_[t];
    const int p = static_cast<int>(pts_.size());
    pts_.push_back((pts_[static_cast<std::size_t>(abc[0])] + pts_[static_cast<std::size_t>(abc[1])] +
                    pts_[static_cast<std::size_t>(abc[2])]) /
                   3.0);
    move_.push_back(kStarFree);
    const std::array<std::size_t, 3> slots{t, tris_.size(), tris_.size() + 1};
    tris_[t] = {abc[0], abc[1], p};
    tris_.push_back({abc[1], abc[2], p});
    tris_.push_back({abc[2], abc[0], p});
    for (std::size_t s : slots) FlipOpposite(s, p);
    Smooth(p);
    if (Better(keepPts, keepTris)) return true;
    pts_ = keepPts;
    tris_ = keepTris;
    move_.pop_back();
    return false;
  }

 private:
  // Triangle s = (u, v, p): flips u-v when it is no constraint and the flip raises the smaller
  // ratio of the two triangles on it.
  void FlipOpposite(std::size_t s, int p) {
    const int u = tris_[s][0], v = tris_[s][1];
    if (std::binary_search(constraints_.begin(), constraints_.end(), EdgeKey(u, v))) return;
    for (std::size_t o = 0; o < tris_.size(); ++o) {
      const auto& n = tris_[o];
      for (std::size_t c = 0; c < 3; ++c) {
        if (n[c] != v || n[(c + 1) % 3] != u) continue;
        const int x = n[(c + 2) % 3];
        const std::array<int, 3> f1{p, u, x}, f2{p, x, v};
        const double before = std::min(Q(pts_, tris_[s]), Q(pts_, n));
        const double after = std::min(Q(pts_, f1), Q(pts_, f2));
        if (after > before) {
          tris_[s] = f1;
          tris_[o] = f2;
        }
        return;
      }
    }
  }
  // The new node p and its movable neighbours, smoothed with the search.
  void Smooth(int p) {
    std::vector<char> local(move_.size(), kStarFixed);
    local[static_cast<std::size_t>(p)] = kStarFree;
    for (const auto& tr : tris_)
      if (tr[0] == p || tr[1] == p || tr[2] == p)
        for (int v : tr) local[static_cast<std::size_t>(v)] = move_[static_cast<std::size_t>(v)];
    ImproveStars(pts_, local, tris_, sweeps_, 1.0, true);
  }
  // Over the triangles at the nodes that moved or whose triangles changed: fewer under below_,
  // and no smaller minimum, than before.
  bool Better(const std::vector<Vec2>& keepPts, const std::vector<std::array<int, 3>>& keepTris) const {
    std::vector<char> touched(pts_.size(), 0);
    for (std::size_t i = 0; i < keepPts.size(); ++i) touched[i] = keepPts[i] != pts_[i];
    touched.back() = 1;
    for (std::size_t s = 0; s < keepTris.size(); ++s)
      if (keepTris[s] != tris_[s])
        for (int v : keepTris[s]) touched[static_cast<std::size_t>(v)] = 1;
    const auto tally = [&](const std::vector<Vec2>& pts, const std::vector<std::array<int, 3>>& tris,
                           std::size_t& under, double& least) {
      under = 0;
      least = INFINITY;
      for (const auto& tr : tris) {
        if (!touched[static_cast<std::size_t>(tr[0])] && !touched[static_cast<std::size_t>(tr[1])] &&
            !touched[static_cast<std::size_t>(tr[2])])
          continue;
        const double q = Q(pts, tr);
        under += q < below_;
        least = std::min(least, q);
      }
    };
    std::size_t underBefore = 0, underAfter = 0;
    double leastBefore = 0, leastAfter = 0;
    tally(keepPts, keepTris, underBefore, leastBefore);
    tally(pts_, tris_, underAfter, leastAfter);
    return leastAfter > 0 && underAfter < underBefore && leastAfter >= std::min(leastBefore, kFloor);
  }

  // The smallest ratio of those triangles may fall, but not under this (dfn128 p01 0.8984 when it
  // may not fall at all, 0.8990 with 0.8 or 0.7).
  static constexpr double kFloor = 0.8;
  std::vector<Vec2>& pts_;
  std::vector<char>& move_;
  std::vector<std::array<int, 3>>& tris_;
  std::vector<std::uint64_t> constraints_;
  const int sweeps_;
  const double below_;
};

}  // namespace

std::size_t InsertInBadTriangles(std::vector<Vec2>& pts, std::vector<char>& move,
                                 std::vector<std::array<int, 3>>& tris,
                                 const std::vector<std::array<int, 2>>& innerEdges, int sweeps,
                                 double below) {
  Inserter inserter(pts, move, tris, innerEdges, sweeps, below);
  std::size_t inserted = 0;
  // One pass over the input triangles (a second one gave dfn128 p01 0.9002 against 0.9000 for 20%
  // more CPU).
  const std::size_t n = tris.size();
  // Each trial copies and rescans the whole piece (O(bad x n)): a 20,000-vertex disc took 195 s
  // instead of 4. Until the trials are local, pieces above kMaxTriangles skip the pass (the
  // largest of dfn128, hexagons:1800 and dense:1000 has 1,843 triangles, so their meshes are
  // unchanged by the limit).
  constexpr std::size_t kMaxTriangles = 5000;
  if (n > kMaxTriangles) return 0;
  for (std::size_t t = 0; t < n; ++t) inserted += inserter.Try(t);
  return inserted;
}

}  // namespace jointmesh
