// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 17: a pencil of joints through one line (24 rectangles through the z axis, 7.5 degrees
// apart, or 6 of them 30 degrees apart) made the paper's splitting stop with
// "splitting joint N does not terminate": the chord along the common line, once a boundary edge
// of the split pieces, was found again (by rounding) and split off zero-area slivers for ever.
// Every joint through the line is cut into two halves by it: 2 faces per joint, total area kept.
// Two pencils of 3 through parallel lines that cut each other: area kept, both methods mesh all 6.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/paper/SplitPaper.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

JointNetwork Pencil(int n, const Vec3& at, int firstId) {
  JointNetwork net;
  for (int i = 0; i < n; ++i) {
    const double a = kPi * i / n;
    const Vec3 d(std::cos(a), std::sin(a), 0.0);
    Joint j;
    j.id = firstId + i;
    j.vertices = {at - d + Vec3(0, 0, -1), at + d + Vec3(0, 0, -1), at + d + Vec3(0, 0, 1),
                  at - d + Vec3(0, 0, 1)};
    net.joints.push_back(j);
  }
  return net;
}

TEST(SplitPencil, TwentyFourOrSixJointsThroughOneLineSplitInHalves) {
  for (int n : {24, 6}) {
    SCOPED_TRACE(n);
    const NetworkGeometry g = PrepareNetwork(Pencil(n, Vec3::Zero(), 0), {});
    const SplitResult s = SplitPaper(g, {});
    // Every joint but the last is cut in two halves by the common line (the last, cut by none
    // after it, stays whole).
    EXPECT_EQ(s.faces.size(), 2u * static_cast<std::size_t>(n - 1) + 1u);
    double area = 0.0;
    for (const Face& f : s.faces) area += f.polygon.Area();
    EXPECT_NEAR(area, n * 4.0, 1e-9);
  }
}

TEST(SplitPencil, BothMethodsMeshAPencil) {
  for (Method method : {Method::Paper, Method::Conforming}) {
    MeshOptions o;
    o.method = method;
    o.particleRadius = 0.1;
    o.maximumNumberOfSteps = 20;
    const MeshResult m = MeshNetwork(Pencil(24, Vec3::Zero(), 0), o);
    EXPECT_EQ(m.report.meshedJointIds.size(), 24u);
  }
}

TEST(SplitPencil, SixJointsOnTwoCrossingPencils) {
  // Two pencils of 3 joints through parallel lines 0.8 apart: the pencils also cut each other,
  // so the common lines are met again by the other pencil's cuts.
  JointNetwork net = Pencil(3, Vec3::Zero(), 0);
  for (const Joint& j : Pencil(3, Vec3(0.0, 0.8, 0.0), 3).joints) net.joints.push_back(j);
  const NetworkGeometry g = PrepareNetwork(net, {});
  const SplitResult s = SplitPaper(g, {});
  double area = 0.0;
  for (const Face& f : s.faces) area += f.polygon.Area();
  EXPECT_NEAR(area, 6 * 4.0, 1e-9);
  EXPECT_GT(s.faces.size(), 6u);
  for (Method method : {Method::Paper, Method::Conforming}) {
    MeshOptions o;
    o.method = method;
    o.particleRadius = 0.1;
    o.maximumNumberOfSteps = 20;
    const MeshResult m = MeshNetwork(net, o);
    EXPECT_EQ(m.report.meshedJointIds.size(), 6u);
  }
}

}  // namespace
}  // namespace jointmesh
