// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MeshConforming.h"

#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "core/Constants.h"
#include "core/Random.h"
#include "core/StallWatch.h"
#include "core/Stopwatch.h"
#include "geometry/Grid2.h"
#include "geometry/Segment.h"
#include "jointmesh/mesh/Quality.h"
#include "mesh/TriangulateConstrained.h"
#include "relax/RelaxParticles.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <omp.h>

namespace jointmesh {
namespace {

// What one joint's interior meshing produced.
struct JointMesh {
  std::vector<Vec2> interior;                 // interior node positions (2D)
  std::vector<char> interiorOnBoundary;       // per interior node: 1 for a boundary split node
  std::vector<Vec2> smoothed;                 // interior nodes after relaxation and smoothing
  std::vector<std::array<int, 2>> requests;   // shared 1D pieces (global ids) refinement would split
  std::vector<std::array<int, 3>> triangles;  // local: [0, n1D) the joint's 1D nodes, then interior
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0;
  RelaxReport relax;
  bool stalled = false;                // the relaxation stopped on ConformingOptions' stall criterion
  int sweeps = 0, triangulations = 0;  // smoothing sweeps done, triangulations during them
  double secondsSeed = 0, secondsRelax = 0, secondsTriangulate = 0, secondsSmooth = 0;
  std::vector<Diagnostic> diagnostics;
};

// Circumcentre of the triangle (a, b, c); its circumradius in `radius`.
Vec2 Circumcentre(const Vec2& a, const Vec2& b, const Vec2& c, double& radius) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const Vec2 o(a.x() + (ac.y() * ab2 - ab.y() * ac2) / d, a.y() + (ab.x() * ac2 - ac.x() * ab2) / d);
  radius = (o - a).norm();
  return o;
}

// Angle at p of the triangle (p, q, s), radians.
double AngleAt(const Vec2& p, const Vec2& q, const Vec2& s) {
  const Vec2 u = q - p, v = s - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

// True when the smallest angle of the triangle (a, b, c) is certainly above the angle whose sine is
// `sinAngle` (an angle under 60 degrees, plus a margin): the sine of the smallest angle, opposite
// the shortest side, is twice the area over the product of the two longer sides.
bool ClearlyNotThin(const Vec2& a, const Vec2& b, const Vec2& c, double sinAngle) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const double shortest = std::min({ab, bc, ca});
  const double product2 = ab * bc * ca / shortest;  // squared product of the two longer sides
  const double area2 = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  return product2 > 0 && area2 * area2 > sinAngle * sinAngle * product2;
}

// Local Delaunay refinement (Ruppert-like) of one joint's constrained triangulation, for the
// triangles with an angle under conf.refineAngleDeg that the 1D discretisation leaves at small
// features. The circumcentre of each such triangle (worst first) is inserted unless it encroaches
// a constraint piece (lies inside its diametral circle); an encroached boundary piece that no
// other joint uses is split at its midpoint instead (the new node belongs to this joint only),
// and an encroached shared piece (an intersection, or a boundary piece another joint has too)
// cancels the insertion and, for a triangle under conf.splitAngleDeg, is added to out.requests
// (MeshConforming splits it in every joint that has it), so every shared 1D node, and every graph
// vertex, stays as it is here. Left alone: the triangle at an acute angle of the graph (both its
// edges at the smallest angle are constraints: no point inside the joint improves it) and
// circumcentres in an acute wedge where it is narrower than 2r (`acute`: apex, reach). `pts`:
// the joint's 1D nodes then its interior nodes (new nodes appended); out.triangles is
// re-triangulated after every round.
void RefineLocally(const PlanarPolygon& poly, const JointNodes1D& jn, const std::vector<char>& boundaryShared,
                   const std::vector<std::pair<Vec2, double>>& acute, double r, const ConformingOptions& conf,
                   std::vector<Vec2>& pts, JointMesh& out) {
  const std::size_t n1 = jn.nodes.size();
  struct Piece {
    int a = 0, b = 0;
    bool boundary = false, splittable = false, alive = true;
  };
  std::vector<Piece> pieces;
  for (std::size_t e = 0; e < jn.boundaryEdges.size(); ++e)
    pieces.push_back({jn.boundaryEdges[e][0], jn.boundaryEdges[e][1], true, !boundaryShared[e], true});
  for (const auto& e : jn.innerEdges) pieces.push_back({e[0], e[1], false, false, true});
  const auto [lo, hi] = BoundingBox(poly.vertices2d);
  Grid2 pieceGrid(lo, hi, 2 * r), pointGrid(lo, hi, r);
  auto addPiece = [&](const Piece& p) {
    pieceGrid.Add(pts[static_cast<std::size_t>(p.a)], pts[static_cast<std::size_t>(p.b)],
                  static_cast<int>(pieces.size()));
    pieces.push_back(p);
  };
  {
    std::vector<Piece> initial;
    initial.swap(pieces);
    for (const Piece& p : initial) addPiece(p);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) pointGrid.Add(pts[i], pts[i], static_cast<int>(i));
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::set<std::pair<int, int>> constrained;
  for (const Piece& p : pieces) constrained.insert(key(p.a, p.b));
  out.interiorOnBoundary.resize(pts.size() - n1, 0);
  auto addPoint = [&](const Vec2& q, char onBoundary) {
    const int id = static_cast<int>(pts.size());
    pts.push_back(q);
    pointGrid.Add(q, q, id);
    out.interiorOnBoundary.push_back(onBoundary);
    return id;
  };
  const double threshold = conf.refineAngleDeg * detail::kPi / 180.0;
  // Cheap pre-test (no atan2) for the many triangles far above the threshold; margin for rounding.
  const double sinThreshold = threshold < detail::kPi / 3 ? std::sin(threshold) * (1 + 1e-6) : 2.0;
  for (int round = 0; round < conf.refineRounds; ++round) {
    struct Bad {
      double angle;
      std::size_t t;
    };
    std::vector<Bad> bad;
    for (std::size_t t = 0; t < out.triangles.size(); ++t) {
      const auto& tri = out.triangles[t];
      if (ClearlyNotThin(pts[static_cast<std::size_t>(tri[0])], pts[static_cast<std::size_t>(tri[1])],
                         pts[static_cast<std::size_t>(tri[2])], sinThreshold))
        continue;
      double best = INFINITY;
      int apex = 0;
      for (int c = 0; c < 3; ++c) {
        const double a = AngleAt(pts[static_cast<std::size_t>(tri[static_cast<std::size_t>(c)])],
                                 pts[static_cast<std::size_t>(tri[static_cast<std::size_t>((c + 1) % 3)])],
                                 pts[static_cast<std::size_t>(tri[static_cast<std::size_t>((c + 2) % 3)])]);
        if (a < best) {
          best = a;
          apex = c;
        }
      }
      if (best >= threshold) continue;
      const int v = tri[static_cast<std::size_t>(apex)];
      if (constrained.count(key(v, tri[static_cast<std::size_t>((apex + 1) % 3)])) &&
          constrained.count(key(v, tri[static_cast<std::size_t>((apex + 2) % 3)])))
        continue;
      bad.push_back({best, t});
    }
    std::sort(bad.begin(), bad.end(), [](const Bad& x, const Bad& y) {
      return x.angle < y.angle || (x.angle == y.angle && x.t < y.t);
    });
    bool changed = false;
    std::vector<int> encroached;
    for (const Bad& b : bad) {
      const auto& tri = out.triangles[b.t];
      double radius = 0;
      const Vec2 c =
          Circumcentre(pts[static_cast<std::size_t>(tri[0])], pts[static_cast<std::size_t>(tri[1])],
                       pts[static_cast<std::size_t>(tri[2])], radius);
      if (!std::isfinite(radius)) continue;
      // Inside the wedge of an acute graph angle, where it is narrower than 2r, every triangle
      // across it is thin whatever is done: refining there only makes more of them.
      bool inWedge = false;
      for (const auto& [apex, reach] : acute) inWedge = inWedge || (c - apex).norm() < reach;
      if (inWedge) continue;
      encroached.clear();
      pieceGrid.Visit(c, 2 * r, [&](int i) {
        const Piece& p = pieces[static_cast<std::size_t>(i)];
        if (!p.alive) return;
        const Vec2& a = pts[static_cast<std::size_t>(p.a)];
        const Vec2& e = pts[static_cast<std::size_t>(p.b)];
        if ((c - 0.5 * (a + e)).norm() < 0.5 * (e - a).norm() &&
            std::find(encroached.begin(), encroached.end(), i) == encroached.end())
          encroached.push_back(i);
      });
      if (!encroached.empty()) {
        for (int i : encroached) {
          Piece p = pieces[static_cast<std::size_t>(i)];
          if (!p.splittable) {
            // A shared piece: split by every joint at once, between passes (MeshConforming).
            if (b.angle < conf.splitAngleDeg * detail::kPi / 180.0 && static_cast<std::size_t>(p.a) < n1 &&
                static_cast<std::size_t>(p.b) < n1 &&
                (pts[static_cast<std::size_t>(p.a)] - pts[static_cast<std::size_t>(p.b)]).norm() >
                    conf.minSplitLength * r)
              out.requests.push_back(
                  {jn.nodes[static_cast<std::size_t>(p.a)], jn.nodes[static_cast<std::size_t>(p.b)]});
            continue;
          }
          pieces[static_cast<std::size_t>(i)].alive = false;
          const int m =
              addPoint(0.5 * (pts[static_cast<std::size_t>(p.a)] + pts[static_cast<std::size_t>(p.b)]), 1);
          constrained.erase(key(p.a, p.b));
          constrained.insert(key(p.a, m));
          constrained.insert(key(m, p.b));
          addPiece({p.a, m, true, true, true});
          addPiece({m, p.b, true, true, true});
          changed = true;
        }
        continue;
      }
      if (!poly.Contains2d(c)) continue;
      bool room = true;
      pointGrid.Visit(c, 0.5 * radius, [&](int i) {
        room = room && (pts[static_cast<std::size_t>(i)] - c).norm() >= 0.5 * radius;
      });
      if (!room) continue;
      addPoint(c, 0);
      changed = true;
    }
    if (!changed) break;
    std::vector<std::array<int, 2>> boundary;
    for (const Piece& p : pieces)
      if (p.alive && p.boundary) boundary.push_back({p.a, p.b});
    TriangulateConstrained(pts, boundary, jn.innerEdges, out.triangles);
  }
}

// The distinct edges {a < b} of the triangles, sorted lexicographically (what sorting every
// triangle side and removing duplicates gives), by buckets of the smaller end: linear, where a
// sort of the 3 #T sides was a noticeable part of the smoothing on a million nodes.
void UniqueEdges(const std::vector<std::array<int, 3>>& tris, std::size_t nNodes,
                 std::vector<std::array<int, 2>>& edges) {
  std::vector<int> start(nNodes + 1, 0);
  for (const auto& t : tris)
    for (int c = 0; c < 3; ++c)
      ++start[static_cast<std::size_t>(
                  std::min(t[static_cast<std::size_t>(c)], t[static_cast<std::size_t>((c + 1) % 3)])) +
              1];
  for (std::size_t i = 0; i < nNodes; ++i) start[i + 1] += start[i];
  std::vector<int> other(static_cast<std::size_t>(start[nNodes]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& t : tris)
      for (int c = 0; c < 3; ++c) {
        const int a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
        other[static_cast<std::size_t>(fill[static_cast<std::size_t>(std::min(a, b))]++)] = std::max(a, b);
      }
  }
  edges.clear();
  edges.reserve(other.size() / 2 + nNodes);
  for (std::size_t i = 0; i < nNodes; ++i) {
    const auto b = other.begin() + start[i], e = other.begin() + start[i + 1];
    std::sort(b, e);
    for (auto it = b; it != e; ++it)
      if (it == b || *it != *(it - 1)) edges.push_back({static_cast<int>(i), *it});
  }
}

// Radius ratio of the 2D triangle (a, b, c), negative when it is not counter-clockwise.
double SignedQuality(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (!(area2 > 0)) return -1.0;
  const double x = (b - c).norm(), y = (c - a).norm(), z = (a - b).norm();
  return (y + z - x) * (z + x - y) * (x + y - z) / (x * y * z);
}

// Quality smoothing on a fixed connectivity: every free node (index >= n1 and not `fixed`)
// whose incident triangles have a radius ratio under `below` moves to the best of a few
// candidate positions (the mean of its neighbours, the area-weighted mean of its triangles'
// centroids, and halfway to each) when that raises the smallest radius ratio of its incident
// triangles; no triangle can fold. `sweeps` passes in node order (deterministic).
void ImproveStars(std::vector<Vec2>& pts, std::size_t n1, const std::vector<char>& fixed,
                  const std::vector<std::array<int, 3>>& tris, int sweeps, double below) {
  const std::size_t n = pts.size();
  // Incident triangles of every node, increasing, in one array (no allocation per node).
  std::vector<int> starStart(n + 1, 0), starTris(3 * tris.size());
  for (const auto& tr : tris)
    for (int c : tr) ++starStart[static_cast<std::size_t>(c) + 1];
  for (std::size_t i = 0; i < n; ++i) starStart[i + 1] += starStart[i];
  {
    std::vector<int> fill(starStart.begin(), starStart.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int c : tris[t])
        starTris[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<int>(t);
  }
  struct Star {
    const int *b, *e;
    const int* begin() const { return b; }
    const int* end() const { return e; }
    bool empty() const { return b == e; }
    std::size_t size() const { return static_cast<std::size_t>(e - b); }
  };
  auto starOf = [&](std::size_t i) {
    return Star{starTris.data() + starStart[i], starTris.data() + starStart[i + 1]};
  };
  auto starMin = [&](std::size_t i, const Vec2& q) {
    const Vec2 keep = pts[i];
    pts[i] = q;
    double m = INFINITY;
    for (int t : starOf(i)) {
      const auto& tr = tris[static_cast<std::size_t>(t)];
      m = std::min(m,
                   SignedQuality(pts[static_cast<std::size_t>(tr[0])], pts[static_cast<std::size_t>(tr[1])],
                                 pts[static_cast<std::size_t>(tr[2])]));
    }
    pts[i] = keep;
    return m;
  };
  // Radius ratio of every triangle at the current positions (updated around each moved node),
  // so a node's current smallest ratio is not recomputed every sweep: the same values.
  auto triangleQ = [&](int t) {
    const auto& tr = tris[static_cast<std::size_t>(t)];
    return SignedQuality(pts[static_cast<std::size_t>(tr[0])], pts[static_cast<std::size_t>(tr[1])],
                         pts[static_cast<std::size_t>(tr[2])]);
  };
  std::vector<double> triQ(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) triQ[t] = triangleQ(static_cast<int>(t));
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool moved = false;
    for (std::size_t i = n1; i < n; ++i) {
      if (fixed[i - n1] || starOf(i).empty()) continue;
      double current = INFINITY;
      for (int t : starOf(i)) current = std::min(current, triQ[static_cast<std::size_t>(t)]);
      if (current >= below) continue;
      Vec2 mean = Vec2::Zero(), centroid = Vec2::Zero();
      double area = 0;
      for (int t : starOf(i)) {
        const auto& tr = tris[static_cast<std::size_t>(t)];
        const Vec2 &a = pts[static_cast<std::size_t>(tr[0])], &b = pts[static_cast<std::size_t>(tr[1])],
                   &c = pts[static_cast<std::size_t>(tr[2])];
        for (int v : tr)
          if (static_cast<std::size_t>(v) != i) mean += pts[static_cast<std::size_t>(v)];
        const double w = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
        centroid += w * (a + b + c) / 3.0;
        area += w;
      }
      mean /= 2.0 * static_cast<double>(starOf(i).size());
      if (area > 0) centroid /= area;
      double best = current;
      Vec2 bestQ = pts[i];
      for (const Vec2& q : {mean, centroid, Vec2(0.5 * (mean + pts[i])), Vec2(0.5 * (centroid + pts[i]))}) {
        const double m = starMin(i, q);
        if (m > best + 1e-12) {
          best = m;
          bestQ = q;
        }
      }
      if (best > current) {
        pts[i] = bestQ;
        for (int t : starOf(i)) triQ[static_cast<std::size_t>(t)] = triangleQ(t);
        moved = true;
      }
    }
    if (!moved) break;
  }
}

// One joint's final triangulation from its smoothed interior nodes (out.smoothed) and the
// current 1D nodes: constrained Delaunay, local refinement, quality smoothing. Fills
// out.interior, out.interiorOnBoundary, out.triangles and out.requests.
void FinishJoint(const PlanarPolygon& poly, const JointNodes1D& jn, const std::vector<char>& boundaryShared,
                 const std::vector<std::pair<Vec2, double>>& acute, double r, const ConformingOptions& conf,
                 JointMesh& out) {
  const std::size_t n1 = jn.nodes.size();
  std::vector<Vec2> pts(jn.nodes2d.begin(), jn.nodes2d.end());
  pts.insert(pts.end(), out.smoothed.begin(), out.smoothed.end());
  TriangulateConstrained(pts, jn.boundaryEdges, jn.innerEdges, out.triangles);
  out.interiorOnBoundary.assign(out.smoothed.size(), 0);
  out.requests.clear();
  if (conf.refineRounds > 0) RefineLocally(poly, jn, boundaryShared, acute, r, conf, pts, out);
  if (conf.starSweeps > 0)
    ImproveStars(pts, n1, out.interiorOnBoundary, out.triangles, conf.starSweeps, conf.starBelow);
  out.interior.assign(pts.begin() + static_cast<std::ptrdiff_t>(n1), pts.end());
  std::sort(out.requests.begin(), out.requests.end());
  out.requests.erase(std::unique(out.requests.begin(), out.requests.end()), out.requests.end());
}

std::size_t InteriorCountOf(InteriorCount rule, double area, double r, std::size_t nBoundary,
                            std::size_t nInner) {
  double n = 0;
  if (rule == InteriorCount::E3)
    n = std::ceil(area / (detail::kPi * r * r) + 0.5 * static_cast<double>(nBoundary)) -
        static_cast<double>(nBoundary + nInner);
  else
    n = std::round(area / (2.0 * std::sqrt(3.0) * r * r) - 0.5 * static_cast<double>(nBoundary) -
                   static_cast<double>(nInner));
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

// Interior nodes of one joint: seeding, relaxation with the 1D nodes fixed, clean-up, then the
// constrained Delaunay triangulation of the joint's graph.
JointMesh MeshJointInterior(const ValidJoint& joint, std::size_t jointIndex, const Discretization1D& d,
                            const std::vector<JointNodes1D>& jn1d, const std::vector<char>& boundaryShared,
                            const std::vector<std::pair<Vec2, double>>& acute, double r, double dMax,
                            const MeshOptions& options, const ConformingOptions& conf,
                            const std::function<bool()>& keepGoing) {
  JointMesh out;
  const PlanarPolygon& poly = joint.polygon;
  const JointNodes1D& jn = jn1d[jointIndex];
  const std::size_t n1 = jn.nodes.size();
  detail::Stopwatch watch;

  // --- Count: 1D nodes on the boundary carry half a cell inside, the others a whole cell.
  std::vector<char> onJointBoundary(n1, 0);
  for (const auto& e : jn.boundaryEdges)
    onJointBoundary[static_cast<std::size_t>(e[0])] = onJointBoundary[static_cast<std::size_t>(e[1])] = 1;
  std::size_t nB = 0;
  for (char c : onJointBoundary) nB += c;
  out.requested = InteriorCountOf(conf.count, poly.Area(), r, nB, n1 - nB);

  // --- Constraint edges in a grid (clearance checks), 1D nodes in a point grid.
  const auto [lo, hi] = BoundingBox(poly.vertices2d);
  std::vector<std::array<int, 2>> constraints = jn.boundaryEdges;
  constraints.insert(constraints.end(), jn.innerEdges.begin(), jn.innerEdges.end());
  Grid2 edgeGrid(lo, hi, 2 * r);
  for (std::size_t e = 0; e < constraints.size(); ++e)
    edgeGrid.Add(jn.nodes2d[static_cast<std::size_t>(constraints[e][0])],
                 jn.nodes2d[static_cast<std::size_t>(constraints[e][1])], static_cast<int>(e));
  auto edgeDistance = [&](const Vec2& p, double within) {
    double best = INFINITY;
    edgeGrid.Visit(p, within, [&](int e) {
      const auto& c = constraints[static_cast<std::size_t>(e)];
      best = std::min(best, DistanceToSegment2(p, jn.nodes2d[static_cast<std::size_t>(c[0])],
                                               jn.nodes2d[static_cast<std::size_t>(c[1])]));
    });
    return best;
  };

  // --- Size field: 2r, refined near the 1D nodes that DiscretizeGraphs graded (small features):
  // h(q) = min(2r, h_i + grading |q - x_i|).
  const double h0 = 2 * r;
  std::vector<int> sources;
  for (std::size_t i = 0; i < n1; ++i)
    if (d.nodeSize[static_cast<std::size_t>(jn.nodes[i])] < 0.99 * h0) sources.push_back(static_cast<int>(i));
  auto sizeAt = [&](const Vec2& q) {
    double h = h0;
    for (int i : sources)
      h = std::min(h, d.nodeSize[static_cast<std::size_t>(jn.nodes[static_cast<std::size_t>(i)])] +
                          conf.grading * (q - jn.nodes2d[static_cast<std::size_t>(i)]).norm());
    return h;
  };
  if (!sources.empty() && conf.grading > 0) {
    // More particles where the size is smaller: the count's area is the integral of (2r / h)^2,
    // by the midpoint rule on a grid of step r.
    double extra = 0;
    for (double x = lo.x() + 0.5 * r; x < hi.x(); x += r)
      for (double y = lo.y() + 0.5 * r; y < hi.y(); y += r)
        if (poly.Contains2d(Vec2(x, y))) {
          const double f = h0 / sizeAt(Vec2(x, y));
          extra += (f * f - 1.0) * r * r;
        }
    out.requested += InteriorCountOf(conf.count, extra, r, 0, 0);
  }

  // --- Seeding: uniform in the joint's 2D box, kept inside the joint, at least
  // 0.65 (h_q + h_j) from every node j so far (1.3 r at full size) and the clearance from the
  // constraint edges; the factor is lowered after many misses, never below 0.25 (0.5 r).
  std::vector<Vec2> pts(jn.nodes2d.begin(), jn.nodes2d.end());
  std::vector<double> ptSize(n1);
  for (std::size_t i = 0; i < n1; ++i) ptSize[i] = d.nodeSize[static_cast<std::size_t>(jn.nodes[i])];
  Grid2 pointGrid(lo, hi, r);
  for (std::size_t i = 0; i < pts.size(); ++i) pointGrid.Add(pts[i], pts[i], static_cast<int>(i));
  detail::Random rng(detail::SplitMix64(options.randomSeed) ^ (0x9E3779B97F4A7C15ull * (jointIndex + 1)));
  // Corner nodes first: at every graph vertex, each angle phi >= 75 degrees between consecutive
  // constraint edges (opening into the joint) is split into round(phi / 60) sectors by nodes at
  // the mean length of the two pieces, so a right angle (a segment meeting the boundary, two
  // segments crossing) gets two 45-degree triangles (q 0.94) instead of one right triangle
  // (q 0.83), and a 120-degree corner two equilateral ones. They are held fixed afterwards.
  std::vector<char> pinned(n1, 1);
  if (conf.cornerNodes) {
    std::vector<std::vector<int>> incident(n1);
    for (const auto& e : constraints) {
      incident[static_cast<std::size_t>(e[0])].push_back(e[1]);
      incident[static_cast<std::size_t>(e[1])].push_back(e[0]);
    }
    for (std::size_t v = 0; v < n1; ++v) {
      if (!d.isVertex[static_cast<std::size_t>(jn.nodes[v])] || incident[v].size() < 2) continue;
      std::vector<std::pair<double, double>> dirs;  // (angle, piece length)
      for (int w : incident[v]) {
        const Vec2 dv = jn.nodes2d[static_cast<std::size_t>(w)] - jn.nodes2d[v];
        dirs.emplace_back(std::atan2(dv.y(), dv.x()), dv.norm());
      }
      std::sort(dirs.begin(), dirs.end());
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        const auto [a0, l0] = dirs[i];
        const double a1 = i + 1 < dirs.size() ? dirs[i + 1].first : dirs[0].first + 2 * detail::kPi;
        const double l1 = dirs[(i + 1) % dirs.size()].second;
        const double phi = a1 - a0;
        if (phi < 75.0 * detail::kPi / 180.0) continue;
        const int k = static_cast<int>(std::lround(phi / (detail::kPi / 3)));
        const double len = 0.5 * (l0 + l1);
        for (int j = 1; j < k; ++j) {
          const double a = a0 + phi * j / k;
          const Vec2 q = jn.nodes2d[v] + len * Vec2(std::cos(a), std::sin(a));
          if (!poly.Contains2d(q) || edgeDistance(q, h0) < 0.5 * len) continue;
          bool ok = true;
          pointGrid.Visit(
              q, h0, [&](int o) { ok = ok && (pts[static_cast<std::size_t>(o)] - q).norm() >= 0.75 * len; });
          if (!ok) continue;
          pointGrid.Add(q, q, static_cast<int>(pts.size()));
          pts.push_back(q);
          ptSize.push_back(h0);
          pinned.push_back(1);
        }
      }
    }
  }
  const std::size_t nCorner = pts.size() - n1;
  out.requested = out.requested > nCorner ? out.requested - nCorner : 0;
  if (conf.seeding == ConformingSeeding::Lattice && out.requested > 0) {
    // A hexagonal lattice at the density of the count (one node per S / requested), rows
    // parallel to the joint's longest polygon edge and the first row one row height inside it,
    // shifted along the rows by a random fraction of the spacing; kept where the random seeding
    // would accept a point (inside, 1.3 r from the 1D nodes, 0.65 r from the constraints).
    const std::size_t nv = poly.vertices2d.size();
    std::size_t longest = 0;
    for (std::size_t i = 0; i < nv; ++i)
      if ((poly.vertices2d[(i + 1) % nv] - poly.vertices2d[i]).squaredNorm() >
          (poly.vertices2d[(longest + 1) % nv] - poly.vertices2d[longest]).squaredNorm())
        longest = i;
    const Vec2 ex = (poly.vertices2d[(longest + 1) % nv] - poly.vertices2d[longest]).normalized();
    Vec2 ey(-ex.y(), ex.x());
    if (!poly.Contains2d(0.5 * (poly.vertices2d[longest] + poly.vertices2d[(longest + 1) % nv]) +
                         1e-6 * r * ey))
      ey = -ey;  // inward
    const double a = std::sqrt(
        2.0 * poly.Area() /
        (std::sqrt(3.0) * (static_cast<double>(out.requested + n1 - nB) + 0.5 * static_cast<double>(nB))));
    const double shiftFraction = rng.Uniform();
    // The lattice points at a given spacing that the random seeding would accept.
    auto lattice = [&](double spacing) {
      std::vector<Vec2> q;
      const double rowH = 0.5 * std::sqrt(3.0) * spacing;
      const Vec2 origin = poly.vertices2d[longest] + rowH * ey + shiftFraction * spacing * ex;
      double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
      for (const Vec2& v : poly.vertices2d) {
        u0 = std::min(u0, (v - origin).dot(ex));
        u1 = std::max(u1, (v - origin).dot(ex));
        v0 = std::min(v0, (v - origin).dot(ey));  // below -rowH only for a non-convex joint
        v1 = std::max(v1, (v - origin).dot(ey));
      }
      for (int row = static_cast<int>(std::floor(v0 / rowH)); row * rowH <= v1; ++row) {
        const double shift = ((row % 2 + 2) % 2) * 0.5 * spacing;
        for (int col = static_cast<int>(std::floor((u0 - shift) / spacing)); col * spacing + shift <= u1;
             ++col) {
          const Vec2 c = origin + (col * spacing + shift) * ex + (row * rowH) * ey;
          if (!poly.Contains2d(c) || sizeAt(c) < 0.99 * h0 || edgeDistance(c, 0.65 * r) < 0.65 * r) continue;
          bool ok = true;
          pointGrid.Visit(
              c, 2 * r, [&](int i) { ok = ok && (pts[static_cast<std::size_t>(i)] - c).norm() >= 1.3 * r; });
          if (ok) q.push_back(c);
        }
      }
      return q;
    };
    double spacing = std::clamp(a, conf.latticeSpacingMin * r, 2.0 * r);
    std::vector<Vec2> grid = lattice(spacing);
    // The band the 1D nodes keep free is not exactly the count's n_b / 2: one correction of the
    // spacing for the count found (within the limits), then evenly spread points dropped if
    // there are too many.
    if (conf.latticeFit && !grid.empty() && grid.size() != out.requested) {
      const double s2 = std::clamp(
          spacing * std::sqrt(static_cast<double>(grid.size()) / static_cast<double>(out.requested)),
          conf.latticeSpacingMin * r, 2.0 * r);
      if (s2 != spacing) grid = lattice(s2);
    }
    const std::size_t nGrid = grid.size(), take = std::min(nGrid, out.requested);
    for (std::size_t j = 0; j < nGrid; ++j) {
      if ((j + 1) * take / nGrid == j * take / nGrid) continue;  // keeps `take` of nGrid, evenly
      pointGrid.Add(grid[j], grid[j], static_cast<int>(pts.size()));
      pts.push_back(grid[j]);
      ptSize.push_back(h0);
      pinned.push_back(0);
    }
    out.onLattice = take;
  }
  double factor = 0.65;
  int misses = 0;
  // The farthest node that can reject a point q: factor (h_q + h_i) / 2 with h_q <= h0.
  const double largestSize =
      ptSize.empty() ? h0 : std::max(h0, *std::max_element(ptSize.begin(), ptSize.end()));
  while (pts.size() - n1 - nCorner < out.requested) {
    const Vec2 q(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
    if (!poly.Contains2d(q)) continue;
    const double hq = sizeAt(q);
    const double clearance = std::max(0.5 * factor * hq, conf.edgeClearance * 0.5 * hq);
    bool ok = edgeDistance(q, clearance) >= clearance;  // every edge closer is in the cells visited
    if (ok)
      pointGrid.Visit(q, factor * 0.5 * (hq + largestSize), [&](int i) {
        ok = ok && (pts[static_cast<std::size_t>(i)] - q).norm() >=
                       factor * 0.5 * (hq + ptSize[static_cast<std::size_t>(i)]);
      });
    if (!ok) {
      if (++misses > 2000) {
        factor *= 0.9;
        misses = 0;
        if (factor < 0.25) break;
      }
      continue;
    }
    misses = 0;
    pointGrid.Add(q, q, static_cast<int>(pts.size()));
    pts.push_back(q);
    ptSize.push_back(hq);
    pinned.push_back(0);
  }
  out.seeded = pts.size() - n1 - nCorner;
  if (out.seeded < out.requested) {
    Diagnostic dg;
    dg.severity = Severity::Info;
    dg.jointId = joint.id;
    dg.message = "conforming seeding placed " + std::to_string(out.seeded) + " of " +
                 std::to_string(out.requested) + " interior particles (no room left at 0.5 r)";
    out.diagnostics.push_back(std::move(dg));
  }
  out.secondsSeed = watch.Lap();

  // --- Relaxation of this joint alone: its 1D nodes fixed, and the refined particles near small
  // features (the relaxer knows one radius only), the others free. Joints are relaxed
  // independently (particles of different joints never interact, docs/CONFORMING.md).
  const int relaxSteps = std::min(options.maximumNumberOfSteps, conf.maxRelaxSteps);
  if (out.seeded > 0 && relaxSteps > 0) {
    Particles p;
    p.radius = r;
    for (std::size_t i = 0; i < n1; ++i)
      p.Add(d.nodes[static_cast<std::size_t>(jn.nodes[i])], 0, onJointBoundary[i] != 0, true);
    for (std::size_t i = n1; i < pts.size(); ++i)
      p.Add(poly.plane.Lift(pts[i]), 0, false, pinned[i] || ptSize[i] < 0.95 * h0);
    RelaxOptions ro;
    if (conf.relaxIntegrator == RelaxOptions::Integrator::Fire) UseMeasuredFire(ro);
    ro.maxSteps = relaxSteps;
    ro.convergenceOverlap = options.convergenceOverlap;
    ro.threads = 1;  // joints run in parallel
    ro.maxDiameter = dMax;
    // Stall: the max overlap (one value per check) has not fallen below (1 - stallImprovement)
    // times the best of the checks before the last stallChecks ones.
    detail::StallWatch stall(conf.stallChecks, conf.stallImprovement);
    out.relax = RelaxParticles({poly}, p, ro, [&](double, double overlap) {
      if (!keepGoing()) return false;
      if (!stall.Stalled(overlap)) return true;
      out.stalled = true;
      return false;
    });
    if (out.stalled) out.relax.aborted = false;
    for (std::size_t i = n1; i < pts.size(); ++i) pts[i] = poly.plane.Project(p.Position(i));
  }
  // Clean-up: interior particles pushed outside the joint or onto a constraint edge go.
  std::vector<Vec2> kept(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(n1));
  std::vector<char> keptPinned(n1, 1);
  for (std::size_t i = n1; i < pts.size(); ++i) {
    const double c = conf.edgeClearance * 0.5 * sizeAt(pts[i]);
    if (pinned[i] || (poly.Contains2d(pts[i]) && edgeDistance(pts[i], c) >= c)) {
      kept.push_back(pts[i]);
      keptPinned.push_back(pinned[i]);
    } else {
      ++out.removed;
    }
  }
  out.interior.assign(kept.begin() + static_cast<std::ptrdiff_t>(n1), kept.end());
  out.secondsRelax = watch.Lap();

  // --- Constrained Delaunay of the graph with the interior nodes.
  TriangulateConstrained(kept, jn.boundaryEdges, jn.innerEdges, out.triangles);

  // --- DistMesh-style smoothing of the interior nodes on the Delaunay edges: repulsive springs
  // toward smoothingScale times the local size (scaled so the springs' mean rest length matches
  // the edges: the nodes spread to fill the joint); a move is refused when it would leave the
  // joint or come closer than the clearance to a constraint edge; re-triangulated every sweep.
  if (conf.smoothingIterations > 0 && kept.size() > n1) {
    const detail::Stopwatch smoothWatch;
    std::vector<Vec2> force(kept.size());
    std::vector<Vec2> atTriangulation(kept);  // positions at the last triangulation
    // A node closer to `anchor` than `slack` is inside the joint and farther than the clearance
    // from every constraint edge (the distance to the edges changes by at most the move, and the
    // boundary is made of constraint edges), so the exact checks are skipped there.
    std::vector<Vec2> anchor(kept);
    std::vector<double> slack(kept.size(), -1.0);
    std::vector<std::array<int, 2>> edges;
    std::vector<double> hMid;
    bool edgesStale = true;  // the edge list follows the last triangulation
    for (int it = 0; it < conf.smoothingIterations; ++it) {
      if (edgesStale) {
        UniqueEdges(out.triangles, kept.size(), edges);
        edgesStale = false;
      }
      double sumL2 = 0, sumH2 = 0;
      hMid.resize(edges.size());
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const Vec2& a = kept[static_cast<std::size_t>(edges[e][0])];
        const Vec2& b = kept[static_cast<std::size_t>(edges[e][1])];
        hMid[e] = sources.empty() ? h0 : sizeAt(0.5 * (a + b));
        sumL2 += (a - b).squaredNorm();
        sumH2 += hMid[e] * hMid[e];
      }
      const double scale = conf.smoothingScale * std::sqrt(sumL2 / std::max(sumH2, 1e-300));
      std::fill(force.begin(), force.end(), Vec2::Zero());
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const Vec2 dv =
            kept[static_cast<std::size_t>(edges[e][0])] - kept[static_cast<std::size_t>(edges[e][1])];
        const double l = dv.norm(), target = scale * hMid[e];
        if (!(l > 0) || l >= target) continue;
        const Vec2 f = ((target - l) / l) * dv;
        force[static_cast<std::size_t>(edges[e][0])] += f;
        force[static_cast<std::size_t>(edges[e][1])] -= f;
      }
      double largest = 0, drift = 0;
      for (std::size_t i = n1; i < kept.size(); ++i) {
        if (keptPinned[i]) continue;
        const Vec2 q = kept[i] + conf.smoothingStep * force[i];
        bool accept = false;
        if (sources.empty() && (q - anchor[i]).norm() < slack[i]) {
          accept = true;
        } else {
          const double c = conf.edgeClearance * 0.5 * (sources.empty() ? h0 : sizeAt(q));
          if (poly.Contains2d(q)) {
            const double within = std::max(c, r);
            const double e = edgeDistance(q, within);
            accept = e >= c;
            if (accept && sources.empty()) {
              anchor[i] = q;
              slack[i] = std::min(e, within) - c;
            }
          }
        }
        if (accept) {
          largest = std::max(largest, (q - kept[i]).norm());
          kept[i] = q;
        }
        drift = std::max(drift, (kept[i] - atTriangulation[i]).norm());
      }
      ++out.sweeps;
      const bool last = largest < conf.smoothingTolerance * r || it + 1 == conf.smoothingIterations;
      // The connectivity changes only once nodes have moved a fair part of an edge; the final
      // triangulation is made in FinishJoint from the smoothed nodes anyway.
      const bool finish = conf.refineRounds > 0 || conf.starSweeps > 0;  // FinishJoint triangulates
      if (last ? !finish && drift > 0 : drift > conf.smoothingRetriangulate * r) {
        TriangulateConstrained(kept, jn.boundaryEdges, jn.innerEdges, out.triangles);
        atTriangulation = kept;
        ++out.triangulations;
        edgesStale = true;
      }
      if (last) break;
    }
    out.secondsSmooth = smoothWatch.Seconds();
    out.interior.assign(kept.begin() + static_cast<std::ptrdiff_t>(n1), kept.end());
  }
  out.smoothed = out.interior;
  if (conf.refineRounds > 0 || conf.starSweeps > 0)
    FinishJoint(poly, jn, boundaryShared, acute, r, conf, out);
  else
    out.interiorOnBoundary.assign(out.interior.size(), 0);
  out.secondsTriangulate = watch.Seconds();
  return out;
}

}  // namespace

