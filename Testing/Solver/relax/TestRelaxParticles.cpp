// SPDX-License-Identifier: GPL-3.0-or-later
// The relaxer (E5-E16): convergence on the bundled cases, planarity, range limits, the paper's
// gap, packing density and evenness, thread independence, abort.

#include "IndependentChecks.h"
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/Validation.h"
#include "paper/PaperRecipes.h"
#include "paper/Seeding.h"
#include "relax/RelaxParticles.h"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <map>
#include <tuple>

using namespace jointmesh;

namespace {

PlanarPolygon Face(const Joint& j) { return test::ValidFace(j); }

PlanarPolygon Rect(std::initializer_list<double> xyz) { return Face(test::MakeJoint(1, xyz)); }

// three_orthogonal split as the paper would: x = 0 in 4 quadrants, y = 0 in 2 halves, z = 0 whole.
std::vector<PlanarPolygon> ThreeOrthogonalFaces() {
  return {Rect({0, 0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2}),     Rect({0, -2, 0, 0, 0, 0, 0, 0, 2, 0, -2, 2}),
          Rect({0, -2, -2, 0, 0, -2, 0, 0, 0, 0, -2, 0}), Rect({0, 0, -2, 0, 2, -2, 0, 2, 0, 0, 0, 0}),
          Rect({-2, 0, 0, 2, 0, 0, 2, 0, 2, -2, 0, 2}),   Rect({-2, 0, -2, 2, 0, -2, 2, 0, 0, -2, 0, 0}),
          Rect({-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0})};
}

std::vector<PlanarPolygon> Dfn128Faces() {
  const ValidationResult v = ValidateNetwork(test::LoadCase("dfn128"), ValidationOptions{});
  std::vector<PlanarPolygon> faces;
  for (const ValidJoint& j : v.joints) faces.push_back(j.polygon);
  return faces;
}

using test::FitPlane;
using test::ForPairsCloser;

double MaxOverlap(const Particles& p) {
  double m = 0.0;
  ForPairsCloser(p, 2 * p.radius,
                 [&](std::size_t, std::size_t, double d) { m = std::max(m, 2 * p.radius - d); });
  return m / p.radius;
}

struct Relaxed {
  std::vector<PlanarPolygon> faces;
  Particles initial, p;
  RelaxReport report;
};

Relaxed SeedAndRelax(std::vector<PlanarPolygon> faces, double r, int threads = 0) {
  Relaxed out;
  out.faces = std::move(faces);
  SeedOptions so;
  so.radius = r;
  SeedReport sr;
  out.initial = SeedParticles(out.faces, so, sr);
  out.p = out.initial;
  RelaxOptions ro;
  ro.run.threads = threads;
  out.report = RelaxParticles(out.faces, out.p, ro);
  return out;
}

// Convergence, planarity to 1e-9 relative, normal turn < 4 degrees, E14 and E15.
void CheckInvariants(const Relaxed& run) {
  const Particles& p = run.p;
  const double r = p.radius;
  EXPECT_TRUE(run.report.converged);
  EXPECT_FALSE(run.report.stepLimitReached);
  EXPECT_LT(run.report.maxOverlap, 0.2);
  EXPECT_NEAR(MaxOverlap(p), run.report.maxOverlap, 1e-12);
  for (std::size_t f = 0; f < run.faces.size(); ++f) {
    std::vector<std::size_t> ids;
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < p.Size(); ++i)
      if (p.face[i] == static_cast<int>(f)) {
        ids.push_back(i);
        pts.push_back(p.Position(i));
      }
    ASSERT_GE(ids.size(), 3u);
    const auto [mean, n] = FitPlane(pts);
    const double d = run.faces[f].Diameter();
    for (std::size_t i : ids) ASSERT_LT(std::abs((p.Position(i) - mean).dot(n)), 1e-9 * d) << "face " << f;
    const double turn =
        std::acos(std::min(1.0, std::abs(n.dot(run.faces[f].plane.normal)))) * 180.0 / 3.14159265358979;
    EXPECT_LT(turn, 4.0) << "face " << f;
    const Vec3 n0 = run.faces[f].plane.normal;
    for (std::size_t i : ids) {
      const Vec3 e = p.Position(i) - run.initial.Position(i);
      EXPECT_LE(std::abs(e.dot(n0)), 2.0 * r * (1 + 1e-9));           // E14
      EXPECT_LE((e - e.dot(n0) * n0).norm(), 10.0 * r * (1 + 1e-9));  // E15
    }
  }
}

// Bit for bit the same relaxed positions (the 1- and 2-thread runs).
void ExpectSamePositions(const Relaxed& a, const Relaxed& b) {
  EXPECT_EQ(a.p.x, b.p.x);
  EXPECT_EQ(a.p.y, b.p.y);
  EXPECT_EQ(a.p.z, b.p.z);
}

}  // namespace

