// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/geometry/Validation.h"

#include "geometry/Diameter.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <utility>

#include <cmath>
#include <sstream>
#include <unordered_set>

namespace jointmesh {
namespace {

bool Reject(const Joint& joint, const std::string& why, std::vector<Diagnostic>& diagnostics) {
  diagnostics.push_back({Severity::Error, joint.id, -1, why});
  return false;
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

int Sign(double x) { return (x > 0.0) - (x < 0.0); }

// Proper or touching intersection of segments ab and cd (2D).
bool SegmentsTouch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = Sign(Cross(b - a, c - a)), o2 = Sign(Cross(b - a, d - a));
  const int o3 = Sign(Cross(d - c, a - c)), o4 = Sign(Cross(d - c, b - c));
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) {
    if (o1 != 0 || o2 != 0) return true;
  }
  auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& x) { return (x - p).dot(x - q) <= 0.0; };
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

// Whether edges i and j (i < j) of the closed polygon p are adjacent (they share a vertex).
bool Adjacent(int i, int j, int n) { return j == i + 1 || (i == 0 && j == n - 1); }

// Index pair of two non-adjacent edges that touch, or {-1, -1}: the smallest (i, j) in
// lexicographic order, as a scan of every pair finds it. Up to 64 edges every pair; beyond, a
// uniform grid of about n cells over the bounding box, each edge in the cells its box covers,
// the pairs sharing a cell tested (O(n) for the polygons of real networks, every pair at worst).
std::pair<int, int> FindSelfIntersection(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  if (n <= 64) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (!Adjacent(i, j, n) && SegmentsTouch(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return {i, j};
    return {-1, -1};
  }
  Vec2 lo = p.front(), hi = lo;
  for (const Vec2& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  auto cellOf = [&](double v, double l, double s) {
    return std::clamp(static_cast<int>((v - l) / s * side), 0, side - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  for (int i = 0; i < n; ++i) {
    const Vec2 a = p[i].cwiseMin(p[(i + 1) % n]), b = p[i].cwiseMax(p[(i + 1) % n]);
    for (int y = cellOf(a.y(), lo.y(), size.y()); y <= cellOf(b.y(), lo.y(), size.y()); ++y)
      for (int x = cellOf(a.x(), lo.x(), size.x()); x <= cellOf(b.x(), lo.x(), size.x()); ++x)
        cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(side) + static_cast<std::size_t>(x)]
            .push_back(i);
  }
  std::pair<int, int> best{-1, -1};
  for (const std::vector<int>& c : cells)  // edges enter in increasing order: i < j below
    for (std::size_t a = 0; a < c.size(); ++a)
      for (std::size_t b = a + 1; b < c.size(); ++b) {
        const int i = c[a], j = c[b];
        if (best.first >= 0 && std::make_pair(i, j) >= best) break;
        if (!Adjacent(i, j, n) && SegmentsTouch(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) best = {i, j};
      }
  return best;
}

// Drops vertices collinear with their neighbours (cross product within `collinear`, pointing
// on), in passes until none is dropped. Each pass visits the vertices in order and, after a
// drop, skips the vertex that follows (as erasing from a vector while stepping an index would);
// a circular linked list makes a pass O(n) instead of O(n^2).
void DropCollinear(std::vector<Vec2>& q, double collinear) {
  const std::size_t n = q.size();
  std::vector<std::size_t> next(n), prev(n);
  for (std::size_t i = 0; i < n; ++i) next[i] = (i + 1) % n, prev[i] = (i + n - 1) % n;
  std::size_t alive = n, first = 0;
  for (bool changed = true; changed && alive >= 3;) {
    changed = false;
    // Vertices in vector order: the pass ends when the walk wraps past the last one.
    std::size_t i = first, visited = 0, total = alive;
    while (visited < total && alive >= 3) {
      const Vec2& a = q[prev[i]];
      const Vec2& c = q[next[i]];
      if (std::abs(Cross(q[i] - a, c - a)) <= collinear && (q[i] - a).dot(c - q[i]) > 0.0) {
        next[prev[i]] = next[i];
        prev[next[i]] = prev[i];
        if (i == first) first = next[i];
        --alive;
        changed = true;
        i = next[i];  // now at the vector index the erase moved here, which the loop skips
        visited += 2;
        if (visited >= total) break;
        i = next[i];
      } else {
        i = next[i];
        ++visited;
      }
    }
  }
  std::vector<Vec2> kept;
  kept.reserve(alive);
  for (std::size_t k = 0, i = first; k < alive; ++k, i = next[i]) kept.push_back(q[i]);
  q = std::move(kept);
}

}  // namespace

bool ValidateJoint(const Joint& joint, const ValidationOptions& options, PlanarPolygon& polygon,
                   std::vector<Diagnostic>& diagnostics) {
  if (joint.vertices.size() > options.maxVerticesPerJoint) {
    return Reject(joint,
                  std::to_string(joint.vertices.size()) + " vertices, above the limit of " +
                      std::to_string(options.maxVerticesPerJoint) +
                      " (ValidationOptions::maxVerticesPerJoint)",
                  diagnostics);
  }
  for (std::size_t i = 0; i < joint.vertices.size(); ++i) {
    if (!joint.vertices[i].allFinite()) {
      return Reject(joint, "vertex " + std::to_string(i) + " has a non-finite coordinate", diagnostics);
    }
    if (joint.vertices[i].cwiseAbs().maxCoeff() > kMaxAbsCoordinate) {
      std::ostringstream s;
      s << "vertex " << i << " has a coordinate out of range (" << joint.vertices[i].cwiseAbs().maxCoeff()
        << ", the limit is " << kMaxAbsCoordinate << ")";
      return Reject(joint, s.str(), diagnostics);
    }
  }
  std::vector<Vec3> pts;
  for (const Vec3& p : joint.vertices) {
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  if (pts.size() < 3) {
    return Reject(joint, "fewer than 3 distinct vertices (" + std::to_string(pts.size()) + ")", diagnostics);
  }

  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());

  // Newell's normal carries the orientation of the vertex order; the least-squares normal the plane.
  Vec3 newell = Vec3::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 a = pts[i] - mean, b = pts[(i + 1) % pts.size()] - mean;
    newell += a.cross(b);
    cov += a * a.transpose();
  }
  // Finite coordinates whose differences, squares or cross products overflow (about 1e154 and
  // beyond) cannot be meshed: name them here instead of failing deep inside.
  if (!mean.allFinite() || !newell.allFinite() || !cov.allFinite())
    return Reject(joint, "coordinates out of range (their products overflow)", diagnostics);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Vec3 normal = eig.eigenvectors().col(0);
  if (normal.dot(newell) < 0.0) normal = -normal;
  const Plane plane = Plane::FromPointNormal(mean, normal);
  std::vector<Vec2> q;
  q.reserve(pts.size());
  for (const Vec3& p : pts) q.push_back(plane.Project(p));
  const double diameter = detail::PlanarDiameter(pts, q);
  if (!std::isfinite(diameter) || !(diameter * diameter < std::numeric_limits<double>::max()))
    return Reject(joint, "coordinates out of range (the diameter overflows)", diagnostics);
  if (eig.eigenvalues()(1) <= 1e-24 * diameter * diameter * static_cast<double>(pts.size())) {
    return Reject(joint, "zero area (all vertices on one line)", diagnostics);
  }

  double worst = 0.0;
  std::size_t worstVertex = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = std::abs(plane.SignedDistance(pts[i]));
    if (d > worst) worst = d, worstVertex = i;
  }
  if (worst > options.planarityTolerance * diameter) {
    std::ostringstream s;
    s << "not planar: vertex " << worstVertex << " is " << worst << " off the best-fit plane (tolerance "
      << options.planarityTolerance * diameter << ")";
    return Reject(joint, s.str(), diagnostics);
  }

  // Work in the plane; drop vertices that are collinear with their neighbours.
  DropCollinear(q, 1e-12 * diameter * diameter);
  const auto [e1, e2] = FindSelfIntersection(q);
  if (e1 >= 0) {
    return Reject(joint,
                  "self-intersecting: edges " + std::to_string(e1) + " and " + std::to_string(e2) + " cross",
                  diagnostics);
  }
  if (q.size() < 3 || std::abs(SignedArea(q)) <= 1e-12 * diameter * diameter) {
    return Reject(joint, "zero area", diagnostics);
  }
  polygon = PlanarPolygon::FromPlaneCoordinates(plane, std::move(q));
  return true;
}

ValidationResult ValidateNetwork(const JointNetwork& network, const ValidationOptions& options) {
  ValidationResult result;
  std::unordered_set<int> seen;
  for (std::size_t i = 0; i < network.joints.size(); ++i) {
    const Joint& joint = network.joints[i];
    if (!seen.insert(joint.id).second) {
      result.diagnostics.push_back(
          {Severity::Error, joint.id, -1, "duplicate joint id (input joint " + std::to_string(i) + ")"});
      continue;
    }
    PlanarPolygon polygon;
    if (ValidateJoint(joint, options, polygon, result.diagnostics)) {
      result.joints.push_back({static_cast<int>(i), joint.id, joint.setId, std::move(polygon)});
    }
  }
  return result;
}

}  // namespace jointmesh
