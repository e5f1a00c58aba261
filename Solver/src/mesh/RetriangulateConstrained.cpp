// SPDX-License-Identifier: GPL-3.0-or-later
// Written here rather than with CGAL's Constrained_Delaunay_triangulation_2: CGAL 5.5 cannot move
// a vertex of a constrained triangulation, and keeping one CDT per joint alive through the
// smoothing would hold CGAL's ~150 bytes per vertex and face for every joint of a thread. The
// predicates are CGAL's exact ones.
#include "mesh/RetriangulateConstrained.h"

#include "mesh/CgalTriangulation.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace jointmesh {

using namespace detail;

namespace {

// The triangles as half-edges: half-edge 3t + i is the edge of triangle t opposite its corner i,
// from corner i + 1 to corner i + 2; twin_ is the opposite half-edge (-1 on the boundary).
class FlipMesh {
 public:
  FlipMesh(const std::vector<Vec2>& points, std::vector<std::array<int, 3>>& tris)
      : tris_(tris), pts_(points.size()) {
    for (std::size_t k = 0; k < points.size(); ++k) pts_[k] = Point(points[k].x(), points[k].y());
  }

  // Puts every point that no triangle uses into the triangles: inside a triangle (strictly), it
  // splits it in three; between the ends a, b of a triangle's edge when the boundary edges have
  // (a, p) and (p, b) (a boundary piece split at p), it splits it in two. False when a point is
  // neither (outside the domain, on an inner edge, a duplicate): the caller starts afresh.
  // A split inner piece (the inner edges have (a, p) and (p, b), a shared split of an intersection
  // line) splits both triangles on a-b in two.
  bool InsertUnused(const std::vector<std::array<int, 2>>& boundaryEdges,
                    const std::vector<std::array<int, 2>>& innerEdges) {
    std::vector<char> used(pts_.size(), 0);
    for (const auto& t : tris_)
      for (int v : t)
        if (v >= 0 && Idx(v) < pts_.size()) used[Idx(v)] = 1;
    for (const auto& t : tris_)
      for (int v : t)
        if (v < 0 || Idx(v) >= pts_.size()) return false;
    // The unused points' neighbours along the boundary edges and along the inner edges (a split
    // piece: two of them); a third neighbour marks the point as neither (-2).
    std::vector<std::array<int, 2>> partner(pts_.size(), {-1, -1}), innerPartner(pts_.size(), {-1, -1});
    const auto collect = [&](const std::vector<std::array<int, 2>>& edges,
                             std::vector<std::array<int, 2>>& to) {
      for (const auto& e : edges)
        for (int s = 0; s < 2; ++s) {
          const int v = e[Idx(s)], w = e[Idx(1 - s)];
          if (v < 0 || Idx(v) >= pts_.size() || used[Idx(v)]) continue;
          auto& pp = to[Idx(v)];
          if (pp[0] == -1)
            pp[0] = w;
          else if (pp[1] == -1)
            pp[1] = w;
          else
            pp = {-2, -2};
        }
    };
    collect(boundaryEdges, partner);
    collect(innerEdges, innerPartner);
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      if (used[i]) continue;
      const int p = static_cast<int>(i), a = partner[i][0], b = partner[i][1];
      const int c = innerPartner[i][0], d = innerPartner[i][1];
      bool done = false;
      if (a >= 0 && b >= 0 && c == -1)
        done = SplitEdge(p, a, b) || SplitEdge(p, b, a);
      else if (c >= 0 && d >= 0 && a == -1)
        done = SplitEdge(p, c, d) && SplitEdge(p, d, c);
      else if (a == -1 && c == -1)
        done = SplitTriangle(p);
      if (!done) return false;
    }
    return true;
  }

  // The triangle with edge a -> b becomes two, through p.
  bool SplitEdge(int p, int a, int b) {
    for (std::size_t t = 0; t < tris_.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        const std::array<int, 3> tr = tris_[t];
        if (tr[k] != a || tr[(k + 1) % 3] != b) continue;
        const int c = tr[(k + 2) % 3];
        tris_[t] = {a, p, c};
        tris_.push_back({p, b, c});
        return true;
      }
    return false;
  }

