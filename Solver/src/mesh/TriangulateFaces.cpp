// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL 2D Delaunay per face (mesh/CgalTriangulation.h holds the CGAL types).
#include "mesh/TriangulateFaces.h"

#include "core/Constants.h"
#include "core/ParallelErrors.h"
#include "jointmesh/core/Diagnostics.h"
#include "mesh/CgalTriangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace jointmesh {

namespace {

using namespace detail;

struct FaceResult {
  Triangles triangles;
  std::size_t trimmed = 0, unused = 0, duplicates = 0, isolated = 0;
  bool degenerate = false;
};

// Distance from q to the polygon when q is outside it, 0 inside.
double DistanceOutside(const PlanarPolygon& poly, const Vec2& q) {
  if (poly.Contains2d(q)) return 0.0;
  double d2 = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.Size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly.vertices2d[i];
    const Vec2 ab = poly.vertices2d[(i + 1) % n] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    d2 = std::min(d2, (a + t * ab - q).squaredNorm());
  }
  return std::sqrt(d2);
}

// Trimming thresholds in face-plane lengths; a non-positive edge length or a negative outside
// distance disables that rule.
struct TrimRule {
  double maxEdge = 0.0;          // cloud rule: longest edge of a triangle of the node cloud
  double maxBoundaryEdge = 0.0;  // edge rule: longest exposed edge
  double maxOutside = -1.0;      // polygon rule
  double minOppositeCos = -1.0;  // cosine of the largest angle allowed opposite a boundary edge
};

// `tri` are the finite triangles (local vertex ids, counter-clockwise) and `nbr` their neighbours
// across the edge opposite each vertex (-1: outside the convex hull). `alive` marks the kept ones.

// Cloud rule (see TriangulationOptions::cloudEdgeFactor): removes every triangle with an edge
// longer than `maxEdge` that is reachable from the outside of the hull through such triangles
// (a flood fill across edges). Triangles with all edges short are never removed, nor the long
// ones they enclose, so the kept part has no hole and every boundary edge is short.
void FloodOutside(const std::vector<Vec2>& xy, const Triangles& tri, const Triangles& nbr, double maxEdge,
                  std::vector<char>& alive, std::size_t& trimmed) {
  if (!(maxEdge > 0.0)) return;
  const double max2 = maxEdge * maxEdge;
  auto isLong = [&](std::size_t t) {
    for (int i = 0; i < 3; ++i)
      if ((xy[tri[t][i]] - xy[tri[t][(i + 1) % 3]]).squaredNorm() > max2) return true;
    return false;
  };
  std::vector<int> stack;
  auto visit = [&](std::size_t t) {
    if (!alive[t] || !isLong(t)) return;
    alive[t] = 0;
    ++trimmed;
    stack.push_back(static_cast<int>(t));
  };
  for (std::size_t t = 0; t < tri.size(); ++t)
    if (nbr[t][0] < 0 || nbr[t][1] < 0 || nbr[t][2] < 0) visit(t);
  while (!stack.empty()) {
    const std::size_t t = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    for (int i = 0; i < 3; ++i)
      if (nbr[t][i] >= 0) visit(static_cast<std::size_t>(nbr[t][i]));
  }
}

