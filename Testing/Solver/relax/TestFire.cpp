// SPDX-License-Identifier: GPL-3.0-or-later
// The FIRE controller against values computed by hand: a restart at P <= 0, the mixing, the
// time step's growth after `delay` steps of positive power and its cap, one controller per face.

#include "relax/Fire.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace jointmesh::detail;

namespace {

// dt in [0.05, 1], alpha 0.1 after a restart, decay 0.99, growth 1.1, cut 0.5, delay 5.
FireSettings Settings(bool perFace = false) {
  return FireSettings{1.0, 0.05, 0.1, 0.99, 1.1, 0.5, 5, perFace};
}

PowerSums Power(double fv, double ff, double vv) {
  PowerSums p;
  p.fv = fv;
  p.ff = ff;
  p.vv = vv;
  return p;
}

}  // namespace

TEST(Fire, RestartAtNonPositivePowerZeroesVelocitiesCutsDtResetsAlpha) {
  FireState S;
  S.dt = 0.4;
  S.alpha = 0.05;  // decayed
  S.positiveSteps = 7;
  EXPECT_TRUE(UpdateFire(Settings(), Power(-1.0, 4.0, 1.0), S));
  EXPECT_TRUE(S.zero);
  EXPECT_DOUBLE_EQ(S.dt, 0.2);  // 0.4 * 0.5
  EXPECT_EQ(S.alpha, 0.1);      // alphaStart
  EXPECT_EQ(S.positiveSteps, 0);
  const Xyz q = MixedVelocity(S, Xyz{1.0, -2.0, 3.0}, Xyz{4.0, 5.0, 6.0});
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_EQ(q.z, 0.0);

  // P = 0 restarts too; the cut stops at the smallest time step.
  S.dt = 0.06;
  EXPECT_TRUE(UpdateFire(Settings(), Power(0.0, 4.0, 1.0), S));
  EXPECT_EQ(S.dt, 0.05);  // max(0.03, 0.05)

  // At rest (v = 0) nothing is decided: no restart, no mixing, dt and alpha kept.
  S.dt = 0.3;
  EXPECT_FALSE(UpdateFire(Settings(), Power(0.0, 4.0, 0.0), S));
  EXPECT_FALSE(S.zero);
  EXPECT_EQ(S.keep, 1.0);
  EXPECT_EQ(S.toForce, 0.0);
  EXPECT_EQ(S.dt, 0.3);
}

TEST(Fire, DtGrowsAfterDelayStepsOfPositivePowerUpToTheLargest) {
  FireState S;
  S.dt = 0.4;
  S.alpha = 0.1;
  // |v| / |F| = sqrt(1 / 4) = 0.5: v <- 0.9 v + 0.1 * 0.5 F.
  for (int k = 1; k <= 5; ++k) {
    EXPECT_FALSE(UpdateFire(Settings(), Power(1.0, 4.0, 1.0), S));
    EXPECT_EQ(S.dt, 0.4) << "step " << k;  // within the delay: unchanged
    EXPECT_EQ(S.alpha, 0.1);
  }
  const Xyz q = MixedVelocity(S, Xyz{1.0, 0.0, 0.0}, Xyz{0.0, 2.0, 0.0});
  EXPECT_DOUBLE_EQ(q.x, 0.9);
  EXPECT_DOUBLE_EQ(q.y, 0.1);
  EXPECT_EQ(q.z, 0.0);

  UpdateFire(Settings(), Power(1.0, 4.0, 1.0), S);  // sixth step of positive power
  EXPECT_DOUBLE_EQ(S.dt, 0.44);
  EXPECT_DOUBLE_EQ(S.alpha, 0.099);
  EXPECT_DOUBLE_EQ(S.keep, 1.0 - 0.099);
  EXPECT_DOUBLE_EQ(S.toForce, 0.099 * 0.5);
  // 0.44 * 1.1^9 = 1.0375 > 1: capped from the tenth growth on.
  for (int k = 0; k < 8; ++k) UpdateFire(Settings(), Power(1.0, 4.0, 1.0), S);
  EXPECT_NEAR(S.dt, 0.44 * std::pow(1.1, 8), 1e-12);
  UpdateFire(Settings(), Power(1.0, 4.0, 1.0), S);
  EXPECT_EQ(S.dt, 1.0);
  UpdateFire(Settings(), Power(1.0, 4.0, 1.0), S);
  EXPECT_EQ(S.dt, 1.0);
}

TEST(Fire, OneControllerPerFaceRestartsOnlyThatFace) {
  // Face 0: chunks 0 and 1, face 1: chunk 2.
  FaceLayout layout;
  layout.faces.resize(2);
  layout.faces[0].firstChunk = 0;
  layout.faces[0].endChunk = 2;
  layout.faces[1].firstChunk = 2;
  layout.faces[1].endChunk = 3;
  layout.chunks = {{0, 10, 0}, {10, 20, 0}, {20, 30, 1}};
  // Face 0's power sums to -1 + 0.5 < 0; face 1's is positive; the total is 0.5 - 0.5 + 1 > 0.
  const std::vector<PowerSums> power = {Power(-1.0, 1.0, 1.0), Power(0.5, 1.0, 1.0), Power(1.0, 1.0, 1.0)};

  FireController perFace(Settings(true), 0.4, 2);
  EXPECT_EQ(perFace.Update(power, layout), 1);
  EXPECT_TRUE(perFace.Of(0).zero);
  EXPECT_DOUBLE_EQ(perFace.Of(0).dt, 0.2);
  EXPECT_FALSE(perFace.Of(1).zero);
  EXPECT_EQ(perFace.Of(1).dt, 0.4);
  EXPECT_DOUBLE_EQ(perFace.TimeStep(), 0.2);  // the first controller's

  FireController global(Settings(false), 0.4, 2);
  EXPECT_EQ(global.Update(power, layout), 0);  // P = 0.5 > 0 over all chunks
  EXPECT_FALSE(global.Of(0).zero);
  EXPECT_EQ(&global.Of(0), &global.Of(1));  // one controller for every face
}
