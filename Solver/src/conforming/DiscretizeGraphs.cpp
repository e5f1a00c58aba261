// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/DiscretizeGraphs.h"

#include "conforming/BuildJointGraphs.h"
#include "core/Constants.h"
#include "geometry/Segment.h"
#include "jointmesh/MeshOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

namespace jointmesh {
namespace {

// 3D points matched within `tol`: a hash of cells of side `tol`, the 27 cells around a point.
class PointMatcher {
 public:
  explicit PointMatcher(double tol) : tol_(tol) {}
  int Find(const Vec3& p) const {
    const auto c = Cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if ((points_[static_cast<std::size_t>(id)] - p).norm() <= tol_) return id;
        }
    return -1;
  }
  int Insert(const Vec3& p) {
    const int id = static_cast<int>(points_.size());
    points_.push_back(p);
    cells_[Key(Cell(p))].push_back(id);
    return id;
  }
  const std::vector<Vec3>& Points() const { return points_; }

 private:
  std::array<long long, 3> Cell(const Vec3& p) const {
    return {static_cast<long long>(std::floor(p.x() / tol_)),
            static_cast<long long>(std::floor(p.y() / tol_)),
            static_cast<long long>(std::floor(p.z() / tol_))};
  }
  static std::uint64_t Key(const std::array<long long, 3>& c) {
    std::uint64_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  double tol_;
  std::vector<Vec3> points_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

struct EdgeUse {
  int joint = 0, localEdge = 0, label = -1;
};

std::string FormatPoint(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

const char* ToString(SmallFeature::Kind kind) {
  switch (kind) {
    case SmallFeature::Kind::ShortEdge:
      return "short edge";
    case SmallFeature::Kind::CloseVertices:
      return "close vertex and edge";
    case SmallFeature::Kind::AcuteAngle:
      return "acute angle";
    case SmallFeature::Kind::CollapsedEdge:
      return "collapsed edge";
  }
  return "?";
}

Discretization1D DiscretizeGraphs(const NetworkGeometry& geometry, const std::vector<JointGraph>& graphs,
                                  double spacing, double smallFeatureFactor, double acuteAngleDeg,
                                  double grading) {
  if (!(spacing > 0)) throw std::invalid_argument("DiscretizeGraphs: spacing must be > 0");
  Discretization1D out;
  const std::size_t nJoints = geometry.joints.size();
  double dMax = 0.0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  const double tol = kNodeMatchTolerance * std::max(dMax, 1e-300);
  out.matchTolerance = tol;
  const double featureLength = smallFeatureFactor * spacing;

  // --- Graph vertices matched across joints (first occurrence keeps its position).
  PointMatcher matcher(tol);
  std::vector<std::vector<int>> globalOf(nJoints);
  for (std::size_t k = 0; k < nJoints; ++k) {
    const JointGraph& g = graphs[k];
    globalOf[k].resize(g.vertices.size());
    for (std::size_t v = 0; v < g.vertices.size(); ++v) {
      int id = matcher.Find(g.vertices[v]);
      if (id < 0) id = matcher.Insert(g.vertices[v]);
      globalOf[k][v] = id;
    }
  }
  const std::vector<Vec3>& vertexPos = matcher.Points();
  out.nodes = vertexPos;
  out.isVertex.assign(vertexPos.size(), 1);

  auto addFeature = [&](SmallFeature::Kind kind, int joint, int other, const Vec3& where, double size) {
    out.features.push_back({kind, joint, other, where, size});
    Diagnostic d;
    d.severity = Severity::Warning;
    d.jointId = geometry.joints[static_cast<std::size_t>(joint)].id;
    d.otherJointId = other >= 0 ? geometry.joints[static_cast<std::size_t>(other)].id : -1;
    char buf[160];
    std::snprintf(buf, sizeof buf, "small feature: %s of %s %.4g at %s", ToString(kind),
                  kind == SmallFeature::Kind::AcuteAngle ? "angle" : "size", size,
                  FormatPoint(where).c_str());
    d.message = buf;
    if (other >= 0) d.message += " (intersection with joint " + std::to_string(d.otherJointId) + ")";
    out.diagnostics.push_back(std::move(d));
  };
  auto otherJointOf = [&](std::size_t k, int label) {
    if (label < 0) return -1;
    const IntersectionSegment& s = geometry.segments[static_cast<std::size_t>(label)];
    return s.jointA == static_cast<int>(k) ? s.jointB : s.jointA;
  };

  // --- Distinct edges over all joints, keyed by their matched end points.
  std::map<std::array<int, 2>, int> edgeId;
  std::vector<std::array<int, 2>> edges;  // global vertex ids, as first seen
  std::vector<std::vector<EdgeUse>> uses;
  std::vector<std::vector<int>> jointEdgeGlobal(nJoints);
  for (std::size_t k = 0; k < nJoints; ++k) {
    const JointGraph& g = graphs[k];
    jointEdgeGlobal[k].assign(g.edges.size(), -1);
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const int U = globalOf[k][static_cast<std::size_t>(g.edges[e][0])];
      const int V = globalOf[k][static_cast<std::size_t>(g.edges[e][1])];
      if (U == V) {
        addFeature(SmallFeature::Kind::CollapsedEdge, static_cast<int>(k), otherJointOf(k, g.edgeSegment[e]),
                   g.vertices[static_cast<std::size_t>(g.edges[e][0])],
                   (g.vertices[static_cast<std::size_t>(g.edges[e][0])] -
                    g.vertices[static_cast<std::size_t>(g.edges[e][1])])
                       .norm());
        continue;
      }
      const std::array<int, 2> key{std::min(U, V), std::max(U, V)};
      auto [it, inserted] = edgeId.emplace(key, static_cast<int>(edges.size()));
      if (inserted) {
        edges.push_back({U, V});
        uses.emplace_back();
      }
      uses[static_cast<std::size_t>(it->second)].push_back(
          {static_cast<int>(k), static_cast<int>(e), g.edgeSegment[e]});
      jointEdgeGlobal[k][e] = it->second;
    }
  }

  // --- Small features of each joint (a vertex close to an edge it is not on, acute angles) and
  // the local sizes they impose on the 1D spacing.
  std::vector<double> vertexSize(vertexPos.size(), spacing);
  std::vector<std::vector<std::pair<double, double>>> sizePoints(edges.size());  // (t, size) along an edge
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const double len =
        (vertexPos[static_cast<std::size_t>(edges[e][1])] - vertexPos[static_cast<std::size_t>(edges[e][0])])
            .norm();
    for (int v : edges[e])
      vertexSize[static_cast<std::size_t>(v)] = std::min(vertexSize[static_cast<std::size_t>(v)], len);
  }
  for (std::size_t k = 0; k < nJoints; ++k) {
    const JointGraph& g = graphs[k];
    // Small features inside this joint: a vertex close to an edge it is not on, acute angles.
    const PlanarPolygon& poly = geometry.joints[k].polygon;
    const std::size_t nv = g.vertices.size();
    std::vector<std::vector<int>> incident(nv);
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      incident[static_cast<std::size_t>(g.edges[e][0])].push_back(static_cast<int>(e));
      incident[static_cast<std::size_t>(g.edges[e][1])].push_back(static_cast<int>(e));
    }
    for (std::size_t v = 0; v < nv; ++v) {
      for (std::size_t e = 0; e < g.edges.size(); ++e) {
        const int a = g.edges[e][0], b = g.edges[e][1];
        if (a == static_cast<int>(v) || b == static_cast<int>(v)) continue;
        const double d = DistanceToSegment2(g.vertices2d[v], g.vertices2d[static_cast<std::size_t>(a)],
                                            g.vertices2d[static_cast<std::size_t>(b)]);
        if (d >= spacing) continue;
        // Skip when v and the edge are joined through a short edge (already reported as such).
        bool adjacent = false;
        for (int f : incident[v]) {
          const int w = g.edges[static_cast<std::size_t>(f)][0] == static_cast<int>(v)
                            ? g.edges[static_cast<std::size_t>(f)][1]
                            : g.edges[static_cast<std::size_t>(f)][0];
          adjacent = adjacent || w == a || w == b;
        }
        if (adjacent) continue;
        // Local size: the vertex and the point of the edge next to it get spacing d.
        const int gv = globalOf[k][v];
        vertexSize[static_cast<std::size_t>(gv)] = std::min(vertexSize[static_cast<std::size_t>(gv)], d);
        const int ge = jointEdgeGlobal[k][e];
        if (ge >= 0) {
          const Vec3 pa = vertexPos[static_cast<std::size_t>(edges[static_cast<std::size_t>(ge)][0])];
          const Vec3 pb = vertexPos[static_cast<std::size_t>(edges[static_cast<std::size_t>(ge)][1])];
          const double len = (pb - pa).norm();
          const double t =
              std::clamp((vertexPos[static_cast<std::size_t>(gv)] - pa).dot(pb - pa) / len, 0.0, len);
          sizePoints[static_cast<std::size_t>(ge)].emplace_back(t, d);
        }
        if (d >= featureLength) continue;
        int other = otherJointOf(k, g.edgeSegment[e]);
        for (int f : incident[v])
          if (other < 0) other = otherJointOf(k, g.edgeSegment[static_cast<std::size_t>(f)]);
        addFeature(SmallFeature::Kind::CloseVertices, static_cast<int>(k), other, g.vertices[v], d);
      }
      // Angles between consecutive incident edges that open into the joint.
      if (incident[v].size() < 2) continue;
      std::vector<std::pair<double, int>> dirs;
      for (int f : incident[v]) {
        const auto& ed = g.edges[static_cast<std::size_t>(f)];
        const int w = ed[0] == static_cast<int>(v) ? ed[1] : ed[0];
        const Vec2 d = g.vertices2d[static_cast<std::size_t>(w)] - g.vertices2d[v];
        dirs.emplace_back(std::atan2(d.y(), d.x()), f);
      }
      std::sort(dirs.begin(), dirs.end());
      const double step = 1e-7 * poly.Diameter();
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        const double a0 = dirs[i].first;
        const double a1 = i + 1 < dirs.size() ? dirs[i + 1].first : dirs[0].first + 2 * detail::kPi;
        const double gap = (a1 - a0) * 180.0 / detail::kPi;
        if (gap >= acuteAngleDeg) continue;
        const double mid = 0.5 * (a0 + a1);
        if (!poly.Contains2d(g.vertices2d[v] + step * Vec2(std::cos(mid), std::sin(mid)))) continue;
        int other = otherJointOf(k, g.edgeSegment[static_cast<std::size_t>(dirs[i].second)]);
        if (other < 0)
          other =
              otherJointOf(k, g.edgeSegment[static_cast<std::size_t>(dirs[(i + 1) % dirs.size()].second)]);
        addFeature(SmallFeature::Kind::AcuteAngle, static_cast<int>(k), other, g.vertices[v], gap);
      }
    }
  }