TEST(Relaxation, TwoJointsConvergesWithThePapersGap) {
  const Relaxed run = SeedAndRelax(test::SplitTwoJoints(), 0.1);
  CheckInvariants(run);
  EXPECT_GT(run.report.initialMaxOverlap, 0.5);  // the crossing faces start overlapping
  // The paper's gap: no node of one face closer than 1.5 r to a node of another face.
  double closest = 1e300;
  ForPairsCloser(run.p, 4 * run.p.radius, [&](std::size_t i, std::size_t j, double d) {
    if (run.p.face[i] != run.p.face[j]) closest = std::min(closest, d);
  });
  EXPECT_GE(closest, 1.5 * run.p.radius);
}

TEST(Relaxation, ThreeOrthogonalSevenFacesConverge) {
  CheckInvariants(SeedAndRelax(ThreeOrthogonalFaces(), 0.1));
}

TEST(Relaxation, Dfn128ConvergesDenseAndEven) {
  // The joints are relaxed whole (unsplit): splitting is another unit's work.
  const Relaxed run = SeedAndRelax(Dfn128Faces(), 0.06, 2);
  CheckInvariants(run);
  // Nearest same-face neighbour spacing: mean in [1.8 r, 2.0 r], coefficient of variation < 0.08.
  const double r = run.p.radius;
  std::vector<double> nearest(run.p.Size(), 1e300);
  ForPairsCloser(run.p, 6 * r, [&](std::size_t i, std::size_t j, double d) {
    if (run.p.face[i] != run.p.face[j]) return;
    nearest[i] = std::min(nearest[i], d);
    nearest[j] = std::min(nearest[j], d);
  });
  double s = 0.0, s2 = 0.0;
  for (double d : nearest) {
    const double v = std::min(d, 6 * r) / r;
    s += v;
    s2 += v * v;
  }
  const double n = static_cast<double>(nearest.size());
  const double mean = s / n, cv = std::sqrt(s2 / n - mean * mean) / mean;
  EXPECT_GE(mean, 1.8);
  EXPECT_LE(mean, 2.0);
  EXPECT_LT(cv, 0.08);

  // Same seed on 1 thread: bitwise the same.
  const Relaxed one = SeedAndRelax(Dfn128Faces(), 0.06, 1);
  EXPECT_EQ(one.report.steps, run.report.steps);
  EXPECT_EQ(one.p.x, run.p.x);
  EXPECT_EQ(one.p.y, run.p.y);
  EXPECT_EQ(one.p.z, run.p.z);
}

TEST(Relaxation, OneAndTwoThreadsBitwiseEqualDifferentSeedsDiffer) {
  const Relaxed a = SeedAndRelax(ThreeOrthogonalFaces(), 0.1, 1);
  const Relaxed b = SeedAndRelax(ThreeOrthogonalFaces(), 0.1, 2);
  EXPECT_EQ(a.report.steps, b.report.steps);
  ExpectSamePositions(a, b);
  Relaxed c;
  c.faces = ThreeOrthogonalFaces();
  SeedOptions so;
  so.radius = 0.1;
  so.seed = 7;
  SeedReport sr;
  c.p = SeedParticles(c.faces, so, sr);
  RelaxParticles(c.faces, c.p, RelaxOptions{});
  ASSERT_EQ(c.p.Size(), a.p.Size());
  EXPECT_NE(c.p.x, a.p.x);
}

TEST(Relaxation, FixedParticlesNeverMove) {
  std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  SeedOptions so;
  so.radius = 0.1;
  SeedReport sr;
  Particles p = SeedParticles(faces, so, sr);
  for (std::size_t i = 0; i < p.Size(); i += 7) p.fixed[i] = 1;
  const Particles before = p;
  RelaxOptions ro;
  ro.run.maxSteps = 50;
  RelaxParticles(faces, p, ro);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (p.fixed[i]) {
      EXPECT_EQ(p.Position(i), before.Position(i));
    } else if (p.Position(i) != before.Position(i)) {
      ++moved;
    }
  }
  EXPECT_GT(moved, 0u);
}

