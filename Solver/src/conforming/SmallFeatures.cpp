// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SmallFeatures.h"

#include "core/Constants.h"
#include "geometry/PolygonLocator.h"
#include "geometry/Segment.h"
#include "jointmesh/mesh/Quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

namespace jointmesh {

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

std::string FormatPoint(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf;
}

void FeatureLog::Add(SmallFeature::Kind kind, int joint, int other, const Vec3& where, double size) {
  features_.push_back({kind, joint, other, where, size});
  int& listed = listed_[static_cast<std::size_t>(joint)];
  if (listed > kListedPerJoint) return;
  Diagnostic d;
  d.severity = Severity::Warning;
  d.jointId = geometry_.joints[static_cast<std::size_t>(joint)].id;
  d.otherJointId = other >= 0 ? geometry_.joints[static_cast<std::size_t>(other)].id : -1;
  char buf[160];
  std::snprintf(buf, sizeof buf, "small feature: %s of %s %.4g at %s", ToString(kind),
                kind == SmallFeature::Kind::AcuteAngle ? "angle" : "size", size, FormatPoint(where).c_str());
  d.message = buf;
  if (other >= 0) d.message += " (intersection with joint " + std::to_string(d.otherJointId) + ")";
  if (++listed > kListedPerJoint) {
    d.otherJointId = -1;
    d.message = "small features: more than " + std::to_string(kListedPerJoint) +
                " in this joint; the others are counted in NumberOfSmallFeatures, not listed";
  }
  diagnostics_.push_back(std::move(d));
}

int FeatureLog::OtherJoint(std::size_t joint, int label) const {
  if (label < 0) return -1;
  const IntersectionSegment& s = geometry_.segments[static_cast<std::size_t>(label)];
  return s.jointA == static_cast<int>(joint) ? s.jointB : s.jointA;
}

namespace {

// The small features of one joint's graph, vertex by vertex.
class FeatureFinder {
 public:
  FeatureFinder(const JointGraph& g, const PlanarPolygon& poly, std::size_t joint,
                const FeatureThresholds& limits, FeatureLog& log)
      : g_(g),
        locator_(poly),
        joint_(joint),
        limits_(limits),
        log_(log),
        incident_(g.vertices.size()),
        insideStep_(1e-7 * poly.Diameter()) {
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      incident_[static_cast<std::size_t>(g.edges[e][0])].push_back(static_cast<int>(e));
      incident_[static_cast<std::size_t>(g.edges[e][1])].push_back(static_cast<int>(e));
    }
    BuildEdgeGrid();
  }

  std::vector<CloseVertex> Run() {
    std::vector<CloseVertex> close;
    for (std::size_t v = 0; v < g_.vertices.size(); ++v) {
      CloseEdges(v, close);
      AcuteAngles(v);
    }
    return close;
  }

 private:
  // The other end of graph edge f at vertex v.
  int OtherEnd(int f, std::size_t v) const {
    const auto& ed = g_.edges[static_cast<std::size_t>(f)];
    return ed[0] == static_cast<int>(v) ? ed[1] : ed[0];
  }

