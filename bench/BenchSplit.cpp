// SPDX-License-Identifier: GPL-3.0-or-later
// Prints the time of pair search, intersection and paper splitting for dfn128 (path as argv[1])
// and for a generated network of 10,000 hexagons. Not a test: it only prints figures.
#include "RandomHexagons.h"
#include "conforming/BuildJointGraphs.h"
#include "geometry/FindOverlappingBoxes.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/paper/SplitPaper.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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
  Run("hexagons10k", bench::RandomHexagons(10000, 29.0, 12345));
  return 0;
}
