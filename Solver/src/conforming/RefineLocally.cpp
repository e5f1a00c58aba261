// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/RefineLocally.h"

#include "conforming/SizeField.h"
#include "core/Constants.h"
#include "geometry/Grid2.h"
#include "mesh/RetriangulateConstrained.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <utility>

namespace jointmesh {

std::vector<std::vector<AcuteWedge>> AcuteWedges(const NetworkGeometry& geometry,
                                                 const std::vector<SmallFeature>& features, double radius) {
  return AcuteWedges(geometry, features, std::vector<double>(geometry.joints.size(), radius));
}

std::vector<std::vector<AcuteWedge>> AcuteWedges(const NetworkGeometry& geometry,
                                                 const std::vector<SmallFeature>& features,
                                                 const std::vector<double>& radii) {
  std::vector<std::vector<AcuteWedge>> acute(geometry.joints.size());
  // The wedges under 20 degrees (the acute angles reported before issue 12 raised the report's
  // threshold to 25): the refinement's rule is unchanged.
  constexpr double kWedgeAngleDeg = 20.0;
  for (const SmallFeature& f : features)
    if (f.kind == SmallFeature::Kind::AcuteAngle && f.size < kWedgeAngleDeg) {
      const double theta = std::max(f.size, 0.5) * detail::kPi / 180.0;
      acute[static_cast<std::size_t>(f.joint)].push_back(
          {geometry.joints[static_cast<std::size_t>(f.joint)].polygon.plane.Project(f.where),
           2 * radii[static_cast<std::size_t>(f.joint)] / std::tan(theta)});
    }
  return acute;
}

namespace {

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

class LocalRefiner {
 public:
  LocalRefiner(const JointContext& ctx, std::vector<Vec2>& pts, JointMesh& out)
      : ctx_(ctx),
        pts_(pts),
        out_(out),
        n1_(ctx.jn.nodes.size()),
        box_(BoundingBox(ctx.joint.polygon.vertices2d)),
        pieceGrid_(box_.lo, box_.hi, 2 * ctx.r),
        pointGrid_(box_.lo, box_.hi, ctx.r),
        threshold_(ctx.conf.refineAngleDeg * detail::kPi / 180.0),
        // Cheap pre-test (no atan2) for the many triangles far above the threshold; margin for rounding.
        sinThreshold_(threshold_ < detail::kPi / 3 ? std::sin(threshold_) * (1 + 1e-6) : 2.0),
        size_(ctx.options.sizeField.Active() ? std::make_unique<SizeField>(ctx) : nullptr) {
    const JointNodes1D& jn = ctx.jn;
    for (std::size_t e = 0; e < jn.boundaryEdges.size(); ++e)
      AddPiece({jn.boundaryEdges[e][0], jn.boundaryEdges[e][1], true, !ctx.boundaryShared[e], true});
    for (const auto& e : jn.innerEdges) AddPiece({e[0], e[1], false, false, true});
    for (std::size_t i = 0; i < pts_.size(); ++i) pointGrid_.Add(pts_[i], pts_[i], static_cast<int>(i));
    for (const Piece& p : pieces_) constrained_.insert(Key(p.a, p.b));
    out_.interiorOnBoundary.resize(pts_.size() - n1_, 0);
  }

  void Run() {
    for (int round = 0; round < ctx_.conf.refineRounds; ++round) {
      bool changed = false;
      for (const Thin& b : ThinTriangles())
        if (Treat(b)) changed = true;
      if (!changed) break;
      std::vector<std::array<int, 2>> boundary;
      for (const Piece& p : pieces_)
        if (p.alive && p.boundary) boundary.push_back({p.a, p.b});
      // The new nodes inserted into the last triangles and flipped (issue 18), from scratch only
      // where that cannot be done.
      RetriangulateConstrained(pts_, boundary, ctx_.jn.innerEdges, out_.triangles);
    }
  }

 private:
  struct Piece {
    int a = 0, b = 0;
    bool boundary = false, splittable = false, alive = true;
  };
  struct Thin {
    double angle;
    std::size_t t;
  };
  static std::pair<int, int> Key(int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); }
  const Vec2& P(int i) const { return pts_[static_cast<std::size_t>(i)]; }

  void AddPiece(const Piece& p) {
    pieceGrid_.Add(P(p.a), P(p.b), static_cast<int>(pieces_.size()));
    pieces_.push_back(p);
  }
  int AddPoint(const Vec2& q, char onBoundary) {
    const int id = static_cast<int>(pts_.size());
    pts_.push_back(q);
    pointGrid_.Add(q, q, id);
    out_.interiorOnBoundary.push_back(onBoundary);
    return id;
  }

