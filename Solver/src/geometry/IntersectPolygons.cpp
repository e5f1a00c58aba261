// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/IntersectPolygons.h"

#include "geometry/Diameter.h"

#include "geometry/ExactPredicates.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace jointmesh::detail {

ExactPlane ExactPlane::FromPolygon(const PlanarPolygon& polygon) {
  // The two farthest vertices, then the vertex farthest from their line: a well-conditioned
  // triple, so the orientation of (a, b, c) is certain and matches the polygon's normal.
  const auto& p = polygon.vertices;
  const std::size_t n = p.size();
  const auto [i0, i1] = FarthestPair(p, polygon.vertices2d);  // O(n log n)
  std::size_t i2 = 0;
  double best = -1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = (p[i1] - p[i0]).cross(p[k] - p[i0]).squaredNorm();
    if (d > best) best = d, i2 = k;
  }
  ExactPlane e;
  e.a = p[i0];
  e.b = p[i1];
  e.c = p[i2];
  e.origin = e.a;
  // The triple's own normal (not the least-squares one): distances and the line direction then
  // come out exact for axis-aligned joints, and agree with the exact side tests.
  const Vec3 tripleNormal = (e.b - e.a).cross(e.c - e.a);
  e.flip = tripleNormal.dot(polygon.plane.normal) >= 0.0 ? 1 : -1;
  e.normal = static_cast<double>(e.flip) * tripleNormal.normalized();
  return e;
}

int ExactPlane::Side(const Vec3& p) const { return flip * Orient3d(a, b, c, p); }

TaggedPolygon TaggedPolygon::FromPolygon(int joint, const PlanarPolygon& polygon) {
  TaggedPolygon t;
  t.joint = joint;
  t.points = polygon.vertices;
  t.onPlanes.assign(t.points.size(), {});
  t.UpdateBounds();
  return t;
}

void TaggedPolygon::UpdateBounds() {
  bounds = Box::Empty();
  for (const Vec3& p : points) bounds.Extend(p);
}

namespace {

std::vector<int> Sides(const TaggedPolygon& P, const ExactPlane& other, int otherJoint) {
  std::vector<int> s(P.points.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& tags = P.onPlanes[i];
    s[i] = std::binary_search(tags.begin(), tags.end(), otherJoint) ? 0 : other.Side(P.points[i]);
  }
  return s;
}

// One place where a polygon's boundary meets the line. `plus`/`minus`: the boundary crosses the
// line shifted infinitesimally to the positive/negative side of the other plane here (the
// crossing-number rule with 0 counted as below/above), so the polygon covers the shifted line
// between consecutive events of one kind.
struct Event {
  double t = 0.0;
  int polygon = 0;  // 0: A, 1: B
  bool plus = false, minus = false;
  BoundaryPoint where;
};

void CollectEvents(const TaggedPolygon& P, const std::vector<int>& s, const ExactPlane& other,
                   const Vec3& dir, int which, std::vector<Event>& events) {
  const std::size_t n = P.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const bool plus = (s[i] > 0) != (s[j] > 0);
    const bool minus = (s[i] < 0) != (s[j] < 0);
    if (!plus && !minus) continue;
    Event e;
    e.polygon = which;
    e.plus = plus;
    e.minus = minus;
    e.where.edge = static_cast<int>(i);
    if (s[i] == 0) {
      e.where.vertex = static_cast<int>(i);
      e.where.point = P.points[i];
    } else if (s[j] == 0) {
      e.where.vertex = static_cast<int>(j);
      e.where.point = P.points[j];
    } else {
      const double di = other.Distance(P.points[i]), dj = other.Distance(P.points[j]);
      double f = (di - dj) != 0.0 ? di / (di - dj) : 0.5;
      f = std::clamp(f, 0.0, 1.0);
      e.where.point = P.points[i] + f * (P.points[j] - P.points[i]);
    }
    e.t = dir.dot(e.where.point);
    events.push_back(e);
  }
}

// ---- coplanar polygons: exact 2D tests in the axis plane the polygons project onto best ----

struct Ring2 {
  std::vector<Vec2> p;
};

