// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end figures of MeshNetwork: time per phase, steps, particle-steps per second, quality.
// Usage: BenchMesh [--paper] network.csv [radius=0 (automatic)] [threads...]
#include "jointmesh/Mesher.h"
#include "jointmesh/NetworkCsv.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  jointmesh::Method method = jointmesh::MeshOptions{}.method;
  if (argc > 1 && std::string(argv[1]) == "--paper") {
    method = jointmesh::Method::Paper;
    ++argv;
    --argc;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s [--paper] network.csv [radius] [threads...]\n", argv[0]);
    return 2;
  }
  try {
    const jointmesh::JointNetwork network = jointmesh::ReadNetworkCsv(argv[1]);
    const double radius = argc > 2 ? std::atof(argv[2]) : 0.0;
    std::vector<int> threads;
    for (int i = 3; i < argc; ++i) threads.push_back(std::atoi(argv[i]));
    if (threads.empty()) threads = {1, 2};
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures survive an interrupted run
    std::printf("%s: %zu joints\n", argv[1], network.joints.size());
    for (int t : threads) {
      jointmesh::MeshOptions options;
      options.method = method;
      options.particleRadius = radius;
      options.numberOfThreads = t;
      const jointmesh::MeshResult m = jointmesh::MeshNetwork(network, options);
      const jointmesh::RunReport& r = m.report;
      const double total = r.secondsGeometry + r.secondsSeed + r.secondsRelax + r.secondsTriangulate;
      std::printf(
          "%s, threads %d: r %.4g, faces %zu, particles %zu, triangles %zu, steps %d (%s, max overlap %.3f "
          "r)\n"
          "  geometry %.3f s, seed %.3f s, relax %.3f s (%.1f M particle-steps/s), triangulate %.3f s, "
          "total %.3f s\n"
          "  quality: mean q %.4f, p01 q %.4f, min q %.4f, angles<20: %zu, <10: %zu, spacing %.4f r (cv "
          "%.4f)\n",
          method == jointmesh::Method::Paper ? "paper" : "conforming", t, r.radius, r.faces, r.particles,
          m.triangles.size(), r.steps, r.converged ? "converged" : "NOT converged", r.maxOverlap,
          r.secondsGeometry, r.secondsSeed, r.secondsRelax,
          r.secondsRelax > 0 ? 1e-6 * double(r.particles) * r.steps / r.secondsRelax : 0.0,
          r.secondsTriangulate, total, r.quality.meanQ, r.quality.p01Q, r.quality.minQ,
          r.quality.anglesUnder20, r.quality.anglesUnder10, r.quality.spacingMean / r.radius,
          r.quality.spacingCV);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
