// SPDX-License-Identifier: GPL-3.0-or-later
// Seeding (E2-E4): counts, boundary placement, interior spacing, reproducibility, fallback.

#include "TestSupport.h"
#include "jointmesh/geometry/Validation.h"
#include "paper/Seeding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace jointmesh;

namespace {

PlanarPolygon Face(const Joint& j) { return test::ValidFace(j); }

// The whole joints of a case as faces.
std::vector<PlanarPolygon> CaseFaces(const std::string& name) {
  std::vector<PlanarPolygon> faces;
  for (const Joint& j : test::LoadCase(name).joints) faces.push_back(Face(j));
  return faces;
}

// Distance from q to the polygon boundary, in plane coordinates, and the arc length of the
// closest boundary point from vertex 0.
double BoundaryDistance(const PlanarPolygon& f, const Vec2& q, double& arc) {
  double best = 1e300, s = 0.0;
  for (std::size_t i = 0; i < f.Size(); ++i) {
    const Vec2 a = f.vertices2d[i], b = f.vertices2d[(i + 1) % f.Size()];
    const double len = (b - a).norm();
    const double t = std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0);
    const double d = (a + t * (b - a) - q).norm();
    if (d < best) {
      best = d;
      arc = s + t * len;
    }
    s += len;
  }
  return best;
}

}  // namespace

TEST(Seeding, E3CountOfTheFourByFourJointIs550) {
  // two_joints' joint B: 4 x 4 in z = 0. E2: ceil(16 / 0.2) = 80; E3: ceil(16 / (pi 0.01) + 40)
  // = ceil(549.30) = 550 (the paper reports 551).
  const JointNetwork net = test::LoadCase("two_joints");
  ASSERT_EQ(net.joints.size(), 2u);
  const PlanarPolygon b = Face(net.joints[1]);
  ASSERT_NEAR(b.Area(), 16.0, 1e-12);
  EXPECT_EQ(BoundaryParticleCount(b, 0.1), 80u);
  EXPECT_EQ(ParticleCount(b, 0.1), 550u);
  // Joint A, 6 x 6: ceil(24 / 0.2) = 120; ceil(36 / (pi 0.01) + 60) = ceil(1205.92) = 1206.
  const PlanarPolygon a = Face(net.joints[0]);
  EXPECT_EQ(BoundaryParticleCount(a, 0.1), 120u);
  EXPECT_EQ(ParticleCount(a, 0.1), 1206u);
}

TEST(Seeding, BoundaryParticlesOnTheBoundaryEvenlySpaced) {
  // A 3 x 1.7 rectangle, tilted: perimeter 9.4, r = 0.1 -> ceil(47) = 47 boundary particles.
  const PlanarPolygon f = Face(test::MakeJoint(1, {0, 0, 0, 3, 0, 1, 3, 1.7, 1, 0, 1.7, 0}));
  const double r = 0.1;
  SeedOptions o;
  o.radius = r;
  SeedReport rep;
  const Particles p = SeedParticles({f}, o, rep);
  const std::size_t nEdge = BoundaryParticleCount(f, r);
  EXPECT_EQ(nEdge, static_cast<std::size_t>(std::ceil(f.Perimeter() / (2 * r) - 1e-9)));
  ASSERT_EQ(rep.boundary, nEdge);
  const double step = f.Perimeter() / static_cast<double>(nEdge);
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (!p.boundary[i]) continue;
    EXPECT_NEAR(f.plane.SignedDistance(p.Position(i)), 0.0, 1e-12);
    double arc = 0.0;
    EXPECT_LT(BoundaryDistance(f, f.plane.Project(p.Position(i)), arc), 1e-12);
    EXPECT_NEAR(arc, step * static_cast<double>(k), 1e-9) << "boundary particle " << k;
    ++k;
  }
  EXPECT_EQ(k, nEdge);
}

