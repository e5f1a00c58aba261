// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/DiscretizeGraphs.h"

#include "conforming/BuildJointGraphs.h"
#include "conforming/MatchVertices.h"
#include "geometry/Segment.h"
#include "jointmesh/MeshOptions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace jointmesh {
namespace {

struct EdgeUse {
  int joint = 0, localEdge = 0, label = -1;
};

// One DiscretizeGraphs call, its steps in order (docs/CONFORMING.md, pipeline step 2).
class Discretizer {
 public:
  Discretizer(const NetworkGeometry& geometry, const std::vector<JointGraph>& graphs, double spacing,
              double smallFeatureFactor, double acuteAngleDeg, double grading, const GradedSizes* sizes)
      : geometry_(geometry),
        graphs_(graphs),
        nJoints_(geometry.joints.size()),
        spacing_(spacing),
        featureLength_(smallFeatureFactor * spacing),
        featureFactor_(smallFeatureFactor),
        acuteAngleDeg_(acuteAngleDeg),
        grading_(grading),
        sizes_(sizes),
        tol_(kNodeMatchTolerance * std::max(LargestDiameter(geometry), 1e-300)),
        log_(geometry, out_.features, out_.diagnostics),
        matcher_(tol_) {
    out_.matchTolerance = tol_;
  }

  Discretization1D Run() {
    MatchAll();
    CollectEdges();
    FieldSizes();
    FindLocalSizes();
    PlaceEdgeNodes();
    ShareWithJoints();
    ChainPolylines();
    return std::move(out_);
  }

 private:
  static double LargestDiameter(const NetworkGeometry& geometry) {
    double dMax = 0.0;
    for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
    return dMax;
  }
  const Vec3& VertexPos(int id) const { return matcher_.Points()[static_cast<std::size_t>(id)]; }

  // Graph vertices matched across joints (first occurrence keeps its position).
  void MatchAll() {
    globalOf_ = MatchVertices(graphs_, matcher_);
    out_.nodes = matcher_.Points();
    out_.isVertex.assign(matcher_.Points().size(), 1);
  }

  // Distinct edges over all joints, keyed by their matched end points.
  void CollectEdges() {
    std::map<std::array<int, 2>, int> edgeId;
    jointEdgeGlobal_.resize(nJoints_);
    for (std::size_t k = 0; k < nJoints_; ++k) {
      const JointGraph& g = graphs_[k];
      jointEdgeGlobal_[k].assign(g.edges.size(), -1);
      for (std::size_t e = 0; e < g.edges.size(); ++e) {
        const int U = globalOf_[k][static_cast<std::size_t>(g.edges[e][0])];
        const int V = globalOf_[k][static_cast<std::size_t>(g.edges[e][1])];
        if (U == V) {
          log_.Add(SmallFeature::Kind::CollapsedEdge, static_cast<int>(k),
                   log_.OtherJoint(k, g.edgeSegment[e]), g.vertices[static_cast<std::size_t>(g.edges[e][0])],
                   (g.vertices[static_cast<std::size_t>(g.edges[e][0])] -
                    g.vertices[static_cast<std::size_t>(g.edges[e][1])])
                       .norm());
          continue;
        }
        const std::array<int, 2> key{std::min(U, V), std::max(U, V)};
        auto [it, inserted] = edgeId.emplace(key, static_cast<int>(edges_.size()));
        if (inserted) {
          edges_.push_back({U, V});
          uses_.emplace_back();
        }
        uses_[static_cast<std::size_t>(it->second)].push_back(
            {static_cast<int>(k), static_cast<int>(e), g.edgeSegment[e]});
        jointEdgeGlobal_[k][e] = it->second;
      }
    }
  }

  double JointSpacing(std::size_t k) const { return sizes_ ? sizes_->jointSpacing[k] : spacing_; }

