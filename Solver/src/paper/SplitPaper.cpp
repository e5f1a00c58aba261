// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/paper/SplitPaper.h"

#include "geometry/IntersectPolygons.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <deque>
#include <sstream>

namespace jointmesh {
namespace {

using detail::BoundaryPoint;
using detail::TaggedPolygon;

void AddTag(std::vector<int>& tags, int joint) {
  const auto it = std::lower_bound(tags.begin(), tags.end(), joint);
  if (it == tags.end() || *it != joint) tags.insert(it, joint);
}

// Cuts F into two along the chord between two points of its boundary (through its interior).
// Points inserted on edges lie on the plane of joint `by` by construction, and on every plane
// both ends of their edge lie on; they are tagged so, and shared by both pieces.
// Area of a (planar) tagged polygon, from Newell's vector about its first point.
double NewellArea(const TaggedPolygon& p) {
  Vec3 n = Vec3::Zero();
  const Vec3 o = p.points.empty() ? Vec3::Zero() : p.points.front();
  for (std::size_t i = 1; i + 1 < p.points.size(); ++i) n += (p.points[i] - o).cross(p.points[i + 1] - o);
  return 0.5 * n.norm();
}

// True when the chord lies along one edge of a polygon of n vertices: both ends on one edge,
// or a vertex and an edge (or vertex) next to it.
bool AlongBoundary(const std::array<BoundaryPoint, 2>& chord, std::size_t n) {
  const int m = static_cast<int>(n);
  auto edgesOf = [m](const BoundaryPoint& p) {  // the edges the point lies on
    if (p.vertex >= 0) return std::array<int, 2>{(p.vertex + m - 1) % m, p.vertex};
    return std::array<int, 2>{p.edge, p.edge};
  };
  const auto a = edgesOf(chord[0]), b = edgesOf(chord[1]);
  for (int x : a)
    for (int y : b)
      if (x == y) return true;
  return false;
}

std::array<TaggedPolygon, 2> SplitAlongChord(const TaggedPolygon& F,
                                             const std::array<BoundaryPoint, 2>& chord, int by) {
  TaggedPolygon ring;
  ring.joint = F.joint;
  int at[2] = {-1, -1};
  const std::size_t n = F.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    ring.points.push_back(F.points[i]);
    ring.onPlanes.push_back(F.onPlanes[i]);
    for (int e = 0; e < 2; ++e) {
      if (chord[e].vertex == static_cast<int>(i)) {
        at[e] = static_cast<int>(ring.points.size()) - 1;
        AddTag(ring.onPlanes.back(), by);
      }
    }
    // Points inside edge (i, i + 1), nearest to vertex i first.
    std::vector<int> inside;
    for (int e = 0; e < 2; ++e)
      if (chord[e].vertex < 0 && chord[e].edge == static_cast<int>(i)) inside.push_back(e);
    std::sort(inside.begin(), inside.end(), [&](int x, int y) {
      return (chord[x].point - F.points[i]).squaredNorm() < (chord[y].point - F.points[i]).squaredNorm();
    });
    const auto& a = F.onPlanes[i];
    const auto& b = F.onPlanes[(i + 1) % n];
    std::vector<int> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    AddTag(common, by);
    for (int e : inside) {
      ring.points.push_back(chord[e].point);
      ring.onPlanes.push_back(common);
      at[e] = static_cast<int>(ring.points.size()) - 1;
    }
  }
  const int m = static_cast<int>(ring.points.size());
  if (at[0] < 0 || at[1] < 0 || at[0] == at[1]) throw JointMeshError("internal error: degenerate chord");
  std::array<TaggedPolygon, 2> pieces;
  for (int p = 0; p < 2; ++p) {
    pieces[p].joint = F.joint;
    const int from = at[p], to = at[1 - p];
    for (int k = from;; k = (k + 1) % m) {
      pieces[p].points.push_back(ring.points[static_cast<std::size_t>(k)]);
      pieces[p].onPlanes.push_back(ring.onPlanes[static_cast<std::size_t>(k)]);
      if (k == to) break;
    }
    pieces[p].UpdateBounds();
  }
  return pieces;
}

}  // namespace