TEST(Seeding, InteriorInsideAndAtLeastRminApart) {
  const std::vector<PlanarPolygon> faces = CaseFaces("two_joints");
  SeedOptions o;
  o.radius = 0.1;
  SeedReport rep;
  const Particles p = SeedParticles(faces, o, rep);
  EXPECT_EQ(rep.requested, ParticleCount(faces[0], 0.1) + ParticleCount(faces[1], 0.1));
  EXPECT_EQ(rep.placed, rep.requested);
  EXPECT_EQ(p.Size(), rep.placed);
  EXPECT_EQ(rep.fallbacks, 0u);
  EXPECT_DOUBLE_EQ(rep.minDistanceUsed, 1.3);
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const PlanarPolygon& f = faces[static_cast<std::size_t>(p.face[i])];
    EXPECT_TRUE(f.Contains2d(f.plane.Project(p.Position(i))));
    EXPECT_NEAR(f.plane.SignedDistance(p.Position(i)), 0.0, 1e-12);
    if (p.boundary[i]) continue;
    for (std::size_t j = 0; j < p.Size(); ++j)
      if (j != i && p.face[j] == p.face[i] && (j < i || p.boundary[j])) {
        ASSERT_GE((p.Position(i) - p.Position(j)).norm(), 1.3 * 0.1 * (1 - 1e-12)) << i << " " << j;
      }
  }
}

TEST(Seeding, SameSeedSameParticlesOtherSeedOther) {
  const std::vector<PlanarPolygon> faces = CaseFaces("three_orthogonal");
  SeedOptions o;
  o.radius = 0.1;
  SeedReport r1, r2, r3;
  o.threads = 1;
  const Particles a = SeedParticles(faces, o, r1);
  o.threads = 2;
  const Particles b = SeedParticles(faces, o, r2);
  o.seed = 2;
  const Particles c = SeedParticles(faces, o, r3);
  ASSERT_EQ(a.Size(), b.Size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.face, b.face);
  ASSERT_EQ(a.Size(), c.Size());  // counts do not depend on the seed
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.Size(); ++i)
    if (a.Position(i) != c.Position(i)) ++differ;
  // Boundary particles are deterministic; every interior one moves with the seed.
  EXPECT_EQ(differ, a.Size() - r1.boundary);
}

TEST(Seeding, FallbackLowersRminAndNeverHangs) {
  // r_min = 1.9 r cannot hold the E3 count (random sequential packing jams far below it): the
  // fallback must lower r_min, say so, and still place every particle at >= the r_min it used.
  const PlanarPolygon f = Face(test::MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0}));
  SeedOptions o;
  o.radius = 0.1;
  o.minDistanceFactor = 1.9;
  o.maxTriesPerParticle = 200;
  SeedReport rep;
  const Particles p = SeedParticles({f}, o, rep);
  EXPECT_GT(rep.fallbacks, 0u);
  EXPECT_LT(rep.minDistanceUsed, 1.9);
  EXPECT_FALSE(rep.warnings.empty());
  EXPECT_EQ(rep.placed, ParticleCount(f, 0.1));
  // Each interior particle is at least the final r_min from the earlier ones.
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (p.boundary[i]) continue;
    for (std::size_t j = 0; j < i; ++j) {
      ASSERT_GE((p.Position(i) - p.Position(j)).norm(), rep.minDistanceUsed * 0.1 * (1 - 1e-12));
    }
  }
}

