// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume/RefineBoxFace.h"

#include "mesh/TriangulateConstrained.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace jointmesh {
namespace {

// Points bucketed in square cells, for "is any point within d of q" with d up to the cell size.
class PointBuckets {
 public:
  PointBuckets(const Vec2& lo, double cell) : lo_(lo), cell_(cell) {}
  void Add(const Vec2& p) { cells_[Key(Cell(p[0] - lo_[0]), Cell(p[1] - lo_[1]))].push_back(p); }
  bool AnyWithin(const Vec2& q, double d) const {
    const long x0 = Cell(q[0] - d - lo_[0]), x1 = Cell(q[0] + d - lo_[0]);
    const long y0 = Cell(q[1] - d - lo_[1]), y1 = Cell(q[1] + d - lo_[1]);
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) {
        const auto it = cells_.find(Key(x, y));
        if (it == cells_.end()) continue;
        for (const Vec2& p : it->second)
          if ((p - q).squaredNorm() < d * d) return true;
      }
    return false;
  }

 private:
  long Cell(double t) const { return static_cast<long>(std::floor(t / cell_)); }
  static long long Key(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL); }
  Vec2 lo_;
  double cell_;
  std::unordered_map<long long, std::vector<Vec2>> cells_;
};

bool Circumcentre(const Vec2& a, const Vec2& b, const Vec2& c, Vec2& centre, double& radius) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab[0] * ac[1] - ab[1] * ac[0]);
  if (d == 0.0) return false;
  const double b2 = ab.squaredNorm(), c2 = ac.squaredNorm();
  const Vec2 off((ac[1] * b2 - ab[1] * c2) / d, (ab[0] * c2 - ac[0] * b2) / d);
  centre = a + off;
  radius = off.norm();
  return true;
}

}  // namespace

double RadiusEdge2(const Vec2& a, const Vec2& b, const Vec2& c) {
  Vec2 centre;
  double radius = 0;
  if (!Circumcentre(a, b, c, centre, radius)) return std::numeric_limits<double>::infinity();
  return radius / std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()});
}

std::size_t RefineBoxFace(FaceMesh2& mesh, const Vec2& lo, const Vec2& hi, double ratio, int rounds) {
  std::vector<std::array<int, 2>> constraints = mesh.boundary;
  constraints.insert(constraints.end(), mesh.traces.begin(), mesh.traces.end());
  std::size_t added = 0;
  for (int round = 0; round < rounds; ++round) {
    struct Candidate {
      Vec2 at;
      double radius;
    };
    std::vector<Candidate> candidates;
    for (const auto& t : mesh.triangles) {
      const Vec2 &a = mesh.xy[static_cast<std::size_t>(t[0])], &b = mesh.xy[static_cast<std::size_t>(t[1])],
                 &c = mesh.xy[static_cast<std::size_t>(t[2])];
      Vec2 centre;
      double radius = 0;
      if (!Circumcentre(a, b, c, centre, radius)) continue;
      if (radius <= ratio * std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()})) continue;
      const double border =
          std::min({centre[0] - lo[0], hi[0] - centre[0], centre[1] - lo[1], hi[1] - centre[1]});
      if (border < 0.5 * radius) continue;
      candidates.push_back({centre, radius});
    }
    if (candidates.empty()) break;
    // Larger triangles first: their centres would take the small ones' place anyway.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& x, const Candidate& y) { return x.radius > y.radius; });
    const double median = candidates[candidates.size() / 2].radius;
    PointBuckets nodes(lo, std::max(0.5 * median, 1e-9 * (hi - lo).norm()));
    for (const Vec2& p : mesh.xy) nodes.Add(p);
    const std::size_t before = mesh.xy.size();
    for (const Candidate& c : candidates) {
      bool encroaches = false;
      for (const auto& e : constraints) {
        const Vec2 &p = mesh.xy[static_cast<std::size_t>(e[0])], &q = mesh.xy[static_cast<std::size_t>(e[1])];
        if ((p - c.at).dot(q - c.at) <= 0.0) {
          encroaches = true;
          break;
        }
      }
      if (encroaches || nodes.AnyWithin(c.at, 0.5 * c.radius)) continue;
      nodes.Add(c.at);
      mesh.xy.push_back(c.at);
    }
    if (mesh.xy.size() == before) break;
    added += mesh.xy.size() - before;
    mesh.triangles.clear();
    TriangulateConstrained(mesh.xy, mesh.boundary, mesh.traces, mesh.triangles);
  }
  return added;
}

}  // namespace jointmesh
