// SPDX-License-Identifier: GPL-3.0-or-later
// The size field (issue 12) on the power-law network: joints 0.5 to 25 across (a
// truncated power law of exponent 2.5, three Fisher sets, seed 12, box of side 30), meshed
// uniformly at the automatic radius (no grading) and with By Joint Size N (and intersection
// refinement k). Prints nodes, seconds, quality, and how many joints get fewer than N elements
// across their diameter (mean edge length above D_j / N).
//
// usage: BenchSizeField [joints=1000] [N=10] [k=2] [threads=0] [alpha=1.5] [side=30] [fine=0]
// fine = 1 also runs the uniform mesh at the smallest joint's spacing D_min / N (slow).
//        BenchSizeField --paper [joints=1000] [N=10] [threads=0] [side=30]: the Paper method with
//        By Joint Size N only: steps, seconds, max overlap, mean q, the fewest and median mean
//        edges across a joint (D_j / mean edge), joints under N across.
//        BenchSizeField --write out.csv [joints=1000] [alpha=1.5] [side=30]: the network as a CSV
//        (for bench/sizefield_vs_gmsh.py), nothing meshed.
#include "TestSupport.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace jointmesh;

namespace {

// D_j / (mean edge length) of every meshed joint, sorted.
std::vector<double> EdgesAcross(const JointNetwork& net, const MeshResult& m) {
  std::map<int, double> diameter;
  for (const Joint& j : net.joints) {
    double d = 0;
    for (const Vec3& a : j.vertices)
      for (const Vec3& b : j.vertices) d = std::max(d, (a - b).norm());
    diameter[j.id] = d;
  }
  std::map<int, std::pair<double, int>> sum;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const Vec3& a = m.nodes[static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>(c)])];
      const Vec3& b =
          m.nodes[static_cast<std::size_t>(m.triangles[t][static_cast<std::size_t>((c + 1) % 3)])];
      sum[m.triangleJointId[t]].first += (a - b).norm();
      ++sum[m.triangleJointId[t]].second;
    }
  std::vector<double> across;
  for (const auto& [id, s] : sum) across.push_back(diameter[id] / (s.first / s.second));
  std::sort(across.begin(), across.end());
  return across;
}

// Joints whose mean edge length is above D_j / n (fewer than n edges across), or with no triangle.
int Coarse(const JointNetwork& net, const MeshResult& m, double n) {
  const std::vector<double> across = EdgesAcross(net, m);
  return static_cast<int>(net.joints.size() - across.size()) +
         static_cast<int>(std::count_if(across.begin(), across.end(), [n](double k) { return k < n; }));
}

int RunPaper(int argc, char** argv) {
  const int joints = argc > 2 ? std::atoi(argv[2]) : 1000;
  const double n = argc > 3 ? std::atof(argv[3]) : 10;
  const double side = argc > 5 ? std::atof(argv[5]) : 30;
  const JointNetwork net = test::PowerLawNetwork(joints, 1.5, side);
  MeshOptions o;
  o.method = Method::Paper;
  o.numberOfThreads = argc > 4 ? std::atoi(argv[4]) : 0;
  o.sizeField.mode = SizeFieldMode::ByJointSize;
  o.sizeField.elementsAcross = n;
  const MeshResult m = MeshNetwork(net, o);
  const RunReport& r = m.report;
  const std::vector<double> across = EdgesAcross(net, m);
  int under = 0;
  for (double a : across) under += a < n;
  std::printf(
      "paper by joint size N=%g: %zu joints, %zu faces, %zu nodes, %d steps, %s, max overlap %.3f, "
      "relax s %.2f, total s %.2f, q mean %.4f, meshed %zu, edges across fewest %.2f median %.2f, "
      "joints under %g across %d\n",
      n, net.joints.size(), r.faces, m.nodes.size(), r.steps,
      r.converged ? "converged" : (r.stalled ? "stalled" : "not converged"), r.maxOverlap, r.secondsRelax,
      r.secondsTotal, r.quality.meanQ, r.meshedJointIds.size(), across.empty() ? 0.0 : across.front(),
      across.empty() ? 0.0 : across[across.size() / 2], n, under);
  return 0;
}

void Run(const char* label, const JointNetwork& net, const MeshOptions& o, double n) {
  const MeshResult m = MeshNetwork(net, o);
  const RunReport& r = m.report;
  std::printf(
      "%-28s nodes %8zu  s %7.2f  q mean %.4f p01 %.4f min %.3f  <20deg %6zu  sizes %.4g..%.4g  "
      "joints under %g across %d  meshed %zu\n",
      label, m.nodes.size(), r.secondsTotal, r.quality.meanQ, r.quality.p01Q, r.quality.minQ,
      r.quality.anglesUnder20, r.smallestSize, r.largestSize, n, Coarse(net, m, n), r.meshedJointIds.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--paper") return RunPaper(argc, argv);
  if (argc >= 3 && std::string(argv[1]) == "--write") {
    std::ofstream out(argv[2]);
    WriteNetworkCsv(
        test::PowerLawNetwork(argc > 3 ? std::atoi(argv[3]) : 1000, argc > 4 ? std::atof(argv[4]) : 1.5,
                              argc > 5 ? std::atof(argv[5]) : 30),
        out);
    return out ? 0 : 1;
  }
  const int joints = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double n = argc > 2 ? std::atof(argv[2]) : 10;
  const double k = argc > 3 ? std::atof(argv[3]) : 2;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 0;
  const double alpha = argc > 5 ? std::atof(argv[5]) : 1.5;
  const double side = argc > 6 ? std::atof(argv[6]) : 30;
  const JointNetwork net = test::PowerLawNetwork(joints, alpha, side);
  double area = 0, dMin = 1e300;
  for (const Joint& j : net.joints) {
    Vec3 s = Vec3::Zero();
    double d = 0;
    for (std::size_t i = 0; i < j.vertices.size(); ++i) {
      s += j.vertices[i].cross(j.vertices[(i + 1) % j.vertices.size()]);
      for (const Vec3& b : j.vertices) d = std::max(d, (j.vertices[i] - b).norm());
    }
    area += 0.5 * s.norm();
    dMin = std::min(dMin, d);
  }
  std::printf(
      "power-law network: %zu joints, area %.1f, smallest joint %.3g across; uniform at its spacing "
      "D / %g: about %.3g nodes (area / h^2)\n",
      net.joints.size(), area, dMin, n, area / ((dMin / n) * (dMin / n)));
  MeshOptions uniform;
  uniform.numberOfThreads = threads;
  Run("uniform (automatic r)", net, uniform, n);
  MeshOptions graded = uniform;
  graded.sizeField.mode = SizeFieldMode::ByJointSize;
  graded.sizeField.elementsAcross = n;
  Run("by joint size", net, graded, n);
  graded.sizeField.intersectionRefinement = k;
  Run("by joint size + k", net, graded, n);
  if (argc > 7 && std::atoi(argv[7]) == 1) {
    MeshOptions fine = uniform;
    fine.particleRadius = 0.5 * dMin / n;
    Run("uniform at D_min / N", net, fine, n);
  }
  return 0;
}
