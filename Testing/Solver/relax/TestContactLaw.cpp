// SPDX-License-Identifier: GPL-3.0-or-later
// The contact law (E6-E8) against forces computed by hand: overlap, spring, damping with the
// relative normal velocity, the fixed-pair rule and the coincident-centre direction.

#include "relax/ContactLaw.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace jointmesh::detail;

namespace {

// Particles at the given positions and velocities, in place (no second buffer needed).
RelaxState Cloud(const std::vector<Xyz>& x, const std::vector<Xyz>& v, std::vector<int> face) {
  RelaxState st;
  st.n = x.size();
  st.inPlace = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    st.x.push_back(x[i].x);
    st.y.push_back(x[i].y);
    st.z.push_back(x[i].z);
    st.vx.push_back(v[i].x);
    st.vy.push_back(v[i].y);
    st.vz.push_back(v[i].z);
  }
  st.face = std::move(face);
  st.fixed.assign(st.n, 0);
  return st;
}

FaceState Face(Xyz centre, Xyz u) {
  FaceState f{};
  f.centre[0] = centre.x;
  f.centre[1] = centre.y;
  f.centre[2] = centre.z;
  f.u[0] = u.x;
  f.u[1] = u.y;
  f.u[2] = u.z;
  return f;
}

// r = 0.5 (contact at 1), k_n = 2, c_n = 0.5.
ContactLaw Law(double cn = 0.5) { return ContactLaw{2.0, cn, 1.0, 1.0, 1e-9 * 0.5}; }

}  // namespace

TEST(ContactLaw, TwoParticleSpringAndDampingByHand) {
  // j sits 0.8 from i along n = (0.6, 0.8, 0): overlap delta = 1 - 0.8 = 0.2. A third particle,
  // 1.05 away, is listed (cutoff 1.5) but not in contact.
  RelaxState st = Cloud({{0, 0, 0}, {0.48, 0.64, 0}, {0, 0, 1.05}},
                        {{0.1, 0.2, 0.3}, {-0.1, 0.4, -0.5}, {5, 5, 5}}, {0, 0, 0});
  NeighbourList list;
  list.Build(st.x.data(), st.y.data(), st.z.data(), st.n, 1.5, 1);
  ASSERT_EQ(list.Start()[1] - list.Start()[0], 2);
  const FaceState faces[1] = {Face({0, 0, 0}, {1, 0, 0})};
  ContactScratch scratch;
  scratch.Resize(list.Longest());
  const StateView s = st.View();

  // (v_j - v_i) . n = (-0.2, 0.2, -0.8) . (0.6, 0.8, 0) = 0.04;
  // f = -k_n delta + c_n vrel = -0.4 + 0.02 = -0.38 along n, on i.
  const ContactSum on0 = ContactForce(Law(), s, faces, list, 0, scratch);
  EXPECT_NEAR(on0.fx, -0.38 * 0.6, 1e-12);
  EXPECT_NEAR(on0.fy, -0.38 * 0.8, 1e-12);
  EXPECT_NEAR(on0.fz, 0.0, 1e-12);
  EXPECT_NEAR(on0.maxDelta, 0.2, 1e-12);
  // On j: n reversed, the same relative normal velocity: the opposite force.
  const ContactSum on1 = ContactForce(Law(), s, faces, list, 1, scratch);
  EXPECT_NEAR(on1.fx, 0.38 * 0.6, 1e-12);
  EXPECT_NEAR(on1.fy, 0.38 * 0.8, 1e-12);
  // The third particle touches nobody: no force, no overlap (its velocity is irrelevant).
  const ContactSum on2 = ContactForce(Law(), s, faces, list, 2, scratch);
  EXPECT_EQ(on2.fx, 0.0);
  EXPECT_EQ(on2.fy, 0.0);
  EXPECT_EQ(on2.fz, 0.0);
  EXPECT_EQ(on2.maxDelta, 0.0);

  // Without damping only the spring: -k_n delta = -0.4 along n.
  const ContactSum spring = ContactForce(Law(0.0), s, faces, list, 0, scratch);
  EXPECT_NEAR(spring.fx, -0.4 * 0.6, 1e-12);
  EXPECT_NEAR(spring.fy, -0.4 * 0.8, 1e-12);

  // A pair of two fixed particles still pushes but is left out of the overlap.
  st.fixed[0] = st.fixed[1] = 1;
  const ContactSum fixedPair = ContactForce(Law(), st.View(), faces, list, 0, scratch);
  EXPECT_NEAR(fixedPair.fx, -0.38 * 0.6, 1e-12);
  EXPECT_EQ(fixedPair.maxDelta, 0.0);
}

