// SPDX-License-Identifier: GPL-3.0-or-later
// The size of MeshVolume's tetrahedra inside the box: one square joint z = 0 (3 x 3, spacing
// 2r = 0.2) in the box [-2, 2]^3. The tetrahedra above and below the joint, in shells of |z| (the
// distance to the joint's plane), have a mean edge length near the joint's spacing in the first
// shell, growing shell by shell; a larger gradation grows faster (fewer tetrahedra); without the
// interior size field (gradeInside off) TetGen's own refinement is used.
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/volume/MeshVolume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace jointmesh {
namespace {

const double kShells[] = {0.0, 0.25, 0.75, 1.25, 2.0};  // shell s: kShells[s] <= |z| < kShells[s + 1]

MeshResult OneJoint(const Box& box) {
  JointNetwork net;
  Joint j;
  j.id = 1;
  j.vertices = {Vec3(-1.5, -1.5, 0), Vec3(1.5, -1.5, 0), Vec3(1.5, 1.5, 0), Vec3(-1.5, 1.5, 0)};
  net.joints.push_back(j);
  MeshOptions mo;
  mo.method = Method::Conforming;
  mo.particleRadius = 0.1;
  mo.geometry.clipToDomain = true;
  mo.geometry.domain = box;
  return MeshNetwork(net, mo);
}

/// Mean edge length of the tetrahedra whose centroid is over the joint (|x|, |y| < 1.5), per shell.
std::array<double, 4> ShellMeans(const VolumeMesh& v) {
  std::array<double, 4> sum{}, count{};
  for (const auto& t : v.tets) {
    Vec3 c = Vec3::Zero();
    for (int n : t) c += v.nodes[static_cast<std::size_t>(n)] / 4.0;
    if (std::abs(c.x()) >= 1.5 || std::abs(c.y()) >= 1.5) continue;
    for (std::size_t s = 0; s < 4; ++s) {
      if (std::abs(c.z()) < kShells[s] || std::abs(c.z()) >= kShells[s + 1]) continue;
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b) {
          sum[s] +=
              (v.nodes[static_cast<std::size_t>(t[a])] - v.nodes[static_cast<std::size_t>(t[b])]).norm();
          count[s] += 1;
        }
    }
  }
  for (std::size_t s = 0; s < 4; ++s) sum[s] = count[s] > 0 ? sum[s] / count[s] : 0.0;
  return sum;
}

VolumeMesh Mesh(const MeshResult& joints, const Box& box, double gradation, bool inside) {
  VolumeOptions o;
  o.gradation = gradation;
  o.maximumSize = 1.5;
  o.gradeInside = inside;
  const VolumeMesh v = MeshVolume(joints, box, o);
  const auto m = ShellMeans(v);
  std::printf(
      "gradation %.2f, inside %d: %zu tetrahedra, good %.5f, mean edge per shell |z| < 0.25 %.3f, "
      "< 0.75 %.3f, < 1.25 %.3f, < 2 %.3f\n",
      gradation, inside ? 1 : 0, v.tets.size(), v.report.fractionGood, m[0], m[1], m[2], m[3]);
  return v;
}

TEST(VolumeGradation, TheTetrahedraGrowAwayFromTheJoint) {
  Box box;
  box.lo = Vec3(-2, -2, -2);
  box.hi = Vec3(2, 2, 2);
  const MeshResult joints = OneJoint(box);
  ASSERT_GT(joints.triangles.size(), 100u);
  const VolumeMesh slow = Mesh(joints, box, 0.3, true);
  const VolumeMesh fast = Mesh(joints, box, 1.0, true);
  const auto a = ShellMeans(slow), b = ShellMeans(fast);
  // Next to the joint: the joint's spacing (0.2), within a factor 1.6.
  for (const auto& m : {a, b}) {
    EXPECT_GT(m[0], 0.2 / 1.6);
    EXPECT_LT(m[0], 0.2 * 1.6);
    for (std::size_t s = 1; s < 4; ++s) EXPECT_GT(m[s], 1.15 * m[s - 1]) << "shell " << s;
  }
  // The larger gradation: larger tetrahedra away from the joint, fewer of them.
  EXPECT_GT(b[3], 1.2 * a[3]);
  EXPECT_LT(fast.tets.size(), slow.tets.size());
  // Every joint triangle still a face of two tetrahedra.
  EXPECT_EQ(slow.report.jointTrianglesLost, 0u);
  EXPECT_EQ(fast.report.jointTrianglesLost, 0u);
  Mesh(joints, box, 0.3, false);  // TetGen's own grading, for the figures
}

}  // namespace
}  // namespace jointmesh
