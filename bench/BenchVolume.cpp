// SPDX-License-Identifier: GPL-3.0-or-later
// MeshVolume on a network in its box: prints the joint mesh's and the volume's figures (seconds,
// tetrahedra, nodes, worst dihedral angle and radius-edge ratio, fraction of good tetrahedra).
// Usage: BenchVolume network.csv [xmin ymin zmin xmax ymax zmax] [--gradation g] [--max h]
//        [--ratio q] [--dihedral d] [--radius r] [--grade-inside]
// Without a box the file's domain is used. bench/volume_vs_gmsh.py runs it beside gmsh's route.
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/volume/MeshVolume.h"

#include <Eigen/Geometry>
#include <algorithm>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

int main(int argc, char** argv) {
  using namespace jointmesh;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s network [box6] [--gradation g] [--max h] [--ratio q] [--dihedral d]\n",
                 argv[0]);
    return 2;
  }
  NetworkFile file = ReadNetworkFile(argv[1]);
  VolumeOptions vo;
  MeshOptions mo;
  std::vector<double> box;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const double next = i + 1 < argc ? std::atof(argv[i + 1]) : 0.0;
    if (a == "--gradation")
      vo.gradation = next, ++i;
    else if (a == "--grade-inside")
      vo.gradeInside = true;
    else if (a == "--max")
      vo.maximumSize = next, ++i;
    else if (a == "--ratio")
      vo.radiusEdgeRatio = next, ++i;
    else if (a == "--dihedral")
      vo.minimumDihedralDeg = next, ++i;
    else if (a == "--radius")
      mo.particleRadius = next, ++i;
    else
      box.push_back(std::atof(a.c_str()));
  }
  Box domain;
  if (box.size() == 6) {
    domain.lo = Vec3(box[0], box[1], box[2]);
    domain.hi = Vec3(box[3], box[4], box[5]);
  } else if (file.network.domain) {
    domain = *file.network.domain;
  } else {
    std::fprintf(stderr, "no box given and none in the file\n");
    return 2;
  }
  mo.geometry.clipToDomain = true;
  mo.geometry.domain = domain;
  const auto t0 = std::chrono::steady_clock::now();
  const MeshResult joints = MeshNetwork(file.network, mo);
  const double secondsJoints = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const VolumeMesh v = MeshVolume(joints, domain, vo);
  const VolumeReport& r = v.report;
  std::size_t kept = 0;
  std::vector<char> present;
  for (int id : joints.triangleJointId) {
    if (id >= static_cast<int>(present.size())) present.resize(static_cast<std::size_t>(id) + 1, 0);
    kept += present[static_cast<std::size_t>(id)] ? 0 : 1;
    present[static_cast<std::size_t>(id)] = 1;
  }
  std::printf("joints: %zu in the file, %zu meshed, %zu nodes, %zu triangles, %.3f s (r = %.4g)\n",
              file.network.joints.size(), kept, joints.nodes.size(), joints.triangles.size(), secondsJoints,
              joints.report.radius);
  std::printf(
      "volume: %zu tetrahedra, %zu nodes (%zu on the box faces, %zu Steiner), worst dihedral %.3f deg, "
      "worst radius-edge %.3f, good (>= 5 deg, <= 2) %.5f, lost joint triangles %zu\n",
      r.tetrahedra, r.nodes, r.boxFaceNodes, r.steinerPoints, r.worstDihedralDeg, r.worstRadiusEdge,
      r.fractionGood, r.jointTrianglesLost);
  std::printf(
      "seconds: intersection check %.3f, box faces %.3f, TetGen %.3f, MeshVolume %.3f, joints + volume "
      "%.3f\n",
      r.secondsCheck, r.secondsBoxFaces, r.secondsTetGen, r.secondsTotal, secondsJoints + r.secondsTotal);
  // Where the bad tetrahedra are: by criterion, and by how many of their nodes are joint nodes
  // (and intersection nodes).
  std::size_t lowDihedral = 0, highRatio = 0, byJointNodes[5] = {0, 0, 0, 0, 0}, withIntersectionEdge = 0;
  for (std::size_t t = 0; t < v.tets.size(); ++t) {
    const bool low = v.tetMinDihedralDeg[t]<5.0, high = v.tetRadiusEdge[t]> 2.0;
    if (!low && !high) continue;
    lowDihedral += low;
    highRatio += high;
    int onJoint = 0, onLine = 0;
    for (int n : v.tets[t]) {
      if (n < static_cast<int>(r.inputNodes)) {
        ++onJoint;
        onLine += joints.nodeOnIntersection[static_cast<std::size_t>(n)];
      }
    }
    ++byJointNodes[onJoint];
    withIntersectionEdge += onLine >= 2;
  }
  std::printf(
      "bad tetrahedra: %zu with a dihedral < 5 deg, %zu with radius-edge > 2; by joint nodes 0-4: %zu %zu "
      "%zu %zu %zu; with two intersection nodes %zu\n",
      lowDihedral, highRatio, byJointNodes[0], byJointNodes[1], byJointNodes[2], byJointNodes[3],
      byJointNodes[4], withIntersectionEdge);
  // Bad tetrahedra that no interior point can mend: a face of the tetrahedron is a joint triangle
  // whose own circumradius / shortest edge exceeds 2 (the tetrahedron's circumradius is at least
  // the triangle's, its shortest edge at most the triangle's), since -Y may not split it.
  std::set<std::array<int, 3>> badTriangles;
  for (const auto& tri : joints.triangles) {
    const Vec3 &a = joints.nodes[static_cast<std::size_t>(tri[0])],
               &b = joints.nodes[static_cast<std::size_t>(tri[1])],
               &c = joints.nodes[static_cast<std::size_t>(tri[2])];
    const double la = (b - c).norm(), lb = (a - c).norm(), lc = (a - b).norm();
    const double circumradius = la * lb * lc / (2.0 * (b - a).cross(c - a).norm());
    if (circumradius / std::min({la, lb, lc}) <= 2.0) continue;
    std::array<int, 3> key = tri;
    std::sort(key.begin(), key.end());
    badTriangles.insert(key);
  }
  std::size_t forced = 0;
  for (std::size_t t = 0; t < v.tets.size(); ++t) {
    if (v.tetRadiusEdge[t] <= 2.0) continue;
    bool isForced = false;
    for (std::size_t f = 0; f < 4 && !isForced; ++f) {
      std::array<int, 3> key{};
      std::size_t c = 0;
      for (std::size_t j = 0; j < 4; ++j)
        if (j != f) key[c++] = v.tets[t][j];
      std::sort(key.begin(), key.end());
      isForced = badTriangles.count(key) > 0;
    }
    forced += isForced;
  }
  std::printf(
      "joint triangles with radius-edge > 2: %zu; bad tetrahedra on one of them (no interior point mends): "
      "%zu\n",
      badTriangles.size(), forced);
  // The bad tetrahedra on two joints: the angle between the two joints (their planes), and the
  // bad ones with three nodes on the box faces.
  std::vector<int> jointOfNode(joints.nodes.size(), -1);
  std::vector<Vec3> normalOfJoint;
  for (std::size_t t = 0; t < joints.triangles.size(); ++t) {
    const auto& tri = joints.triangles[t];
    const int j = joints.triangleJointId[t];
    if (j >= static_cast<int>(normalOfJoint.size()))
      normalOfJoint.resize(static_cast<std::size_t>(j) + 1, Vec3::Zero());
    if (normalOfJoint[static_cast<std::size_t>(j)].squaredNorm() == 0.0)
      normalOfJoint[static_cast<std::size_t>(j)] =
          (joints.nodes[static_cast<std::size_t>(tri[1])] - joints.nodes[static_cast<std::size_t>(tri[0])])
              .cross(joints.nodes[static_cast<std::size_t>(tri[2])] -
                     joints.nodes[static_cast<std::size_t>(tri[0])])
              .normalized();
    for (int n : tri)
      if (!joints.nodeOnIntersection[static_cast<std::size_t>(n)])
        jointOfNode[static_cast<std::size_t>(n)] = j;
  }
  // Joint pairs that share a node (they touch or cross: an intersection line between them).
  std::set<std::pair<int, int>> touching;
  {
    std::vector<std::vector<int>> jointsAt(joints.nodes.size());
    for (std::size_t t = 0; t < joints.triangles.size(); ++t)
      for (int n : joints.triangles[t]) {
        auto& list = jointsAt[static_cast<std::size_t>(n)];
        if (std::find(list.begin(), list.end(), joints.triangleJointId[t]) == list.end())
          list.push_back(joints.triangleJointId[t]);
      }
    for (const auto& list : jointsAt)
      for (int x : list)
        for (int y : list)
          if (x != y) touching.emplace(x, y);
  }
  std::size_t nearlyParallelTouching = 0;
  std::size_t byAngle[4] = {0, 0, 0, 0}, onBoxFaces = 0;
  std::vector<double> gaps;  // the < 15 degrees ones: shortest edge from one joint to the other  // < 15,
                             // 15-30, 30-60, >= 60 degrees
  for (std::size_t t = 0; t < v.tets.size(); ++t) {
    if (v.tetMinDihedralDeg[t] >= 5.0 && v.tetRadiusEdge[t] <= 2.0) continue;
    std::set<int> js;
    int boxNodes = 0;
    for (int n : v.tets[t]) {
      if (n < static_cast<int>(r.inputNodes) && jointOfNode[static_cast<std::size_t>(n)] >= 0)
        js.insert(jointOfNode[static_cast<std::size_t>(n)]);
      if (n >= static_cast<int>(r.inputNodes) && n < static_cast<int>(r.inputNodes + r.boxFaceNodes))
        ++boxNodes;
    }
    onBoxFaces += boxNodes >= 3;
    if (js.size() < 2) continue;
    double smallest = 90.0;
    for (int x : js)
      for (int y : js)
        if (x < y) {
          const double c = std::abs(
              normalOfJoint[static_cast<std::size_t>(x)].dot(normalOfJoint[static_cast<std::size_t>(y)]));
          smallest = std::min(smallest, std::acos(std::min(1.0, c)) * 180.0 / M_PI);
        }
    ++byAngle[smallest < 15 ? 0 : smallest < 30 ? 1 : smallest < 60 ? 2 : 3];
    if (smallest >= 15) continue;
    bool touch = false;
    for (int x : js)
      for (int y : js) touch = touch || touching.count({x, y}) > 0;
    nearlyParallelTouching += touch;
    // How far apart the two joints are there: the shortest edge between nodes of different joints.
    double gap = 1e300;
    for (int x : v.tets[t])
      for (int y : v.tets[t]) {
        if (x >= static_cast<int>(r.inputNodes) || y >= static_cast<int>(r.inputNodes)) continue;
        const int jx = jointOfNode[static_cast<std::size_t>(x)],
                  jy = jointOfNode[static_cast<std::size_t>(y)];
        if (jx >= 0 && jy >= 0 && jx != jy)
          gap = std::min(
              gap, (v.nodes[static_cast<std::size_t>(x)] - v.nodes[static_cast<std::size_t>(y)]).norm());
      }
    if (gap < 1e300) gaps.push_back(gap);
  }
  std::printf(
      "bad tetrahedra with nodes of two joints, by the angle between the joints: < 15 deg %zu, 15-30 %zu, "
      "30-60 %zu, >= 60 %zu; with three nodes on the box faces %zu\n",
      byAngle[0], byAngle[1], byAngle[2], byAngle[3], onBoxFaces);
  // The box faces' triangles (tetrahedron faces with three nodes in one box plane): how many are
  // badly shaped (radius-edge > 1.5), and on which kind the bad tetrahedra with a box face sit.
  {
    const auto inPlane = [&](int n, int f) {
      return std::abs(v.nodes[static_cast<std::size_t>(n)][f / 2] -
                      (f % 2 ? domain.hi[f / 2] : domain.lo[f / 2])) <= 1e-9 * (domain.hi - domain.lo).norm();
    };
    std::set<std::array<int, 3>> faceTris;
    std::size_t badFaceTris = 0, badOnGood = 0, badOnBad = 0;
    for (std::size_t t = 0; t < v.tets.size(); ++t) {
      const bool bad = v.tetMinDihedralDeg[t] < 5.0 || v.tetRadiusEdge[t] > 2.0;
      for (std::size_t skip = 0; skip < 4; ++skip) {
        std::array<int, 3> key{};
        std::size_t c = 0;
        for (std::size_t j = 0; j < 4; ++j)
          if (j != skip) key[c++] = v.tets[t][j];
        bool onFace = false;
        for (int f = 0; f < 6 && !onFace; ++f)
          onFace = inPlane(key[0], f) && inPlane(key[1], f) && inPlane(key[2], f);
        if (!onFace) continue;
        const Vec3 &a = v.nodes[static_cast<std::size_t>(key[0])],
                   &b = v.nodes[static_cast<std::size_t>(key[1])],
                   &cc = v.nodes[static_cast<std::size_t>(key[2])];
        const double la = (b - cc).norm(), lb = (a - cc).norm(), lc = (a - b).norm();
        const double ratio = la * lb * lc / (2.0 * (b - a).cross(cc - a).norm()) / std::min({la, lb, lc});
        std::sort(key.begin(), key.end());
        if (faceTris.insert(key).second && ratio > 1.5) ++badFaceTris;
        if (bad) ++(ratio > 1.5 ? badOnBad : badOnGood);
      }
    }
    std::printf(
        "box-face triangles: %zu, %zu with radius-edge > 1.5; bad tetrahedra on a box-face triangle: %zu on "
        "a good one, %zu on a bad one\n",
        faceTris.size(), badFaceTris, badOnGood, badOnBad);
  }
  std::printf("  of those < 15 deg: %zu between joints that touch or cross (an intersection line)\n",
              nearlyParallelTouching);
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty())
    std::printf(
        "  of those < 15 deg: the shortest edge from one joint to the other, median %.4f, 90th percentile "
        "%.4f "
        "(joint spacing 2r = %.4g)\n",
        gaps[gaps.size() / 2], gaps[gaps.size() * 9 / 10], 2 * joints.report.radius);
  return 0;
}