  // The size field's base size of every distinct edge and vertex (nothing without sizes_).
  void FieldSizes() {
    if (!sizes_) return;
    const double k = std::max(1.0, sizes_->intersectionRefinement);
    edgeJointSize_.assign(edges_.size(), INFINITY);
    edgeBase_.assign(edges_.size(), INFINITY);
    fieldSize_.assign(matcher_.Points().size(), INFINITY);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      bool inner = false;
      for (const EdgeUse& u : uses_[e]) {
        edgeJointSize_[e] = std::min(edgeJointSize_[e], JointSpacing(static_cast<std::size_t>(u.joint)));
        inner = inner || u.label != -1;
      }
      edgeBase_[e] = inner ? edgeJointSize_[e] / k : edgeJointSize_[e];
      for (int v : edges_[e])
        fieldSize_[static_cast<std::size_t>(v)] =
            std::min(fieldSize_[static_cast<std::size_t>(v)], edgeBase_[e]);
    }
    for (double& h : fieldSize_)
      if (!std::isfinite(h)) h = spacing_;  // a vertex of collapsed edges only
  }

  // Small features of each joint (reported) and the local sizes they impose on the 1D spacing:
  // a vertex and the point of the edge next to it get spacing d.
  void FindLocalSizes() {
    if (sizes_)
      vertexSize_ = fieldSize_;
    else
      vertexSize_.assign(matcher_.Points().size(), spacing_);
    sizePoints_.resize(edges_.size());
    for (const auto& edge : edges_) {
      const double len = (VertexPos(edge[1]) - VertexPos(edge[0])).norm();
      for (int v : edge)
        vertexSize_[static_cast<std::size_t>(v)] = std::min(vertexSize_[static_cast<std::size_t>(v)], len);
    }
    for (std::size_t k = 0; k < nJoints_; ++k) {
      const double h = JointSpacing(k);
      const FeatureThresholds limits{h, featureFactor_ * h, acuteAngleDeg_};
      for (const CloseVertex& c :
           FindJointFeatures(graphs_[k], geometry_.joints[k].polygon, k, limits, log_)) {
        const int gv = globalOf_[k][static_cast<std::size_t>(c.vertex)];
        vertexSize_[static_cast<std::size_t>(gv)] =
            std::min(vertexSize_[static_cast<std::size_t>(gv)], c.distance);
        const int ge = jointEdgeGlobal_[k][static_cast<std::size_t>(c.edge)];
        if (ge < 0) continue;
        const Vec3 pa = VertexPos(edges_[static_cast<std::size_t>(ge)][0]);
        const Vec3 pb = VertexPos(edges_[static_cast<std::size_t>(ge)][1]);
        const double len = (pb - pa).norm();
        const double t = std::clamp((VertexPos(gv) - pa).dot(pb - pa) / len, 0.0, len);
        sizePoints_[static_cast<std::size_t>(ge)].emplace_back(t, c.distance);
      }
    }
  }