SplitResult SplitPaper(const NetworkGeometry& geometry, const SplitOptions& options) {
  const std::size_t n = geometry.joints.size();
  std::vector<detail::ExactPlane> planes(n);
  std::vector<double> diameter(n);
  for (std::size_t i = 0; i < n; ++i) {
    planes[i] = detail::ExactPlane::FromPolygon(geometry.joints[i].polygon);
    diameter[i] = geometry.joints[i].polygon.Diameter();
  }
  // Faces can only cross where their joints cross (a face's interior is inside its joint's).
  std::vector<std::vector<int>> partners(n);
  for (const IntersectionSegment& s : geometry.segments) {
    if (s.kind != ContactKind::Crossing) continue;
    auto& p = partners[static_cast<std::size_t>(std::min(s.jointA, s.jointB))];
    p.push_back(std::max(s.jointA, s.jointB));
  }
  for (auto& p : partners) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }

  // Last joint first: joint k is cut only by faces of joints > k, which are final by then.
  std::vector<std::vector<TaggedPolygon>> faces(n);
  for (std::size_t k = n; k-- > 0;) {
    std::vector<const TaggedPolygon*> others;
    for (int j : partners[k])
      for (const TaggedPolygon& f : faces[static_cast<std::size_t>(j)]) others.push_back(&f);
    std::deque<TaggedPolygon> work{
        TaggedPolygon::FromPolygon(static_cast<int>(k), geometry.joints[k].polygon)};
    std::size_t splits = 0;
    while (!work.empty()) {
      TaggedPolygon f = std::move(work.front());
      work.pop_front();
      bool split = false;
      for (const TaggedPolygon* g : others) {
        if (!f.bounds.Overlaps(g->bounds)) continue;
        const auto gj = static_cast<std::size_t>(g->joint);
        const double tolerance = detail::kMergeTolerance * std::max(diameter[k], diameter[gj]);
        const detail::Contact c = detail::IntersectPolygons(f, planes[k], *g, planes[gj], tolerance);
        for (const auto& chord : c.crossingChordsA) {
          // A chord along f's own boundary (a pencil of joints through one line: the common line,
          // already an edge of f, found again by rounding) would cut off a zero-area piece for
          // ever: not a split. So is a chord whose smaller piece is thinner than the tolerance
          // (its area over the chord's length); a true sliver of 1e-9 is kept.
          if (AlongBoundary(chord, f.points.size())) continue;
          auto pieces = SplitAlongChord(f, chord, g->joint);
          const double chordLength = (chord[1].point - chord[0].point).norm();
          if (2.0 * std::min(NewellArea(pieces[0]), NewellArea(pieces[1])) <= tolerance * chordLength)
            continue;
          work.push_front(std::move(pieces[1]));
          work.push_front(std::move(pieces[0]));
          split = true;
          break;
        }
        if (split) break;
      }
      if (!split) faces[k].push_back(std::move(f));
      if (split && ++splits > 100000) {
        throw JointMeshError("splitting joint " + std::to_string(geometry.joints[k].id) +
                             " does not terminate");
      }
    }
  }

  SplitResult result;
  for (std::size_t k = 0; k < n; ++k) {
    const Plane& plane = geometry.joints[k].polygon.plane;
    for (const TaggedPolygon& t : faces[k]) {
      Face face;
      face.joint = static_cast<int>(k);
      face.polygon.plane = plane;
      face.polygon.vertices = t.points;
      for (const Vec3& p : t.points) face.polygon.vertices2d.push_back(plane.Project(p));
      const double shortest = face.polygon.ShortestEdge();
      const double limit =
          options.jointSmallFaceEdge.empty() ? options.smallFaceEdge : options.jointSmallFaceEdge[k];
      if (limit > 0.0 && shortest < limit) {
        std::ostringstream why;
        why << "small face: edge of length " << shortest << " is shorter than " << limit;
        result.removed.push_back({geometry.joints[k].id, face.polygon.Area(), why.str()});
        continue;
      }
      result.faces.push_back(std::move(face));
    }
  }
  return result;
}

}  // namespace jointmesh