  // Big graphs (a joint of thousands of vertices): a grid of cells of at least limits.near,
  // each edge listed, in edge order, in every cell its box grown by limits.near covers; the
  // edges within limits.near of a vertex are then among those of the vertex's cell. Small
  // graphs scan every edge (no grid).
  void BuildEdgeGrid() {
    const JointGraph& g = g_;
    if (g.edges.size() <= 64 || !(limits_.near > 0.0)) return;
    gridLo_ = g.vertices2d.front();
    Vec2 hi = gridLo_;
    for (const Vec2& q : g.vertices2d) gridLo_ = gridLo_.cwiseMin(q), hi = hi.cwiseMax(q);
    const double extent = (hi - gridLo_).maxCoeff();
    const double fine = extent / std::sqrt(static_cast<double>(g.edges.size()));
    gridCell_ = std::max(limits_.near, fine);
    gridSide_ = std::max(1, std::min(4096, static_cast<int>(extent / gridCell_) + 1));
    gridCell_ = std::max(gridCell_, extent / gridSide_ * (1.0 + 1e-12));
    grid_.assign(static_cast<std::size_t>(gridSide_) * static_cast<std::size_t>(gridSide_), {});
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const Vec2& a = g.vertices2d[static_cast<std::size_t>(g.edges[e][0])];
      const Vec2& b = g.vertices2d[static_cast<std::size_t>(g.edges[e][1])];
      const Vec2 lo = a.cwiseMin(b) - Vec2::Constant(limits_.near),
                 up = a.cwiseMax(b) + Vec2::Constant(limits_.near);
      for (int y = Cell(lo.y(), gridLo_.y()); y <= Cell(up.y(), gridLo_.y()); ++y)
        for (int x = Cell(lo.x(), gridLo_.x()); x <= Cell(up.x(), gridLo_.x()); ++x)
          grid_[static_cast<std::size_t>(y * gridSide_ + x)].push_back(static_cast<int>(e));
    }
  }
  int Cell(double v, double lo) const {
    return std::clamp(static_cast<int>(std::floor((v - lo) / gridCell_)), 0, gridSide_ - 1);
  }

  // Vertex v closer than limits.near to edges it is not on, reported once below limits.length
  // with its smallest distance (a finely cut boundary has each vertex within the spacing of
  // hundreds of edges: a 20,000-gon logged millions of features at 20,000 points).
  void CloseEdges(std::size_t v, std::vector<CloseVertex>& close) {
    const std::size_t first = close.size();
    if (grid_.empty()) {
      for (std::size_t e = 0; e < g_.edges.size(); ++e) CloseEdge(v, e, close);
    } else {
      const Vec2& p = g_.vertices2d[v];
      for (int e :
           grid_[static_cast<std::size_t>(Cell(p.y(), gridLo_.y()) * gridSide_ + Cell(p.x(), gridLo_.x()))])
        CloseEdge(v, static_cast<std::size_t>(e), close);
    }
    std::size_t best = close.size();
    for (std::size_t i = first; i < close.size(); ++i)
      if (close[i].distance < limits_.length &&
          (best == close.size() || close[i].distance < close[best].distance))
        best = i;
    if (best == close.size()) return;
    int other = log_.OtherJoint(joint_, g_.edgeSegment[static_cast<std::size_t>(close[best].edge)]);
    for (int f : incident_[v])
      if (other < 0) other = log_.OtherJoint(joint_, g_.edgeSegment[static_cast<std::size_t>(f)]);
    log_.Add(SmallFeature::Kind::CloseVertices, static_cast<int>(joint_), other, g_.vertices[v],
             close[best].distance);
  }

  void CloseEdge(std::size_t v, std::size_t e, std::vector<CloseVertex>& close) const {
    const JointGraph& g = g_;
    const int a = g.edges[e][0], b = g.edges[e][1];
    if (a == static_cast<int>(v) || b == static_cast<int>(v)) return;
    const double d = DistanceToSegment2(g.vertices2d[v], g.vertices2d[static_cast<std::size_t>(a)],
                                        g.vertices2d[static_cast<std::size_t>(b)]);
    if (d >= limits_.near) return;
    // Skip when v and the edge are joined through a short edge (already reported as such).
    bool adjacent = false;
    for (int f : incident_[v]) {
      const int w = OtherEnd(f, v);
      adjacent = adjacent || w == a || w == b;
    }
    if (!adjacent) close.push_back({static_cast<int>(v), static_cast<int>(e), d});
  }

