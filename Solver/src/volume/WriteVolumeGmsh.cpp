// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/volume/WriteVolumeGmsh.h"

#include "jointmesh/core/Diagnostics.h"

#include <fstream>
#include <iomanip>
#include <map>
#include <vector>

namespace jointmesh {

void WriteVolumeGmsh(const MeshResult& joints, const VolumeMesh& volume, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw JointMeshError("WriteVolumeGmsh: cannot write " + path);
  out << std::setprecision(17);
  // Joint id -> its triangles; the surfaces are the joints in increasing id.
  std::map<int, std::vector<std::size_t>> byJoint;
  for (std::size_t t = 0; t < joints.triangles.size(); ++t)
    byJoint[joints.triangleJointId.empty() ? 0 : joints.triangleJointId[t]].push_back(t);
  const int rockTag = static_cast<int>(byJoint.size()) + 1;
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" << byJoint.size() + 1 << "\n";
  int tag = 1;
  for (const auto& entry : byJoint) out << "2 " << tag++ << " \"joint_" << entry.first << "\"\n";
  out << "3 " << rockTag << " \"rock\"\n$EndPhysicalNames\n";

  auto writeBox = [&](const std::vector<std::size_t>& tris) {
    Box b = Box::Empty();
    if (tris.empty()) {
      for (const Vec3& p : volume.nodes) b.Extend(p);
    }
    for (std::size_t t : tris)
      for (int v : joints.triangles[t]) b.Extend(joints.nodes[static_cast<std::size_t>(v)]);
    out << b.lo.x() << " " << b.lo.y() << " " << b.lo.z() << " " << b.hi.x() << " " << b.hi.y() << " "
        << b.hi.z();
  };
  out << "$Entities\n0 0 " << byJoint.size() << " 1\n";
  tag = 1;
  for (const auto& entry : byJoint) {
    out << tag << " ";
    writeBox(entry.second);
    out << " 1 " << tag << " 0\n";
    ++tag;
  }
  out << "1 ";
  writeBox({});
  out << " 1 " << rockTag << " 0\n$EndEntities\n";

  const std::size_t n = volume.nodes.size();
  out << "$Nodes\n1 " << n << " 1 " << n << "\n3 1 0 " << n << "\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << "\n";
  for (const Vec3& p : volume.nodes) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  out << "$EndNodes\n";

  const std::size_t nf = joints.triangles.size(), nt = volume.tets.size();
  out << "$Elements\n" << byJoint.size() + 1 << " " << nf + nt << " 1 " << nf + nt << "\n";
  tag = 1;
  for (const auto& entry : byJoint) {
    out << "2 " << tag++ << " 2 " << entry.second.size() << "\n";
    for (std::size_t t : entry.second) {
      const auto& tri = joints.triangles[t];
      out << t + 1 << " " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
    }
  }
  out << "3 1 4 " << nt << "\n";
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& k = volume.tets[t];
    out << nf + t + 1 << " " << k[0] + 1 << " " << k[1] + 1 << " " << k[2] + 1 << " " << k[3] + 1 << "\n";
  }
  out << "$EndElements\n";
  if (!out) throw JointMeshError("WriteVolumeGmsh: writing " + path + " failed");
}

}  // namespace jointmesh