  // --- Nodes along every distinct edge, once, in 3D: chain[e] runs from edges[e][0] to [1].
  out.nodeSize.assign(vertexPos.size(), spacing);
  if (grading > 0) out.nodeSize = vertexSize;
  std::vector<std::vector<int>> chain(edges.size());
  out.onBoundary.assign(out.nodes.size(), 0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Vec3 a = vertexPos[static_cast<std::size_t>(edges[e][0])];
    const Vec3 b = vertexPos[static_cast<std::size_t>(edges[e][1])];
    const double len = (b - a).norm();
    // Size along the edge: h(t) = min(spacing, h_i + grading |t - t_i|) over the end points and
    // the size points; nodes at equal steps of the integral of 1 / h (uniform when h = spacing).
    std::vector<std::pair<double, double>> src = sizePoints[e];
    src.emplace_back(0.0, vertexSize[static_cast<std::size_t>(edges[e][0])]);
    src.emplace_back(len, vertexSize[static_cast<std::size_t>(edges[e][1])]);
    auto size = [&](double t) {
      double h = spacing;
      if (grading > 0)
        for (const auto& [ti, hi] : src) h = std::min(h, hi + grading * std::abs(t - ti));
      return std::max(h, 1e-6 * spacing);
    };
    constexpr int kSamples = 256;
    std::vector<double> cumulative(kSamples + 1, 0.0);
    for (int i = 0; i < kSamples; ++i)
      cumulative[static_cast<std::size_t>(i) + 1] =
          cumulative[static_cast<std::size_t>(i)] + (len / kSamples) / size((i + 0.5) * len / kSamples);
    const long pieces = std::max(1L, std::lround(cumulative.back()));
    bool boundary = false;
    for (const EdgeUse& u : uses[e]) boundary = boundary || u.label == -1;
    chain[e].push_back(edges[e][0]);
    for (long i = 1; i < pieces; ++i) {
      // Invert the cumulative integral (linear in each sample interval).
      const double target = cumulative.back() * static_cast<double>(i) / static_cast<double>(pieces);
      const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
      const std::size_t j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin()));
      const double f = (target - cumulative[j - 1]) / (cumulative[j] - cumulative[j - 1]);
      const double t = grading > 0 ? (static_cast<double>(j) - 1.0 + f) / kSamples
                                   : static_cast<double>(i) / static_cast<double>(pieces);
      chain[e].push_back(static_cast<int>(out.nodes.size()));
      out.nodes.push_back(a + t * (b - a));
      out.nodeSize.push_back(size(t * len));
      out.isVertex.push_back(0);
      out.onBoundary.push_back(0);
    }
    chain[e].push_back(edges[e][1]);
    if (boundary)
      for (int id : chain[e]) out.onBoundary[static_cast<std::size_t>(id)] = 1;
    if (len < featureLength) {
      const EdgeUse& u = uses[e].front();
      int other = otherJointOf(static_cast<std::size_t>(u.joint), u.label);
      if (other < 0 && uses[e].size() > 1) other = uses[e][1].joint;
      addFeature(SmallFeature::Kind::ShortEdge, u.joint, other, 0.5 * (a + b), len);
    }
  }

  // --- Each joint's nodes, with 2D positions interpolated in its own frame.
  out.joints.resize(nJoints);
  std::vector<int> localOf(out.nodes.size(), -1);
  for (std::size_t k = 0; k < nJoints; ++k) {
    const JointGraph& g = graphs[k];
    JointNodes1D& jn = out.joints[k];
    auto local = [&](int global, const Vec2& q) {
      int& l = localOf[static_cast<std::size_t>(global)];
      if (l < 0) {
        l = static_cast<int>(jn.nodes.size());
        jn.nodes.push_back(global);
        jn.nodes2d.push_back(q);
      }
      return l;
    };
    for (std::size_t v = 0; v < g.vertices.size(); ++v) local(globalOf[k][v], g.vertices2d[v]);
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const int ge = jointEdgeGlobal[k][e];
      if (ge < 0) continue;
      const std::vector<int>& c = chain[static_cast<std::size_t>(ge)];
      // The joint's own end points, in the chain's direction.
      int va = g.edges[e][0], vb = g.edges[e][1];
      if (globalOf[k][static_cast<std::size_t>(va)] != c.front()) std::swap(va, vb);
      const Vec2 a = g.vertices2d[static_cast<std::size_t>(va)],
                 b = g.vertices2d[static_cast<std::size_t>(vb)];
      const double pieces = static_cast<double>(c.size() - 1);
      int prev = local(c.front(), a);
      for (std::size_t i = 1; i < c.size(); ++i) {
        const Vec2 q = i + 1 == c.size() ? b : Vec2(a + (static_cast<double>(i) / pieces) * (b - a));
        const int cur = local(c[i], q);
        (g.edgeSegment[e] == -1 ? jn.boundaryEdges : jn.innerEdges).push_back({prev, cur});
        prev = cur;
      }
    }
    for (int id : jn.nodes) localOf[static_cast<std::size_t>(id)] = -1;
  }

  // --- Intersection polylines: the edges of joint A's graph lying on the segment, in order.
  out.onIntersection.assign(out.nodes.size(), 0);
  for (std::size_t s = 0; s < geometry.segments.size(); ++s) {
    const IntersectionSegment& seg = geometry.segments[s];
    if (seg.kind == ContactKind::Point || (seg.p1 - seg.p0).norm() <= tol) {
      const int id = matcher.Find(seg.p0);
      if (id >= 0) out.onIntersection[static_cast<std::size_t>(id)] = 1;
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(seg.jointA);
    const JointGraph& g = graphs[k];
    std::vector<std::pair<double, int>> pieces;  // (parameter of the midpoint, global edge)
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      if (jointEdgeGlobal[k][e] < 0) continue;
      const Vec3& a = g.vertices[static_cast<std::size_t>(g.edges[e][0])];
      const Vec3& b = g.vertices[static_cast<std::size_t>(g.edges[e][1])];
      double t = 0;
      if (DistanceToSegment(a, seg.p0, seg.p1) > tol || DistanceToSegment(b, seg.p0, seg.p1) > tol ||
          DistanceToSegment(0.5 * (a + b), seg.p0, seg.p1, &t) > tol)
        continue;
      pieces.emplace_back(t, jointEdgeGlobal[k][e]);
    }
    std::sort(pieces.begin(), pieces.end());
    IntersectionPolyline pl;
    pl.segment = static_cast<int>(s);
    pl.jointA = seg.jointA;
    pl.jointB = seg.jointB;
    const Vec3 dir = seg.p1 - seg.p0;
    for (const auto& [t, ge] : pieces) {
      std::vector<int> c = chain[static_cast<std::size_t>(ge)];
      if ((vertexPos[static_cast<std::size_t>(c.back())] - vertexPos[static_cast<std::size_t>(c.front())])
              .dot(dir) < 0)
        std::reverse(c.begin(), c.end());
      for (std::size_t i = pl.nodes.empty() || pl.nodes.back() != c.front() ? 0 : 1; i < c.size(); ++i)
        pl.nodes.push_back(c[i]);
    }
    bool ok = !pl.nodes.empty() &&
              (out.nodes[static_cast<std::size_t>(pl.nodes.front())] - seg.p0).norm() <= tol &&
              (out.nodes[static_cast<std::size_t>(pl.nodes.back())] - seg.p1).norm() <= tol;
    for (std::size_t i = 0; ok && i + 1 < pieces.size(); ++i) {
      const auto& c0 = chain[static_cast<std::size_t>(pieces[i].second)];
      const auto& c1 = chain[static_cast<std::size_t>(pieces[i + 1].second)];
      ok = c0.front() == c1.front() || c0.front() == c1.back() || c0.back() == c1.front() ||
           c0.back() == c1.back();
    }
    if (!ok) {
      Diagnostic d;
      d.severity = Severity::Error;
      d.jointId = geometry.joints[k].id;
      d.otherJointId = geometry.joints[static_cast<std::size_t>(seg.jointB)].id;
      d.message = "intersection segment " + std::to_string(s) + " from " + FormatPoint(seg.p0) + " to " +
                  FormatPoint(seg.p1) + " is not a chain of graph edges";
      out.diagnostics.push_back(std::move(d));
    }
    for (int id : pl.nodes) out.onIntersection[static_cast<std::size_t>(id)] = 1;
    out.polylines.push_back(std::move(pl));
  }
  return out;
}

}  // namespace jointmesh