  // Angles under limits.acuteAngleDeg between consecutive edges at vertex v that open into the
  // joint.
  void AcuteAngles(std::size_t v) {
    const JointGraph& g = g_;
    if (incident_[v].size() < 2) return;
    std::vector<std::pair<double, int>> dirs;
    for (int f : incident_[v]) {
      const Vec2 d = g.vertices2d[static_cast<std::size_t>(OtherEnd(f, v))] - g.vertices2d[v];
      dirs.emplace_back(std::atan2(d.y(), d.x()), f);
    }
    std::sort(dirs.begin(), dirs.end());
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const double a0 = dirs[i].first;
      const double a1 = i + 1 < dirs.size() ? dirs[i + 1].first : dirs[0].first + 2 * detail::kPi;
      const double gap = (a1 - a0) * 180.0 / detail::kPi;
      if (gap >= limits_.acuteAngleDeg) continue;
      const double mid = 0.5 * (a0 + a1);
      if (!locator_.Contains2d(g.vertices2d[v] + insideStep_ * Vec2(std::cos(mid), std::sin(mid)))) continue;
      int other = log_.OtherJoint(joint_, g.edgeSegment[static_cast<std::size_t>(dirs[i].second)]);
      if (other < 0)
        other = log_.OtherJoint(joint_,
                                g.edgeSegment[static_cast<std::size_t>(dirs[(i + 1) % dirs.size()].second)]);
      log_.Add(SmallFeature::Kind::AcuteAngle, static_cast<int>(joint_), other, g.vertices[v], gap);
    }
  }

  const JointGraph& g_;
  const detail::PolygonLocator locator_;  // poly_'s Contains2d, fast for many vertices
  const std::size_t joint_;
  const FeatureThresholds limits_;
  FeatureLog& log_;
  std::vector<std::vector<int>> incident_;  // per vertex, its edges
  const double insideStep_;                 // once per joint, not per vertex (big polygons)
  std::vector<std::vector<int>> grid_;      // BuildEdgeGrid: per cell, its edges in order
  Vec2 gridLo_ = Vec2::Zero();
  double gridCell_ = 0.0;
  int gridSide_ = 0;
};

}  // namespace

std::vector<CloseVertex> FindJointFeatures(const JointGraph& g, const PlanarPolygon& poly, std::size_t joint,
                                           const FeatureThresholds& limits, FeatureLog& log) {
  return FeatureFinder(g, poly, joint, limits, log).Run();
}

namespace {

// The features' points in a k-d tree (median splits, leaves of up to 8 points), for the exact
// distance from a point to the nearest one. Written here (a few lines) rather than taken from
// CGAL, which Solver/ allows only in its geometry predicates and mesh files. Cells of the reach
// (the previous version) held thousands of points along a finely cut boundary, each one measured
// for every vertex of every bad triangle there.
class FeatureTree {
 public:
  explicit FeatureTree(const std::vector<Vec3>& points) : points_(points), order_(points.size()) {
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    if (!order_.empty()) Build(0, order_.size());
  }
  // The distance from p to the nearest point, or infinity when none is nearer than `bound`.
  double Nearest(const Vec3& p, double bound) const {
    double best = bound;
    if (!nodes_.empty()) Search(0, p, best);
    return best < bound ? best : INFINITY;
  }

 private:
  struct Node {
    std::size_t begin, end;  // order_[begin, end): the points under this node
    int axis = -1;           // -1: a leaf
    double split = 0;
    int left = -1, right = -1;
  };
  int Build(std::size_t begin, std::size_t end) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({begin, end});
    if (end - begin <= 8) return id;
    Vec3 lo = points_[order_[begin]], hi = lo;
    for (std::size_t i = begin; i < end; ++i)
      lo = lo.cwiseMin(points_[order_[i]]), hi = hi.cwiseMax(points_[order_[i]]);
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::size_t mid = (begin + end) / 2;
    std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin),
                     order_.begin() + static_cast<std::ptrdiff_t>(mid),
                     order_.begin() + static_cast<std::ptrdiff_t>(end),
                     [&](std::size_t x, std::size_t y) { return points_[x][axis] < points_[y][axis]; });
    const double split = points_[order_[mid]][axis];
    const int left = Build(begin, mid), right = Build(mid, end);
    nodes_[static_cast<std::size_t>(id)].axis = axis;
    nodes_[static_cast<std::size_t>(id)].split = split;
    nodes_[static_cast<std::size_t>(id)].left = left;
    nodes_[static_cast<std::size_t>(id)].right = right;
    return id;
  }
  void Search(int id, const Vec3& p, double& best) const {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    if (n.axis < 0) {
      for (std::size_t i = n.begin; i < n.end; ++i) best = std::min(best, (p - points_[order_[i]]).norm());
      return;
    }
    // Left holds coordinates <= split, right >= split: the near side first, the far one only
    // when the splitting plane is nearer than the best so far.
    const double off = p[n.axis] - n.split;
    Search(off < 0 ? n.left : n.right, p, best);
    if (std::abs(off) < best) Search(off < 0 ? n.right : n.left, p, best);
  }
  const std::vector<Vec3>& points_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace

