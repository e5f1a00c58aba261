// SPDX-License-Identifier: GPL-3.0-or-later
// E16's least-squares plane on a tilted cloud (recovered normal and offset), the turn bound
// (a fit beyond maxNormalTurn is rotated back onto the cone around n_0), collinear clouds, and
// the projection.

#include "core/Constants.h"
#include "relax/PlaneFit.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace jointmesh::detail;

namespace {

// The plane n . x = n . p0 with n = (1, 2, 5) / sqrt(30) (24.1 degrees from z), p0 = (1, -2, 3).
const double kS = std::sqrt(30.0);
const double kN[3] = {1 / kS, 2 / kS, 5 / kS};
const double kP0[3] = {1, -2, 3};

// A 7 x 5 grid of that plane (spacing 0.3 and 0.2 along two in-plane axes), as chunk sums
// relative to F.point.
PlaneSums TiltedCloud(const FaceState& F, double mean[3]) {
  const double a[3] = {2 / std::sqrt(5.0), -1 / std::sqrt(5.0), 0};  // a . n = 0
  const double b[3] = {kN[1] * a[2] - kN[2] * a[1], kN[2] * a[0] - kN[0] * a[2], kN[0] * a[1] - kN[1] * a[0]};
  PlaneSums ps;
  mean[0] = mean[1] = mean[2] = 0.0;
  int count = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -2; j <= 2; ++j) {
      double x[3];
      for (int k = 0; k < 3; ++k) x[k] = kP0[k] + 0.3 * i * a[k] + 0.2 * j * b[k];
      AddToPlane(ps, F, x[0], x[1], x[2]);
      for (int k = 0; k < 3; ++k) mean[k] += x[k];
      ++count;
    }
  for (int k = 0; k < 3; ++k) mean[k] /= count;
  return ps;
}

// A face whose initial and current normal is +z, reference point near the cloud.
FaceState FlatFace() {
  FaceState F{};
  const double p[3] = {0.5, -1.5, 2.0};
  for (int k = 0; k < 3; ++k) {
    F.point[k] = p[k];
    F.n0[k] = F.normal[k] = k == 2 ? 1.0 : 0.0;
  }
  return F;
}

double Dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

}  // namespace

TEST(PlaneFit, TiltedCloudRecoversNormalAndOffset) {
  FaceState F = FlatFace();
  double mean[3];
  const PlaneSums ps = TiltedCloud(F, mean);
  EXPECT_EQ(ps.count, 35);
  FitPlane(ps, TurnBound::Degrees(0.0), F);  // no bound
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(F.normal[k], kN[k], 1e-12) << k;  // sign kept: toward the previous +z
    EXPECT_NEAR(F.point[k], mean[k], 1e-12) << k;
  }
  EXPECT_NEAR(Dot(F.normal, F.point), Dot(kN, kP0), 1e-12);  // the plane's offset
}

TEST(PlaneFit, TurnBoundRotatesTheFitBackOntoTheCone) {
  // The fit is 24.09 degrees from n_0 = z; a 10 degree bound keeps its azimuth and turns it back:
  // cos 10 z + sin 10 (1, 2, 0) / sqrt(5).
  FaceState F = FlatFace();
  double mean[3];
  FitPlane(TiltedCloud(F, mean), TurnBound::Degrees(10.0), F);
  const double t = 10.0 * kPi / 180.0;
  EXPECT_NEAR(F.normal[0], std::sin(t) / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(F.normal[1], 2 * std::sin(t) / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(F.normal[2], std::cos(t), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(F.point[k], mean[k], 1e-12);  // the point is the mean
  EXPECT_NEAR(MaxNormalTurnDegrees({F}), 10.0, 1e-9);

  // A bound wider than the turn changes nothing.
  FaceState G = FlatFace();
  FitPlane(TiltedCloud(G, mean), TurnBound::Degrees(30.0), G);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(G.normal[k], kN[k], 1e-12);
}

TEST(PlaneFit, CollinearCloudKeepsTheNormal) {
  FaceState F = FlatFace();
  PlaneSums ps;
  for (int i = 0; i < 10; ++i) AddToPlane(ps, F, 1.0 + 0.1 * i, 2.0 - 0.2 * i, 3.0 + 0.3 * i);
  FitPlane(ps, TurnBound::Degrees(0.0), F);
  EXPECT_EQ(F.normal[0], 0.0);
  EXPECT_EQ(F.normal[1], 0.0);
  EXPECT_EQ(F.normal[2], 1.0);
  EXPECT_NEAR(F.point[0], 1.45, 1e-12);  // but the point moves to the mean
  EXPECT_NEAR(F.point[1], 1.1, 1e-12);
  EXPECT_NEAR(F.point[2], 4.35, 1e-12);
}

TEST(PlaneFit, ProjectionPutsFreeParticlesOnThePlaneWithoutNormalVelocity) {
  // Face: plane z = 1 (normal +z), particles 0..2, particle 1 fixed.
  RelaxState st;
  st.n = 3;
  st.inPlace = true;
  st.x = {0, 1, 2};
  st.y = {0, 0, 0};
  st.z = {1.5, 3, 0.25};
  st.vx = {1, 1, 1};
  st.vy = {0, 0, 0};
  st.vz = {2, 2, -2};
  st.xb = st.x;
  st.yb = st.y;
  st.zb = {1, 3, 1};
  st.fixed = {0, 1, 0};
  st.face = {0, 0, 0};
  FaceLayout layout;
  layout.faces.resize(1);
  layout.faces[0] = FlatFace();
  layout.faces[0].point[2] = 1.0;
  layout.faces[0].firstChunk = 0;
  layout.faces[0].endChunk = 1;
  layout.chunks = {{0, 3, 0}};
  const double disp2 = ProjectFace(layout.faces[0], layout, st.View());
  EXPECT_EQ(st.z, (std::vector<double>{1.0, 3.0, 1.0}));  // the fixed one stays
  EXPECT_EQ(st.vz, (std::vector<double>{0.0, 2.0, 0.0}));
  EXPECT_EQ(st.vx, (std::vector<double>{1.0, 1.0, 1.0}));
  EXPECT_EQ(disp2, 0.0);  // both free ones back at their build positions
}