  // Nodes along every distinct edge, once, in 3D: chain_[e] runs from edges_[e][0] to [1].
  void PlaceEdgeNodes() {
    out_.nodeSize.assign(matcher_.Points().size(), spacing_);
    if (grading_ > 0) out_.nodeSize = vertexSize_;
    if (sizes_)
      for (std::size_t v = 0; v < fieldSize_.size(); ++v)
        out_.nodeSize[v] = grading_ > 0 ? std::min(vertexSize_[v], fieldSize_[v]) : fieldSize_[v];
    chain_.resize(edges_.size());
    out_.onBoundary.assign(out_.nodes.size(), 0);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const double len = PlaceNodesOf(e);
      if (len < (sizes_ ? featureFactor_ * edgeJointSize_[e] : featureLength_)) {
        const EdgeUse& u = uses_[e].front();
        int other = log_.OtherJoint(static_cast<std::size_t>(u.joint), u.label);
        if (other < 0 && uses_[e].size() > 1) other = uses_[e][1].joint;
        log_.Add(SmallFeature::Kind::ShortEdge, u.joint, other,
                 0.5 * (VertexPos(edges_[e][0]) + VertexPos(edges_[e][1])), len);
      }
    }
  }

  // The nodes of distinct edge e; returns its length.
  double PlaceNodesOf(std::size_t e) {
    const Vec3 a = VertexPos(edges_[e][0]);
    const Vec3 b = VertexPos(edges_[e][1]);
    const double len = (b - a).norm();
    // Size along the edge: h(t) = min(spacing, h_i + grading |t - t_i|) over the end points and
    // the size points; nodes at equal steps of the integral of 1 / h (uniform when h = spacing).
    std::vector<std::pair<double, double>> src = sizePoints_[e];
    src.emplace_back(0.0, vertexSize_[static_cast<std::size_t>(edges_[e][0])]);
    src.emplace_back(len, vertexSize_[static_cast<std::size_t>(edges_[e][1])]);
    const double base = sizes_ ? edgeBase_[e] : spacing_;
    const double h0 = sizes_ ? fieldSize_[static_cast<std::size_t>(edges_[e][0])] : 0.0;
    const double h1 = sizes_ ? fieldSize_[static_cast<std::size_t>(edges_[e][1])] : 0.0;
    auto size = [&](double t) {
      double h = base;
      if (grading_ > 0)
        for (const auto& [ti, hi] : src) h = std::min(h, hi + grading_ * std::abs(t - ti));
      if (sizes_) h = std::min({h, h0 + sizes_->gradation * t, h1 + sizes_->gradation * (len - t)});
      return std::max(h, 1e-6 * base);
    };
    constexpr int kSamples = 256;
    std::vector<double> cumulative(kSamples + 1, 0.0);
    for (int i = 0; i < kSamples; ++i)
      cumulative[static_cast<std::size_t>(i) + 1] =
          cumulative[static_cast<std::size_t>(i)] + (len / kSamples) / size((i + 0.5) * len / kSamples);
    const long pieces = std::max(1L, std::lround(cumulative.back()));
    bool boundary = false;
    for (const EdgeUse& u : uses_[e]) boundary = boundary || u.label == -1;
    std::vector<int>& chain = chain_[e];
    chain.push_back(edges_[e][0]);
    for (long i = 1; i < pieces; ++i) {
      // Invert the cumulative integral (linear in each sample interval).
      const double target = cumulative.back() * static_cast<double>(i) / static_cast<double>(pieces);
      const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
      const std::size_t j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin()));
      const double f = (target - cumulative[j - 1]) / (cumulative[j] - cumulative[j - 1]);
      const double t = grading_ > 0 || sizes_ ? (static_cast<double>(j) - 1.0 + f) / kSamples
                                              : static_cast<double>(i) / static_cast<double>(pieces);
      chain.push_back(static_cast<int>(out_.nodes.size()));
      out_.nodes.push_back(a + t * (b - a));
      out_.nodeSize.push_back(size(t * len));
      out_.isVertex.push_back(0);
      out_.onBoundary.push_back(0);
    }
    chain.push_back(edges_[e][1]);
    if (boundary)
      for (int id : chain) out_.onBoundary[static_cast<std::size_t>(id)] = 1;
    return len;
  }

  // Each joint's nodes, with 2D positions interpolated in its own frame.
  void ShareWithJoints() {
    out_.joints.resize(nJoints_);
    std::vector<int> localOf(out_.nodes.size(), -1);
    for (std::size_t k = 0; k < nJoints_; ++k) {
      const JointGraph& g = graphs_[k];
      JointNodes1D& jn = out_.joints[k];
      auto local = [&](int global, const Vec2& q) {
        int& l = localOf[static_cast<std::size_t>(global)];
        if (l < 0) {
          l = static_cast<int>(jn.nodes.size());
          jn.nodes.push_back(global);
          jn.nodes2d.push_back(q);
        }
        return l;
      };
      for (std::size_t v = 0; v < g.vertices.size(); ++v) local(globalOf_[k][v], g.vertices2d[v]);
      for (std::size_t e = 0; e < g.edges.size(); ++e) {
        const int ge = jointEdgeGlobal_[k][e];
        if (ge < 0) continue;
        const std::vector<int>& c = chain_[static_cast<std::size_t>(ge)];
        // The joint's own end points, in the chain's direction.
        int va = g.edges[e][0], vb = g.edges[e][1];
        if (globalOf_[k][static_cast<std::size_t>(va)] != c.front()) std::swap(va, vb);
        const Vec2 a = g.vertices2d[static_cast<std::size_t>(va)],
                   b = g.vertices2d[static_cast<std::size_t>(vb)];
        const double pieces = static_cast<double>(c.size() - 1);
        // Graded nodes are not at equal steps: the 2D node is at the 3D node's parameter along
        // the edge (i / pieces would put the 2D nodes where the 3D ones are not).
        const bool graded = grading_ > 0 || sizes_;
        const Vec3 &p0 = out_.nodes[static_cast<std::size_t>(c.front())],
                   &p1 = out_.nodes[static_cast<std::size_t>(c.back())];
        const double len2 = (p1 - p0).squaredNorm();
        int prev = local(c.front(), a);
        for (std::size_t i = 1; i < c.size(); ++i) {
          const double t = graded && len2 > 0
                               ? (out_.nodes[static_cast<std::size_t>(c[i])] - p0).dot(p1 - p0) / len2
                               : static_cast<double>(i) / pieces;
          const Vec2 q = i + 1 == c.size() ? b : Vec2(a + t * (b - a));
          const int cur = local(c[i], q);
          (g.edgeSegment[e] == -1 ? jn.boundaryEdges : jn.innerEdges).push_back({prev, cur});
          prev = cur;
        }
      }
      for (int id : jn.nodes) localOf[static_cast<std::size_t>(id)] = -1;
    }
  }

  // Intersection polylines: the edges of joint A's graph lying on the segment, in order.
  void ChainPolylines() {
    out_.onIntersection.assign(out_.nodes.size(), 0);
    for (std::size_t s = 0; s < geometry_.segments.size(); ++s) {
      const IntersectionSegment& seg = geometry_.segments[s];
      if (seg.kind == ContactKind::Point || (seg.p1 - seg.p0).norm() <= tol_) {
        const int id = matcher_.Find(seg.p0);
        if (id >= 0) out_.onIntersection[static_cast<std::size_t>(id)] = 1;
        continue;
      }
      IntersectionPolyline pl = ChainOf(s);
      for (int id : pl.nodes) out_.onIntersection[static_cast<std::size_t>(id)] = 1;
      out_.polylines.push_back(std::move(pl));
    }
  }

  // Segment s as a chain of 1D nodes from p0 to p1 (an Error diagnostic when it is not one).
  IntersectionPolyline ChainOf(std::size_t s) {
    const IntersectionSegment& seg = geometry_.segments[s];
    const std::size_t k = static_cast<std::size_t>(seg.jointA);
    const JointGraph& g = graphs_[k];
    std::vector<std::pair<double, int>> pieces;  // (parameter of the midpoint, global edge)
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      if (jointEdgeGlobal_[k][e] < 0) continue;
      const Vec3& a = g.vertices[static_cast<std::size_t>(g.edges[e][0])];
      const Vec3& b = g.vertices[static_cast<std::size_t>(g.edges[e][1])];
      double t = 0;
      if (DistanceToSegment(a, seg.p0, seg.p1) > tol_ || DistanceToSegment(b, seg.p0, seg.p1) > tol_ ||
          DistanceToSegment(0.5 * (a + b), seg.p0, seg.p1, &t) > tol_)
        continue;
      pieces.emplace_back(t, jointEdgeGlobal_[k][e]);
    }
    std::sort(pieces.begin(), pieces.end());
    IntersectionPolyline pl;
    pl.segment = static_cast<int>(s);
    pl.jointA = seg.jointA;
    pl.jointB = seg.jointB;
    const Vec3 dir = seg.p1 - seg.p0;
    for (const auto& [t, ge] : pieces) {
      std::vector<int> c = chain_[static_cast<std::size_t>(ge)];
      if ((VertexPos(c.back()) - VertexPos(c.front())).dot(dir) < 0) std::reverse(c.begin(), c.end());
      for (std::size_t i = pl.nodes.empty() || pl.nodes.back() != c.front() ? 0 : 1; i < c.size(); ++i)
        pl.nodes.push_back(c[i]);
    }
    bool ok = !pl.nodes.empty() &&
              (out_.nodes[static_cast<std::size_t>(pl.nodes.front())] - seg.p0).norm() <= tol_ &&
              (out_.nodes[static_cast<std::size_t>(pl.nodes.back())] - seg.p1).norm() <= tol_;
    for (std::size_t i = 0; ok && i + 1 < pieces.size(); ++i) {
      const auto& c0 = chain_[static_cast<std::size_t>(pieces[i].second)];
      const auto& c1 = chain_[static_cast<std::size_t>(pieces[i + 1].second)];
      ok = c0.front() == c1.front() || c0.front() == c1.back() || c0.back() == c1.front() ||
           c0.back() == c1.back();
    }
    if (!ok) {
      Diagnostic d;
      d.severity = Severity::Error;
      d.jointId = geometry_.joints[k].id;
      d.otherJointId = geometry_.joints[static_cast<std::size_t>(seg.jointB)].id;
      d.message = "intersection segment " + std::to_string(s) + " from " + FormatPoint(seg.p0) + " to " +
                  FormatPoint(seg.p1) + " is not a chain of graph edges";
      out_.diagnostics.push_back(std::move(d));
    }
    return pl;
  }

  const NetworkGeometry& geometry_;
  const std::vector<JointGraph>& graphs_;
  const std::size_t nJoints_;
  const double spacing_, featureLength_, featureFactor_, acuteAngleDeg_, grading_;
  const GradedSizes* sizes_;  // the size field, or null (uniform spacing_)
  const double tol_;          // absolute 3D matching distance
  Discretization1D out_;
  FeatureLog log_;  // into out_.features and out_.diagnostics
  PointMatcher matcher_;
  std::vector<std::vector<int>> globalOf_;  // per joint, per graph vertex: matched vertex id
  // Distinct edges: global vertex ids as first seen, the joints' edges on each, and per joint
  // and graph edge the distinct edge (-1: collapsed by the matching).
  std::vector<std::array<int, 2>> edges_;
  std::vector<std::vector<EdgeUse>> uses_;
  std::vector<std::vector<int>> jointEdgeGlobal_;
  // Local 1D sizes: per matched vertex, and (t, size) points along each distinct edge.
  std::vector<double> vertexSize_;
  std::vector<std::vector<std::pair<double, double>>> sizePoints_;
  // The size field (sizes_ only): per distinct edge the smallest h_j of its joints and its base
  // size (over k on an intersection), per matched vertex the smallest base of its edges.
  std::vector<double> edgeJointSize_, edgeBase_, fieldSize_;
  std::vector<std::vector<int>> chain_;  // per distinct edge, its nodes from edges_[e][0] to [1]
};

}  // namespace

Discretization1D DiscretizeGraphs(const NetworkGeometry& geometry, const std::vector<JointGraph>& graphs,
                                  double spacing, double smallFeatureFactor, double acuteAngleDeg,
                                  double grading, const GradedSizes* sizes) {
  if (!(spacing > 0)) throw std::invalid_argument("DiscretizeGraphs: spacing must be > 0");
  if (sizes && sizes->jointSpacing.size() != geometry.joints.size())
    throw std::invalid_argument("DiscretizeGraphs: one size per joint expected");
  return Discretizer(geometry, graphs, spacing, smallFeatureFactor, acuteAngleDeg, grading, sizes).Run();
}

}  // namespace jointmesh
