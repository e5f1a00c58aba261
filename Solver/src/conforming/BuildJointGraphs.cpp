// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/BuildJointGraphs.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <algorithm>
#include <cmath>
#include <set>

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
    auto vertexOf = [&](const Vec2& q, const Vec3& q3) {
      for (std::size_t v = 0; v < g.vertices2d.size(); ++v)
        if ((g.vertices2d[v] - q).norm() <= tol) return static_cast<int>(v);
      g.vertices2d.push_back(q);
      g.vertices.push_back(q3);
      return static_cast<int>(g.vertices2d.size()) - 1;
    };
    for (const Segment2& s : segs) vertexOf(s.a, s.a3);

    std::set<std::array<int, 2>> seen;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (segs[i].label == -2) continue;
      std::vector<double> params{0.0, 1.0};
      for (std::size_t j = 0; j < segs.size(); ++j)
        if (j != i) CutParameters(segs[i], segs[j], tol, params);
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
