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

// The seeding's nodes so far in cells of side `cell` over the joint's box (clamped as Grid2), each
// node's position and size kept in its cell's chain (no vector per cell), for the test "no node
// j closer than factor (h_q + h_j) / 2": q's own cell first, stopping at the first node too
// close. The answer is Grid2's, which visits every node of the same cells (issue 18: the random
// seeding makes ~250 tries a node kept, nearly all rejected by a lattice node next to them).
class PointCells {
 public:
  PointCells(const Box2& box, double cell, const Seeds& seeds) : lo_(box.lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((box.hi.x() - box.lo.x()) / cell)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((box.hi.y() - box.lo.y()) / cell)) + 1);
    head_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -1);
    for (std::size_t i = 0; i < seeds.pts.size(); ++i) Add(seeds.pts[i], seeds.sizes[i]);
  }
  void Add(const Vec2& q, double h) {
    const std::size_t c = Index(Cx(q.x()), Cy(q.y()));
    nodes_.push_back({q, h, head_[c]});
    head_[c] = static_cast<int>(nodes_.size() - 1);
  }
  // True when every node j within `reach` of q (all that can be too close) has
  // |x_j - q| >= factor * 0.5 * (hq + h_j); hq < 0: the fixed distance -hq instead.
  bool Clear(const Vec2& q, double hq, double factor, double reach) const {
    const int cx = Cx(q.x()), cy = Cy(q.y());
    if (!ChainClear(head_[Index(cx, cy)], q, hq, factor)) return false;
    for (int i = Cx(q.x() - reach); i <= Cx(q.x() + reach); ++i)
      for (int j = Cy(q.y() - reach); j <= Cy(q.y() + reach); ++j)
        if ((i != cx || j != cy) && !ChainClear(head_[Index(i, j)], q, hq, factor)) return false;
    return true;
  }

 private:
  struct Node {
    Vec2 at;
    double size;
    int next;
  };
  bool ChainClear(int k, const Vec2& q, double hq, double factor) const {
    for (; k >= 0; k = nodes_[static_cast<std::size_t>(k)].next) {
      const Node& n = nodes_[static_cast<std::size_t>(k)];
      if (hq < 0 ? !((n.at - q).norm() >= -hq) : !((n.at - q).norm() >= factor * 0.5 * (hq + n.size)))
        return false;
    }
    return true;
  }
  int Cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / cell_)), 0, nx_ - 1);
  }
  int Cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t Index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }
  Vec2 lo_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<int> head_;
  std::vector<Node> nodes_;
};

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

  // One row along every 1D piece of the joint (boundary and intersection pieces) of 0.75-1.25
  // times the joint's size h0: at sqrt(3) / 2 h0 from the piece's midpoint, on each side that is
  // inside (the apex of the equilateral triangle on a piece of h0; the height from h0, not from
  // the piece, measured better: dfn128 CV 0.0703 / 0.0701 at seeds 1 / 10 against 0.0722 / 0.0706),
  // kept as Layers keeps its points (factor 0.75 from the nodes so far, clear of the other
  // constraints) and free (pinned: 0.0793 / 0.0759; a second row: 0.0731 / 0.0733). The
  // relaxation starts the first row at contact with the fixed 1D nodes instead of wherever the
  // lattice's rows cut the constraints (issue 12: the band next to the 1D nodes held most of the
  // spacing variation; docs/CONFORMING.md).
  void EdgeRows() {
    const double h0 = size_.Full();
    const std::vector<Vec2>& p = ctx_.jn.nodes2d;
    auto rows = [&](const std::vector<std::array<int, 2>>& pieces) {
      for (const auto& e : pieces) {
        const Vec2 a = p[static_cast<std::size_t>(e[0])], b = p[static_cast<std::size_t>(e[1])];
        const Vec2 t = b - a;
        const double s = t.norm();
        if (!(s >= 0.75 * h0 && s <= 1.25 * h0)) continue;  // graded or short pieces: no row
        const Vec2 m = 0.5 * (a + b), n = Vec2(-t.y(), t.x()) * (kRowHeight * h0 / s);
        for (const Vec2& q : {Vec2(m + n), Vec2(m - n)})
          if (size_.At(q) >= 0.99 * h0) TryRowPoint(q, h0);
      }
    };
    rows(ctx_.jn.boundaryEdges);
    rows(ctx_.jn.innerEdges);
  }

  // Uniform points in the joint's box until `requested` particles (corner nodes excluded) are
  // placed or the distance factor would go under 0.25.
  void Random(std::size_t requested, std::size_t nCorner, detail::Random& rng) {
    const std::size_t n1 = ctx_.jn.nodes.size();
    const Vec2 &lo = seeds_.box.lo, &hi = seeds_.box.hi;
    const double h0 = size_.Full();
    const std::vector<Vec2>& pts = seeds_.pts;
    const std::vector<double>& ptSize = seeds_.sizes;
    double factor = 0.65;
    int misses = 0;
    // The farthest node that can reject a point q: factor (h_q + h_i) / 2 with h_q <= h0.
    const double largestSize =
        ptSize.empty() ? h0 : std::max(h0, *std::max_element(ptSize.begin(), ptSize.end()));
    // Both tests below only decide between a miss and a kept point, so the node test (which
    // rejects nearly every try) runs first; a point outside is no miss.
    PointCells cells(seeds_.box, ctx_.r, seeds_);
    while (pts.size() - n1 - nCorner < requested) {
      const Vec2 q(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
      if (!ctx_.locator.Contains2d(q)) continue;
      const double hq = size_.At(q);
      const double clearance = std::max(0.5 * factor * hq, ctx_.conf.edgeClearance * 0.5 * hq);
      // every node or edge that can be too close is in the cells visited
      const bool ok =
          cells.Clear(q, hq, factor, factor * 0.5 * (hq + largestSize)) && edges_.Clear(q, clearance);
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
      cells.Add(q, hq);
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

  // A row point along a 1D piece: inside, clear of the constraints by the random seeding's
  // clearance, factor 0.75 (h + h_j) / 2 from the nodes so far; free.
  void TryRowPoint(const Vec2& q, double h) {
    constexpr double factor = 0.75;
    if (!ctx_.locator.Contains2d(q)) return;
    const double clearance = std::max(0.5 * factor * h, ctx_.conf.edgeClearance * 0.5 * h);
    if (!edges_.Clear(q, clearance)) return;
    bool ok = true;
    seeds_.grid.Visit(q, factor * 0.5 * (h + size_.Full()), [&](int i) {
      ok = ok && (seeds_.pts[static_cast<std::size_t>(i)] - q).norm() >=
                     factor * 0.5 * (h + seeds_.sizes[static_cast<std::size_t>(i)]);
    });
    if (ok) seeds_.Add(q, h, 0);
  }

  // The lattice points at a given spacing that the random seeding would accept (inside, 1.3 r
  // from the nodes so far, 0.65 r from the constraints, where the size is the full 2r).
  std::vector<Vec2> LatticePoints(const LatticeFrame& f, double shiftFraction, double spacing) const {
    const double r = ctx_.r, h0 = size_.Full();
    const PlanarPolygon& poly = ctx_.joint.polygon;
    std::vector<Vec2> q;
    const PointCells cells(seeds_.box, r, seeds_);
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
        if (ctx_.locator.Contains2d(c) && size_.At(c) >= 0.99 * h0 && edges_.Clear(c, 0.65 * r) &&
            cells.Clear(c, -1.3 * r, 0, 1.3 * r))
          q.push_back(c);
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
  // Then a row along the 1D pieces: the lattice and the random fill keep their distance from it.
  // Not with a graded size field (its band's rows are Layers'; the rows there cost the band's
  // mean radius ratio, SizeField.TheGradedBandNextToTheLineIsWellShaped).
  if (!(ctx.options.sizeField.Active() && !size.Uniform())) seeder.EdgeRows();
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