// Boundary edge, polygon and angle rules: peels boundary triangles inward, one at a time (see
// TriangulationOptions). Only triangles with an exposed edge are removed; one whose single exposed
// edge faces a vertex already on the boundary is kept (the mesh would pinch there), and an ear (two
// exposed edges) only goes when both are long, or by the polygon rule.
void Peel(const PlanarPolygon& poly, const std::vector<Vec2>& xy, const Triangles& tri, const Triangles& nbr,
          const TrimRule& rule, std::vector<char>& alive, std::size_t& trimmed) {
  const std::size_t nt = tri.size();
  const bool outsideRule = rule.maxOutside >= 0.0 && poly.Size() >= 3;
  const bool angleRule = rule.minOppositeCos > -1.0;
  const bool edgeRule = rule.maxBoundaryEdge > 0.0;
  if ((!outsideRule && !angleRule && !edgeRule) || nt == 0) return;
  const double max2 = edgeRule ? rule.maxBoundaryEdge * rule.maxBoundaryEdge : 0.0;
  auto edgeLength2 = [&](std::size_t t, int i) {
    return (xy[tri[t][(i + 1) % 3]] - xy[tri[t][(i + 2) % 3]]).squaredNorm();
  };
  std::vector<int> boundaryEdges(xy.size(), 0);  // boundary edges at each vertex
  auto exposed = [&](std::size_t t, int i) { return nbr[t][i] < 0 || !alive[nbr[t][i]]; };
  std::vector<int> queue;
  std::size_t aliveCount = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    if (!alive[t]) continue;
    ++aliveCount;
    bool onBoundary = false;
    for (int i = 0; i < 3; ++i)
      if (exposed(t, i)) {
        ++boundaryEdges[tri[t][(i + 1) % 3]];
        ++boundaryEdges[tri[t][(i + 2) % 3]];
        onBoundary = true;
      }
    if (onBoundary) queue.push_back(static_cast<int>(t));
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t t = static_cast<std::size_t>(queue[head]);
    if (!alive[t] || aliveCount == 1) continue;
    int nExposed = 0, nLong = 0, single = -1;
    for (int i = 0; i < 3; ++i)
      if (exposed(t, i)) {
        ++nExposed;
        single = i;
        if (edgeRule && edgeLength2(t, i) > max2) ++nLong;
      }
    if (nExposed == 0 || nExposed == 3) continue;
    // An ear (two exposed edges) goes only when both are long: its apex has no other triangle and
    // would leave the mesh; the cloud rule has already removed the real outliers.
    bool remove = edgeRule && (nExposed == 1 ? nLong == 1 : nLong == 2);
    if (!remove && outsideRule) {
      const Vec2 c = (xy[tri[t][0]] + xy[tri[t][1]] + xy[tri[t][2]]) / 3.0;
      remove = DistanceOutside(poly, c) > rule.maxOutside;
    }
    if (!remove && angleRule && nExposed == 1) {
      // Not for ears: that would drop their apex node from the mesh.
      const Vec2& o = xy[tri[t][single]];
      const Vec2 e1 = xy[tri[t][(single + 1) % 3]] - o, e2 = xy[tri[t][(single + 2) % 3]] - o;
      remove = e1.dot(e2) < rule.minOppositeCos * e1.norm() * e2.norm();
    }
    if (!remove) continue;
    // One exposed edge: removing it brings the opposite vertex to the boundary; refuse if it is
    // there already (the mesh would pinch at that vertex).
    if (nExposed == 1 && boundaryEdges[tri[t][single]] > 0) continue;
    alive[t] = 0;
    --aliveCount;
    ++trimmed;
    for (int i = 0; i < 3; ++i) {
      const int d = exposed(t, i) ? -1 : 1;  // exposed edges vanish, interior ones get exposed
      boundaryEdges[tri[t][(i + 1) % 3]] += d;
      boundaryEdges[tri[t][(i + 2) % 3]] += d;
      if (nbr[t][i] >= 0 && alive[nbr[t][i]]) queue.push_back(nbr[t][i]);
    }
  }
}

FaceResult TriangulateOneFace(const PlanarPolygon& face, const Particles& particles,
                              const std::vector<int>& ids, const TrimRule& rule) {
  FaceResult out;
  std::vector<Point> pts(ids.size());
  std::vector<Vec2> xy(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    xy[k] = face.plane.Project(particles.Position(static_cast<std::size_t>(ids[k])));
    pts[k] = Point(xy[k].x(), xy[k].y());
  }
  Delaunay dt;
  const auto handles = InsertPoints(pts, dt, out.duplicates);
  if (dt.dimension() < 2) {
    out.degenerate = !ids.empty();
    out.unused = ids.size();
    return out;
  }
  Triangles tri, nbr;
  tri.reserve(dt.number_of_faces());
  int index = 0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    f->info() = index++;
    tri.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  nbr.resize(tri.size());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    for (int i = 0; i < 3; ++i) {
      const auto n = f->neighbor(i);
      nbr[f->info()][i] = dt.is_infinite(n) ? -1 : n->info();
    }
  std::vector<char> alive(tri.size(), 1);
  FloodOutside(xy, tri, nbr, rule.maxEdge, alive, out.trimmed);
  Peel(face, xy, tri, nbr, rule, alive, out.trimmed);
  std::vector<char> used(ids.size(), 0);
  for (std::size_t t = 0; t < tri.size(); ++t) {
    if (!alive[t]) continue;
    std::array<int, 3> g{};
    for (int i = 0; i < 3; ++i) {
      used[tri[t][i]] = 1;
      g[i] = ids[tri[t][i]];
    }
    out.triangles.push_back(g);
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (used[k]) continue;
    ++out.unused;
    if (handles[k]->info() == static_cast<int>(k)) ++out.isolated;  // not a duplicate
  }
  SortCanonical(out.triangles);
  return out;
}

}  // namespace

