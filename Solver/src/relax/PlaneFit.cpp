// SPDX-License-Identifier: GPL-3.0-or-later
#include "relax/PlaneFit.h"

#include "core/Constants.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace jointmesh::detail {

TurnBound TurnBound::Degrees(double degrees) {
  TurnBound b;
  b.limit = degrees * kPi / 180.0;
  b.cosLimit = std::cos(b.limit);
  b.sinLimit = std::sin(b.limit);
  return b;
}

PlaneSums GroupSums(const std::vector<int>& group, const FaceLayout& layout,
                    const std::vector<PlaneSums>& sums) {
  PlaneSums t;
  for (int f : group) {
    const FaceState& G = layout.faces[static_cast<std::size_t>(f)];
    for (int c = G.firstChunk; c < G.endChunk; ++c) {
      const PlaneSums& ps = sums[static_cast<std::size_t>(c)];
      for (int a = 0; a < 3; ++a) t.s[a] += ps.s[a];
      for (int a = 0; a < 6; ++a) t.S[a] += ps.S[a];
      t.count += ps.count;
    }
  }
  return t;
}

void FitPlane(const PlaneSums& t, const TurnBound& turn, FaceState& F) {
  if (t.count == 0) return;
  const double inv = 1.0 / t.count;
  const double m[3] = {t.s[0] * inv, t.s[1] * inv, t.s[2] * inv};
  Eigen::Matrix3d cov;
  cov(0, 0) = t.S[0] * inv - m[0] * m[0];
  cov(0, 1) = cov(1, 0) = t.S[1] * inv - m[0] * m[1];
  cov(0, 2) = cov(2, 0) = t.S[2] * inv - m[0] * m[2];
  cov(1, 1) = t.S[3] * inv - m[1] * m[1];
  cov(1, 2) = cov(2, 1) = t.S[4] * inv - m[1] * m[2];
  cov(2, 2) = t.S[5] * inv - m[2] * m[2];
  for (int a = 0; a < 3; ++a) F.point[a] += m[a];
  if (t.count < 3) return;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();
  if (!(ev(1) > 1e-12 * ev(2))) return;  // collinear: keep the previous normal
  Eigen::Vector3d nv = es.eigenvectors().col(0).normalized();
  if (nv.dot(Eigen::Vector3d(F.normal[0], F.normal[1], F.normal[2])) < 0.0) nv = -nv;
  if (turn.limit > 0.0) {
    // Keep the normal within the cone of half-angle turn.limit around n_0.
    const Eigen::Vector3d n0(F.n0[0], F.n0[1], F.n0[2]);
    const double c = nv.dot(n0);
    if (c < turn.cosLimit) {
      const Eigen::Vector3d w = nv - c * n0;
      const double wl = w.norm();
      nv = wl > 0.0 ? (turn.cosLimit * n0 + turn.sinLimit * (w / wl)).normalized() : n0;
    }
  }
  for (int a = 0; a < 3; ++a) F.normal[a] = nv[a];
}

bool KeepPlaneWithinNormalLimit(const std::vector<int>& group, double normalLimit, const StateView& s,
                                FaceLayout& layout) {
  FaceState& F = layout.faces[static_cast<std::size_t>(group.front())];
  const double cn0 = F.normal[0] * F.n0[0] + F.normal[1] * F.n0[1] + F.normal[2] * F.n0[2];
  double lo = 1e300, hi = -1e300;
  for (int f : group) {
    const FaceState& G = layout.faces[static_cast<std::size_t>(f)];
    // Offsets along the group's n_0 from the group's initial plane (the faces start on it).
    for (int i = layout.Begin(G), e = layout.End(G); i < e; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (s.fixed[ui]) continue;
      const double h0 = (s.nx[ui] - F.centre[0]) * F.n0[0] + (s.ny[ui] - F.centre[1]) * F.n0[1] +
                        (s.nz[ui] - F.centre[2]) * F.n0[2];
      const double hp = (s.nx[ui] - F.point[0]) * F.normal[0] + (s.ny[ui] - F.point[1]) * F.normal[1] +
                        (s.nz[ui] - F.point[2]) * F.normal[2];
      const double h = h0 - hp * cn0;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  if (!(hi >= lo) || (hi <= normalLimit && lo >= -normalLimit)) return false;
  if (hi - lo > 2.0 * normalLimit) {
    // Flat at n_0 through the mean point: every offset equals the mean's, which lies inside.
    for (int a = 0; a < 3; ++a) F.normal[a] = F.n0[a];
    return true;
  }
  // Moving the plane's point by t n_0 changes every projected offset by t (n . n_0)^2.
  const double shift = hi > normalLimit ? normalLimit - hi : -normalLimit - lo;
  const double t = shift / (cn0 * cn0);
  for (int a = 0; a < 3; ++a) F.point[a] += t * F.n0[a];
  return true;
}

double ProjectFace(const FaceState& F, const FaceLayout& layout, const StateView& s) {
  double disp2 = 0.0;
  const double nx = F.normal[0], ny = F.normal[1], nz = F.normal[2];
  for (int i = layout.Begin(F), e = layout.End(F); i < e; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    if (s.fixed[ui]) continue;
    const double h =
        (s.nx[ui] - F.point[0]) * nx + (s.ny[ui] - F.point[1]) * ny + (s.nz[ui] - F.point[2]) * nz;
    s.nx[ui] -= h * nx;
    s.ny[ui] -= h * ny;
    s.nz[ui] -= h * nz;
    const double w = s.nvx[ui] * nx + s.nvy[ui] * ny + s.nvz[ui] * nz;
    s.nvx[ui] -= w * nx;
    s.nvy[ui] -= w * ny;
    s.nvz[ui] -= w * nz;
    const double dx = s.nx[ui] - s.xb[ui], dy = s.ny[ui] - s.yb[ui], dz = s.nz[ui] - s.zb[ui];
    disp2 = std::max(disp2, dx * dx + dy * dy + dz * dz);
  }
  return disp2;
}

double MaxNormalTurnDegrees(const std::vector<FaceState>& faces) {
  double worst = 0.0;
  for (const FaceState& F : faces) {
    const double c =
        std::clamp(F.normal[0] * F.n0[0] + F.normal[1] * F.n0[1] + F.normal[2] * F.n0[2], -1.0, 1.0);
    worst = std::max(worst, std::acos(c) * 180.0 / kPi);
  }
  return worst;
}

}  // namespace jointmesh::detail
