// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/geometry/Validation.h"

#include <Eigen/Eigenvalues>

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

// Index pair of two non-adjacent edges that touch, or {-1, -1}.
std::pair<int, int> FindSelfIntersection(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (SegmentsTouch(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return {i, j};
    }
  }
  return {-1, -1};
}

}  // namespace

bool ValidateJoint(const Joint& joint, const ValidationOptions& options, PlanarPolygon& polygon,
                   std::vector<Diagnostic>& diagnostics) {
  for (std::size_t i = 0; i < joint.vertices.size(); ++i) {
    if (!joint.vertices[i].allFinite()) {
      return Reject(joint, "vertex " + std::to_string(i) + " has a non-finite coordinate", diagnostics);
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
  double diameter = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) diameter = std::max(diameter, (pts[i] - pts[j]).norm());

  // Newell's normal carries the orientation of the vertex order; the least-squares normal the plane.
  Vec3 newell = Vec3::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 a = pts[i] - mean, b = pts[(i + 1) % pts.size()] - mean;
    newell += a.cross(b);
    cov += a * a.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.eigenvalues()(1) <= 1e-24 * diameter * diameter * static_cast<double>(pts.size())) {
    return Reject(joint, "zero area (all vertices on one line)", diagnostics);
  }
  Vec3 normal = eig.eigenvectors().col(0);
  if (normal.dot(newell) < 0.0) normal = -normal;
  const Plane plane = Plane::FromPointNormal(mean, normal);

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
  std::vector<Vec2> q;
  for (const Vec3& p : pts) q.push_back(plane.Project(p));
  const double collinear = 1e-12 * diameter * diameter;
  for (bool changed = true; changed && q.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < q.size() && q.size() >= 3; ++i) {
      const Vec2& a = q[(i + q.size() - 1) % q.size()];
      const Vec2& c = q[(i + 1) % q.size()];
      if (std::abs(Cross(q[i] - a, c - a)) <= collinear && (q[i] - a).dot(c - q[i]) > 0.0) {
        q.erase(q.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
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