TriangulationReport TriangulateFaces(const std::vector<PlanarPolygon>& faces, const Particles& particles,
                                     const TriangulationOptions& options, TriangleMesh& mesh) {
  const int nf = static_cast<int>(faces.size());
  // Counting sort of the particles by face: each face's nodes in increasing particle index.
  std::vector<std::size_t> start(faces.size() + 1, 0);
  for (std::size_t i = 0; i < particles.Size(); ++i) {
    const int f = particles.face[i];
    if (f < 0 || f >= nf)
      throw JointMeshError("TriangulateFaces: particle " + std::to_string(i) + " has face index " +
                           std::to_string(f) + ", not in [0, " + std::to_string(nf) + ")");
    if (!particles.Position(i).allFinite())
      throw JointMeshError("TriangulateFaces: particle " + std::to_string(i) + " has a non-finite position");
    ++start[static_cast<std::size_t>(f) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> byFace(particles.Size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < particles.Size(); ++i)
      byFace[fill[static_cast<std::size_t>(particles.face[i])]++] = static_cast<int>(i);
  }

  if (!options.faceRadius.empty() && options.faceRadius.size() != faces.size())
    throw JointMeshError("TriangulateFaces: faceRadius needs one radius per face");
  const auto ruleOf = [&options, &particles](int f) {
    const double r =
        options.faceRadius.empty() ? particles.radius : options.faceRadius[static_cast<std::size_t>(f)];
    TrimRule rule;
    rule.maxEdge = options.cloudEdgeFactor * r;
    rule.maxBoundaryEdge = options.maxBoundaryEdgeFactor * r;
    rule.maxOutside = options.maxCentroidOutsideFactor < 0.0 ? -1.0 : options.maxCentroidOutsideFactor * r;
    rule.minOppositeCos =
        options.maxBoundaryAngleDeg >= 180.0 ? -1.0 : std::cos(options.maxBoundaryAngleDeg * kPi / 180.0);
    return rule;
  };
  std::vector<FaceResult> results(faces.size());
  detail::ParallelErrors errors;
  int threads = options.numberOfThreads;
#ifdef _OPENMP
  if (threads <= 0) threads = omp_get_max_threads();
#endif
  threads = std::max(threads, 1);
  (void)threads;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int f = 0; f < nf; ++f) {
    errors.Run([&] {
      const std::vector<int> ids(byFace.begin() + static_cast<std::ptrdiff_t>(start[f]),
                                 byFace.begin() + static_cast<std::ptrdiff_t>(start[f + 1]));
      results[f] = TriangulateOneFace(faces[f], particles, ids, ruleOf(f));
    });
  }
  errors.Rethrow();

  TriangulationReport report;
  mesh.triangles.clear();
  mesh.face.clear();
  std::size_t total = 0;
  for (const auto& r : results) total += r.triangles.size();
  mesh.triangles.reserve(total);
  mesh.face.reserve(total);
  for (int f = 0; f < nf; ++f) {
    const FaceResult& r = results[f];
    mesh.triangles.insert(mesh.triangles.end(), r.triangles.begin(), r.triangles.end());
    mesh.face.insert(mesh.face.end(), r.triangles.size(), f);
    report.trimmedTriangles += r.trimmed;
    report.unusedNodes += r.unused;
    report.duplicateNodes += r.duplicates;
    if (r.isolated > 0) report.isolated.push_back({f, r.isolated});
    if (r.degenerate) report.degenerateFaces.push_back(f);
  }
  return report;
}

}  // namespace jointmesh
