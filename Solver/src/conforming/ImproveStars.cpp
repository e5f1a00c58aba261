// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/ImproveStars.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace jointmesh {

double SignedQuality(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (!(area2 > 0)) return -1.0;
  const double x = (b - c).norm(), y = (c - a).norm(), z = (a - b).norm();
  return (y + z - x) * (z + x - y) * (x + y - z) / (x * y * z);
}

namespace {

// The incident triangles of every node, increasing, in one array (no allocation per node).
class Stars {
 public:
  struct Star {
    const int *b, *e;
    const int* begin() const { return b; }
    const int* end() const { return e; }
    bool empty() const { return b == e; }
    std::size_t size() const { return static_cast<std::size_t>(e - b); }
  };
  Stars(const std::vector<std::array<int, 3>>& tris, std::size_t n)
      : start_(n + 1, 0), tris_(3 * tris.size()) {
    for (const auto& tr : tris)
      for (int c : tr) ++start_[static_cast<std::size_t>(c) + 1];
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int c : tris[t])
        tris_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<int>(t);
  }
  Star Of(std::size_t i) const { return Star{tris_.data() + start_[i], tris_.data() + start_[i + 1]}; }

 private:
  std::vector<int> start_, tris_;
};

class StarSmoother {
 public:
  StarSmoother(std::vector<Vec2>& pts, const std::vector<std::array<int, 3>>& tris)
      : pts_(pts), tris_(tris), stars_(tris, pts.size()), triQ_(tris.size()) {
    // Radius ratio of every triangle at the current positions (updated around each moved node),
    // so a node's current smallest ratio is not recomputed every sweep: the same values.
    for (std::size_t t = 0; t < tris.size(); ++t) triQ_[t] = TriangleQ(static_cast<int>(t));
  }
  Stars::Star StarOf(std::size_t i) const { return stars_.Of(i); }

  // When the smallest ratio of node i's star is under `below`, moves i to the best candidate
  // if that raises it; true when it moved. With `line` (a sliding node's two boundary
  // neighbours) the candidates are projected on the segment between them.
  bool Improve(std::size_t i, double below, const std::array<int, 2>* line = nullptr) {
    double current = INFINITY;
    for (int t : StarOf(i)) current = std::min(current, triQ_[static_cast<std::size_t>(t)]);
    if (current >= below) return false;
    Vec2 mean = Vec2::Zero(), centroid = Vec2::Zero();
    double area = 0;
    for (int t : StarOf(i)) {
      const auto& tr = tris_[static_cast<std::size_t>(t)];
      const Vec2 &a = pts_[static_cast<std::size_t>(tr[0])], &b = pts_[static_cast<std::size_t>(tr[1])],
                 &c = pts_[static_cast<std::size_t>(tr[2])];
      for (int v : tr)
        if (static_cast<std::size_t>(v) != i) mean += pts_[static_cast<std::size_t>(v)];
      const double w = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      centroid += w * (a + b + c) / 3.0;
      area += w;
    }
    mean /= 2.0 * static_cast<double>(StarOf(i).size());
    if (area > 0) centroid /= area;
    double best = current;
    Vec2 bestQ = pts_[i];
    std::array<Vec2, 5> candidates{mean, centroid, Vec2(0.5 * (mean + pts_[i])),
                                   Vec2(0.5 * (centroid + pts_[i])), pts_[i]};
    std::size_t count = 4;
    if (line) {
      const Vec2& a = pts_[static_cast<std::size_t>((*line)[0])];
      const Vec2 d = pts_[static_cast<std::size_t>((*line)[1])] - a;
      const double d2 = d.squaredNorm();
      const Vec2 p = pts_[i] - a;
      // Not on one line with its neighbours (a corner): it stays.
      if (!(d2 > 0) || std::abs(d.x() * p.y() - d.y() * p.x()) > 1e-9 * d2) return false;
      candidates[4] = a + 0.5 * d;
      count = 5;
      for (std::size_t c = 0; c < 4; ++c)
        candidates[c] = a + std::clamp((candidates[c] - a).dot(d) / d2, 0.15, 0.85) * d;
    }
    if (search_) {
      Search(i, line, candidates, count, best, bestQ);
      if (!(bestQ != pts_[i])) return false;
      pts_[i] = bestQ;
      for (int t : StarOf(i)) triQ_[static_cast<std::size_t>(t)] = TriangleQ(t);
      return true;
    }
    for (std::size_t c = 0; c < count; ++c) {
      const Vec2& q = candidates[c];
      const double m = StarMin(i, q, best + 1e-12);
      if (m > best + 1e-12) {
        best = m;
        bestQ = q;
      }
    }
    if (!(best > current)) return false;
    pts_[i] = bestQ;
    for (int t : StarOf(i)) triQ_[static_cast<std::size_t>(t)] = TriangleQ(t);
    return true;
  }

