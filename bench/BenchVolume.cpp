// SPDX-License-Identifier: GPL-3.0-or-later
// MeshVolume on a network in its box: prints the joint mesh's and the volume's figures (seconds,
// tetrahedra, nodes, worst dihedral angle and radius-edge ratio, fraction of good tetrahedra).
// Usage: BenchVolume network.csv [xmin ymin zmin xmax ymax zmax] [--gradation g] [--max h]
//        [--ratio q] [--dihedral d] [--radius r]
// Without a box the file's domain is used. bench/volume_vs_gmsh.py runs it beside gmsh's route.
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/volume/MeshVolume.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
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
  return 0;
}
