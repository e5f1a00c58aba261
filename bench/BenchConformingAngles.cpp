// SPDX-License-Identifier: GPL-3.0-or-later
// Where the conforming method's triangles with an angle under 20 degrees are (issue 5): for a
// network file (argv[1]) at radius argv[2], prints the acute graph angles (each forces one
// triangle under 20 degrees at its apex: the floor), then every triangle under 20 degrees with
// its smallest angle, how many of its vertices are 1D nodes, whether the smallest angle sits at a
// graph vertex, and the nearest reported small feature (kind, size, distance in r); then a
// summary by class. Not a test: it only prints figures.
//
// Usage: BenchConformingAngles file.csv [radius=0.06] [verbose=1] [refineRounds] [grading] [starSweeps]
// [starBelow] [splitPasses] [maxRelaxSteps] [refineAngleDeg] [seed]
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/MeshConforming.h"
#include "conforming/SmallFeatures.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/mesh/Quality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>

using namespace jointmesh;

namespace {

// Angles of triangle (a, b, c) at each vertex, degrees.
std::array<double, 3> Angles(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto at = [](const Vec3& p, const Vec3& q, const Vec3& s) {
    const Vec3 u = q - p, v = s - p;
    return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
  };
  return {at(a, b, c), at(b, c, a), at(c, a, b)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: BenchConformingAngles file.csv [radius] [verbose]\n");
    return 1;
  }
  const double r = argc > 2 ? std::atof(argv[2]) : 0.06;
  const bool verbose = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const JointNetwork net = ReadNetworkFile(argv[1]).network;
  GeometryOptions go;
  go.clipToDomain = net.domain.has_value();
  const NetworkGeometry g = PrepareNetwork(net, go);
  MeshOptions mo;
  mo.method = Method::Conforming;
  ConformingOptions co;
  if (argc > 4) co.refineRounds = std::atoi(argv[4]);
  if (argc > 5) co.grading = std::atof(argv[5]);
  if (argc > 6) co.starSweeps = std::atoi(argv[6]);
  if (argc > 7) co.starBelow = std::atof(argv[7]);
  if (argc > 8) co.splitPasses = std::atoi(argv[8]);
  if (argc > 9) co.maxRelaxSteps = std::atoi(argv[9]);
  if (argc > 10) co.refineAngleDeg = std::atof(argv[10]);
  if (argc > 11) mo.randomSeed = static_cast<std::uint64_t>(std::atoll(argv[11]));
  MeshOptions withConforming = mo;
  withConforming.conforming = co;
  const std::clock_t meshStart = std::clock();
  const MeshResult m = MeshConforming(g, withConforming, r);
  const double meshCpu = static_cast<double>(std::clock() - meshStart) / CLOCKS_PER_SEC;
  const Discretization1D d = DiscretizeGraphs(g, BuildJointGraphs(g), 2 * r);
  const std::size_t n1 = d.nodes.size();

  std::size_t acute = 0;
  std::map<std::string, std::size_t> featureKinds;
  for (const SmallFeature& f : d.features) {
    ++featureKinds[ToString(f.kind)];
    if (f.kind == SmallFeature::Kind::AcuteAngle) ++acute;
  }
  std::printf("%zu small features:", d.features.size());
  for (const auto& [k, n] : featureKinds) std::printf(" %s %zu,", k.c_str(), n);
  std::printf("\nacute graph angles (< 20 deg, the floor): %zu\n", acute);
  if (verbose)
    for (const SmallFeature& f : d.features)
      if (f.kind == SmallFeature::Kind::AcuteAngle)
        std::printf("  acute: joint %d other %d at (%.4f %.4f %.4f) %.2f deg\n",
                    g.joints[static_cast<std::size_t>(f.joint)].id,
                    f.otherJoint >= 0 ? g.joints[static_cast<std::size_t>(f.otherJoint)].id : -1, f.where.x(),
                    f.where.y(), f.where.z(), f.size);

  std::size_t under20 = 0, under10 = 0, apexAtVertex = 0, all1D = 0, near4 = 0;
  std::map<std::string, std::size_t> nearestKind;
  std::map<int, std::size_t> byJoint;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3& a = m.nodes[static_cast<std::size_t>(tri[0])];
    const Vec3& b = m.nodes[static_cast<std::size_t>(tri[1])];
    const Vec3& c = m.nodes[static_cast<std::size_t>(tri[2])];
    const auto ang = Angles(a, b, c);
    const int iMin = static_cast<int>(std::min_element(ang.begin(), ang.end()) - ang.begin());
    const double minAngle = ang[static_cast<std::size_t>(iMin)];
    if (minAngle >= 20.0) continue;
    ++under20;
    under10 += minAngle < 10.0;
    int n1d = 0;
    for (int i : tri) n1d += static_cast<std::size_t>(i) < n1;
    all1D += n1d == 3;
    const int apex = tri[static_cast<std::size_t>(iMin)];
    const bool atVertex = static_cast<std::size_t>(apex) < n1 && d.isVertex[static_cast<std::size_t>(apex)];
    apexAtVertex += atVertex;
    const Vec3 centre = (a + b + c) / 3.0;
    double best = INFINITY;
    const SmallFeature* nearest = nullptr;
    for (const SmallFeature& f : d.features) {
      const double dist = (f.where - centre).norm();
      if (dist < best) {
        best = dist;
        nearest = &f;
      }
    }
    near4 += best <= 4 * r;
    ++nearestKind[nearest ? std::string(ToString(nearest->kind)) + (best <= 4 * r ? "" : " (far)") : "none"];
    ++byJoint[m.triangleJointId[t]];
    if (verbose)
      std::printf(
          "  tri joint %d: min %.2f deg, 1D %d, apex at vertex %d, centre (%.4f %.4f %.4f), nearest %s %.3g "
          "at %.2f r\n",
          m.triangleJointId[t], minAngle, n1d, atVertex ? 1 : 0, centre.x(), centre.y(), centre.z(),
          nearest ? ToString(nearest->kind) : "-", nearest ? nearest->size : 0.0, best / r);
  }
  std::printf(
      "triangles under 20 deg: %zu (under 10: %zu), all three vertices 1D %zu, smallest angle at a graph "
      "vertex %zu, centre within 4 r of a feature %zu\n",
      under20, under10, all1D, apexAtVertex, near4);
  for (const auto& [k, n] : nearestKind) std::printf("  nearest feature %s: %zu\n", k.c_str(), n);
  // Triangles under q = 0.85 and 0.9 by the number of their vertices on 1D nodes, by whether a
  // vertex has a size under 0.95 x 2r (a refinement node or a shared split: a graded
  // transition), and by whether the centre is within 4 r of a reported small feature.
  for (const double below : {0.85, 0.9}) {
    std::array<std::size_t, 4> lowQ{};
    std::size_t graded = 0, nearFeature = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.triangleQuality[t] >= below) continue;
      int n1d = 0;
      bool small = false;
      Vec3 centre = Vec3::Zero();
      for (int i : m.triangles[t]) {
        n1d += static_cast<std::size_t>(i) < n1;
        small = small || m.nodeSize[static_cast<std::size_t>(i)] < 0.95 * 2 * r;
        centre += m.nodes[static_cast<std::size_t>(i)] / 3.0;
      }
      ++lowQ[static_cast<std::size_t>(n1d)];
      graded += small;
      bool near = false;
      for (const SmallFeature& f : d.features) near = near || (f.where - centre).norm() <= 4 * r;
      nearFeature += near;
    }
    std::printf(
        "triangles under q %.2f with 0/1/2/3 vertices on 1D nodes: %zu %zu %zu %zu (1%% of all: %zu); at a "
        "node finer than the spacing %zu, within 4 r of a feature %zu\n",
        below, lowQ[0], lowQ[1], lowQ[2], lowQ[3], m.triangles.size() / 100, graded, nearFeature);
  }
  const SmallFeatureCounts& sf = m.report.smallFeatures;
  std::printf(
      "report: %zu angles < 25 deg, %zu sizes < spacing; under 25 deg %zu, explained %zu, unexplained %zu "
      "(farthest %.2f spacings), spacing cv per joint %.4f\n",
      sf.smallAngle, sf.smallSize, sf.trianglesUnder25, sf.explained, sf.unexplained, sf.farthest,
      m.report.quality.spacingCVJointMedian);
  // The CPU of the rule's counting and of the spacing variation (both serial, at the end of
  // MeshConforming), repeated 5 times, against the CPU of the whole MeshConforming call.
  const Discretization1D d25 =
      DiscretizeGraphs(g, BuildJointGraphs(g), 2 * r, kSmallSizeFactor, kSmallAngleDeg);
  const std::vector<double> spacing(g.joints.size(), 2 * r);
  std::clock_t start = std::clock();
  for (int rep = 0; rep < 5; ++rep) (void)CountSmallFeatures(d25.features, m, spacing);
  const double countCpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / 5;
  start = std::clock();
  for (int rep = 0; rep < 5; ++rep)
    (void)JointSpacingVariation(m.nodes, m.triangles, m.triangleFace, m.nodeSize);
  const double cvCpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / 5;
  std::printf(
      "CPU: MeshConforming %.3f s; CountSmallFeatures %.4f s (%.2f%%), JointSpacingVariation %.4f s "
      "(%.2f%%)\n",
      meshCpu, countCpu, 100 * countCpu / meshCpu, cvCpu, 100 * cvCpu / meshCpu);
  // What the spacing variation is made of: the per-joint median counted over the interior nodes
  // only, and over the 1D nodes only (a size of 0 leaves a node out of the statistic).
  std::vector<double> interiorOnly = m.nodeSize, onlyOneD = m.nodeSize;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) (i < n1 ? interiorOnly : onlyOneD)[i] = 0.0;
  std::printf("spacing cv per joint (median): all nodes %.4f, interior nodes %.4f, 1D nodes %.4f\n",
              m.report.quality.spacingCVJointMedian,
              JointSpacingVariation(m.nodes, m.triangles, m.triangleFace, interiorOnly),
              JointSpacingVariation(m.nodes, m.triangles, m.triangleFace, onlyOneD));
  // Triangles under q 0.9 by where their 1D vertices are: on an intersection (shared, fixed),
  // only on a boundary (nodeBoundary), or none.
  std::array<std::size_t, 3> lowWhere{};
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (m.triangleQuality[t] >= 0.9) continue;
    bool inter = false, boundary = false;
    for (int i : m.triangles[t]) {
      inter = inter || m.nodeOnIntersection[static_cast<std::size_t>(i)];
      boundary = boundary || m.nodeBoundary[static_cast<std::size_t>(i)];
    }
    ++lowWhere[inter ? 0 : boundary ? 1 : 2];
  }
  std::printf(
      "triangles under q 0.9: %zu with an intersection node, %zu with boundary nodes only, %zu neither\n",
      lowWhere[0], lowWhere[1], lowWhere[2]);
  const QualityStats& q = m.report.quality;
  std::printf(
      "quality: %zu triangles, mean q %.4f, p01 q %.4f, min angle %.2f deg, <20 deg %zu, <10 deg %zu\n",
      m.triangles.size(), q.meanQ, q.p01Q, q.minAngleDeg, q.anglesUnder20, q.anglesUnder10);
  return 0;
}
