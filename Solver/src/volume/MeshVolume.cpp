// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/volume/MeshVolume.h"

#include "jointmesh/core/Diagnostics.h"
#include "volume/BoxFaces.h"
#include "volume/FindCrossings.h"
#include "volume/SizeGrid.h"
#include "volume/TetGenCall.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <unordered_map>

namespace jointmesh {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBackgroundCells = 32;    // the background lattice's cells along the longest side
constexpr double kRadiusPerEdge = 0.7;  // TetGen's size (a circumradius) per target edge length
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct FaceHash {
  std::size_t operator()(const std::array<int, 3>& k) const {
    return (static_cast<std::size_t>(k[0]) * 73856093u) ^ (static_cast<std::size_t>(k[1]) * 19349663u) ^
           (static_cast<std::size_t>(k[2]) * 83492791u);
  }
};

std::array<int, 3> Sorted(int a, int b, int c) {
  std::array<int, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

void CheckInput(const MeshResult& joints, const Box& box, const VolumeOptions& options) {
  if (joints.nodes.empty() || joints.triangles.empty())
    throw JointMeshError("MeshVolume: the joint mesh is empty (no nodes or no triangles)");
  if (!box.IsValid() || !((box.hi - box.lo).array() > 0).all())
    throw JointMeshError("MeshVolume: the domain box is empty or invalid");
  for (const auto& t : joints.triangles)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(joints.nodes.size()))
        throw JointMeshError("MeshVolume: a joint triangle names a node that does not exist");
  if (!(options.radiusEdgeRatio >= 1.0) || !(options.minimumDihedralDeg >= 0.0) ||
      !(options.gradation >= 0.0) || !(options.maximumSize >= 0.0))
    throw JointMeshError(
        "MeshVolume: invalid options (radius-edge ratio >= 1, dihedral, gradation and "
        "maximum size >= 0)");
}

// Throws when joint triangles cross each other away from shared nodes and edges.
void CheckConforming(const MeshResult& joints) {
  const auto crossing = FindCrossings(joints.nodes, joints.triangles);
  if (crossing.empty()) return;
  const auto jointOf = [&](int t) {
    return joints.triangleJointId.empty() ? -1 : joints.triangleJointId[static_cast<std::size_t>(t)];
  };
  std::ostringstream s;
  s << "MeshVolume: the joint mesh is not conforming: " << crossing.size()
    << " pairs of joint triangles cross without sharing the intersection's nodes and edges, e.g. triangles "
    << crossing.front()[0] << " (joint " << jointOf(crossing.front()[0]) << ") and " << crossing.front()[1]
    << " (joint " << jointOf(crossing.front()[1]) << ")";
  throw JointMeshError(s.str());
}

// Orients every tetrahedron positively and fills the quality arrays and figures.
void OrientAndMeasure(VolumeMesh& v) {
  v.tetMinDihedralDeg.resize(v.tets.size());
  v.tetRadiusEdge.resize(v.tets.size());
  VolumeReport& r = v.report;
  r.worstDihedralDeg = 180.0;
  r.worstRadiusEdge = 0.0;
  std::size_t good = 0;
  for (std::size_t t = 0; t < v.tets.size(); ++t) {
    auto& k = v.tets[t];
    const Vec3 &a = v.nodes[static_cast<std::size_t>(k[0])], &b = v.nodes[static_cast<std::size_t>(k[1])];
    const Vec3 &c = v.nodes[static_cast<std::size_t>(k[2])], &d = v.nodes[static_cast<std::size_t>(k[3])];
    const double volume6 = (b - a).cross(c - a).dot(d - a);
    if (volume6 == 0.0) throw JointMeshError("MeshVolume: TetGen returned a flat tetrahedron");
    if (volume6 < 0) std::swap(k[2], k[3]);
    const auto q = TetQuality(a, b, c, d);
    v.tetMinDihedralDeg[t] = q[0];
    v.tetRadiusEdge[t] = q[1];
    r.worstDihedralDeg = std::min(r.worstDihedralDeg, q[0]);
    r.worstRadiusEdge = std::max(r.worstRadiusEdge, q[1]);
    if (q[0] >= 5.0 && q[1] <= 2.0) ++good;
  }
  r.fractionGood = v.tets.empty() ? 0.0 : static_cast<double>(good) / static_cast<double>(v.tets.size());
}

// The two tetrahedra on each joint triangle; counts the triangles TetGen did not keep.
std::size_t FindJointFaces(const MeshResult& joints, VolumeMesh& v) {
  std::unordered_map<std::array<int, 3>, int, FaceHash> index;
  index.reserve(joints.triangles.size() * 2);
  for (std::size_t t = 0; t < joints.triangles.size(); ++t) {
    const auto& tri = joints.triangles[t];
    index.emplace(Sorted(tri[0], tri[1], tri[2]), static_cast<int>(t));
  }
  v.jointFaceTets.assign(joints.triangles.size(), {-1, -1});
  static const int kFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (std::size_t t = 0; t < v.tets.size(); ++t)
    for (const auto& f : kFaces) {
      const auto& k = v.tets[t];
      const auto it = index.find(Sorted(k[static_cast<std::size_t>(f[0])], k[static_cast<std::size_t>(f[1])],
                                        k[static_cast<std::size_t>(f[2])]));
      if (it == index.end()) continue;
      auto& pair = v.jointFaceTets[static_cast<std::size_t>(it->second)];
      (pair[0] < 0 ? pair[0] : pair[1]) = static_cast<int>(t);
    }
  std::size_t lost = 0;
  for (const auto& pair : v.jointFaceTets)
    if (pair[0] < 0) ++lost;
  return lost;
}

}  // namespace

