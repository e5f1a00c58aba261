// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/BuildJointGraphs.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <unordered_map>
#include <utility>

namespace jointmesh {
namespace {

struct Segment2 {
  Vec2 a, b;
  Vec3 a3, b3;
  int label = -1;  // -1 boundary, -2 a Point contact (cuts, makes no edge), else the segment index
};

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parameters along s (in [0, 1]) where t touches or crosses it, within `tol` (a distance).
void CutParameters(const Segment2& s, const Segment2& t, double tol, std::vector<double>& params) {
  const Vec2 d = s.b - s.a, e = t.b - t.a;
  const double len = d.norm();
  if (len == 0.0) return;
  const double lenT = e.norm();
  auto along = [&](const Vec2& p) { return (p - s.a).dot(d) / (len * len); };
  auto distance = [&](const Vec2& p) { return std::abs(Cross(d, p - s.a)) / len; };
  // Ends of t on s.
  for (const Vec2& p : {t.a, t.b}) {
    const double f = along(p);
    if (distance(p) <= tol && f * len >= -tol && f * len <= len + tol)
      params.push_back(std::clamp(f, 0.0, 1.0));
  }
  const double den = Cross(d, e);
  if (std::abs(den) <= 1e-14 * len * lenT) return;  // parallel: only end points matter
  const double f = Cross(t.a - s.a, e) / den;
  const double g = Cross(t.a - s.a, d) / den;
  if (f * len >= -tol && f * len <= len + tol && g * lenT >= -tol && g * lenT <= lenT + tol)
    params.push_back(std::clamp(f, 0.0, 1.0));
}

// 2D points of one joint in a hash grid of cells of `tol`: the first point (in insertion order)
// within tol of a query, as a scan of all points finds it, in O(1) per query.
class VertexMerger {
 public:
  VertexMerger(const Vec2& lo, double tol) : lo_(lo), tol_(tol) {}
  int Find(const std::vector<Vec2>& pts, const Vec2& q) const {
    const auto [cx, cy] = Cell(q);
    int best = -1;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(Key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int v : it->second)
          if ((best < 0 || v < best) && (pts[static_cast<std::size_t>(v)] - q).norm() <= tol_) best = v;
      }
    return best;
  }
  void Add(const Vec2& q, int v) {
    const auto [cx, cy] = Cell(q);
    cells_[Key(cx, cy)].push_back(v);
  }

 private:
  std::pair<long long, long long> Cell(const Vec2& q) const {
    auto c = [&](double v, double l) {
      return static_cast<long long>(std::clamp(std::floor((v - l) / tol_), -1e15, 1e15));
    };
    return {c(q.x(), lo_.x()), c(q.y(), lo_.y())};
  }
  static std::uint64_t Key(long long x, long long y) {
    return static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(y);
  }
  Vec2 lo_;
  double tol_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

// For each segment the others whose boxes, grown by 2 tol, overlap its own: the only ones that
// can cut it (CutParameters). A uniform grid of about as many cells as segments; every pair
// when there are few.
std::vector<std::vector<int>> CutCandidates(const std::vector<Segment2>& segs, double tol) {
  const std::size_t n = segs.size();
  std::vector<std::vector<int>> out(n);
  std::vector<Vec2> lo(n), hi(n);
  Vec2 all0 = segs.front().a, all1 = all0;
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = segs[i].a.cwiseMin(segs[i].b) - Vec2::Constant(2 * tol);
    hi[i] = segs[i].a.cwiseMax(segs[i].b) + Vec2::Constant(2 * tol);
    all0 = all0.cwiseMin(lo[i]);
    all1 = all1.cwiseMax(hi[i]);
  }
  auto overlap = [&](std::size_t i, std::size_t j) {
    return !((lo[j].array() > hi[i].array()).any() || (hi[j].array() < lo[i].array()).any());
  };
  const int side = n <= 64 ? 1 : static_cast<int>(std::sqrt(static_cast<double>(n)));
  const Vec2 size = (all1 - all0).cwiseMax(Vec2::Constant(1e-300));
  auto cell = [&](double v, double l, double w) {
    return std::clamp(static_cast<int>((v - l) / w * side), 0, side - 1);
  };
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(side * side));
  for (std::size_t i = 0; i < n; ++i)
    for (int y = cell(lo[i].y(), all0.y(), size.y()); y <= cell(hi[i].y(), all0.y(), size.y()); ++y)
      for (int x = cell(lo[i].x(), all0.x(), size.x()); x <= cell(hi[i].x(), all0.x(), size.x()); ++x)
        grid[static_cast<std::size_t>(y * side + x)].push_back(static_cast<int>(i));
  for (const std::vector<int>& c : grid)
    for (int i : c)
      for (int j : c)
        if (i != j && overlap(static_cast<std::size_t>(i), static_cast<std::size_t>(j)))
          out[static_cast<std::size_t>(i)].push_back(j);
  for (std::vector<int>& o : out) {
    std::sort(o.begin(), o.end());
    o.erase(std::unique(o.begin(), o.end()), o.end());
  }
  return out;
}

}  // namespace