  // The triangles with an angle under the threshold, worst first, except those whose two edges
  // at the smallest angle are both constraints (an acute graph angle).
  std::vector<Thin> ThinTriangles() const {
    std::vector<Thin> bad;
    for (std::size_t t = 0; t < out_.triangles.size(); ++t) {
      const auto& tri = out_.triangles[t];
      if (TooLarge(tri)) {
        bad.push_back({threshold_, t});  // after every thin one
        continue;
      }
      if (ClearlyNotThin(P(tri[0]), P(tri[1]), P(tri[2]), sinThreshold_)) continue;
      double best = INFINITY;
      int apex = 0;
      for (int c = 0; c < 3; ++c) {
        const double a =
            AngleAt(P(tri[static_cast<std::size_t>(c)]), P(tri[static_cast<std::size_t>((c + 1) % 3)]),
                    P(tri[static_cast<std::size_t>((c + 2) % 3)]));
        if (a < best) {
          best = a;
          apex = c;
        }
      }
      if (best >= threshold_) continue;
      const int v = tri[static_cast<std::size_t>(apex)];
      if (constrained_.count(Key(v, tri[static_cast<std::size_t>((apex + 1) % 3)])) &&
          constrained_.count(Key(v, tri[static_cast<std::size_t>((apex + 2) % 3)])))
        continue;
      bad.push_back({best, t});
    }
    std::sort(bad.begin(), bad.end(), [](const Thin& x, const Thin& y) {
      return x.angle < y.angle || (x.angle == y.angle && x.t < y.t);
    });
    return bad;
  }

  // The size field's criterion: a circumradius above kLargeCircumradius times the local size
  // there (an equilateral triangle of side h has 0.577 h), where the graded region's seeding was
  // too sparse.
  bool TooLarge(const std::array<int, 3>& tri) const {
    constexpr double kLargeCircumradius = 0.9;
    if (!size_ || size_->Uniform()) return false;
    double radius = 0;
    const Vec2 c = Circumcentre(P(tri[0]), P(tri[1]), P(tri[2]), radius);
    const Vec2 g = (P(tri[0]) + P(tri[1]) + P(tri[2])) / 3.0;
    return std::isfinite(radius) && radius > kLargeCircumradius * std::min(size_->At(g), size_->At(c));
  }

  // Inserts the circumcentre of thin triangle b, or splits (or requests) the pieces it
  // encroaches; true when a node was added.
  bool Treat(const Thin& b) {
    const auto& tri = out_.triangles[b.t];
    double radius = 0;
    const Vec2 c = Circumcentre(P(tri[0]), P(tri[1]), P(tri[2]), radius);
    if (!std::isfinite(radius)) return false;
    // Inside the wedge of an acute graph angle, where it is narrower than 2r, every triangle
    // across it is thin whatever is done: refining there only makes more of them.
    bool inWedge = false;
    for (const auto& [apex, reach] : ctx_.acute) inWedge = inWedge || (c - apex).norm() < reach;
    if (inWedge) return false;
    encroached_.clear();
    pieceGrid_.Visit(c, 2 * ctx_.r, [&](int i) {
      const Piece& p = pieces_[static_cast<std::size_t>(i)];
      if (!p.alive) return;
      const Vec2& a = P(p.a);
      const Vec2& e = P(p.b);
      if ((c - 0.5 * (a + e)).norm() < 0.5 * (e - a).norm() &&
          std::find(encroached_.begin(), encroached_.end(), i) == encroached_.end())
        encroached_.push_back(i);
    });
    if (!encroached_.empty()) return SplitEncroached(b.angle);
    if (!ctx_.locator.Contains2d(c)) return false;
    bool room = true;
    pointGrid_.Visit(c, 0.5 * radius, [&](int i) { room = room && (P(i) - c).norm() >= 0.5 * radius; });
    if (!room) return false;
    AddPoint(c, 0);
    return true;
  }

  // Splits the encroached pieces of this joint alone at their midpoints; a shared one is
  // requested instead (split by every joint at once, between passes: MeshConforming), when the
  // triangle (smallest angle `angle`) is under splitAngleDeg and the piece long enough.
  bool SplitEncroached(double angle) {
    const ConformingOptions& conf = ctx_.conf;
    bool changed = false;
    for (int i : encroached_) {
      Piece p = pieces_[static_cast<std::size_t>(i)];
      if (!p.splittable) {
        if (angle < conf.splitAngleDeg * detail::kPi / 180.0 && static_cast<std::size_t>(p.a) < n1_ &&
            static_cast<std::size_t>(p.b) < n1_ && (P(p.a) - P(p.b)).norm() > conf.minSplitLength * ctx_.r)
          out_.requests.push_back(
              {ctx_.jn.nodes[static_cast<std::size_t>(p.a)], ctx_.jn.nodes[static_cast<std::size_t>(p.b)]});
        continue;
      }
      pieces_[static_cast<std::size_t>(i)].alive = false;
      const int m = AddPoint(0.5 * (P(p.a) + P(p.b)), 1);
      constrained_.erase(Key(p.a, p.b));
      constrained_.insert(Key(p.a, m));
      constrained_.insert(Key(m, p.b));
      AddPiece({p.a, m, true, true, true});
      AddPiece({m, p.b, true, true, true});
      changed = true;
    }
    return changed;
  }

  const JointContext& ctx_;
  std::vector<Vec2>& pts_;
  JointMesh& out_;
  const std::size_t n1_;
  const Box2 box_;
  std::vector<Piece> pieces_;  // constraint pieces, split ones dead, their halves appended
  Grid2 pieceGrid_, pointGrid_;
  std::set<std::pair<int, int>> constrained_;  // the live pieces' end pairs
  const double threshold_, sinThreshold_;
  std::unique_ptr<SizeField> size_;  // the size field's local size (null when it is off)
  std::vector<int> encroached_;
};

}  // namespace

void RefineLocally(const JointContext& ctx, std::vector<Vec2>& pts, JointMesh& out) {
  LocalRefiner(ctx, pts, out).Run();
}

}  // namespace jointmesh
