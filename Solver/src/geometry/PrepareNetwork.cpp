// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/geometry/PrepareNetwork.h"

#include "core/Stopwatch.h"
#include "geometry/ClipToBox.h"
#include "geometry/ExactPredicates.h"
#include "geometry/FindOverlappingBoxes.h"
#include "geometry/IntersectPolygons.h"

#include <algorithm>
#include <sstream>

namespace jointmesh {

const char* ToString(ContactKind kind) {
  switch (kind) {
    case ContactKind::Crossing:
      return "crossing";
    case ContactKind::TJunction:
      return "T-junction";
    case ContactKind::SharedEdge:
      return "shared edge";
    case ContactKind::Point:
      return "point";
    case ContactKind::CoplanarOverlap:
      return "coplanar overlap";
  }
  return "unknown";
}

namespace {

// Validation lifts every vertex from plane coordinates, which moves exactly planar input by
// rounding and would turn exact contacts (an edge lying in another joint's plane) into near
// misses. When the input vertices are exactly coplanar, put the input coordinates back.
void RestoreExactVertices(const Joint& input, PlanarPolygon& polygon) {
  const double d = polygon.Diameter();
  PlanarPolygon restored = polygon;
  for (Vec3& p : restored.vertices) {
    const Vec3* best = &input.vertices.front();
    for (const Vec3& q : input.vertices)
      if ((p - q).squaredNorm() < (p - *best).squaredNorm()) best = &q;
    if ((p - *best).norm() > 1e-9 * d) return;  // not an input vertex
    p = *best;
  }
  const detail::ExactPlane exact = detail::ExactPlane::FromPolygon(restored);
  for (const Vec3& q : input.vertices)
    if (detail::Orient3d(exact.a, exact.b, exact.c, q) != 0) return;  // not exactly planar
  polygon.vertices = std::move(restored.vertices);
}

// True when no two non-adjacent edges touch (exact). Clipping a non-convex joint into several
// pieces leaves a ring that touches itself along the box face.
bool IsSimple(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  auto onSegment = [](const Vec2& a, const Vec2& b, const Vec2& q) {
    return detail::Orient2d(a, b, q) == 0 && (q - a).dot(q - b) <= 0.0;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      const int o1 = detail::Orient2d(a, b, c), o2 = detail::Orient2d(a, b, d);
      const int o3 = detail::Orient2d(c, d, a), o4 = detail::Orient2d(c, d, b);
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;
      if (onSegment(a, b, c) || onSegment(a, b, d) || onSegment(c, d, a) || onSegment(c, d, b)) return false;
    }
  return true;
}

}  // namespace

NetworkGeometry PrepareNetwork(const JointNetwork& network, const GeometryOptions& options,
                               const std::function<void(double fraction)>& progress) {
  NetworkGeometry g;
  ValidationResult valid = ValidateNetwork(network, options.validation);
  if (HasErrors(valid.diagnostics) && !options.skipBadJoints) {
    std::ostringstream s;
    s << "invalid joints:";
    for (const Diagnostic& d : valid.diagnostics)
      if (d.severity == Severity::Error) s << "\n  " << Format(d);
    throw JointMeshError(s.str(), valid.diagnostics);
  }
  g.diagnostics = std::move(valid.diagnostics);

  std::optional<Box> domain = options.domain ? options.domain : network.domain;
  g.domain = domain;
  if (options.clipToDomain && !domain) {
    g.diagnostics.push_back({Severity::Warning, -1, -1, "clipping requested but no domain box given"});
  }
  for (ValidJoint& joint : valid.joints) {
    RestoreExactVertices(network.joints[static_cast<std::size_t>(joint.index)], joint.polygon);
    if (options.clipToDomain && domain) {
      const Box b = joint.polygon.Bounds();
      const bool inside =
          (b.lo.array() >= domain->lo.array()).all() && (b.hi.array() <= domain->hi.array()).all();
      if (!inside) {
        PlanarPolygon clipped;
        const double before = joint.polygon.Area();
        if (!ClipToBox(joint.polygon, *domain, clipped)) {
          g.diagnostics.push_back(
              {Severity::Warning, joint.id, -1, "lies outside the domain box and is left out"});
          continue;
        }
        std::ostringstream s;
        s << "clipped to the domain box: area " << before << " -> " << clipped.Area();
        g.diagnostics.push_back({Severity::Info, joint.id, -1, s.str()});
        if (!IsSimple(clipped.vertices2d)) {
          g.diagnostics.push_back(
              {Severity::Warning, joint.id, -1,
               "the domain box cuts this non-convex joint into several pieces; they are kept "
               "as one polygon joined along the box face"});
        }
        joint.polygon = std::move(clipped);
      }
    }
    g.joints.push_back(std::move(joint));
  }

  const std::size_t n = g.joints.size();
  std::vector<Box> boxes(n);
  std::vector<detail::TaggedPolygon> tagged(n);
  std::vector<detail::ExactPlane> planes(n);
  std::vector<double> diameter(n);
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = g.joints[i].polygon.Bounds();
    tagged[i] = detail::TaggedPolygon::FromPolygon(static_cast<int>(i), g.joints[i].polygon);
    planes[i] = detail::ExactPlane::FromPolygon(g.joints[i].polygon);
    diameter[i] = g.joints[i].polygon.Diameter();
  }

