// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/SmoothInterior.h"

#include "core/Stopwatch.h"
#include "mesh/RetriangulateConstrained.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace jointmesh {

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

namespace {

class Smoother {
 public:
  Smoother(const JointContext& ctx, const ConstraintGrid& constraints, const SizeField& size,
           JointNodes2D& nodes, JointMesh& out)
      : ctx_(ctx),
        constraints_(constraints),
        size_(size),
        kept_(nodes.pts),
        pinned_(nodes.pinned),
        out_(out),
        force_(kept_.size()),
        atTriangulation_(kept_),
        anchor_(kept_),
        slack_(kept_.size(), -1.0) {}

  void Run() {
    const ConformingOptions& conf = ctx_.conf;
    const double r = ctx_.r;
    for (int it = 0; it < conf.smoothingIterations; ++it) {
      if (edgesStale_) {
        UniqueEdges(out_.triangles, kept_.size(), edges_);
        edgesStale_ = false;
      }
      Forces();
      const auto [largest, drift] = Move();
      ++out_.sweeps;
      const bool last = largest < conf.smoothingTolerance * r || it + 1 == conf.smoothingIterations;
      // The connectivity changes only once nodes have moved a fair part of an edge; the final
      // triangulation is made in FinishJoint from the smoothed nodes anyway.
      const bool finish = conf.refineRounds > 0 || conf.starSweeps > 0;  // FinishJoint triangulates
      if (last ? !finish && drift > 0 : drift > conf.smoothingRetriangulate * r) {
        // The last triangulation moved by flips (issue 18), from scratch only where a node
        // crossed an edge.
        RetriangulateConstrained(kept_, ctx_.jn.boundaryEdges, ctx_.jn.innerEdges, out_.triangles);
        atTriangulation_ = kept_;
        ++out_.triangulations;
        edgesStale_ = true;
      }
      if (last) break;
    }
  }

 private:
  // The spring forces on the current edges.
  void Forces() {
    const double h0 = size_.Full();
    double sumL2 = 0, sumH2 = 0;
    hMid_.resize(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const Vec2& a = kept_[static_cast<std::size_t>(edges_[e][0])];
      const Vec2& b = kept_[static_cast<std::size_t>(edges_[e][1])];
      hMid_[e] = size_.Uniform() ? h0 : size_.At(0.5 * (a + b));
      sumL2 += (a - b).squaredNorm();
      sumH2 += hMid_[e] * hMid_[e];
    }
    const double scale = ctx_.conf.smoothingScale * std::sqrt(sumL2 / std::max(sumH2, 1e-300));
    std::fill(force_.begin(), force_.end(), Vec2::Zero());
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const Vec2 dv =
          kept_[static_cast<std::size_t>(edges_[e][0])] - kept_[static_cast<std::size_t>(edges_[e][1])];
      const double l = dv.norm(), target = scale * hMid_[e];
      if (!(l > 0) || l >= target) continue;
      const Vec2 f = ((target - l) / l) * dv;
      force_[static_cast<std::size_t>(edges_[e][0])] += f;
      force_[static_cast<std::size_t>(edges_[e][1])] -= f;
    }
  }

  // Moves the free interior nodes; returns the largest move and the largest drift since the
  // last triangulation. A node closer to its anchor than its slack is inside the joint and
  // farther than the clearance from every constraint piece (the distance to the pieces changes
  // by at most the move, and the boundary is made of pieces), so the exact checks are skipped.
  std::pair<double, double> Move() {
    const ConformingOptions& conf = ctx_.conf;
    const double r = ctx_.r, h0 = size_.Full();
    const bool uniform = size_.Uniform();
    double largest = 0, drift = 0;
    for (std::size_t i = ctx_.jn.nodes.size(); i < kept_.size(); ++i) {
      if (pinned_[i]) continue;
      const Vec2 q = kept_[i] + conf.smoothingStep * force_[i];
      bool accept = false;
      if (uniform && (q - anchor_[i]).norm() < slack_[i]) {
        accept = true;
      } else {
        const double c = conf.edgeClearance * 0.5 * (uniform ? h0 : size_.At(q));
        if (ctx_.locator.Contains2d(q)) {
          const double within = std::max(c, r);
          const double e = constraints_.Distance(q, within);
          accept = e >= c;
          if (accept && uniform) {
            anchor_[i] = q;
            slack_[i] = std::min(e, within) - c;
          }
        }
      }
      if (accept) {
        largest = std::max(largest, (q - kept_[i]).norm());
        kept_[i] = q;
      }
      drift = std::max(drift, (kept_[i] - atTriangulation_[i]).norm());
    }
    return {largest, drift};
  }

  const JointContext& ctx_;
  const ConstraintGrid& constraints_;
  const SizeField& size_;
  std::vector<Vec2>& kept_;
  const std::vector<char>& pinned_;
  JointMesh& out_;
  std::vector<Vec2> force_;
  std::vector<Vec2> atTriangulation_;  // positions at the last triangulation
  std::vector<Vec2> anchor_;           // where each node's slack was measured
  std::vector<double> slack_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<double> hMid_;  // the size at each edge's midpoint
  bool edgesStale_ = true;    // the edge list follows the last triangulation
};

}  // namespace

void SmoothInterior(const JointContext& ctx, const ConstraintGrid& edges, const SizeField& size,
                    JointNodes2D& nodes, JointMesh& out) {
  const std::size_t n1 = ctx.jn.nodes.size();
  if (ctx.conf.smoothingIterations <= 0 || nodes.pts.size() <= n1) return;
  const detail::Stopwatch watch;
  Smoother(ctx, edges, size, nodes, out).Run();
  out.secondsSmooth = watch.Seconds();
  out.interior.assign(nodes.pts.begin() + static_cast<std::ptrdiff_t>(n1), nodes.pts.end());
}

}  // namespace jointmesh
