// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to the relaxer: E16, each plane group's least-squares plane (mean point, normal = the
// covariance's smallest-eigenvalue direction, sign kept), its optional turn bound and E14 check,
// and the projection of the group's particles onto it.

#include "relax/RelaxState.h"

#include <vector>

namespace jointmesh::detail {

// Partial sums of a least-squares plane fit, relative to the face's reference point (its
// current plane point).
struct PlaneSums {
  double s[3] = {0, 0, 0};
  double S[6] = {0, 0, 0, 0, 0, 0};  // xx xy xz yy yz zz
  int count = 0;
};

inline void AddToPlane(PlaneSums& ps, const FaceState& F, double x, double y, double z) {
  const double ax = x - F.point[0], ay = y - F.point[1], az = z - F.point[2];
  ps.s[0] += ax;
  ps.s[1] += ay;
  ps.s[2] += az;
  ps.S[0] += ax * ax;
  ps.S[1] += ax * ay;
  ps.S[2] += ax * az;
  ps.S[3] += ay * ay;
  ps.S[4] += ay * az;
  ps.S[5] += az * az;
  ++ps.count;
}

// The bound on a fitted normal's turn from n_0 (maxNormalTurn; limit 0 = none).
struct TurnBound {
  double limit = 0.0, cosLimit = 1.0, sinLimit = 0.0;  // radians
  static TurnBound Degrees(double degrees);
};

// The sums of a group's chunks, face by face in the group's order, chunks in order.
PlaneSums GroupSums(const std::vector<int>& group, const FaceLayout& layout,
                    const std::vector<PlaneSums>& sums);

// The least-squares plane of `t` (relative to F.point) into F.point and F.normal: the point moves
// to the mean; the normal is the smallest-eigenvalue direction with F.normal's sign, bounded by
// `turn` around F.n0. Fewer than 3 points or a collinear cloud keep the previous normal.
void FitPlane(const PlaneSums& t, const TurnBound& turn, FaceState& F);

// E14 after E16 for a group whose plane is in its first face: a particle's offset along n_0
// after the projection is affine in the plane, so its range over the group's free particles is
// measured for the fitted plane, and a plane that leaves the slab of half-width `normalLimit`
// somewhere is shifted back along n_0 (or, when its tilt alone spans more than the slab, laid
// flat at n_0). Returns whether the plane was moved.
bool KeepPlaneWithinNormalLimit(const std::vector<int>& group, double normalLimit, const StateView& s,
                                FaceLayout& layout);

// Projects a face's free particles (next state) onto its plane and removes the normal part of
// their velocity; returns the largest squared displacement since the last list build (xb).
double ProjectFace(const FaceState& F, const FaceLayout& layout, const StateView& s);

// The largest angle (degrees) between a face's current and initial normal.
double MaxNormalTurnDegrees(const std::vector<FaceState>& faces);

}  // namespace jointmesh::detail