  // Also search the max-min position of each treated node (ApexOfWorst, Search).
  void SetSearch(bool on) { search_ = on; }

 private:
  // The apex over the opposite edge of the star's worst triangle that makes it equilateral (the
  // frontal meshers' ideal point: the edge is often a fixed 1D piece).
  Vec2 ApexOfWorst(std::size_t i) const {
    int worst = -1;
    for (int t : StarOf(i))
      if (worst < 0 || triQ_[static_cast<std::size_t>(t)] < triQ_[static_cast<std::size_t>(worst)]) worst = t;
    const auto& tr = tris_[static_cast<std::size_t>(worst)];
    std::size_t k = 0;
    while (static_cast<std::size_t>(tr[k]) != i) ++k;
    const Vec2& a = pts_[static_cast<std::size_t>(tr[(k + 1) % 3])];
    const Vec2 d = pts_[static_cast<std::size_t>(tr[(k + 2) % 3])] - a;
    return a + 0.5 * d + 0.8660254037844386 * Vec2(-d.y(), d.x());
  }
  // Compass search of the smallest ratio of node i's star from (best, bestQ): the ideal apex of
  // the worst triangle and halfway to it first, then steps in 8 directions (along the line for
  // a sliding node, kept within 15%-85% of it), halved when none improves.
  void Search(std::size_t i, const std::array<int, 2>* line, const std::array<Vec2, 5>& candidates,
              std::size_t count, double& best, Vec2& bestQ) {
    const Vec2 apex = ApexOfWorst(i);
    double h = 0;
    std::size_t nv = 0;
    for (int t : StarOf(i))
      for (int v : tris_[static_cast<std::size_t>(t)])
        if (static_cast<std::size_t>(v) != i) {
          h += (pts_[static_cast<std::size_t>(v)] - pts_[i]).norm();
          ++nv;
        }
    if (nv == 0) return;
    h /= static_cast<double>(nv);
    Vec2 a = Vec2::Zero(), d = Vec2::Zero();
    double d2 = 0;
    if (line) {
      a = pts_[static_cast<std::size_t>((*line)[0])];
      d = pts_[static_cast<std::size_t>((*line)[1])] - a;
      d2 = d.squaredNorm();
    }
    const auto place = [&](const Vec2& q) {
      return line ? Vec2(a + std::clamp((q - a).dot(d) / d2, 0.15, 0.85) * d) : q;
    };
    const double floor = std::min(best, kTarget);
    double bestDeficit = StarDeficit(i, bestQ, nullptr);
    const auto tryAt = [&](const Vec2& q) {
      const Vec2 p = place(q);
      double m = 0;
      const double deficit = StarDeficit(i, p, &m);
      if (!(m > 0) || m < floor || !(deficit < bestDeficit - 1e-12)) return false;
      best = m;
      bestQ = p;
      bestDeficit = deficit;
      return true;
    };
    for (std::size_t c = 0; c < count; ++c) tryAt(candidates[c]);
    tryAt(apex);
    tryAt(0.5 * (apex + pts_[i]));
    static const std::array<Vec2, 8> dirs{Vec2(1, 0),  Vec2(0.7071067811865476, 0.7071067811865476),
                                          Vec2(0, 1),  Vec2(-0.7071067811865476, 0.7071067811865476),
                                          Vec2(-1, 0), Vec2(-0.7071067811865476, -0.7071067811865476),
                                          Vec2(0, -1), Vec2(0.7071067811865476, -0.7071067811865476)};
    const Vec2 u = line ? Vec2(d / std::sqrt(d2)) : Vec2(1, 0);
    double step = 0.1 * h;
    for (int round = 0; round < kSearchRounds && step > 1e-3 * h; ++round) {
      const Vec2 from = bestQ;
      bool improved = false;
      if (line) {
        for (double sgn : {1.0, -1.0}) improved = tryAt(from + sgn * step * u) || improved;
      } else {
        for (const Vec2& dir : dirs) improved = tryAt(from + step * dir) || improved;
      }
      if (!improved) step *= 0.5;
    }
  }
  static constexpr int kSearchRounds = 40;