Ring2 ProjectRing(const std::vector<Vec3>& pts, int drop) {
  Ring2 r;
  const int i0 = (drop + 1) % 3, i1 = (drop + 2) % 3;
  for (const Vec3& q : pts) r.p.emplace_back(q[i0], q[i1]);
  double a = 0.0;
  for (std::size_t i = 0; i < r.p.size(); ++i) {
    const Vec2& u = r.p[i];
    const Vec2& v = r.p[(i + 1) % r.p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  if (a < 0.0) std::reverse(r.p.begin(), r.p.end());
  return r;
}

bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  return Orient2d(a, b, q) == 0 && std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
}

// -1 outside, 0 on the boundary, 1 strictly inside; exact for the double point q.
int Locate(const Ring2& r, const Vec2& q) {
  bool inside = false;
  const std::size_t n = r.p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = r.p[i];
    const Vec2& b = r.p[(i + 1) % n];
    if (OnSegment(a, b, q)) return 0;
    if (a.y() <= q.y() && q.y() < b.y() && Orient2d(a, b, q) > 0) inside = !inside;
    if (b.y() <= q.y() && q.y() < a.y() && Orient2d(a, b, q) < 0) inside = !inside;
  }
  return inside ? 1 : -1;
}

bool ProperCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = Orient2d(a, b, c), o2 = Orient2d(a, b, d), o3 = Orient2d(c, d, a), o4 = Orient2d(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// Some part of an edge of `r` runs through the interior of `s` (edges cut at s's vertices).
bool EdgeThroughInterior(const Ring2& r, const Ring2& s) {
  const std::size_t n = r.p.size(), m = s.p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = r.p[i];
    const Vec2& b = r.p[(i + 1) % n];
    std::vector<double> cuts{0.0, 1.0};
    const Vec2 ab = b - a;
    for (const Vec2& q : s.p)
      if (OnSegment(a, b, q)) cuts.push_back((q - a).dot(ab) / ab.squaredNorm());
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] <= cuts[k]) continue;
      const Vec2 u = a + cuts[k] * ab, v = a + cuts[k + 1] * ab;
      // A piece along an edge of s is boundary contact, judged by the direction test.
      bool alongEdge = false;
      for (std::size_t j = 0; j < m && !alongEdge; ++j) {
        const Vec2& c = s.p[j];
        const Vec2& d = s.p[(j + 1) % m];
        alongEdge = Orient2d(c, d, a) == 0 && Orient2d(c, d, b) == 0 && OnSegment(c, d, 0.5 * (u + v));
      }
      if (!alongEdge && Locate(s, 0.5 * (u + v)) == 1) return true;
    }
  }
  return false;
}

