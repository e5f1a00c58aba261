// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SeedInterior.h"

#include "core/Constants.h"
#include "core/Random.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace jointmesh {

Seeds::Seeds(const JointContext& ctx, const Box2& b)
    : box(b),
      pts(ctx.jn.nodes2d.begin(), ctx.jn.nodes2d.end()),
      pinned(ctx.jn.nodes.size(), 1),
      grid(b.lo, b.hi, ctx.r) {
  sizes.resize(ctx.jn.nodes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
    sizes[i] = ctx.d.nodeSize[static_cast<std::size_t>(ctx.jn.nodes[i])];
  for (std::size_t i = 0; i < pts.size(); ++i) grid.Add(pts[i], pts[i], static_cast<int>(i));
}

std::vector<char> BoundaryNodes(const JointNodes1D& jn) {
  std::vector<char> onJointBoundary(jn.nodes.size(), 0);
  for (const auto& e : jn.boundaryEdges)
    onJointBoundary[static_cast<std::size_t>(e[0])] = onJointBoundary[static_cast<std::size_t>(e[1])] = 1;
  return onJointBoundary;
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

std::size_t RequestedCount(const JointContext& ctx, const SizeField& size, const Box2& box,
                           std::size_t nBoundary) {
  const double r = ctx.r;
  std::size_t n = InteriorCountOf(ctx.conf.count, ctx.joint.polygon.Area(), r, nBoundary,
                                  ctx.jn.nodes.size() - nBoundary);
  // More particles where the size is smaller: the count's area is the integral of (2r / h)^2.
  if (!size.Uniform() && (ctx.conf.grading > 0 || ctx.options.sizeField.Active()))
    n += InteriorCountOf(ctx.conf.count, size.ExtraArea(ctx.locator, box, r), r, 0, 0);
  return n;
}

namespace {

// Lattice rows run parallel to `ex` (the joint's longest polygon edge, from `corner`), `ey`
// points into the joint.
struct LatticeFrame {
  Vec2 corner, ex, ey;
};

LatticeFrame LatticeFrameOf(const PlanarPolygon& poly, double r) {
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
  return {poly.vertices2d[longest], ex, ey};
}

// Places particles in `seeds`, testing them against the nodes there and the constraint pieces.
class Seeder {
 public:
  Seeder(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size, Seeds& seeds)
      : ctx_(ctx), edges_(edges), size_(size), seeds_(seeds) {}

  // A hexagonal lattice at the density of the count (one node per S / requested), rows parallel
  // to the joint's longest polygon edge and the first row one row height inside it, shifted along
  // the rows by a random fraction of the spacing. Returns the number kept.
  std::size_t Lattice(std::size_t requested, std::size_t nBoundary, detail::Random& rng) {
    const double r = ctx_.r;
    const std::size_t n1 = ctx_.jn.nodes.size();
    const LatticeFrame frame = LatticeFrameOf(ctx_.joint.polygon, r);
    const double a = std::sqrt(2.0 * ctx_.joint.polygon.Area() /
                               (std::sqrt(3.0) * (static_cast<double>(requested + n1 - nBoundary) +
                                                  0.5 * static_cast<double>(nBoundary))));
    const double shiftFraction = rng.Uniform();
    double spacing = std::clamp(a, ctx_.conf.latticeSpacingMin * r, 2.0 * r);
    std::vector<Vec2> grid = LatticePoints(frame, shiftFraction, spacing);
    // The band the 1D nodes keep free is not exactly the count's n_b / 2: one correction of the
    // spacing for the count found (within the limits), then evenly spread points dropped if
    // there are too many.
    if (ctx_.conf.latticeFit && !grid.empty() && grid.size() != requested) {
      const double s2 =
          std::clamp(spacing * std::sqrt(static_cast<double>(grid.size()) / static_cast<double>(requested)),
                     ctx_.conf.latticeSpacingMin * r, 2.0 * r);
      if (s2 != spacing) grid = LatticePoints(frame, shiftFraction, s2);
    }
    const std::size_t nGrid = grid.size(), take = std::min(nGrid, requested);
    for (std::size_t j = 0; j < nGrid; ++j) {
      if ((j + 1) * take / nGrid == j * take / nGrid) continue;  // keeps `take` of nGrid, evenly
      seeds_.Add(grid[j], size_.Full(), 0);
    }
    return take;
  }

  // The graded band next to each intersection line of the joint whose pieces are finer than the
  // joint's size (issue 12): rows of particles parallel to the line on both sides, in blocks of
  // rows at one spacing (a block of rows of spacing s, the triangles between two of its rows
  // equilateral), each block 3/2 times the spacing of the one before, the first that of the line.
  // A block ends after kRowsPerBlock rows and once the size field at the next row allows the next
  // spacing, so the rows are never coarser than h(d); the rows end where the next spacing would
  // reach the joint's size, and the lattice takes over. A block transition costs quality (the
  // Delaunay triangles between rows of spacings s and 1.5 s average about 0.91, equal rows 1.0),
  // hence blocks rather than a new spacing every row (which follows h(d) closer, at 0.89-0.90).
  // Each point passes the random seeding's tests (inside, clearance, 0.75 (h_q + h_j) / 2 from
  // the nodes so far, crossing lines' rows included) and is pinned (the relaxation and smoothing
  // would spread it to the field's larger size) unless it is near another constraint (the
  // joint's boundary at the line's ends, a crossing line), where the rows do not fit.
  void Layers(double grading) {
    const double h0 = size_.Full();
    const int index = static_cast<int>(ctx_.index);
    const PlanarPolygon& poly = ctx_.joint.polygon;
    for (const IntersectionPolyline& line : ctx_.d.polylines) {
      if ((line.jointA != index && line.jointB != index) || line.nodes.size() < 3) continue;
      const Vec2 p0 = poly.plane.Project(ctx_.d.nodes[static_cast<std::size_t>(line.nodes.front())]);
      const Vec2 p1 = poly.plane.Project(ctx_.d.nodes[static_cast<std::size_t>(line.nodes.back())]);
      const double length = (p1 - p0).norm(), hLine = length / static_cast<double>(line.nodes.size() - 1);
      if (!(hLine < 0.99 * h0)) continue;  // not graded
      const Vec2 ex = (p1 - p0) / length, ey(-ex.y(), ex.x());
      double d = 0, spacing = hLine;
      int inBlock = 0;
      for (int row = 1;; ++row) {
        const double up = kBlockGrowth * spacing;
        const bool grow =
            inBlock >= kRowsPerBlock && hLine + grading * (d + kTransitionHeight * spacing) >= up;
        if (grow && up >= 0.99 * h0) break;
        d += grow ? kTransitionHeight * spacing : kRowHeight * spacing;
        if (grow) spacing = up, inBlock = 0;
        ++inBlock;
        const int n = std::max(1, static_cast<int>(std::lround(length / spacing)));
        const double shift = (row % 2) * 0.5;
        for (int m = 0; m <= n; ++m) {
          const double t = (m + shift) * length / n;
          if (t <= 0 || t >= length) continue;
          TryLayerPoint(p0 + t * ex + d * ey, d, spacing);
          TryLayerPoint(p0 + t * ex - d * ey, d, spacing);
        }
      }
    }
  }

  // Uniform points in the joint's box until `requested` particles (corner nodes excluded) are
  // placed or the distance factor would go under 0.25.
  void Random(std::size_t requested, std::size_t nCorner, detail::Random& rng) {
    const std::size_t n1 = ctx_.jn.nodes.size();
    const Vec2 &lo = seeds_.box.lo, &hi = seeds_.box.hi;
    const double h0 = size_.Full();
    std::vector<Vec2>& pts = seeds_.pts;
    const std::vector<double>& ptSize = seeds_.sizes;
    double factor = 0.65;
    int misses = 0;
    // The farthest node that can reject a point q: factor (h_q + h_i) / 2 with h_q <= h0.
    const double largestSize =
        ptSize.empty() ? h0 : std::max(h0, *std::max_element(ptSize.begin(), ptSize.end()));
    while (pts.size() - n1 - nCorner < requested) {
      const Vec2 q(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
      if (!ctx_.locator.Contains2d(q)) continue;
      const double hq = size_.At(q);
      const double clearance = std::max(0.5 * factor * hq, ctx_.conf.edgeClearance * 0.5 * hq);
      bool ok = edges_.Distance(q, clearance) >= clearance;  // every edge closer is in the cells visited
      if (ok)
        seeds_.grid.Visit(q, factor * 0.5 * (hq + largestSize), [&](int i) {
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
      seeds_.Add(q, hq, 0);
    }
  }

 private:
  static constexpr double kRowHeight = 0.8660254037844386;  // sqrt(3) / 2: equal rows
  static constexpr double kTransitionHeight = 1.1;          // from rows s to 1.5 s, in s (best mean)
  static constexpr double kBlockGrowth = 1.5;
  static constexpr int kRowsPerBlock = 2;

  // A row point at distance `d` from its line, of the row's spacing h: kept as Random would keep
  // a point of size h (factor 0.75), pinned when no constraint but its own line is within 2 h.
  void TryLayerPoint(const Vec2& q, double d, double h) {
    constexpr double factor = 0.75;
    if (!ctx_.locator.Contains2d(q)) return;
    const double clearance = std::max(0.5 * factor * h, ctx_.conf.edgeClearance * 0.5 * h);
    const double toEdges = edges_.Distance(q, 2 * h);
    if (toEdges < clearance) return;
    bool ok = true;
    seeds_.grid.Visit(q, factor * 0.5 * (h + size_.Full()), [&](int i) {
      ok = ok && (seeds_.pts[static_cast<std::size_t>(i)] - q).norm() >=
                     factor * 0.5 * (h + seeds_.sizes[static_cast<std::size_t>(i)]);
    });
    // The own line is at d; another constraint closer than min(d, 2 h) leaves the point free.
    if (ok) seeds_.Add(q, h, toEdges >= std::min(d, 2 * h) * (1 - 1e-9) ? 1 : 0);
  }

  // The lattice points at a given spacing that the random seeding would accept (inside, 1.3 r
  // from the nodes so far, 0.65 r from the constraints, where the size is the full 2r).
  std::vector<Vec2> LatticePoints(const LatticeFrame& f, double shiftFraction, double spacing) const {
    const double r = ctx_.r, h0 = size_.Full();
    const PlanarPolygon& poly = ctx_.joint.polygon;
    std::vector<Vec2> q;
    const double rowH = 0.5 * std::sqrt(3.0) * spacing;
    const Vec2 origin = f.corner + rowH * f.ey + shiftFraction * spacing * f.ex;
    double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
    for (const Vec2& v : poly.vertices2d) {
      u0 = std::min(u0, (v - origin).dot(f.ex));
      u1 = std::max(u1, (v - origin).dot(f.ex));
      v0 = std::min(v0, (v - origin).dot(f.ey));  // below -rowH only for a non-convex joint
      v1 = std::max(v1, (v - origin).dot(f.ey));
    }
    for (int row = static_cast<int>(std::floor(v0 / rowH)); row * rowH <= v1; ++row) {
      const double shift = ((row % 2 + 2) % 2) * 0.5 * spacing;
      for (int col = static_cast<int>(std::floor((u0 - shift) / spacing)); col * spacing + shift <= u1;
           ++col) {
        const Vec2 c = origin + (col * spacing + shift) * f.ex + (row * rowH) * f.ey;
        if (!ctx_.locator.Contains2d(c) || size_.At(c) < 0.99 * h0 || edges_.Distance(c, 0.65 * r) < 0.65 * r)
          continue;
        bool ok = true;
        seeds_.grid.Visit(c, 2 * r, [&](int i) {
          ok = ok && (seeds_.pts[static_cast<std::size_t>(i)] - c).norm() >= 1.3 * r;
        });
        if (ok) q.push_back(c);
      }
    }
    return q;
  }

  const JointContext& ctx_;
  const ConstraintGrid& edges_;
  const SizeField& size_;
  Seeds& seeds_;
};

}  // namespace

void SeedInterior(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                  std::size_t nBoundary, Seeds& seeds, JointMesh& out) {
  const std::size_t n1 = ctx.jn.nodes.size(), nCorner = seeds.pts.size() - n1;
  out.requested = out.requested > nCorner ? out.requested - nCorner : 0;
  detail::Random rng(detail::SplitMix64(ctx.options.randomSeed) ^ (0x9E3779B97F4A7C15ull * (ctx.index + 1)));
  Seeder seeder(ctx, edges, size, seeds);
  // With the size field the lattice (which stays out of the graded region) gets the density of
  // the uniform count, not of the count with the graded region's extra particles.
  std::size_t onLattice = out.requested;
  if (ctx.options.sizeField.Active() && !size.Uniform())
    onLattice = std::min(onLattice, InteriorCountOf(ctx.conf.count, ctx.joint.polygon.Area(), ctx.r,
                                                    nBoundary, n1 - nBoundary));
  // The graded band's rows first: the lattice then keeps 1.3 r from them.
  if (ctx.options.sizeField.Active() && !size.Uniform()) seeder.Layers(ctx.options.sizeField.gradation);
  if (ctx.conf.seeding == ConformingSeeding::Lattice && onLattice > 0)
    out.onLattice = seeder.Lattice(onLattice, nBoundary, rng);
  seeder.Random(out.requested, nCorner, rng);
  out.seeded = seeds.pts.size() - n1 - nCorner;
  if (out.seeded < out.requested) {
    Diagnostic dg;
    dg.severity = Severity::Info;
    dg.jointId = ctx.joint.id;
    dg.message = "conforming seeding placed " + std::to_string(out.seeded) + " of " +
                 std::to_string(out.requested) + " interior particles (no room left at 0.5 r)";
    out.diagnostics.push_back(std::move(dg));
  }
}

}  // namespace jointmesh