  double TriangleQ(int t) const {
    const auto& tr = tris_[static_cast<std::size_t>(t)];
    return SignedQuality(pts_[static_cast<std::size_t>(tr[0])], pts_[static_cast<std::size_t>(tr[1])],
                         pts_[static_cast<std::size_t>(tr[2])]);
  }
  // Sum of the squared shortfalls under kTarget of node i's star with i at q (infinite when a
  // triangle falls under both its current ratio and kKeep); its smallest ratio in *min.
  double StarDeficit(std::size_t i, const Vec2& q, double* min) {
    const Vec2 keep = pts_[i];
    pts_[i] = q;
    double m = INFINITY, deficit = 0;
    bool dropped = false;
    for (int t : StarOf(i)) {
      const double r = TriangleQ(t);
      m = std::min(m, r);
      if (r < kTarget) deficit += (kTarget - r) * (kTarget - r);
      dropped = dropped || r < std::min(triQ_[static_cast<std::size_t>(t)], kKeep);
    }
    if (dropped) deficit = INFINITY;
    pts_[i] = keep;
    if (min) *min = m;
    return deficit;
  }
  // dfn128 p01 (with InsertInBadTriangles): target 0.92 0.8990, 0.95 0.8981, 1.0 0.8994 and the
  // mean 0.9858 kept (0.9853 with 0.92); no triangle dropped under 0.7 0.8998, under 0.8 0.9000
  // (and 81 / 85 under 20 degrees against 91 without).
  static constexpr double kTarget = 1.0;
  static constexpr double kKeep = 0.8;
  // The smallest ratio of node i's star with i at q, or a ratio <= `stop` once one is there
  // (the caller rejects q then: the same moves, fewer ratios computed; issue 18).
  double StarMin(std::size_t i, const Vec2& q, double stop) {
    const Vec2 keep = pts_[i];
    pts_[i] = q;
    double m = INFINITY;
    for (int t : StarOf(i)) {
      m = std::min(m, TriangleQ(t));
      if (m <= stop) break;
    }
    pts_[i] = keep;
    return m;
  }

  std::vector<Vec2>& pts_;
  const std::vector<std::array<int, 3>>& tris_;
  const Stars stars_;
  std::vector<double> triQ_;
  bool search_ = false;
};

// The two boundary neighbours (previous, next along the counter-clockwise boundary) of every
// node marked kStarSlide, from the edges that only one triangle has; {-1, -1} where there are
// not exactly one of each. The directed edges are grouped by their first node (a counting sort;
// a sort of all of them and a binary search per edge were 5-7% of the conforming method): an
// edge is a boundary edge when its second node has no edge back.
std::vector<std::array<int, 2>> BoundaryNeighbours(const std::vector<char>& move,
                                                   const std::vector<std::array<int, 3>>& tris) {
  const std::size_t n = move.size();
  std::vector<std::array<int, 2>> line(n, {-1, -1});
  std::vector<int> start(n + 1, 0), to(3 * tris.size());
  for (const auto& t : tris)
    for (int c : t) ++start[static_cast<std::size_t>(c) + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& t : tris)
      for (std::size_t c = 0; c < 3; ++c)
        to[static_cast<std::size_t>(fill[static_cast<std::size_t>(t[c])]++)] = t[(c + 1) % 3];
  }
  std::vector<char> seen(n, 0);  // bit 1: a previous neighbour, bit 2: a next one; 4: more
  for (std::size_t ua = 0; ua < n; ++ua)
    for (int k = start[ua]; k < start[ua + 1]; ++k) {
      const int a = static_cast<int>(ua), b = to[static_cast<std::size_t>(k)];
      const auto ub = static_cast<std::size_t>(b);
      const int *back = to.data() + start[ub], *backEnd = to.data() + start[ub + 1];
      if (std::find(back, backEnd, a) != backEnd) continue;  // inner edge
      if (move[ua] == kStarSlide) {
        seen[ua] = static_cast<char>(seen[ua] | ((seen[ua] & 2) ? 4 : 2));
        line[ua][1] = b;
      }
      if (move[ub] == kStarSlide) {
        seen[ub] = static_cast<char>(seen[ub] | ((seen[ub] & 1) ? 4 : 1));
        line[ub][0] = a;
      }
    }
  for (std::size_t i = 0; i < n; ++i)
    if (seen[i] != 3) line[i] = {-1, -1};
  return line;
}

}  // namespace

void ImproveStars(std::vector<Vec2>& pts, std::size_t n1, const std::vector<char>& fixed,
                  const std::vector<std::array<int, 3>>& tris, int sweeps, double below) {
  std::vector<char> move(pts.size(), kStarFixed);
  for (std::size_t i = n1; i < pts.size(); ++i) move[i] = fixed[i - n1] ? kStarFixed : kStarFree;
  ImproveStars(pts, move, tris, sweeps, below);
}

void ImproveStars(std::vector<Vec2>& pts, const std::vector<char>& move,
                  const std::vector<std::array<int, 3>>& tris, int sweeps, double below, bool search) {
  StarSmoother smoother(pts, tris);
  smoother.SetSearch(search);
  const bool sliding = std::find(move.begin(), move.end(), kStarSlide) != move.end();
  const std::vector<std::array<int, 2>> line =
      sliding ? BoundaryNeighbours(move, tris) : std::vector<std::array<int, 2>>();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool moved = false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (move[i] == kStarFixed || smoother.StarOf(i).empty()) continue;
      if (move[i] == kStarSlide) {
        if (line[i][0] >= 0 && smoother.Improve(i, below, &line[i])) moved = true;
      } else if (smoother.Improve(i, below)) {
        moved = true;
      }
    }
    if (!moved) break;
  }
}

}  // namespace jointmesh
