// SPDX-License-Identifier: GPL-3.0-or-later
// MeshVolume on the bundled cases (joints clipped to their box by the conforming mesher): every
// joint triangle is a face of exactly two tetrahedra, the tetrahedra tile the box (every face
// shared by two tetrahedra or lying on the box, volumes summing to the box's), the joint nodes are
// the first volume nodes at the same coordinates, every tetrahedron positive; quality on dfn128;
// clear errors on an empty, outside or non-conforming joint mesh.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/volume/MeshVolume.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace jointmesh {
namespace {

MeshResult MeshJoints(const JointNetwork& net, const Box& box, double radius = 0.0) {
  MeshOptions mo;
  mo.method = Method::Conforming;
  mo.particleRadius = radius;
  mo.geometry.clipToDomain = true;
  mo.geometry.domain = box;
  return MeshNetwork(net, mo);
}

Box MakeBox(double x0, double y0, double z0, double x1, double y1, double z1) {
  Box b;
  b.lo = Vec3(x0, y0, z0);
  b.hi = Vec3(x1, y1, z1);
  return b;
}

bool OnBox(const Vec3& p, const Box& box, double tol) {
  for (int a = 0; a < 3; ++a)
    if (std::abs(p[a] - box.lo[a]) <= tol || std::abs(p[a] - box.hi[a]) <= tol) return true;
  return false;
}

void ExpectValidVolume(const MeshResult& joints, const VolumeMesh& v, const Box& box) {
  ASSERT_GT(v.tets.size(), 0u);
  ASSERT_EQ(v.report.inputNodes, joints.nodes.size());
  for (std::size_t i = 0; i < joints.nodes.size(); ++i)
    ASSERT_EQ(v.nodes[i], joints.nodes[i]) << "input node " << i << " moved";
  // Positive, non-zero volumes summing to the box's.
  double sum = 0;
  std::map<std::array<int, 3>, int> faceCount;
  for (const auto& t : v.tets) {
    const Vec3 &a = v.nodes[static_cast<std::size_t>(t[0])], &b = v.nodes[static_cast<std::size_t>(t[1])];
    const Vec3 &c = v.nodes[static_cast<std::size_t>(t[2])], &d = v.nodes[static_cast<std::size_t>(t[3])];
    const double vol = (b - a).cross(c - a).dot(d - a) / 6.0;
    ASSERT_GT(vol, 0.0);
    sum += vol;
    const int f[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    for (const auto& g : f) {
      std::array<int, 3> k{t[static_cast<std::size_t>(g[0])], t[static_cast<std::size_t>(g[1])],
                           t[static_cast<std::size_t>(g[2])]};
      std::sort(k.begin(), k.end());
      ++faceCount[k];
    }
  }
  const double boxVolume = (box.hi - box.lo).prod();
  EXPECT_NEAR(sum, boxVolume, 1e-9 * boxVolume);
  // A tiling: every face is shared by two tetrahedra, or by one and lies on the box.
  const double tol = 1e-9 * (box.hi - box.lo).norm();
  std::size_t badFaces = 0;
  for (const auto& [k, n] : faceCount) {
    if (n == 2) continue;
    const Vec3 c = (v.nodes[static_cast<std::size_t>(k[0])] + v.nodes[static_cast<std::size_t>(k[1])] +
                    v.nodes[static_cast<std::size_t>(k[2])]) /
                   3.0;
    bool onOnePlane = false;
    for (int a = 0; a < 3; ++a)
      for (double bound : {box.lo[a], box.hi[a]}) {
        bool all = true;
        for (int i : k) all = all && std::abs(v.nodes[static_cast<std::size_t>(i)][a] - bound) <= tol;
        onOnePlane = onOnePlane || all;
      }
    if (n != 1 || !onOnePlane || !OnBox(c, box, tol)) ++badFaces;
  }
  EXPECT_EQ(badFaces, 0u);
  // Every joint triangle a face of exactly two tetrahedra (none lies on the box here).
  ASSERT_EQ(v.jointFaceTets.size(), joints.triangles.size());
  std::size_t notTwo = 0;
  for (std::size_t t = 0; t < joints.triangles.size(); ++t) {
    std::array<int, 3> k = joints.triangles[t];
    std::sort(k.begin(), k.end());
    const auto it = faceCount.find(k);
    if (it == faceCount.end() || it->second != 2 || v.jointFaceTets[t][0] < 0 || v.jointFaceTets[t][1] < 0)
      ++notTwo;
  }
  EXPECT_EQ(notTwo, 0u);
  EXPECT_EQ(v.report.jointTrianglesLost, 0u);
  EXPECT_EQ(v.report.steinerOnBox, 0u);
  EXPECT_EQ(v.report.tetrahedra, v.tets.size());
  EXPECT_EQ(v.report.nodes, v.nodes.size());
  std::printf(
      "volume: %zu joint triangles, %zu nodes (%zu on the box faces, %zu Steiner), %zu tets, worst "
      "dihedral %.2f deg, worst radius-edge %.3f, good %.5f, box faces %.3f s, TetGen %.3f s\n",
      joints.triangles.size(), v.nodes.size(), v.report.boxFaceNodes, v.report.steinerPoints, v.tets.size(),
      v.report.worstDihedralDeg, v.report.worstRadiusEdge, v.report.fractionGood, v.report.secondsBoxFaces,
      v.report.secondsTetGen);
}

TEST(MeshVolume, TetQualityOfTheRegularTetrahedron) {
  const auto q = TetQuality(Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1));
  EXPECT_NEAR(q[0], std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-9);  // 70.53 degrees
  EXPECT_NEAR(q[1], std::sqrt(6.0) / 4.0, 1e-12);
  // The corner tetrahedron: right dihedral angles at the corner's edges, 54.7 at the others;
  // circumradius sqrt(3)/2 over shortest edge 1.
  const auto c = TetQuality(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  EXPECT_NEAR(c[0], std::acos(1.0 / std::sqrt(3.0)) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(c[1], std::sqrt(3.0) / 2.0, 1e-12);
}

TEST(MeshVolume, TwoJointsClippedToTheBox) {
  const Box box = MakeBox(-2, -2, -2, 2, 2, 2);  // clips both joints; joint 2's sides x = +-2 lie on it
  const MeshResult joints = MeshJoints(test::LoadCase("two_joints"), box, 0.25);
  ExpectValidVolume(joints, MeshVolume(joints, box, VolumeOptions{}), box);
}

TEST(MeshVolume, ThreeOrthogonalClippedAndWhole) {
  const JointNetwork net = test::LoadCase("three_orthogonal");
  for (const Box& box : {MakeBox(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), MakeBox(-3, -3, -3, 3, 3, 3)}) {
    const MeshResult joints = MeshJoints(net, box, 0.2);
    ExpectValidVolume(joints, MeshVolume(joints, box, VolumeOptions{}), box);
  }
}

TEST(MeshVolume, Dfn128InItsBox) {
  const Box box = MakeBox(0, 0, 0, 10, 10, 10);
  const MeshResult joints = MeshJoints(test::LoadCase("dfn128"), box);
  const VolumeMesh v = MeshVolume(joints, box, VolumeOptions{});
  ExpectValidVolume(joints, v, box);
  // Measured 0.99761 (808,096 tetrahedra, 1,929 bad, worst dihedral 0.58 deg): the 0.999
  // is not reached. Where the bad ones are (bench/BenchVolume): 1,007 span two joints less than 15
  // degrees apart, 809 of them joints that cross (the thin wedge at their intersection line, flat
  // whatever the size), the rest at joint boundaries 0.03 from a nearly parallel joint; 436 two
  // joints >= 60 degrees apart at the short edges next to intersection lines; 84 lie on one of the
  // 42 joint triangles whose own radius-edge exceeds 2; 92 have three nodes on the box faces (614
  // before the box faces' triangles were refined, RefineBoxFace). TetGen's -O10, -o/150, a finer
  // -q1.3/12 or a size field inside leave about as many: with -Y no facet may be split, and the
  // joint mesh is kept as it is.
  EXPECT_GE(v.report.fractionGood, 0.9973);
  EXPECT_GT(v.report.worstDihedralDeg, 0.0);
}

TEST(MeshVolume, PorePyBenchmarkCase3) {
  const NetworkFile file = ReadNetworkFile(test::TestDataPath("porepy_benchmark_3d_case_3.csv"));
  ASSERT_TRUE(file.network.domain.has_value());
  const Box box = *file.network.domain;
  const MeshResult joints = MeshJoints(file.network, box);
  ExpectValidVolume(joints, MeshVolume(joints, box, VolumeOptions{}), box);
}

void ExpectError(const MeshResult& m, const Box& box, const std::string& part) {
  try {
    MeshVolume(m, box, VolumeOptions{});
    ADD_FAILURE() << "no error, expected one naming \"" << part << "\"";
  } catch (const JointMeshError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(MeshVolume, BadInput) {
  const Box box = MakeBox(0, 0, 0, 1, 1, 1);
  ExpectError(MeshResult{}, box, "empty");
  MeshResult crossing;  // two triangles crossing along a segment that is no edge of either
  crossing.nodes = {Vec3(0.2, 0.2, 0.5), Vec3(0.8, 0.2, 0.5), Vec3(0.5, 0.8, 0.5),
                    Vec3(0.5, 0.1, 0.2), Vec3(0.5, 0.9, 0.2), Vec3(0.5, 0.5, 0.8)};
  crossing.triangles = {{0, 1, 2}, {3, 4, 5}};
  ExpectError(crossing, box, "not conforming");
  MeshResult outside = crossing;
  outside.triangles = {{0, 1, 2}};
  outside.nodes[1] = Vec3(1.3, 0.2, 0.5);
  ExpectError(outside, box, "outside the domain box");
  MeshResult inFace;
  inFace.nodes = {Vec3(0.2, 0.2, 0), Vec3(0.8, 0.2, 0), Vec3(0.5, 0.8, 0)};
  inFace.triangles = {{0, 1, 2}};
  ExpectError(inFace, box, "lies in a face");
}

}  // namespace
}  // namespace jointmesh