SmallFeatureCounts CountSmallFeatures(const std::vector<SmallFeature>& features, const MeshResult& mesh,
                                      const std::vector<double>& jointSpacing) {
  SmallFeatureCounts c;
  std::vector<SmallFeature> acute;
  std::vector<Vec3> other;
  for (const SmallFeature& f : features) {
    if (f.kind == SmallFeature::Kind::AcuteAngle) {
      ++c.smallAngle;
      acute.push_back(f);
    } else {
      ++c.smallSize;
      other.push_back(f.where);
    }
  }
  // One point per position (only the distance counts here): a vertex may be reported by several
  // joints that share it.
  const auto less = [](const Vec3& a, const Vec3& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  };
  std::sort(other.begin(), other.end(), less);
  other.erase(std::unique(other.begin(), other.end()), other.end());
  double hMax = 0;
  for (double h : jointSpacing) hMax = std::max(hMax, h);
  // Size features are looked for up to twice the largest reach (farther ones count as none),
  // the acute angles whatever their distance.
  const FeatureTree tree(other);
  const double bound = hMax > 0 ? 2 * kFeatureReach * hMax : INFINITY;
  // The radius ratio of a triangle with an angle theta is at most the isosceles one's,
  // 4 sin(theta / 2) (1 - sin(theta / 2)): 0.678 at 25 degrees, so q >= 0.75 skips the angles.
  constexpr double kSkipAbove = 0.75;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (t < mesh.triangleQuality.size() && mesh.triangleQuality[t] >= kSkipAbove) continue;
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.nodes[static_cast<std::size_t>(tri[0])],
               &b = mesh.nodes[static_cast<std::size_t>(tri[1])],
               &e = mesh.nodes[static_cast<std::size_t>(tri[2])];
    if (!(MinimumAngleDeg(a, b, e) < kSmallAngleDeg)) continue;
    ++c.trianglesUnder25;
    double nearest = INFINITY;
    const double h = jointSpacing[static_cast<std::size_t>(mesh.triangleFace[t])];
    for (const SmallFeature& f : acute) {
      // An acute angle's feature is the part of its wedge narrower than the spacing, within
      // h / tan(theta) of the apex: distances count from that reach on.
      const double wedge =
          std::max(0.0, h / std::tan(std::max(f.size, 0.5) * detail::kPi / 180.0) - kFeatureReach * h);
      for (int v : tri)
        nearest = std::min(nearest,
                           std::max(0.0, (mesh.nodes[static_cast<std::size_t>(v)] - f.where).norm() - wedge));
    }
    for (int v : tri)
      nearest =
          std::min(nearest, tree.Nearest(mesh.nodes[static_cast<std::size_t>(v)], std::min(nearest, bound)));
    // A triangle with no acute angle and no size feature within the bound: not in `farthest`.
    if (std::isfinite(nearest)) c.farthest = std::max(c.farthest, nearest / h);
    nearest /= h;
    if (nearest <= kFeatureReach)
      ++c.explained;
    else
      ++c.unexplained;
  }
  return c;
}

}  // namespace jointmesh
