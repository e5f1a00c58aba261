// SPDX-License-Identifier: GPL-3.0-or-later
// Sleeping faces: a hot face (a contact above the criterion) keeps the faces touching it and
// their plane groups awake while a far balanced face sleeps (next = current, at rest); a face
// that wakes without a neighbour list asks for a rebuild.

#include "relax/SleepingFaces.h"

#include <gtest/gtest.h>

#include <vector>

using namespace jointmesh::detail;

namespace {

constexpr double kR = 0.1;  // contact at 0.2, criterion 0.2 r = 0.02

// Four faces of one or two particles each, in the working order (faces contiguous):
//   A (face 0): two particles 0.1 apart, overlap 0.1 = 1 r: hot.
//   B (face 1): one particle 0.19 from A's second one, overlap 0.01 = 0.1 r: touches A.
//   C (face 2): two particles 10 away, not in contact: balanced and far.
//   D (face 3): one particle 20 away, in B's plane group.
struct Case {
  RelaxState st;
  FaceLayout layout;
  NeighbourList list;
  std::vector<double> chunkMax;
};

Case MakeCase() {
  Case c;
  RelaxState& st = c.st;
  st.x = {0.0, 0.1, 0.29, 10.0, 10.25, 20.0};
  st.n = st.x.size();
  st.y.assign(st.n, 0.0);
  st.z.assign(st.n, 0.0);
  st.vx.assign(st.n, 0.5);
  st.vy.assign(st.n, -0.5);
  st.vz.assign(st.n, 0.25);
  for (auto* v : {&st.xn, &st.yn, &st.zn, &st.vxn, &st.vyn, &st.vzn}) v->assign(st.n, 7.0);  // stale
  st.face = {0, 0, 1, 2, 2, 3};
  st.fixed.assign(st.n, 0);
  FaceLayout& L = c.layout;
  L.chunks = {{0, 2, 0}, {2, 3, 1}, {3, 5, 2}, {5, 6, 3}};
  L.faces.resize(4);
  for (int f = 0; f < 4; ++f) {
    L.faces[static_cast<std::size_t>(f)].firstChunk = f;
    L.faces[static_cast<std::size_t>(f)].endChunk = f + 1;
  }
  L.groups = {{0}, {1, 3}, {2}};
  L.groupOf = {0, 1, 2, 1};
  c.list.Build(st.x.data(), st.y.data(), st.z.data(), st.n, 3.5 * kR, 1);
  // Each chunk's largest overlap, as the gather measures it.
  c.chunkMax = {0.1, 0.01, 0.0, 0.0};
  return c;
}

}  // namespace

TEST(SleepingFaces, HotFaceKeepsItsNeighboursAwakeWhileAFarBalancedFaceSleeps) {
  Case c = MakeCase();
  SleepingFaces sleeping(4);
  EXPECT_FALSE(sleeping.Started());
  EXPECT_EQ(sleeping.Listed(c.st), nullptr);  // before sleeping starts every particle is listed
  sleeping.Update(c.layout, c.chunkMax, c.list, 0.2 * kR, 4 * kR * kR, c.st);
  EXPECT_TRUE(sleeping.Started());
  // A hot, B touches A, D shares B's plane: awake. C sleeps.
  EXPECT_EQ(sleeping.Awake(), (std::vector<char>{1, 1, 0, 1}));
  for (std::size_t i : {3u, 4u}) {
    EXPECT_EQ(c.st.xn[i], c.st.x[i]) << i;  // next = current
    EXPECT_EQ(c.st.yn[i], 0.0);
    EXPECT_EQ(c.st.vx[i], 0.0);  // at rest, now and next
    EXPECT_EQ(c.st.vz[i], 0.0);
    EXPECT_EQ(c.st.vxn[i], 0.0);
  }
  for (std::size_t i : {0u, 1u, 2u, 5u}) {
    EXPECT_EQ(c.st.xn[i], 7.0) << i;  // awake particles untouched
    EXPECT_EQ(c.st.vx[i], 0.5) << i;
  }
  EXPECT_FALSE(sleeping.WakeUp(c.layout));  // nobody is waking
  const char* listed = sleeping.Listed(c.st);
  ASSERT_NE(listed, nullptr);
  EXPECT_EQ(std::vector<char>(listed, listed + 6), (std::vector<char>{1, 1, 1, 0, 0, 1}));
}

TEST(SleepingFaces, AFaceThatTurnsHotWakesAtTheNextStepAndNeedsAList) {
  Case c = MakeCase();
  SleepingFaces sleeping(4);
  sleeping.Update(c.layout, c.chunkMax, c.list, 0.2 * kR, 4 * kR * kR, c.st);
  sleeping.Listed(c.st);  // the list built while C slept
  // Balanced everywhere: every group sleeps.
  c.chunkMax = {0.0, 0.0, 0.0, 0.0};
  sleeping.Update(c.layout, c.chunkMax, c.list, 0.2 * kR, 4 * kR * kR, c.st);
  EXPECT_EQ(sleeping.Awake(), (std::vector<char>{0, 0, 0, 0}));
  // C turns hot (an awake neighbour pushed it): it wakes at the start of the next step, and its
  // particles have no list.
  c.chunkMax[2] = 0.05;
  sleeping.Update(c.layout, c.chunkMax, c.list, 0.2 * kR, 4 * kR * kR, c.st);
  EXPECT_EQ(sleeping.Awake(), (std::vector<char>{0, 0, 0, 0}));
  EXPECT_TRUE(sleeping.WakeUp(c.layout));
  EXPECT_EQ(sleeping.Awake(), (std::vector<char>{0, 0, 1, 0}));
  EXPECT_FALSE(sleeping.WakeUp(c.layout));  // woken once
}