TEST(Relaxation, AbortStopsWithinOneCheckInterval) {
  std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  SeedOptions so;
  so.radius = 0.1;
  SeedReport sr;
  Particles p = SeedParticles(faces, so, sr);
  RelaxOptions ro;
  ro.run.checkInterval = 10;
  int calls = 0;
  const RelaxReport rep = RelaxParticles(faces, p, ro, [&](double fraction, double overlap) {
    ++calls;
    EXPECT_GT(fraction, 0.0);
    EXPECT_GT(overlap, 0.2);  // still unconverged at step 10
    return false;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(rep.aborted);
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.steps, 10);
  EXPECT_NEAR(MaxOverlap(p), rep.maxOverlap, 1e-12);
}

TEST(Relaxation, StepLimitIsReported) {
  std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  SeedOptions so;
  so.radius = 0.1;
  SeedReport sr;
  Particles p = SeedParticles(faces, so, sr);
  RelaxOptions ro;
  ro.run.maxSteps = 5;
  const RelaxReport rep = RelaxParticles(faces, p, ro);
  EXPECT_EQ(rep.steps, 5);
  EXPECT_TRUE(rep.stepLimitReached);
  EXPECT_FALSE(rep.converged);
}

namespace {

// Seeding and relaxation as MeshNetwork's Paper method does them (FIRE, lattice start,
// separated chord rows, plane kept inside E14, normal turn bounded).
Relaxed SeedAndRelaxPaperMethod(std::vector<PlanarPolygon> faces, double r, int threads,
                                RelaxOptions ro = PaperMethodRelaxOptions()) {
  Relaxed out;
  out.faces = std::move(faces);
  SeedReport sr;
  out.initial = SeedParticles(out.faces, PaperMethodSeedOptions(r, 1, threads), sr);
  out.p = out.initial;
  ro.run.threads = threads;
  out.report = RelaxParticles(out.faces, out.p, ro);
  return out;
}

}  // namespace

TEST(Relaxation, PaperMethodOptionsConvergeKeepTheGapAndAreThreadIndependent) {
  const Relaxed two = SeedAndRelaxPaperMethod(test::SplitTwoJoints(), 0.1, 0);
  CheckInvariants(two);
  double closest = 1e300;
  ForPairsCloser(two.p, 4 * two.p.radius, [&](std::size_t i, std::size_t j, double d) {
    if (two.p.face[i] != two.p.face[j]) closest = std::min(closest, d);
  });
  EXPECT_GE(closest, 1.5 * two.p.radius);

  const Relaxed a = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 1);
  const Relaxed b = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 2);
  CheckInvariants(a);
  EXPECT_GT(a.report.steps, 0);
  EXPECT_EQ(a.report.steps, b.report.steps);
  ExpectSamePositions(a, b);
}

TEST(Relaxation, FirePerFaceIsThreadIndependentToo) {
  RelaxOptions ro = PaperMethodRelaxOptions();
  ro.integrator.fire.perFace = true;
  const Relaxed a = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 1, ro);
  const Relaxed b = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 2, ro);
  CheckInvariants(a);
  ExpectSamePositions(a, b);
}

namespace {

// Largest distance of the group's particles from their own least-squares plane.
double OffPlane(const Particles& p, const std::vector<int>& faceGroup, int group) {
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < p.Size(); ++i)
    if (faceGroup[static_cast<std::size_t>(p.face[i])] == group) pts.push_back(p.Position(i));
  const auto [mean, n] = FitPlane(pts);
  double worst = 0.0;
  for (const Vec3& q : pts) worst = std::max(worst, std::abs((q - mean).dot(n)));
  return worst;
}

}  // namespace

// RelaxOptions::Plane::group: the split faces of one joint share one E16 plane, so after relaxing
// every particle of a joint lies on one plane; the same on 1 and 2 threads.
TEST(Relaxation, PlaneGroupKeepsTheFacesOfAJointOnOnePlane) {
  const std::vector<int> jointOfFace = {0, 0, 0, 0, 1, 1, 2};  // three_orthogonal's split
  RelaxOptions ro = PaperMethodRelaxOptions();
  ro.plane.group = jointOfFace;
  const Relaxed a = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 1, ro);
  const Relaxed b = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 2, ro);
  CheckInvariants(a);
  for (int g = 0; g < 3; ++g) EXPECT_LT(OffPlane(a.p, jointOfFace, g), 1e-12 * 4.0) << "joint " << g;
  ExpectSamePositions(a, b);

  Particles p = a.initial;
  RelaxOptions wrong = PaperMethodRelaxOptions();
  wrong.plane.group = {0, 0, 1};  // 3 entries for 7 faces
  EXPECT_THROW(RelaxParticles(ThreeOrthogonalFaces(), p, wrong), JointMeshError);
}

// RelaxOptions::Speed::sleepingFaces: the faces without a hot contact stop moving; the run still
// converges with every invariant, the reported max overlap is the exact one of the returned state
// (independent pair search, in CheckInvariants), something did sleep, and 1 and 2 threads agree.
TEST(Relaxation, SleepingFacesConvergeExactlyAndAreThreadIndependent) {
  // dfn128's 128 whole joints: many faces, hot spots where they cross.
  RelaxOptions ro = PaperMethodRelaxOptions();
  ro.speed.sleepingFaces = true;
  const Relaxed a = SeedAndRelaxPaperMethod(Dfn128Faces(), 0.06, 1, ro);
  const Relaxed b = SeedAndRelaxPaperMethod(Dfn128Faces(), 0.06, 2, ro);
  CheckInvariants(a);
  const double all = static_cast<double>(a.p.Size()) * a.report.steps;
  EXPECT_GT(a.report.awakeParticleSteps, 0.0);
  EXPECT_LT(a.report.awakeParticleSteps, all);
  EXPECT_EQ(a.report.steps, b.report.steps);
  EXPECT_EQ(a.report.awakeParticleSteps, b.report.awakeParticleSteps);
  ExpectSamePositions(a, b);

  // Without sleeping every particle is integrated at every step.
  ro.speed.sleepingFaces = false;
  ro.plane.group = {0, 0, 0, 0, 1, 1, 2};
  const Relaxed c = SeedAndRelaxPaperMethod(ThreeOrthogonalFaces(), 0.1, 1, ro);
  EXPECT_EQ(c.report.awakeParticleSteps, static_cast<double>(c.p.Size()) * c.report.steps);
}