TEST(ContactLaw, CoincidentCentresPushAlongTheFaceCentroids) {
  // Two particles at one point on faces whose centroids lie along +z from face 0 to face 1: the
  // full overlap 2r = 1 pushes them apart along that line, antisymmetrically.
  RelaxState st = Cloud({{1, 1, 1}, {1, 1, 1}}, {{0, 0, 0}, {0, 0, 0}}, {0, 1});
  NeighbourList list;
  list.Build(st.x.data(), st.y.data(), st.z.data(), st.n, 1.5, 1);
  const FaceState faces[2] = {Face({0, 0, 0}, {1, 0, 0}), Face({0, 0, 3}, {0, 1, 0})};
  ContactScratch scratch;
  scratch.Resize(list.Longest());
  const ContactSum on0 = ContactForce(Law(), st.View(), faces, list, 0, scratch);
  const ContactSum on1 = ContactForce(Law(), st.View(), faces, list, 1, scratch);
  EXPECT_NEAR(on0.fz, -2.0, 1e-12);  // -k_n * 1 along +z
  EXPECT_NEAR(on1.fz, 2.0, 1e-12);
  EXPECT_EQ(on0.fx, 0.0);
  EXPECT_NEAR(on0.maxDelta, 1.0, 1e-12);

  // Same centroid as well (two faces of one plane): the lower face's u axis, signed by index.
  const FaceState same[2] = {Face({0, 0, 0}, {1, 0, 0}), Face({0, 0, 0}, {0, 1, 0})};
  EXPECT_NEAR(ContactForce(Law(), st.View(), same, list, 0, scratch).fx, -2.0, 1e-12);
  EXPECT_NEAR(ContactForce(Law(), st.View(), same, list, 1, scratch).fx, 2.0, 1e-12);
}

TEST(ContactLaw, UndampedVectorLoopIsBitIdenticalToOneContactAtATime) {
  // A jammed cloud (spacing 0.3 with contact distance 1: dozens of contacts each, odd and even
  // counts, so the vector loop's remainder runs too), two fixed particles. The undamped law's
  // vector loop must give the forces of the plain loop below bit for bit (same terms, same
  // order), and the largest overlap the max over the pairs that count.
  std::vector<Xyz> x, v;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 3; ++c) {
        const double jitter = 0.01 * ((a * 7 + b * 3 + c * 5) % 11);
        x.push_back({0.3 * a + jitter, 0.3 * b - 0.5 * jitter, 0.3 * c + 0.25 * jitter});
        v.push_back({0, 0, 0});
      }
  RelaxState st = Cloud(x, v, std::vector<int>(x.size(), 0));
  st.fixed[3] = st.fixed[4] = 1;
  NeighbourList list;
  list.Build(st.x.data(), st.y.data(), st.z.data(), st.n, 1.5, 1);
  const FaceState faces[1] = {Face({0, 0, 0}, {1, 0, 0})};
  ContactScratch scratch;
  scratch.Resize(list.Longest());
  const StateView s = st.View();
  const ContactLaw law = Law(0.0);
  ASSERT_FALSE(law.damping());
  int withContacts = 0;
  for (int i = 0; i < static_cast<int>(st.n); ++i) {
    double fx = 0.0, fy = 0.0, fz = 0.0, maxDelta = 0.0;
    for (int k = list.Start()[i]; k < list.Start()[i + 1]; ++k) {
      const int j = list.Index()[k];
      const double dx = st.x[j] - st.x[i], dy = st.y[j] - st.y[i], dz = st.z[j] - st.z[i];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (!(d2 < law.diam2)) continue;
      const double d = std::sqrt(d2), inv = 1.0 / d;
      const double f = -law.kn * (law.diam - d);
      fx += f * (dx * inv);
      fy += f * (dy * inv);
      fz += f * (dz * inv);
      if (!(st.fixed[i] && st.fixed[j])) maxDelta = std::max(maxDelta, law.diam - d);
      ++withContacts;
    }
    const ContactSum got = ContactForce(law, s, faces, list, i, scratch);
    EXPECT_EQ(got.fx, fx) << i;
    EXPECT_EQ(got.fy, fy) << i;
    EXPECT_EQ(got.fz, fz) << i;
    EXPECT_EQ(got.maxDelta, maxDelta) << i;
  }
  EXPECT_GT(withContacts, 60 * 20);  // the cloud is jammed: the loops really ran
}