  // The triangle that has p strictly inside becomes three.
  bool SplitTriangle(int p) {
    const Point& q = P(p);
    for (std::size_t t = 0; t < tris_.size(); ++t) {
      const std::array<int, 3> tr = tris_[t];
      const Point &a = P(tr[0]), &b = P(tr[1]), &c = P(tr[2]);
      if (q.x() < std::min({a.x(), b.x(), c.x()}) || q.x() > std::max({a.x(), b.x(), c.x()}) ||
          q.y() < std::min({a.y(), b.y(), c.y()}) || q.y() > std::max({a.y(), b.y(), c.y()}))
        continue;
      if (CGAL::orientation(a, b, q) != CGAL::LEFT_TURN || CGAL::orientation(b, c, q) != CGAL::LEFT_TURN ||
          CGAL::orientation(c, a, q) != CGAL::LEFT_TURN)
        continue;
      tris_[t] = {tr[0], tr[1], p};
      tris_.push_back({tr[1], tr[2], p});
      tris_.push_back({tr[2], tr[0], p});
      return true;
    }
    return false;
  }

  // The checks of RetriangulateConstrained.h; false when the triangles are not a triangulation
  // of the domain at the current positions. Linear: half-edges bucketed by their first point.
  bool Build(const std::vector<std::array<int, 2>>& boundaryEdges,
             const std::vector<std::array<int, 2>>& innerEdges) {
    const std::size_t np = pts_.size(), nh = 3 * tris_.size();
    std::vector<int> start(np + 1, 0);
    for (const auto& t : tris_) {
      for (int v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= np) return false;
      if (CGAL::orientation(P(t[0]), P(t[1]), P(t[2])) != CGAL::LEFT_TURN) return false;
      for (int v : t) ++start[static_cast<std::size_t>(v) + 1];
    }
    for (std::size_t i = 0; i < np; ++i) {
      if (start[i + 1] == 0) return false;  // an unused point
      start[i + 1] += start[i];
    }
    // out[start[v] ..] = the half-edges leaving v (each corner of a triangle has one), with the
    // point each one goes to.
    // Half-edge 3t + i runs from corner kFrom[i] to corner kTo[i] (no division by 3: this loop
    // and the next were most of the call on a dense network); the point and the half-edge side
    // by side, one cache line per vertex.
    static constexpr int kFrom[3] = {1, 2, 0}, kTo[3] = {2, 0, 1};
    struct Out {
      int to, half;
    };
    std::vector<Out> outs(nh);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < tris_.size(); ++t)
      for (int i = 0; i < 3; ++i) {
        const std::array<int, 3>& tr = tris_[t];
        outs[Idx(fill[Idx(tr[Idx(kFrom[i])])]++)] = {tr[Idx(kTo[i])], static_cast<int>(3 * t) + i};
      }
    const auto find = [&](int from, int target) {
      const Out* const end = outs.data() + start[Idx(from) + 1];
      for (const Out* o = outs.data() + start[Idx(from)]; o != end; ++o)
        if (o->to == target) return o->half;
      return -1;
    };
    twin_.assign(nh, -1);
    constrained_.assign(nh, 0);
    for (std::size_t t = 0; t < tris_.size(); ++t)
      for (int i = 0; i < 3; ++i) {
        const std::array<int, 3>& tr = tris_[t];
        twin_[3 * t + Idx(i)] = find(tr[Idx(kTo[i])], tr[Idx(kFrom[i])]);
      }
    // An edge twice in one direction: the twin of one of them is not mutual (or, with no
    // reverse, one of them stays an unmarked open edge, below).
    for (std::size_t h = 0; h < nh; ++h)
      if (twin_[h] >= 0 && twin_[Idx(twin_[h])] != static_cast<int>(h)) return false;
    // Every boundary edge the edge of one triangle, every inner edge a mesh edge, both marked;
    // then every open edge (one triangle) must be a boundary edge.
    for (const auto& e : boundaryEdges) {
      if (e[0] < 0 || e[1] < 0 || Idx(e[0]) >= np || Idx(e[1]) >= np) return false;
      const int ab = find(e[0], e[1]), ba = find(e[1], e[0]);
      if ((ab >= 0) == (ba >= 0)) return false;
      constrained_[Idx(std::max(ab, ba))] = 2;
    }
    for (const auto& e : innerEdges) {
      if (e[0] < 0 || e[1] < 0 || Idx(e[0]) >= np || Idx(e[1]) >= np) return false;
      const int ab = find(e[0], e[1]), ba = find(e[1], e[0]);
      if (ab < 0 && ba < 0) return false;
      for (int h : {ab, ba})
        if (h >= 0) constrained_[Idx(h)] = std::max<char>(constrained_[Idx(h)], 1);
    }
    for (std::size_t h = 0; h < nh; ++h)
      if (twin_[h] < 0 && constrained_[h] != 2) return false;
    return true;
  }

  // Lawson's flips until every unconstrained edge is locally Delaunay; false when the (generous)
  // budget ran out, which exact predicates should never allow.
  bool Flip() {
    std::vector<int> stack;
    for (std::size_t h = 0; h < twin_.size(); ++h)
      if (!constrained_[h] && twin_[h] > static_cast<int>(h)) stack.push_back(static_cast<int>(h));
    std::size_t budget = 20 * tris_.size() + 1000;
    while (!stack.empty()) {
      const int h = stack.back();
      stack.pop_back();
      const int g = twin_[static_cast<std::size_t>(h)];
      if (g < 0 || constrained_[static_cast<std::size_t>(h)]) continue;
      const int a = Corner(h, 0), b = Corner(h, 1), c = Corner(h, 2), d = Corner(g, 0);
      if (CGAL::side_of_oriented_circle(P(a), P(b), P(c), P(d)) != CGAL::ON_POSITIVE_SIDE) continue;
      if (budget-- == 0) return false;
      FlipEdge(h, g, a, b, c, d, stack);
    }
    return true;
  }

 private:
  const Point& P(int v) const { return pts_[static_cast<std::size_t>(v)]; }
  // Corner k of half-edge h's triangle counted from h's opposite corner (0), h runs 1 -> 2.
  int Corner(int h, int k) const {
    return tris_[static_cast<std::size_t>(h / 3)][static_cast<std::size_t>((h % 3 + k) % 3)];
  }
  static int Half(int t, int k) { return 3 * t + k; }
  static std::size_t Idx(int i) { return static_cast<std::size_t>(i); }

  // Triangles t = (a, b, c) and u = (d, c, b) across b-c become t = (a, b, d), u = (a, d, c).
  void FlipEdge(int h, int g, int a, int b, int c, int d, std::vector<int>& stack) {
    const int t = h / 3, u = g / 3, ht = h % 3, hu = g % 3;
    // The outer half-edges: t's a->b (opposite c) and c->a (opposite b), u's b->d (opposite c)
    // and d->c (opposite b).
    const int tAB = Half(t, (ht + 2) % 3), tCA = Half(t, (ht + 1) % 3);
    const int uBD = Half(u, (hu + 1) % 3), uDC = Half(u, (hu + 2) % 3);
    const int outer[4] = {twin_[tAB], twin_[tCA], twin_[uBD], twin_[uDC]};
    const char cons[4] = {constrained_[tAB], constrained_[tCA], constrained_[uBD], constrained_[uDC]};
    tris_[static_cast<std::size_t>(t)] = {a, b, d};
    tris_[static_cast<std::size_t>(u)] = {a, d, c};
    // New half-edges: t: 0 = b->d, 1 = d->a, 2 = a->b; u: 0 = d->c, 1 = c->a, 2 = a->d.
    const int now[4] = {Half(t, 2), Half(u, 1), Half(t, 0), Half(u, 0)};
    for (int k = 0; k < 4; ++k) {
      const auto n = static_cast<std::size_t>(now[k]);
      twin_[n] = outer[k];
      constrained_[n] = cons[k];
      if (outer[k] >= 0) twin_[static_cast<std::size_t>(outer[k])] = now[k];
      stack.push_back(now[k]);
    }
    twin_[static_cast<std::size_t>(Half(t, 1))] = Half(u, 2);
    twin_[static_cast<std::size_t>(Half(u, 2))] = Half(t, 1);
    constrained_[static_cast<std::size_t>(Half(t, 1))] = constrained_[static_cast<std::size_t>(Half(u, 2))] =
        0;
  }

  std::vector<std::array<int, 3>>& tris_;
  std::vector<Point> pts_;
  std::vector<int> twin_;
  std::vector<char> constrained_;
};

}  // namespace

bool RetriangulateConstrained(const std::vector<Vec2>& points,
                              const std::vector<std::array<int, 2>>& boundaryEdges,
                              const std::vector<std::array<int, 2>>& innerEdges,
                              std::vector<std::array<int, 3>>& triangles) {
  if (!triangles.empty()) {
    bool finite = true;
    for (const Vec2& p : points) finite = finite && p.allFinite();
    std::vector<std::array<int, 3>> work = triangles;
    FlipMesh mesh(points, work);
    if (finite && mesh.InsertUnused(boundaryEdges, innerEdges) && mesh.Build(boundaryEdges, innerEdges) &&
        mesh.Flip()) {
      SortCanonical(work);
      triangles.swap(work);
      return true;
    }
  }
  TriangulateConstrained(points, boundaryEdges, innerEdges, triangles);
  return false;
}

}  // namespace jointmesh