Contact CoplanarContact(const TaggedPolygon& A, const ExactPlane& planeA, const TaggedPolygon& B) {
  Contact c;
  c.coplanar = true;
  int drop = 0;
  planeA.normal.cwiseAbs().maxCoeff(&drop);
  const Ring2 ra = ProjectRing(A.points, drop), rb = ProjectRing(B.points, drop);
  const std::size_t n = ra.p.size(), m = rb.p.size();
  for (std::size_t i = 0; i < n && !c.coplanarOverlap; ++i)
    for (std::size_t j = 0; j < m && !c.coplanarOverlap; ++j)
      c.coplanarOverlap = ProperCross(ra.p[i], ra.p[(i + 1) % n], rb.p[j], rb.p[(j + 1) % m]);
  for (const Vec2& q : rb.p) c.coplanarOverlap = c.coplanarOverlap || Locate(ra, q) == 1;
  for (const Vec2& q : ra.p) c.coplanarOverlap = c.coplanarOverlap || Locate(rb, q) == 1;
  c.coplanarOverlap = c.coplanarOverlap || EdgeThroughInterior(ra, rb) || EdgeThroughInterior(rb, ra);
  // Collinear overlapping edges: same direction means both interiors lie on the same side.
  for (std::size_t i = 0; i < n && !c.coplanarOverlap; ++i) {
    const Vec2 &a0 = ra.p[i], &a1 = ra.p[(i + 1) % n];
    for (std::size_t j = 0; j < m; ++j) {
      const Vec2 &b0 = rb.p[j], &b1 = rb.p[(j + 1) % m];
      if (Orient2d(a0, a1, b0) != 0 || Orient2d(a0, a1, b1) != 0) continue;
      const Vec2 d = a1 - a0;
      const double lo = std::max(0.0, std::min(d.dot(b0 - a0), d.dot(b1 - a0)));
      const double hi = std::min(d.squaredNorm(), std::max(d.dot(b0 - a0), d.dot(b1 - a0)));
      if (hi <= lo) continue;
      if (d.dot(b1 - b0) > 0.0) {
        c.coplanarOverlap = true;
        break;
      }
      // Side by side: a shared edge (3D end points by linear interpolation along A's edge).
      const double s = d.squaredNorm();
      // Map the 2D parameter back through the 3D edge of A with the same end points.
      auto lift = [&](double f) {
        // Find the 3D edge of A whose projection is (a0, a1) (ProjectRing may have reversed).
        for (std::size_t k = 0; k < A.points.size(); ++k) {
          const Vec3& p = A.points[k];
          const Vec3& q = A.points[(k + 1) % A.points.size()];
          const int j0 = (drop + 1) % 3, j1 = (drop + 2) % 3;
          const Vec2 p2(p[j0], p[j1]), q2(q[j0], q[j1]);
          if (p2 == a0 && q2 == a1) return Vec3(p + f * (q - p));
          if (p2 == a1 && q2 == a0) return Vec3(q + f * (p - q));
        }
        return Vec3(Vec3::Zero());
      };
      ContactPiece piece;
      piece.kind = ContactKind::SharedEdge;
      piece.onBoundaryA = piece.onBoundaryB = true;
      piece.p0 = lift(lo / s);
      piece.p1 = lift(hi / s);
      c.pieces.push_back(piece);
    }
  }
  if (c.coplanarOverlap) c.pieces.clear();
  return c;
}

}  // namespace