std::vector<JointGraph> BuildJointGraphs(const NetworkGeometry& geometry) {
  const std::size_t n = geometry.joints.size();
  std::vector<std::vector<int>> segmentsOf(n);
  for (std::size_t s = 0; s < geometry.segments.size(); ++s) {
    segmentsOf[static_cast<std::size_t>(geometry.segments[s].jointA)].push_back(static_cast<int>(s));
    segmentsOf[static_cast<std::size_t>(geometry.segments[s].jointB)].push_back(static_cast<int>(s));
  }

  std::vector<JointGraph> graphs(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PlanarPolygon& poly = geometry.joints[k].polygon;
    const double tol = kGraphMergeTolerance * poly.Diameter();
    JointGraph& g = graphs[k];
    g.joint = static_cast<int>(k);

    std::vector<Segment2> segs;
    const std::size_t nv = poly.Size();
    for (std::size_t i = 0; i < nv; ++i) {
      const std::size_t j = (i + 1) % nv;
      segs.push_back({poly.vertices2d[i], poly.vertices2d[j], poly.vertices[i], poly.vertices[j], -1});
    }
    for (int s : segmentsOf[k]) {
      const IntersectionSegment& is = geometry.segments[static_cast<std::size_t>(s)];
      if (is.kind == ContactKind::Point || (is.p1 - is.p0).norm() <= tol) {
        const Vec2 q = poly.plane.Project(is.p0);
        segs.push_back({q, q, is.p0, is.p0, -2});
        continue;
      }
      segs.push_back({poly.plane.Project(is.p0), poly.plane.Project(is.p1), is.p0, is.p1, s});
    }

    // Vertices: merged when closer than tol; the first one added keeps its 3D position
    // (boundary vertices come first, so they stay bit for bit).
    Vec2 lo = segs.front().a;
    for (const Segment2& sg : segs) lo = lo.cwiseMin(sg.a).cwiseMin(sg.b);
    VertexMerger merger(lo, tol);
    auto vertexOf = [&](const Vec2& q, const Vec3& q3) {
      const int found = merger.Find(g.vertices2d, q);
      if (found >= 0) return found;
      g.vertices2d.push_back(q);
      g.vertices.push_back(q3);
      merger.Add(q, static_cast<int>(g.vertices2d.size()) - 1);
      return static_cast<int>(g.vertices2d.size()) - 1;
    };
    for (const Segment2& s : segs) vertexOf(s.a, s.a3);

    std::set<std::array<int, 2>> seen;
    const std::vector<std::vector<int>> candidates = CutCandidates(segs, tol);
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (segs[i].label == -2) continue;
      std::vector<double> params{0.0, 1.0};
      for (int j : candidates[i]) CutParameters(segs[i], segs[static_cast<std::size_t>(j)], tol, params);
      std::sort(params.begin(), params.end());
      std::vector<int> chain;
      for (double f : params) {
        const Vec2 q = f == 0.0   ? segs[i].a
                       : f == 1.0 ? segs[i].b
                                  : Vec2(segs[i].a + f * (segs[i].b - segs[i].a));
        const Vec3 q3 = f == 0.0   ? segs[i].a3
                        : f == 1.0 ? segs[i].b3
                                   : Vec3(segs[i].a3 + f * (segs[i].b3 - segs[i].a3));
        const int v = vertexOf(q, q3);
        if (chain.empty() || chain.back() != v) chain.push_back(v);
      }
      for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
        const std::array<int, 2> key{std::min(chain[c], chain[c + 1]), std::max(chain[c], chain[c + 1])};
        if (!seen.insert(key).second) continue;  // boundary edges come first and win
        g.edges.push_back({chain[c], chain[c + 1]});
        g.edgeSegment.push_back(segs[i].label);
      }
    }
  }
  return graphs;
}

}  // namespace jointmesh
