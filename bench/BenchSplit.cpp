// SPDX-License-Identifier: GPL-3.0-or-later
// Prints the time of pair search, intersection and paper splitting for dfn128 (path as argv[1])
// and for a generated network of 10,000 hexagons. Not a test: it only prints figures.
#include "jointmesh/Geometry.h"
#include "jointmesh/NetworkCsv.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// N regular hexagons of circumradius in [0.75, 1.25], uniformly random centres in [0, L]^3 and
// isotropic random normals. For thin disks of radius R the mean number of neighbours a disk
// meets is N pi^2 R^3 / L^3 (excluded volume pi^2 R^3), so L = 29 gives about 4 for N = 10,000.
JointNetwork Hexagons(int n, double side, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  JointNetwork net;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(side * uni(rng), side * uni(rng), side * uni(rng));
    const Vec3 normal = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
    const double r = 0.75 + 0.5 * uni(rng), phase = 2.0 * M_PI * uni(rng);
    Joint j;
    j.id = i + 1;
    j.setId = 1;
    for (int k = 0; k < 6; ++k) {
      const double a = phase + k * M_PI / 3.0;
      j.vertices.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
    }
    net.joints.push_back(std::move(j));
  }
  return net;
}

void Run(const char* name, const JointNetwork& net) {
  const double t0 = Now();
  const NetworkGeometry g = PrepareNetwork(net, {});
  const double t1 = Now();
  const SplitResult s = SplitPaper(g, {});
  const double t2 = Now();
  const auto graphs = BuildJointGraphs(g);
  const double t3 = Now();
  std::size_t crossings = 0;
  for (const IntersectionSegment& seg : g.segments) crossings += seg.kind == ContactKind::Crossing;
  std::size_t graphEdges = 0;
  for (const JointGraph& jg : graphs) graphEdges += jg.edges.size();
  std::printf("%s: %zu joints, %zu segments (%zu crossing), %zu faces, %zu graph edges\n", name,
              g.joints.size(), g.segments.size(), crossings, s.faces.size(), graphEdges);
  std::vector<Box> boxes;
  for (const ValidJoint& j : g.joints) boxes.push_back(j.polygon.Bounds());
  const std::size_t candidates = FindOverlappingBoxes(boxes).size();
  std::printf("  pair search   %9.4f s (%zu candidate pairs of overlapping boxes)\n", g.secondsPairSearch,
              candidates);
  std::printf("  intersection  %9.4f s\n", g.secondsIntersection);
  std::printf("  prepare total %9.4f s (validation, pair search, intersection)\n", t1 - t0);
  std::printf("  split (paper) %9.4f s\n", t2 - t1);
  std::printf("  joint graphs  %9.4f s\n", t3 - t2);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    Run("dfn128", ReadNetworkCsv(argv[1]));
  } else {
    std::printf("usage: %s path/to/dfn128.csv (skipping dfn128)\n", argv[0]);
  }
  Run("hexagons10k", Hexagons(10000, 29.0, 12345));
  return 0;
}