TEST(Seeding, FloorStopsAnImpossibleFace) {
  // A floor above what fits: the face keeps fewer particles, with a warning, and returns.
  const PlanarPolygon f = Face(test::MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  SeedOptions o;
  o.radius = 0.1;
  o.minDistanceFactor = 2.5;
  o.minDistanceFloor = 2.0;
  o.maxTriesPerParticle = 100;
  SeedReport rep;
  const Particles p = SeedParticles({f}, o, rep);
  EXPECT_LT(rep.placed, rep.requested);
  EXPECT_EQ(p.Size(), rep.placed);
  ASSERT_FALSE(rep.warnings.empty());
  EXPECT_NE(rep.warnings.front().message.find("face 0"), std::string::npos);
}

TEST(Seeding, RejectsNonPositiveRadius) {
  SeedReport rep;
  SeedOptions o;
  EXPECT_THROW(SeedParticles({}, o, rep), std::invalid_argument);
}

namespace {

// Nearest-neighbour distance of every interior particle to any other particle of its face.
std::vector<double> InteriorNearest(const Particles& p) {
  std::vector<double> d(p.Size(), 1e300);
  for (std::size_t i = 0; i < p.Size(); ++i)
    for (std::size_t j = 0; j < p.Size(); ++j)
      if (j != i && p.face[j] == p.face[i]) d[i] = std::min(d[i], (p.Position(i) - p.Position(j)).norm());
  std::vector<double> out;
  for (std::size_t i = 0; i < p.Size(); ++i)
    if (!p.boundary[i]) out.push_back(d[i]);
  return out;
}

double Cv(const std::vector<double>& v) {
  double s = 0.0, s2 = 0.0;
  for (double x : v) {
    s += x;
    s2 += x * x;
  }
  const double n = static_cast<double>(v.size()), mean = s / n;
  return std::sqrt(std::max(0.0, s2 / n - mean * mean)) / mean;
}

}  // namespace

TEST(Seeding, JitteredHexagonalKeepsTheCountsRminAndIsALattice) {
  const std::vector<PlanarPolygon> faces = CaseFaces("two_joints");
  SeedOptions o;
  o.radius = 0.1;
  o.interior = SeedOptions::Interior::JitteredHexagonal;
  SeedReport rep;
  const Particles p = SeedParticles(faces, o, rep);
  // E3 is unchanged: 1206 + 550 (the 4 x 4 joint keeps its 550).
  EXPECT_EQ(rep.requested, 1206u + 550u);
  EXPECT_EQ(rep.placed, rep.requested);
  std::size_t onB = 0;
  for (std::size_t i = 0; i < p.Size(); ++i) onB += p.face[i] == 1;
  EXPECT_EQ(onB, 550u);
  EXPECT_EQ(rep.fallbacks, 0u);
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const PlanarPolygon& f = faces[static_cast<std::size_t>(p.face[i])];
    EXPECT_TRUE(f.Contains2d(f.plane.Project(p.Position(i))));
    EXPECT_NEAR(f.plane.SignedDistance(p.Position(i)), 0.0, 1e-12);
  }
  // E4 holds between any two particles of a face, at least one of them interior.
  for (std::size_t i = 0; i < p.Size(); ++i)
    for (std::size_t j = i + 1; j < p.Size(); ++j)
      if (p.face[i] == p.face[j] && !(p.boundary[i] && p.boundary[j])) {
        ASSERT_GE((p.Position(i) - p.Position(j)).norm(), 1.3 * 0.1 * (1 - 1e-12)) << i << " " << j;
      }
  // A lattice: the nearest-neighbour distances of the interior particles are nearly equal
  // (jitter 0.1 r), unlike the paper's random placement.
  const std::vector<double> lattice = InteriorNearest(p);
  o.interior = SeedOptions::Interior::PaperRandom;
  SeedReport repRandom;
  const std::vector<double> random = InteriorNearest(SeedParticles(faces, o, repRandom));
  std::printf("nearest-neighbour CV of the interior: lattice %.4f, random %.4f\n", Cv(lattice), Cv(random));
  EXPECT_LT(Cv(lattice), 0.5 * Cv(random));

  // Reproducible, and the seed matters.
  o.interior = SeedOptions::Interior::JitteredHexagonal;
  SeedReport r2, r3;
  o.threads = 1;
  const Particles again = SeedParticles(faces, o, r2);
  EXPECT_EQ(again.x, p.x);
  EXPECT_EQ(again.y, p.y);
  EXPECT_EQ(again.z, p.z);
  o.seed = 2;
  const Particles other = SeedParticles(faces, o, r3);
  ASSERT_EQ(other.Size(), p.Size());
  EXPECT_NE(other.x, p.x);
}