VolumeMesh MeshVolume(const MeshResult& joints, const Box& box, const VolumeOptions& options,
                      const ProgressCallback& progress) {
  const auto t0 = Clock::now();
  CheckInput(joints, box, options);
  const double tolerance = 1e-9 * (box.hi - box.lo).norm();
  VolumeMesh v;
  VolumeReport& r = v.report;
  r.maximumSize = options.maximumSize > 0 ? options.maximumSize : 0.1 * (box.hi - box.lo).maxCoeff();
  std::vector<double> sizes = NodeSpacing(joints.nodes, joints.triangles);
  for (double& h : sizes) h = std::min(h, r.maximumSize);
  const SizeGrid grid(box, joints.nodes, sizes, options.gradation, r.maximumSize);
  const BoxSurface surface = TriangulateBoxFaces(joints.nodes, joints.triangles, box, grid, tolerance);
  const auto tc = Clock::now();
  CheckConforming(joints);
  r.secondsCheck = Since(tc);
  r.inputNodes = joints.nodes.size();
  r.boxFaceNodes = surface.nodes.size();
  r.secondsBoxFaces = Since(t0) - r.secondsCheck;
  if (progress && !progress(0.1, 0.0)) throw JointMeshError("MeshVolume: aborted");

  std::vector<Vec3> points = joints.nodes;
  points.insert(points.end(), surface.nodes.begin(), surface.nodes.end());
  std::vector<std::array<int, 3>> facets = joints.triangles;
  facets.insert(facets.end(), surface.triangles.begin(), surface.triangles.end());
  std::ostringstream switches;
  // p: a PLC; Y: keep every input facet (no Steiner point on the joints or the box faces);
  // z: numbering from 0; J: keep the input points' numbers; Q: quiet; q: radius-edge / dihedral
  // refinement; a: volume bound (a regular tetrahedron of the maximum size); O7: TetGen's mesh
  // optimisation at level 7 (dfn128: 0.9963 good instead of 0.9951). No -m: point sizes made TetGen
  // refine the whole space between the joints to their spacing (dfn128: 2.4 million tetrahedra,
  // 3 times the time, instead of 0.7 million); its refinement grades from the joints by itself.
  switches << std::setprecision(6) << "pYzJQq" << options.radiusEdgeRatio << "/" << options.minimumDihedralDeg
           << "a" << r.maximumSize * r.maximumSize * r.maximumSize / (6.0 * std::sqrt(2.0)) << "O7";
  const auto t1 = Clock::now();
  // The size field inside (-m): a background lattice carrying the graded sizes (the box faces'
  // field), so the tetrahedra grow away from the joints. Sizes at the joint nodes only would be
  // interpolated between the joints (no growth there: 2.4 M tetrahedra on dfn128). TetGen splits a
  // tetrahedron whose circumradius exceeds the size: kRadiusPerEdge times the edge length.
  TetGenBackground background;
  if (options.gradeInside) {
    background = BackgroundLattice(box, grid, kBackgroundCells, kRadiusPerEdge);
    switches << "m";
  }
  TetGenResult tets =
      RunTetGen(points, facets, switches.str(), background.nodes.empty() ? nullptr : &background);
  r.secondsTetGen = Since(t1);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (i >= tets.nodes.size() || tets.nodes[i] != points[i])
      throw JointMeshError("MeshVolume: TetGen moved or dropped input node " + std::to_string(i));
  v.nodes = std::move(tets.nodes);
  v.tets = std::move(tets.tets);
  if (progress && !progress(0.9, 0.0)) throw JointMeshError("MeshVolume: aborted");

  OrientAndMeasure(v);
  r.jointTrianglesLost = FindJointFaces(joints, v);
  r.steinerPoints = v.nodes.size() - points.size();
  for (std::size_t i = points.size(); i < v.nodes.size(); ++i) {
    const Vec3& p = v.nodes[i];
    bool onBox = false;
    for (int a = 0; a < 3; ++a)
      onBox = onBox || std::abs(p[a] - box.lo[a]) <= tolerance || std::abs(p[a] - box.hi[a]) <= tolerance;
    if (!onBox) continue;
    ++r.steinerOnBox;
    r.steinerOnBoxPositions.push_back(p);
  }
  r.tetrahedra = v.tets.size();
  r.nodes = v.nodes.size();
  r.secondsTotal = Since(t0);
  if (progress) progress(1.0, 0.0);
  return v;
}

}  // namespace jointmesh
