// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file IntersectPolygons.h
/// @brief Internal: how two planar polygons of different joints meet along the line of their
/// planes. Shared by PrepareNetwork (joint pairs) and SplitPaper (face pairs).
///
/// Every side-of-plane decision is exact (Orient3d on the double coordinates, or a vertex tag
/// saying the vertex was constructed on that plane); only the positions along the line are
/// computed in floating point, and positions closer than `tolerance` are one point.

#include "jointmesh/geometry/PrepareNetwork.h"

#include <array>
#include <vector>

namespace jointmesh::detail {

/// A joint's plane for exact side tests: three well-spread vertices of the joint. Every face of
/// the joint uses the same three points, so all faces of a joint share one exact plane.
struct ExactPlane {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero(), c = Vec3::Zero();
  int flip = 1;                 ///< makes the positive side the side `normal` points to
  Vec3 normal = Vec3::UnitZ();  ///< unit normal of (a, b, c), on the polygon's normal side
  Vec3 origin = Vec3::Zero();   ///< a point of the plane (a)

  static ExactPlane FromPolygon(const PlanarPolygon& polygon);
  int Side(const Vec3& p) const;
  double Distance(const Vec3& p) const { return normal.dot(p - origin); }
};

/// A polygon ring of one joint with, per vertex, the other joints whose planes the vertex lies
/// on by construction (sorted joint indices): their side test is 0 without a predicate.
struct TaggedPolygon {
  int joint = 0;
  std::vector<Vec3> points;
  std::vector<std::vector<int>> onPlanes;
  Box bounds;

  static TaggedPolygon FromPolygon(int joint, const PlanarPolygon& polygon);
  void UpdateBounds();
};

/// A point of a polygon's boundary: a vertex (vertex >= 0) or a point inside edge
/// (edge, edge + 1).
struct BoundaryPoint {
  int vertex = -1;
  int edge = -1;
  Vec3 point = Vec3::Zero();
};

struct ContactPiece {
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  ContactKind kind = ContactKind::Crossing;
  bool onBoundaryA = false, onBoundaryB = false;
};

struct Contact {
  bool coplanar = false;
  bool coplanarOverlap = false;
  std::vector<ContactPiece> pieces;  ///< in order along the line
  /// Chords of A (maximal intervals of the line through A's interior, ending on A's boundary)
  /// that contain a Crossing piece, in order along the line.
  std::vector<std::array<BoundaryPoint, 2>> crossingChordsA;
};

/// How A and B (different joints) meet. `tolerance` is the absolute distance below which two
/// positions along the line are merged (see kMergeTolerance).
Contact IntersectPolygons(const TaggedPolygon& A, const ExactPlane& planeA, const TaggedPolygon& B,
                          const ExactPlane& planeB, double tolerance);

/// Relative tolerance (times the larger joint diameter) for merging positions along a line and
/// graph vertices: points of one triple junction computed in different planes differ by rounding
/// (about 1e-16 relative times the conditioning of the planes' angle), far below this.
constexpr double kMergeTolerance = 1e-11;

}  // namespace jointmesh::detail
