// SPDX-License-Identifier: GPL-3.0-or-later
// RelaxOptions::Traction::reliefSteps, the Paper method's final phase with the traction relaxed:
// why it is needed (E13's k_g is one value for the network, but its squeeze adds up over a face,
// so a wide face stalls above the criterion where a narrow one converges), that it converges
// such a run, and that it keeps the result independent of the thread count.

#include "IndependentChecks.h"
#include "TestSupport.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/paper/SplitPaper.h"
#include "paper/PaperRecipes.h"
#include "paper/Seeding.h"
#include "relax/RelaxParticles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace jointmesh;

namespace {

// The paper's two-joint example (§3.1: a 6 x 6 joint split in two by a 4 x 4 one) at r = 0.04
// instead of 0.1: the faces are 168 r and 141 r across, E13's D_max (the 6 x 6 joint's diagonal)
// 212 r, so the traction squeezes a face's centre about 2.5 times more than at the paper's radius.
constexpr double kRadius = 0.04;

struct Relaxed {
  Particles p;
  RelaxReport report;
};

Relaxed RelaxTwoJoints(int reliefSteps, int maxSteps, int threads) {
  const SplitResult split = SplitPaper(PrepareNetwork(test::LoadCase("two_joints"), {}), {});
  std::vector<PlanarPolygon> faces;
  std::vector<int> jointOf;
  for (const Face& f : split.faces) {
    faces.push_back(f.polygon);
    jointOf.push_back(f.joint);
  }
  SeedReport sr;
  Relaxed run;
  run.p = SeedParticles(faces, PaperMethodSeedOptions(kRadius, 1, threads), sr);
  RelaxOptions ro = PaperMethodRelaxOptions();
  ro.plane.group = jointOf;  // one E16 plane per joint, as MeshNetwork sets it
  ro.traction.maxDiameter = std::sqrt(72.0);
  ro.traction.reliefSteps = reliefSteps;
  ro.run.maxSteps = maxSteps;
  ro.run.threads = threads;
  run.report = RelaxParticles(faces, run.p, ro);
  return run;
}

// Each face's largest overlap (contacts of two particles of that face), in r, independent search.
std::vector<double> FaceMaxOverlap(const Particles& p) {
  std::vector<double> m(3, 0.0);
  test::ForPairsCloser(p, 2 * p.radius, [&](std::size_t i, std::size_t j, double d) {
    if (p.face[i] == p.face[j])
      m[static_cast<std::size_t>(p.face[i])] =
          std::max(m[static_cast<std::size_t>(p.face[i])], 2 - d / p.radius);
  });
  return m;
}

}  // namespace

// The cause: with the paper's k_g all the time the run stalls, and the contacts above the
// criterion are inside the two wide faces of the 6 x 6 joint, while the narrower 4 x 4 face stays
// below it. The counts are those of this trajectory (a change of the relaxer's arithmetic
// changes them; the conclusions must hold).
TEST(TractionRelief, WideFacesStallUnderThePapersTractionNarrowOneDoesNot) {
  const Relaxed old = RelaxTwoJoints(0, 1200, 1);
  EXPECT_FALSE(old.report.converged);
  EXPECT_TRUE(old.report.stepLimitReached);
  EXPECT_EQ(old.report.steps, 1200);
  EXPECT_EQ(old.report.tractionReliefs, 0);
  EXPECT_EQ(old.report.finalTractionStiffness, old.report.tractionStiffness);
  EXPECT_GT(old.report.maxOverlap, 0.24);
  const std::vector<double> byFace = FaceMaxOverlap(old.p);
  EXPECT_GT(std::max(byFace[0], byFace[1]), 0.24);  // the 6 x 6 joint's halves
  EXPECT_LT(byFace[2], 0.2);                        // the 4 x 4 joint
  // E13's k_g: 0.02 k_n r / D_max.
  EXPECT_DOUBLE_EQ(old.report.tractionStiffness, 0.02 * kRadius / std::sqrt(72.0));
}

// The fix: the same run with the Paper method's default final phase. The trajectory is the old
// one until the watch fires (500 steps without a 1% improvement), then k_g is halved once and the
// run converges; the same on 2 threads, bit for bit.
TEST(TractionRelief, HalvedTractionConvergesTheStalledRunOnAnyThreadCount) {
  const int relief = PaperMethodRelaxOptions().traction.reliefSteps;
  ASSERT_EQ(relief, 500);
  const Relaxed a = RelaxTwoJoints(relief, 3000, 1);
  EXPECT_TRUE(a.report.converged);
  EXPECT_LT(a.report.maxOverlap, 0.2);
  EXPECT_EQ(a.report.tractionReliefs, 1);
  EXPECT_EQ(a.report.firstReliefStep, 850);
  EXPECT_EQ(a.report.steps, 970);
  EXPECT_EQ(a.report.finalTractionStiffness, 0.5 * a.report.tractionStiffness);
  const std::vector<double> byFace = FaceMaxOverlap(a.p);
  for (double m : byFace) EXPECT_LT(m, 0.2);

  const Relaxed b = RelaxTwoJoints(relief, 3000, 2);
  EXPECT_EQ(b.report.steps, a.report.steps);
  EXPECT_EQ(b.report.firstReliefStep, a.report.firstReliefStep);
  EXPECT_EQ(a.p.x, b.p.x);
  EXPECT_EQ(a.p.y, b.p.y);
  EXPECT_EQ(a.p.z, b.p.z);
}

// The floor: reliefs stop at Traction::minimumFactor (here one halving: 0.02 -> 0.01), and a run
// that converges before the watch can fire never changes k_g.
TEST(TractionRelief, ReliefStopsAtItsFloorAndLeavesConvergingRunsAlone) {
  const std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  SeedReport sr;
  Particles p = SeedParticles(faces, PaperMethodSeedOptions(0.1, 1, 1), sr);  // the paper's r
  RelaxOptions ro = PaperMethodRelaxOptions();
  ro.plane.group = {0, 0, 1};
  const RelaxReport converging = RelaxParticles(faces, p, ro);
  EXPECT_TRUE(converging.converged);
  EXPECT_EQ(converging.tractionReliefs, 0);
  EXPECT_EQ(converging.firstReliefStep, -1);

  // A criterion no run reaches: the watch fires every 50 steps, k_g stops at the floor.
  Particles q = SeedParticles(faces, PaperMethodSeedOptions(0.1, 1, 1), sr);
  ro.run.convergenceOverlap = 0.001;
  ro.run.maxSteps = 400;
  ro.traction.reliefSteps = 50;
  ro.traction.minimumFactor = 0.01;
  const RelaxReport floored = RelaxParticles(faces, q, ro);
  EXPECT_FALSE(floored.converged);
  EXPECT_EQ(floored.tractionReliefs, 1);
  EXPECT_DOUBLE_EQ(floored.finalTractionStiffness, 0.5 * floored.tractionStiffness);
}