  constexpr double kValidated = 0.2;  // share of the validation and clipping
  if (progress) progress(kValidated);
  detail::Stopwatch watch;
  const auto pairs = FindOverlappingBoxes(boxes);
  g.secondsPairSearch = watch.Lap();

  std::vector<Diagnostic> overlaps;
  std::vector<char> dropped(n, 0);  // with skipBadJoints: the later joint of an overlapping pair
  const std::size_t stride = std::max<std::size_t>(1, pairs.size() / 50);
  std::size_t done = 0;
  for (const auto& [a, b] : pairs) {
    if (progress && ++done % stride == 0)
      progress(kValidated +
               (1.0 - kValidated) * static_cast<double>(done) / static_cast<double>(pairs.size()));
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const double tolerance = detail::kMergeTolerance * std::max(diameter[ua], diameter[ub]);
    const detail::Contact c =
        detail::IntersectPolygons(tagged[ua], planes[ua], tagged[ub], planes[ub], tolerance);
    if (c.coplanarOverlap) {
      overlaps.push_back({Severity::Error, g.joints[ua].id, g.joints[ub].id,
                          "coplanar overlap: the joints lie in one plane and their areas overlap"});
      if (!dropped[ua]) dropped[ub] = 1;
      continue;
    }
    for (const detail::ContactPiece& p : c.pieces) {
      IntersectionSegment s;
      s.jointA = a;
      s.jointB = b;
      s.p0 = p.p0;
      s.p1 = p.p1;
      s.kind = p.kind;
      s.onBoundaryA = p.onBoundaryA;
      s.onBoundaryB = p.onBoundaryB;
      g.segments.push_back(s);
    }
  }
  g.secondsIntersection = watch.Seconds();
  if (progress) progress(1.0);
  if (overlaps.empty()) return g;
  g.diagnostics.insert(g.diagnostics.end(), overlaps.begin(), overlaps.end());
  if (!options.skipBadJoints) {
    std::ostringstream s;
    s << "coplanar overlapping joints:";
    for (const Diagnostic& d : overlaps) s << "\n  " << Format(d);
    throw JointMeshError(s.str(), g.diagnostics);
  }
  // Leave out the later joint of each overlapping pair and renumber the rest.
  std::vector<int> newIndex(n, -1);
  std::vector<ValidJoint> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (dropped[i]) {
      g.diagnostics.push_back(
          {Severity::Error, g.joints[i].id, -1, "left out: it overlaps a coplanar joint"});
      continue;
    }
    newIndex[i] = static_cast<int>(kept.size());
    kept.push_back(std::move(g.joints[i]));
  }
  g.joints = std::move(kept);
  std::vector<IntersectionSegment> segments;
  for (IntersectionSegment s : g.segments) {
    s.jointA = newIndex[static_cast<std::size_t>(s.jointA)];
    s.jointB = newIndex[static_cast<std::size_t>(s.jointB)];
    if (s.jointA >= 0 && s.jointB >= 0) segments.push_back(s);
  }
  g.segments = std::move(segments);
  return g;
}

}  // namespace jointmesh