Contact IntersectPolygons(const TaggedPolygon& A, const ExactPlane& planeA, const TaggedPolygon& B,
                          const ExactPlane& planeB, double tolerance) {
  Contact contact;
  const std::vector<int> sa = Sides(A, planeB, B.joint);
  const std::vector<int> sb = Sides(B, planeA, A.joint);
  auto allEqual = [](const std::vector<int>& s, int v) {
    return std::all_of(s.begin(), s.end(), [v](int x) { return x == v; });
  };
  if (allEqual(sa, 1) || allEqual(sa, -1) || allEqual(sb, 1) || allEqual(sb, -1)) return contact;
  if (allEqual(sa, 0) || allEqual(sb, 0)) return CoplanarContact(A, planeA, B);

  const Vec3 cross = planeA.normal.cross(planeB.normal);
  // Planes through the same points up to rounding, but not exactly one plane: as coplanar.
  if (cross.norm() < 1e-14) return CoplanarContact(A, planeA, B);
  const Vec3 dir = cross.normalized();
  std::vector<Event> events;
  CollectEvents(A, sa, planeB, dir, 0, events);
  CollectEvents(B, sb, planeA, dir, 1, events);
  if (events.empty()) return contact;
  std::stable_sort(events.begin(), events.end(), [](const Event& x, const Event& y) { return x.t < y.t; });

  // Clusters of events closer than the tolerance are one point of the line.
  struct Cluster {
    int plusA = 0, minusA = 0, plusB = 0, minusB = 0;
    int firstA = -1, firstB = -1;  // an event of A (a vertex when there is one), of B
    Vec3 point = Vec3::Zero();
  };
  std::vector<Cluster> clusters;
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (k == 0 || events[k].t - events[k - 1].t > tolerance) clusters.emplace_back();
    Cluster& c = clusters.back();
    const Event& e = events[k];
    int& first = e.polygon == 0 ? c.firstA : c.firstB;
    if (first < 0 || (events[first].where.vertex < 0 && e.where.vertex >= 0)) first = static_cast<int>(k);
    (e.polygon == 0 ? c.plusA : c.plusB) += e.plus;
    (e.polygon == 0 ? c.minusA : c.minusB) += e.minus;
  }
  for (Cluster& c : clusters) {
    // Prefer an exact input/constructed vertex as the point, then A's edge point.
    const int a = c.firstA, b = c.firstB;
    if (a >= 0 && events[a].where.vertex >= 0)
      c.point = events[a].where.point;
    else if (b >= 0 && events[b].where.vertex >= 0)
      c.point = events[b].where.point;
    else
      c.point = events[a >= 0 ? a : b].where.point;
  }

  // Status of each open interval between clusters k and k + 1: 0 outside, 1 on the boundary
  // (covered on one side of the line only), 2 interior.
  const std::size_t nc = clusters.size();
  std::vector<int> statusA(nc, 0), statusB(nc, 0);
  bool pa = false, ma = false, pb = false, mb = false;
  for (std::size_t k = 0; k < nc; ++k) {
    pa ^= (clusters[k].plusA & 1) != 0;
    ma ^= (clusters[k].minusA & 1) != 0;
    pb ^= (clusters[k].plusB & 1) != 0;
    mb ^= (clusters[k].minusB & 1) != 0;
    statusA[k] = static_cast<int>(pa) + static_cast<int>(ma);
    statusB[k] = static_cast<int>(pb) + static_cast<int>(mb);
  }

  auto kindOf = [&](std::size_t k, ContactPiece& piece) {
    piece.onBoundaryA = statusA[k] == 1;
    piece.onBoundaryB = statusB[k] == 1;
    piece.kind = piece.onBoundaryA && piece.onBoundaryB   ? ContactKind::SharedEdge
                 : piece.onBoundaryA || piece.onBoundaryB ? ContactKind::TJunction
                                                          : ContactKind::Crossing;
  };
  auto both = [&](std::size_t k) { return k < nc && statusA[k] > 0 && statusB[k] > 0; };

  for (std::size_t k = 0; k < nc; ++k) {
    const bool left = k > 0 && both(k - 1);
    if (both(k)) {
      ContactPiece piece;
      kindOf(k, piece);
      if (left && !contact.pieces.empty()) {
        ContactPiece prev;
        kindOf(k - 1, prev);
        if (prev.kind == piece.kind && prev.onBoundaryA == piece.onBoundaryA &&
            prev.onBoundaryB == piece.onBoundaryB) {
          contact.pieces.back().p1 = clusters[k + 1].point;
          continue;
        }
      }
      piece.p0 = clusters[k].point;
      piece.p1 = clusters[k + 1].point;
      contact.pieces.push_back(piece);
    } else if (!left) {
      // A single point where both polygons' closures meet.
      const bool inA = clusters[k].firstA >= 0 || statusA[k] > 0 || (k > 0 && statusA[k - 1] > 0);
      const bool inB = clusters[k].firstB >= 0 || statusB[k] > 0 || (k > 0 && statusB[k - 1] > 0);
      if (inA && inB) {
        ContactPiece piece;
        piece.kind = ContactKind::Point;
        piece.p0 = piece.p1 = clusters[k].point;
        piece.onBoundaryA = clusters[k].firstA >= 0 || statusA[k] == 1 || (k > 0 && statusA[k - 1] == 1);
        piece.onBoundaryB = clusters[k].firstB >= 0 || statusB[k] == 1 || (k > 0 && statusB[k - 1] == 1);
        contact.pieces.push_back(piece);
      }
    }
  }

  // Chords of A through its interior, broken wherever A's boundary touches the line.
  for (std::size_t k = 0; k < nc; ++k) {
    if (statusA[k] != 2 || clusters[k].firstA < 0) continue;
    std::size_t end = k;
    bool crossing = false;
    while (true) {
      crossing = crossing || statusB[end] == 2;
      ++end;
      if (end >= nc || clusters[end].firstA >= 0 || statusA[end] != 2) break;
    }
    if (end < nc && clusters[end].firstA >= 0 && crossing) {
      contact.crossingChordsA.push_back(
          {events[clusters[k].firstA].where, events[clusters[end].firstA].where});
    }
    k = end - 1;
  }
  return contact;
}

}  // namespace jointmesh::detail
