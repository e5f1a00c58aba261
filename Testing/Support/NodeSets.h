// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Synthetic node sets for the triangulation and quality tests: a hexagonal lattice clipped to a
// polygon, boundary nodes along its edges drifting in and out of it as paper-mode relaxed
// boundary particles do, random jitter; and independent mesh checks.

#include "core/Particles.h"
#include "jointmesh/geometry/PlanarPolygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace jointmesh::test {

struct NodeSetOptions {
  double spacing = 1.9;         ///< lattice spacing, in r
  double boundaryDrift = 0.3;   ///< boundary nodes move up to this (in r) in and out of the polygon
  double jitter = 0.1;          ///< every node moves up to this (in r) in a random direction
  double boundaryOffset = 0.0;  ///< boundary nodes move this far (in r) out of the polygon
  bool boundaryNodes = true;    ///< false: lattice points inside the polygon only (a perfect lattice)
};

inline double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

inline double DistanceToBoundary(const PlanarPolygon& poly, const Vec2& p) {
  double d = INFINITY;
  const std::size_t n = poly.Size();
  for (std::size_t i = 0; i < n; ++i)
    d = std::min(d, DistanceToSegment(p, poly.vertices2d[i], poly.vertices2d[(i + 1) % n]));
  return d;
}

/// Adds the nodes of one face to `particles` (radius `particles.radius`).
inline void AddLatticeNodes(const PlanarPolygon& poly, int faceIndex, const NodeSetOptions& o,
                            std::mt19937& rng, Particles& particles) {
  const double r = particles.radius;
  const double h = o.spacing * r;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto jitter = [&]() {
    if (o.jitter <= 0.0) return Vec2(0, 0);
    Vec2 d;
    do d = Vec2(unit(rng), unit(rng));
    while (d.squaredNorm() > 1.0);
    return Vec2(o.jitter * r * d);
  };
  std::vector<Vec2> pts;
  const std::size_t n = poly.Size();
  if (o.boundaryNodes) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = poly.vertices2d[i], b = poly.vertices2d[(i + 1) % n];
      const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (2.0 * r))));
      const Vec2 t = (b - a).normalized();
      const Vec2 normal(t.y(), -t.x());  // outward for a counter-clockwise polygon
      for (int k = 0; k < m; ++k) {
        const Vec2 p = a + (b - a) * (static_cast<double>(k) / m);
        pts.push_back(p + (o.boundaryOffset + o.boundaryDrift * unit(rng)) * r * normal + jitter());
        particles.Add(poly.plane.Lift(pts.back()), faceIndex, true);
      }
    }
  }
  Vec2 lo = poly.vertices2d[0], hi = lo;
  for (const Vec2& v : poly.vertices2d) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double dy = h * std::sqrt(3.0) / 2.0;
  const double margin = o.boundaryNodes ? 0.8 * h : 0.0;
  for (int row = 0; lo.y() + row * dy <= hi.y() + 1e-12; ++row)
    for (int col = 0; lo.x() + col * h <= hi.x() + 1e-12; ++col) {
      const Vec2 p(lo.x() + col * h + (row % 2 ? h / 2 : 0.0), lo.y() + row * dy);
      if (!poly.Contains2d(p) || DistanceToBoundary(poly, p) < margin) continue;
      particles.Add(poly.plane.Lift(p + jitter()), faceIndex, false);
    }
}

/// A square-ish polygon in the plane through `origin` with normal `normal`.
inline PlanarPolygon MakePolygon(const Vec3& origin, const Vec3& normal, std::vector<Vec2> pts) {
  return PlanarPolygon::FromPlaneCoordinates(Plane::FromPointNormal(origin, normal), std::move(pts));
}

/// Topology of a set of triangles (node indices), with orientation measured in 2D.
struct MeshTopology {
  std::size_t usedVertices = 0, edges = 0, faces = 0;
  std::size_t nonPositive = 0;    ///< triangles with signed area <= 0
  std::size_t overusedEdges = 0;  ///< edges in more than 2 triangles, or twice in one direction
  std::size_t boundaryEdges = 0;
  std::size_t boundaryLoops = 0;
  std::size_t pinchedVertices = 0;  ///< vertices with more than one outgoing boundary edge
  std::size_t components = 0;       ///< pieces connected through shared vertices
  long Euler() const {
    return static_cast<long>(usedVertices) - static_cast<long>(edges) + static_cast<long>(faces);
  }
};

inline MeshTopology Topology(const std::vector<Vec2>& xy, const std::vector<std::array<int, 3>>& tris) {
  MeshTopology t;
  t.faces = tris.size();
  std::map<std::pair<int, int>, int> directed;
  std::vector<char> used(xy.size(), 0);
  for (const auto& tri : tris) {
    const Vec2 e1 = xy[tri[1]] - xy[tri[0]], e2 = xy[tri[2]] - xy[tri[0]];
    if (e1.x() * e2.y() - e1.y() * e2.x() <= 0.0) ++t.nonPositive;
    for (int i = 0; i < 3; ++i) {
      used[tri[i]] = 1;
      ++directed[{tri[i], tri[(i + 1) % 3]}];
    }
  }
  t.usedVertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  // Union-find over the vertices of each triangle. A union of triangles without holes has
  // V - E + F equal to its number of pieces.
  std::vector<int> parent(xy.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& tri : tris)
    for (int i = 1; i < 3; ++i) parent[root(tri[i])] = root(tri[0]);
  for (std::size_t i = 0; i < xy.size(); ++i)
    if (used[i] && root(static_cast<int>(i)) == static_cast<int>(i)) ++t.components;
  std::map<int, std::vector<int>> next;  // boundary edges a -> b
  for (const auto& [e, count] : directed) {
    if (count > 1) ++t.overusedEdges;
    const auto rev = directed.find({e.second, e.first});
    if (rev == directed.end()) {
      ++t.edges;
      ++t.boundaryEdges;
      next[e.first].push_back(e.second);
    } else if (e.first < e.second) {
      ++t.edges;
    }
  }
  for (const auto& [v, outs] : next)
    if (outs.size() > 1) ++t.pinchedVertices;
  std::map<int, char> seen;
  for (const auto& [v, outs] : next) {
    if (seen[v]) continue;
    ++t.boundaryLoops;
    int w = v;
    while (!seen[w]) {
      seen[w] = 1;
      w = next[w].front();
    }
  }
  return t;
}

/// Area of the convex hull of 2D points (Andrew's monotone chain).
inline double ConvexHullArea(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return SignedArea(h);
}

inline double TriangleArea2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// Number of triangles containing p strictly inside.
inline int CoverCount(const std::vector<Vec2>& xy, const std::vector<std::array<int, 3>>& tris,
                      const Vec2& p) {
  int count = 0;
  for (const auto& t : tris)
    if (TriangleArea2d(xy[t[0]], xy[t[1]], p) > 0 && TriangleArea2d(xy[t[1]], xy[t[2]], p) > 0 &&
        TriangleArea2d(xy[t[2]], xy[t[0]], p) > 0)
      ++count;
  return count;
}

}  // namespace jointmesh::test
