// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/TriangulateConstrained.h"

#include "jointmesh/core/Diagnostics.h"
#include "mesh/CgalTriangulation.h"

#include <string>
#include <unordered_map>
#include <unordered_set>

namespace jointmesh {

using namespace detail;

ConstrainedReport TriangulateConstrained(const std::vector<Vec2>& points,
                                         const std::vector<std::array<int, 2>>& boundaryEdges,
                                         const std::vector<std::array<int, 2>>& innerEdges,
                                         std::vector<std::array<int, 3>>& triangles) {
  ConstrainedReport report;
  triangles.clear();
  const int np = static_cast<int>(points.size());
  std::vector<Point> pts(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite())
      throw JointMeshError("TriangulateConstrained: point " + std::to_string(k) + " is not finite");
    pts[k] = Point(points[k].x(), points[k].y());
  }
  CDT cdt;
  const auto handles = InsertPoints(pts, cdt, report.duplicatePoints);

  // Constraints, each checked on its own so an error names the edge.
  auto insertAll = [&](const std::vector<std::array<int, 2>>& edges, const char* kind) {
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int a = edges[e][0], b = edges[e][1];
      // The edge's name only when it is needed (built for every edge, it was ~1% of a dense run).
      const auto fail = [&](const char* why) {
        throw JointMeshError("TriangulateConstrained: " + std::string(kind) + " edge " + std::to_string(e) +
                             " (points " + std::to_string(a) + ", " + std::to_string(b) + ")" + why);
      };
      if (a < 0 || b < 0 || a >= np || b >= np) fail(" refers to a point out of range");
      if (handles[a] == handles[b]) fail(" has zero length");
      try {
        cdt.insert_constraint(handles[a], handles[b]);
      } catch (const CDT::Intersection_of_constraints_exception&) {
        fail(" crosses an earlier constraint edge");
      }
    }
  };
  insertAll(boundaryEdges, "boundary");
  insertAll(innerEdges, "inner");
  if (cdt.dimension() < 2) {  // no point, or all collinear: no triangle, no face to mark
    report.unusedPoints = points.size();
    return report;
  }

  // Which constrained mesh edges lie on a boundary edge. A boundary edge through another input
  // point is split there; its pieces are matched to it with exact collinearity tests.
  std::unordered_set<std::uint64_t> boundaryKeys;
  for (const auto& e : boundaryEdges)
    boundaryKeys.insert(PairKey(handles[e[0]]->info(), handles[e[1]]->info()));
  std::unordered_map<std::uint64_t, bool> splitPieces;
  auto onBoundary = [&](CDT::Face_handle f, int i) {
    if (!f->is_constrained(i)) return false;
    const auto va = f->vertex(CDT::cw(i)), vb = f->vertex(CDT::ccw(i));
    const std::uint64_t key = PairKey(va->info(), vb->info());
    if (boundaryKeys.count(key)) return true;
    auto found = splitPieces.find(key);
    if (found != splitPieces.end()) return found->second;
    bool piece = false;
    const Point &pa = va->point(), &pb = vb->point();
    for (const auto& e : boundaryEdges) {
      const Point &s0 = handles[e[0]]->point(), &s1 = handles[e[1]]->point();
      // Exact bounding-box rejection first: has_on needs both points in the segment's box, and
      // the exact collinearity test of every inner edge against every boundary edge was a few
      // percent of the conforming method.
      auto inBox = [&](const Point& q) {
        return std::min(s0.x(), s1.x()) <= q.x() && q.x() <= std::max(s0.x(), s1.x()) &&
               std::min(s0.y(), s1.y()) <= q.y() && q.y() <= std::max(s0.y(), s1.y());
      };
      if (!inBox(pa) || !inBox(pb)) continue;
      const K::Segment_2 s(s0, s1);
      if (s.has_on(pa) && s.has_on(pb)) {
        piece = true;
        break;
      }
    }
    splitPieces.emplace(key, piece);
    return piece;
  };

  // Nesting levels by flood fill; crossing a boundary edge starts the next level.
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::vector<CDT::Face_handle> seeds{cdt.infinite_face()}, next, stack;
  for (int level = 0; !seeds.empty(); ++level) {
    next.clear();
    for (const auto& seed : seeds) {
      if (seed->info() != -1) continue;
      seed->info() = level;
      stack.assign(1, seed);
      while (!stack.empty()) {
        const CDT::Face_handle f = stack.back();
        stack.pop_back();
        for (int i = 0; i < 3; ++i) {
          const CDT::Face_handle n = f->neighbor(i);
          if (n->info() != -1) continue;
          if (onBoundary(f, i)) {
            next.push_back(n);
          } else {
            n->info() = level;
            stack.push_back(n);
          }
        }
      }
    }
    seeds.swap(next);
  }

  auto inside = [&](CDT::Face_handle f) { return !cdt.is_infinite(f) && f->info() % 2 == 1; };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (inside(f)) triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  SortCanonical(triangles);
  std::vector<char> used(points.size(), 0);
  for (const auto& t : triangles)
    for (int i : t) used[static_cast<std::size_t>(i)] = 1;
  report.unusedPoints = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));

  auto check = [&](const std::vector<std::array<int, 2>>& edges, bool inner) {
    for (const auto& e : edges) {
      CDT::Face_handle f;
      int i = 0;
      if (!cdt.is_edge(handles[e[0]], handles[e[1]], f, i)) {
        ++report.splitConstraints;
      } else if (inner && !inside(f) && !inside(f->neighbor(i))) {
        ++report.constraintsOutside;
      }
    }
  };
  check(boundaryEdges, false);
  check(innerEdges, true);
  return report;
}

}  // namespace jointmesh