TEST(Seeding, SharedEdgeOffsetSeparatesTheRowsOfCoplanarNeighboursOnly) {
  // A and B: coplanar squares sharing the edge x = 2 (the two halves of a split joint); C: a
  // perpendicular square on the same line (another joint), which must not count as shared.
  const std::vector<PlanarPolygon> faces = {Face(test::MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0})),
                                            Face(test::MakeJoint(2, {2, 0, 0, 4, 0, 0, 4, 2, 0, 2, 2, 0})),
                                            Face(test::MakeJoint(3, {2, 0, 0, 2, 2, 0, 2, 2, 2, 2, 0, 2}))};
  const double r = 0.1;
  SeedOptions o;
  o.radius = r;
  SeedReport r0, r1;
  const Particles before = SeedParticles(faces, o, r0);
  o.sharedEdgeOffset = 1.0;
  const Particles after = SeedParticles(faces, o, r1);
  ASSERT_EQ(after.Size(), before.Size());
  EXPECT_EQ(r1.placed, r1.requested);
  std::size_t onLine[3] = {0, 0, 0}, moved[3] = {0, 0, 0};
  for (std::size_t i = 0; i < before.Size(); ++i) {
    if (!before.boundary[i]) continue;
    const int f = before.face[i];
    const Vec3 b = before.Position(i), a = after.Position(i);
    const bool line = std::abs(b.x() - 2.0) < 1e-12 && std::abs(b.z()) < 1e-12;
    if (line) ++onLine[f];
    if ((a - b).norm() > 1e-12) {
      ++moved[f];
      // Moved by exactly r, across the line, into its own face.
      EXPECT_TRUE(line) << "face " << f;
      EXPECT_NEAR((a - b).norm(), r, 1e-12);
      EXPECT_NEAR(std::abs(a.x() - 2.0), r, 1e-12);
      EXPECT_NEAR(a.z(), 0.0, 1e-12);
      EXPECT_TRUE(
          faces[static_cast<std::size_t>(f)].Contains2d(faces[static_cast<std::size_t>(f)].plane.Project(a)));
    }
  }
  EXPECT_GT(onLine[0], 0u);
  EXPECT_EQ(moved[0], onLine[0]);
  EXPECT_EQ(moved[1], onLine[1]);
  EXPECT_GT(onLine[2], 0u);
  EXPECT_EQ(moved[2], 0u);  // C is not coplanar with A or B
}

TEST(Seeding, CrossFaceDistanceKeepsInteriorsAwayFromOtherFacesBoundaries) {
  const std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  const double r = 0.1;
  SeedOptions o;
  o.radius = r;
  o.crossFaceDistance = 1.8;
  SeedReport rep;
  const Particles p = SeedParticles(faces, o, rep);
  EXPECT_EQ(rep.placed, rep.requested);
  double closest = 1e300;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (p.boundary[i]) continue;
    for (std::size_t j = 0; j < p.Size(); ++j)
      if (p.boundary[j] && p.face[j] != p.face[i])
        closest = std::min(closest, (p.Position(i) - p.Position(j)).norm());
  }
  EXPECT_GE(closest, 1.8 * r * (1 - 1e-12));
  // Without the option, B's interior reaches the chord (closer than 1.8 r).
  o.crossFaceDistance = 0.0;
  SeedReport rep0;
  const Particles q = SeedParticles(faces, o, rep0);
  double closest0 = 1e300;
  for (std::size_t i = 0; i < q.Size(); ++i) {
    if (q.boundary[i]) continue;
    for (std::size_t j = 0; j < q.Size(); ++j)
      if (q.boundary[j] && q.face[j] != q.face[i])
        closest0 = std::min(closest0, (q.Position(i) - q.Position(j)).norm());
  }
  EXPECT_LT(closest0, 1.8 * r);
}

TEST(Seeding, CrossFaceDistanceGivesWayToTheCount) {
  // The same split with a cross-face distance (3 units) that leaves joint B almost no room: the
  // fallback shrinks it with r_min, so E3's count still holds, and the face says so.
  const std::vector<PlanarPolygon> faces = test::SplitTwoJoints();
  SeedOptions o;
  o.radius = 0.1;
  o.crossFaceDistance = 30.0;
  SeedReport rep;
  const Particles p = SeedParticles(faces, o, rep);
  EXPECT_EQ(rep.placed, rep.requested);
  EXPECT_EQ(p.Size(), rep.requested);
  bool named = false;
  for (const Diagnostic& d : rep.warnings) named = named || d.message.rfind("face 2: r_min lowered", 0) == 0;
  EXPECT_TRUE(named);
}
