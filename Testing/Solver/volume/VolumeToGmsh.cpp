// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes a network in a box (conforming, clipped), its volume (MeshVolume) and writes the volume
// as .msh (WriteVolumeGmsh); prints "joints J triangles F tets T" for TestVolumeGmshRead.py.
// Usage: VolumeToGmsh network.csv xmin ymin zmin xmax ymax zmax radius out.msh
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/volume/WriteVolumeGmsh.h"

#include <cstdio>
#include <cstdlib>
#include <set>

int main(int argc, char** argv) {
  using namespace jointmesh;
  if (argc != 10) {
    std::fprintf(stderr, "usage: %s network xmin ymin zmin xmax ymax zmax radius out.msh\n", argv[0]);
    return 2;
  }
  const NetworkFile file = ReadNetworkFile(argv[1]);
  Box box;
  box.lo = Vec3(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
  box.hi = Vec3(std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]));
  MeshOptions mo;
  mo.particleRadius = std::atof(argv[8]);
  mo.geometry.clipToDomain = true;
  mo.geometry.domain = box;
  const MeshResult joints = MeshNetwork(file.network, mo);
  const VolumeMesh v = MeshVolume(joints, box, VolumeOptions{});
  WriteVolumeGmsh(joints, v, argv[9]);
  const std::set<int> ids(joints.triangleJointId.begin(), joints.triangleJointId.end());
  std::printf("joints %zu triangles %zu tets %zu nodes %zu\n", ids.size(), joints.triangles.size(),
              v.tets.size(), v.nodes.size());
  return 0;
}
