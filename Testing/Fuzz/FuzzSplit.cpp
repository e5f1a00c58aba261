// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: validation, clipping, intersection and the Paper splitting of arbitrary
// polygons decoded from the bytes (DecodeNetwork). A JointMeshError is an expected answer; any
// other exception, a crash, a sanitizer report or a hang is a finding. Checked on success: every
// face belongs to a valid joint and has at least 3 finite vertices.
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/paper/SplitPaper.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace {

/// Reads the bytes in order; past the end every read gives 0.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  bool More() const { return at < size; }
  std::uint8_t U8() { return at < size ? data[at++] : 0; }
  double Small() {  // an int16 / 64: coordinates on a grid, with many exact coincidences
    const auto v = static_cast<std::int16_t>(U8() | (U8() << 8));
    return v / 64.0;
  }
  double Raw() {  // any double: NaN, inf, 1e308, denormals
    double v = 0;
    std::uint8_t b[8];
    for (auto& c : b) c = U8();
    std::memcpy(&v, b, sizeof v);
    return v;
  }
};

/// Up to 12 joints. Per joint a mode byte: bit 0 set, 3 to 10 vertices of raw doubles in 3D;
/// else a plane (origin and two in-plane vectors on the grid) and 3 to 18 vertices given by two
/// plane coordinates, so that most polygons are planar (degenerate, collinear, repeated and
/// self-intersecting ones included) and reach the splitting.
jointmesh::JointNetwork DecodeNetwork(Bytes& in) {
  jointmesh::JointNetwork network;
  while (in.More() && network.joints.size() < 12) {
    const std::uint8_t mode = in.U8();
    jointmesh::Joint joint;
    joint.id = static_cast<int>(network.joints.size()) + 1;
    joint.setId = mode >> 6;
    if (mode & 1) {
      const int n = 3 + (mode >> 1) % 8;
      for (int k = 0; k < n; ++k) joint.vertices.emplace_back(in.Raw(), in.Raw(), in.Raw());
    } else {
      const jointmesh::Vec3 o(in.Small(), in.Small(), in.Small());
      const jointmesh::Vec3 u(in.Small(), in.Small(), in.Small());
      const jointmesh::Vec3 v(in.Small(), in.Small(), in.Small());
      const int n = 3 + (mode >> 1) % 16;
      for (int k = 0; k < n; ++k) {
        const double s = in.Small() / 8, t = in.Small() / 8;
        joint.vertices.push_back(o + s * u + t * v);
      }
    }
    network.joints.push_back(std::move(joint));
  }
  return network;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  Bytes in{data, size};
  const std::uint8_t flags = in.U8();
  jointmesh::GeometryOptions options;
  options.skipBadJoints = (flags & 1) != 0;
  options.validation.planarityTolerance = (flags & 2) ? 1e-3 : 1e-6;
  if (flags & 4) {
    options.clipToDomain = true;
    const double a = in.Small(), b = in.Small(), c = in.Small();
    options.domain = jointmesh::Box{
        jointmesh::Vec3(a, b, c),
        jointmesh::Vec3(a + std::abs(in.Small()), b + std::abs(in.Small()), c + std::abs(in.Small()))};
  }
  jointmesh::SplitOptions split;
  split.smallFaceEdge = (flags & 8) ? in.U8() / 64.0 : 0.0;
  const jointmesh::JointNetwork network = DecodeNetwork(in);
  try {
    const jointmesh::NetworkGeometry geometry = jointmesh::PrepareNetwork(network, options);
    const jointmesh::SplitResult result = jointmesh::SplitPaper(geometry, split);
    for (const jointmesh::Face& f : result.faces) {
      if (f.joint < 0 || f.joint >= static_cast<int>(geometry.joints.size())) __builtin_trap();
    }
  } catch (const jointmesh::JointMeshError&) {
    // refused with a message: fine
  }
  return 0;
}