MeshResult MeshConforming(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                          const ProgressCallback& progress) {
  const ConformingOptions& conf = options.conforming;
  if (!(radius > 0)) throw std::invalid_argument("MeshConforming: radius must be > 0");
  MeshResult result;
  RunReport& report = result.report;
  report.radius = radius;
  report.diagnostics = geometry.diagnostics;
  const detail::Stopwatch watch;

  const std::vector<JointGraph> graphs = BuildJointGraphs(geometry);
  Discretization1D d = DiscretizeGraphs(geometry, graphs, 2 * radius, 0.5, 20.0, conf.grading);
  report.diagnostics.insert(report.diagnostics.end(), d.diagnostics.begin(), d.diagnostics.end());
  report.secondsGeometry = geometry.secondsPairSearch + geometry.secondsIntersection + watch.Seconds();
  const std::size_t nJoints = geometry.joints.size();
  report.faces = nJoints;
  double dMax = 0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());

  // --- Boundary pieces another joint uses too (a T-junction: one joint's boundary piece on the
  // other's intersection or boundary): local refinement must not split them.
  std::vector<std::vector<char>> boundaryShared(nJoints);
  auto findShared = [&]() {
    std::map<std::pair<int, int>, int> users;
    auto key = [&](const JointNodes1D& jn, const std::array<int, 2>& e) {
      const int a = jn.nodes[static_cast<std::size_t>(e[0])], b = jn.nodes[static_cast<std::size_t>(e[1])];
      return std::make_pair(std::min(a, b), std::max(a, b));
    };
    for (const JointNodes1D& jn : d.joints) {
      for (const auto& e : jn.boundaryEdges) ++users[key(jn, e)];
      for (const auto& e : jn.innerEdges) ++users[key(jn, e)];
    }
    for (std::size_t k = 0; k < nJoints; ++k) {
      boundaryShared[k].clear();
      for (const auto& e : d.joints[k].boundaryEdges)
        boundaryShared[k].push_back(users[key(d.joints[k], e)] > 1);
    }
  };
  findShared();
  // Acute graph angles of each joint (2D apex, and the distance from it within which the wedge
  // is narrower than 2r): refinement leaves those wedges alone.
  std::vector<std::vector<std::pair<Vec2, double>>> acute(nJoints);
  for (const SmallFeature& f : d.features)
    if (f.kind == SmallFeature::Kind::AcuteAngle) {
      const double theta = std::max(f.size, 0.5) * detail::kPi / 180.0;
      acute[static_cast<std::size_t>(f.joint)].emplace_back(
          geometry.joints[static_cast<std::size_t>(f.joint)].polygon.plane.Project(f.where),
          2 * radius / std::tan(theta));
    }

  // --- Interior of every joint, in parallel over joints (each joint is independent, so the
  // result does not depend on the thread count). Progress from the calling thread only.
  std::vector<JointMesh> meshes(nJoints);
  std::atomic<bool> aborted{false};
  std::atomic<std::size_t> done{0};
  std::vector<int> order(nJoints);  // largest joints first, for load balance
  for (std::size_t k = 0; k < nJoints; ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return geometry.joints[static_cast<std::size_t>(a)].polygon.Area() >
           geometry.joints[static_cast<std::size_t>(b)].polygon.Area();
  });
  const int threads = options.numberOfThreads > 0 ? options.numberOfThreads : 0;
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (int o = 0; o < static_cast<int>(nJoints); ++o) {
    const std::size_t k = static_cast<std::size_t>(order[static_cast<std::size_t>(o)]);
    auto keepGoing = [&]() {
      if (progress && omp_get_thread_num() == 0 && !aborted.load())
        if (!progress(
                static_cast<double>(done.load()) / static_cast<double>(std::max<std::size_t>(nJoints, 1)),
                0.0))
          aborted.store(true);
      return !aborted.load();
    };
    try {
      if (!aborted.load())
        meshes[k] = MeshJointInterior(geometry.joints[k], k, d, d.joints, boundaryShared[k], acute[k], radius,
                                      dMax, options, conf, keepGoing);
    } catch (...) {
#pragma omp critical(jointmesh_conforming_failure)
      if (!failure) failure = std::current_exception();
    }
    ++done;
  }
  if (failure) std::rethrow_exception(failure);
  report.aborted = aborted.load();

  // --- Shared pieces the local refinement of some joint wanted split: split them in every
  // joint that has them (one new 1D node at the 3D midpoint, each joint's 2D position the
  // midpoint of its own 2D ends, the intersection polylines too), then finish the joints that
  // changed again from their smoothed interior nodes. Repeated while requests come.
  std::size_t globalSplits = 0;
  for (int pass = 0; pass < conf.splitPasses && !report.aborted; ++pass) {
    std::vector<std::array<int, 2>> requests;
    for (const JointMesh& m : meshes) requests.insert(requests.end(), m.requests.begin(), m.requests.end());
    for (auto& q : requests)
      if (q[0] > q[1]) std::swap(q[0], q[1]);
    std::sort(requests.begin(), requests.end());
    requests.erase(std::unique(requests.begin(), requests.end()), requests.end());
    if (requests.empty()) break;
    std::vector<char> changed(nJoints, 0);
    // Which joints and polylines have each requested piece (increasing index): a split only
    // touches those, instead of every edge of every joint per request. Splitting one piece never
    // creates or removes another requested one (new pieces end at new nodes), so the lists hold.
    auto requestIndex = [&](int a, int b) -> std::ptrdiff_t {
      const std::array<int, 2> q{std::min(a, b), std::max(a, b)};
      const auto it = std::lower_bound(requests.begin(), requests.end(), q);
      return it != requests.end() && *it == q ? it - requests.begin() : -1;
    };
    std::vector<std::vector<std::size_t>> jointsWith(requests.size()), polylinesWith(requests.size());
    for (std::size_t k = 0; k < nJoints; ++k) {
      const JointNodes1D& jn = d.joints[k];
      for (const auto* edges : {&jn.boundaryEdges, &jn.innerEdges})
        for (const auto& e : *edges) {
          const std::ptrdiff_t r = requestIndex(jn.nodes[static_cast<std::size_t>(e[0])],
                                                jn.nodes[static_cast<std::size_t>(e[1])]);
          auto& list = jointsWith[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
          if (r >= 0 && (list.empty() || list.back() != k)) list.push_back(k);
        }
    }
    for (std::size_t l = 0; l < d.polylines.size(); ++l) {
      const auto& nodes = d.polylines[l].nodes;
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
        const std::ptrdiff_t r = requestIndex(nodes[i], nodes[i + 1]);
        auto& list = polylinesWith[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
        if (r >= 0 && (list.empty() || list.back() != l)) list.push_back(l);
      }
    }
    for (std::size_t qi = 0; qi < requests.size(); ++qi) {
      const auto& q = requests[qi];
      const int id = static_cast<int>(d.nodes.size());
      const Vec3 mid =
          0.5 * (d.nodes[static_cast<std::size_t>(q[0])] + d.nodes[static_cast<std::size_t>(q[1])]);
      bool inner = false, boundary = false, used = false;
      for (std::size_t k : jointsWith[qi]) {
        JointNodes1D& jn = d.joints[k];
        for (int list = 0; list < 2; ++list) {
          auto& edges = list == 0 ? jn.boundaryEdges : jn.innerEdges;
          for (std::size_t e = 0; e < edges.size(); ++e) {
            const int a = jn.nodes[static_cast<std::size_t>(edges[e][0])];
            const int b = jn.nodes[static_cast<std::size_t>(edges[e][1])];
            if (std::min(a, b) != q[0] || std::max(a, b) != q[1]) continue;
            const int lm = static_cast<int>(jn.nodes.size());
            jn.nodes.push_back(id);
            jn.nodes2d.push_back(0.5 * (jn.nodes2d[static_cast<std::size_t>(edges[e][0])] +
                                        jn.nodes2d[static_cast<std::size_t>(edges[e][1])]));
            const int second = edges[e][1];
            edges[e][1] = lm;
            edges.push_back({lm, second});
            (list == 0 ? boundary : inner) = true;
            used = true;
            changed[k] = 1;
            break;
          }
        }
      }
      if (!used) continue;
      d.nodes.push_back(mid);
      d.onBoundary.push_back(boundary ? 1 : 0);
      d.onIntersection.push_back(inner ? 1 : 0);
      d.isVertex.push_back(0);
      d.nodeSize.push_back(
          0.5 * (d.nodes[static_cast<std::size_t>(q[0])] - d.nodes[static_cast<std::size_t>(q[1])]).norm());
      for (std::size_t l : polylinesWith[qi]) {
        IntersectionPolyline& pl = d.polylines[l];
        for (std::size_t i = 0; i + 1 < pl.nodes.size(); ++i)
          if (std::min(pl.nodes[i], pl.nodes[i + 1]) == q[0] &&
              std::max(pl.nodes[i], pl.nodes[i + 1]) == q[1]) {
            pl.nodes.insert(pl.nodes.begin() + static_cast<std::ptrdiff_t>(i) + 1, id);
            d.onIntersection.back() = 1;
            break;
          }
      }
      ++globalSplits;
    }
    findShared();
    for (JointMesh& m : meshes) m.requests.clear();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
    for (int o = 0; o < static_cast<int>(nJoints); ++o) {
      const std::size_t k = static_cast<std::size_t>(order[static_cast<std::size_t>(o)]);
      if (!changed[k]) continue;
      const detail::Stopwatch finishWatch;
      FinishJoint(geometry.joints[k].polygon, d.joints[k], boundaryShared[k], acute[k], radius, conf,
                  meshes[k]);
      meshes[k].secondsTriangulate += finishWatch.Seconds();
    }
  }

  // --- Assembly: the 1D nodes once, then each joint's interior nodes.
  const std::size_t n1 = d.nodes.size();
  result.nodes = d.nodes;
  result.nodeFace.assign(n1, -1);
  result.nodeJointId.assign(n1, -1);
  result.nodeBoundary.assign(d.onBoundary.begin(), d.onBoundary.end());
  result.nodeOnIntersection.assign(d.onIntersection.begin(), d.onIntersection.end());
  for (std::size_t k = 0; k < nJoints; ++k)
    for (int id : d.joints[k].nodes)
      if (result.nodeFace[static_cast<std::size_t>(id)] < 0) {
        result.nodeFace[static_cast<std::size_t>(id)] = static_cast<int>(k);
        result.nodeJointId[static_cast<std::size_t>(id)] = geometry.joints[k].id;
      }
  report.converged = true;
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0, stalledJoints = 0, limitJoints = 0;
  std::size_t relaxSteps = 0, sweeps = 0, triangulations = 0;
  double secondsSmooth = 0;
  for (std::size_t k = 0; k < nJoints; ++k) {
    const ValidJoint& joint = geometry.joints[k];
    const JointMesh& m = meshes[k];
    const JointNodes1D& jn = d.joints[k];
    const int base = static_cast<int>(result.nodes.size());
    for (const Vec2& q : m.interior) {
      result.nodes.push_back(joint.polygon.plane.Lift(q));
      result.nodeFace.push_back(static_cast<int>(k));
      result.nodeJointId.push_back(joint.id);
      result.nodeBoundary.push_back(m.interiorOnBoundary[static_cast<std::size_t>(&q - m.interior.data())]);
      result.nodeOnIntersection.push_back(0);
    }
    const int nLocal1D = static_cast<int>(jn.nodes.size());
    for (const auto& t : m.triangles) {
      std::array<int, 3> g{};
      for (int c = 0; c < 3; ++c)
        g[static_cast<std::size_t>(c)] =
            t[static_cast<std::size_t>(c)] < nLocal1D
                ? jn.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(c)])]
                : base + t[static_cast<std::size_t>(c)] - nLocal1D;
      result.triangles.push_back(g);
      result.triangleFace.push_back(static_cast<int>(k));
      result.triangleJointId.push_back(joint.id);
      result.triangleSetId.push_back(joint.setId);
    }
    requested += m.requested;
    seeded += m.seeded;
    onLattice += m.onLattice;
    removed += m.removed;
    report.steps = std::max(report.steps, m.relax.steps);
    report.maxOverlap = std::max(report.maxOverlap, m.relax.maxOverlap);
    if (m.seeded > 0 && !m.relax.converged) {
      report.converged = false;
      Diagnostic dg;
      dg.severity = Severity::Info;
      dg.jointId = joint.id;
      char buf[192];
      if (m.stalled) {
        ++stalledJoints;
        std::snprintf(
            buf, sizeof buf,
            "relaxation stopped after %d steps, not converged: the max overlap (%.3g r) fell by less "
            "than %g%% in the last %d checks",
            m.relax.steps, m.relax.maxOverlap, 100.0 * conf.stallImprovement, conf.stallChecks);
      } else if (m.relax.aborted) {
        std::snprintf(buf, sizeof buf, "relaxation aborted after %d steps (max overlap %.3g r)",
                      m.relax.steps, m.relax.maxOverlap);
      } else if (m.relax.steps == 0) {
        std::snprintf(buf, sizeof buf,
                      "relaxation off (step limit 0): the seeded particles are smoothed as they are");
      } else {
        ++limitJoints;
        std::snprintf(
            buf, sizeof buf,
            "relaxation ran its %d steps (the step limit), not converged: max overlap %.3g r, above "
            "%g r",
            m.relax.steps, m.relax.maxOverlap, options.convergenceOverlap);
      }
      dg.message = buf;
      report.diagnostics.push_back(std::move(dg));
    }
    relaxSteps += static_cast<std::size_t>(m.relax.steps);
    sweeps += static_cast<std::size_t>(m.sweeps);
    triangulations += static_cast<std::size_t>(m.triangulations);
    secondsSmooth += m.secondsSmooth;
    report.diagnostics.insert(report.diagnostics.end(), m.diagnostics.begin(), m.diagnostics.end());
    report.secondsSeed += m.secondsSeed;
    report.secondsRelax += m.secondsRelax;
    report.secondsTriangulate += m.secondsTriangulate;
  }
  for (const IntersectionPolyline& pl : d.polylines)
    result.intersections.push_back({geometry.joints[static_cast<std::size_t>(pl.jointA)].id,
                                    geometry.joints[static_cast<std::size_t>(pl.jointB)].id, pl.nodes});
  report.particles = result.nodes.size();
  result.triangleQuality = RadiusRatios(result.nodes, result.triangles);
  report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
  Diagnostic summary;
  summary.message =
      "conforming: " + std::to_string(n1) + " 1D nodes, " + std::to_string(seeded) + " of " +
      std::to_string(requested) + " interior particles seeded (" + std::to_string(onLattice) +
      " on the lattice), " + std::to_string(removed) +
      " removed after relaxation (outside the joint or closer than the clearance to an edge), " +
      std::to_string(globalSplits) + " shared 1D pieces split by the local refinement; relaxation " +
      std::to_string(relaxSteps) + " steps over " + std::to_string(nJoints) + " joints (" +
      std::to_string(stalledJoints) + " stopped on the stall criterion, " + std::to_string(limitJoints) +
      " at the step limit); smoothing " + std::to_string(sweeps) + " sweeps, " +
      std::to_string(triangulations) + " triangulations, " + std::to_string(secondsSmooth) + " thread-s";
  report.diagnostics.push_back(std::move(summary));
  return result;
}

}  // namespace jointmesh
