// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end figures of MeshNetwork: time per phase, steps, particle-steps per second, quality.
// Usage: BenchMesh [--paper] [--seed N] network.csv|hexagons:N|dense:N [radius=0 (automatic)] [threads...]
//        BenchMesh --write hexagons:N|dense:N out.csv (the network as a CSV, for bench/dense_vs_gmsh.py)
// hexagons:N is bench/RandomHexagons.h's network of N hexagons (circumradius 0.75-1.25, each
// meeting about 4 others): at the automatic radius (E1: 0.04) its faces are as wide in units of r
// as dfn128's, so N scales the particle count the way a bigger network does (N = 1900: about
// 1,000,000 particles), unlike a smaller radius, which makes every face wider. dense:N is issue 18's
// dense network (RandomHexagons.h's DenseHexagons: circumradius 1-2.5 in a 20 m box; N = 1000).
// Memory: the peak resident set of each run (VmHWM, reset before the run through
// /proc/self/clear_refs) minus the resident set before it, per output node.
#include "RandomHexagons.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkCsv.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

// A field of /proc/self/status in bytes (VmRSS, VmHWM); 0 where there is none.
double StatusBytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  double kb = 0;
  while (in >> key) {
    if (key == std::string(field) + ":") {
      in >> kb;
      return 1024.0 * kb;
    }
    in.ignore(1 << 16, '\n');
  }
  return 0;
}

// The network of a BenchMesh source: a CSV file, hexagons:N or dense:N.
jointmesh::JointNetwork Source(const std::string& source) {
  const std::string prefix = "hexagons:", dense = "dense:";
  if (source.rfind(prefix, 0) == 0) {
    const int n = std::atoi(source.c_str() + prefix.size());
    return jointmesh::bench::RandomHexagons(n, jointmesh::bench::DefaultSide(n), 7);
  }
  if (source.rfind(dense, 0) == 0)
    return jointmesh::bench::DenseHexagons(std::atoi(source.c_str() + dense.size()));
  return jointmesh::ReadNetworkCsv(source);
}

// Resets the peak resident set (VmHWM) to the current one (Linux >= 4.0).
void ResetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--write") {  // the source's network as a CSV file
    try {
      std::ofstream out(argv[3]);
      jointmesh::WriteNetworkCsv(Source(argv[2]), out);
      return out ? 0 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }
  jointmesh::Method method = jointmesh::MeshOptions{}.method;
  if (argc > 1 && std::string(argv[1]) == "--paper") {
    method = jointmesh::Method::Paper;
    ++argv;
    --argc;
  }
  std::uint32_t seed = jointmesh::MeshOptions{}.randomSeed;
  if (argc > 2 && std::string(argv[1]) == "--seed") {
    seed = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
    argv += 2;
    argc -= 2;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s [--paper] [--seed N] network.csv [radius] [threads...]\n", argv[0]);
    return 2;
  }
  try {
    const std::string source = argv[1];
    const jointmesh::JointNetwork network = Source(source);
    const double radius = argc > 2 ? std::atof(argv[2]) : 0.0;
    std::vector<int> threads;
    for (int i = 3; i < argc; ++i) threads.push_back(std::atoi(argv[i]));
    if (threads.empty()) threads = {1, 2};
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures survive an interrupted run
    std::printf("%s: %zu joints\n", argv[1], network.joints.size());
    for (int t : threads) {
      jointmesh::MeshOptions options;
      options.method = method;
      options.randomSeed = seed;
      options.particleRadius = radius;
      options.numberOfThreads = t;
      ResetPeak();
      const double baseline = StatusBytes("VmRSS");
      const jointmesh::MeshResult m = jointmesh::MeshNetwork(network, options);
      const jointmesh::RunReport& r = m.report;
      // Sleeping faces: the share of the particle-steps integrated, and their rate.
      std::string awake;
      if (r.awakeParticleSteps > 0 && r.steps > 0 && r.secondsRelax > 0) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "; %.0f%% awake, %.1f M integrated/s",
                      100.0 * r.awakeParticleSteps / (double(r.particles) * r.steps),
                      1e-6 * r.awakeParticleSteps / r.secondsRelax);
        awake = buf;
      }
      std::printf(
          "%s, threads %d: r %.4g, faces %zu, particles %zu, triangles %zu, steps %d (%s, max overlap %.3f "
          "r)\n"
          "  geometry %.3f s, seed %.3f s, relax %.3f s (%.1f M particle-steps/s%s), triangulate %.3f s, "
          "total %.3f s wall\n"
          "  quality: mean q %.4f, p01 q %.4f, min q %.4f, angles<20: %zu, <10: %zu, spacing %.4f r (cv "
          "%.4f)\n",
          method == jointmesh::Method::Paper ? "paper" : "conforming", t, r.radius, r.faces, r.particles,
          m.triangles.size(), r.steps,
          r.converged ? "converged" : (r.stalled ? "NOT converged, stalled" : "NOT converged"), r.maxOverlap,
          r.secondsGeometry, r.secondsSeed, r.secondsRelax,
          r.secondsRelax > 0 ? 1e-6 * double(r.particles) * r.steps / r.secondsRelax : 0.0, awake.c_str(),
          r.secondsTriangulate, r.secondsTotal, r.quality.meanQ, r.quality.p01Q, r.quality.minQ,
          r.quality.anglesUnder20, r.quality.anglesUnder10, r.quality.spacingMean / r.radius,
          r.quality.spacingCV);
      if (method == jointmesh::Method::Conforming) {
        const jointmesh::SmallFeatureCounts& f = r.smallFeatures;
        std::printf(
            "  small features: %zu angles < 25 deg, %zu sizes < the spacing; triangles < 25 deg %zu "
            "(explained "
            "%zu, unexplained %zu, farthest %.2f spacings from a feature); spacing cv per joint (median) "
            "%.4f\n",
            f.smallAngle, f.smallSize, f.trianglesUnder25, f.explained, f.unexplained, f.farthest,
            r.quality.spacingCVJointMedian);
      }
      const double peak = StatusBytes("VmHWM") - baseline;
      std::printf(
          "  nodes %zu, intersection lines %zu; seed + relax + triangulate %.3f thread-s; peak RSS %.1f MB "
          "above the baseline (%.1f MB), %.0f bytes per node\n",
          m.nodes.size(), m.intersections.size(), r.secondsSeed + r.secondsRelax + r.secondsTriangulate,
          1e-6 * peak, 1e-6 * baseline, peak / std::max<double>(1.0, double(m.nodes.size())));
      // FNV-1a over the node coordinates' bits and the triangles: equal checksums, identical mesh.
      std::uint64_t h = 1469598103934665603ull;
      auto mix = [&](const void* p, std::size_t n) {
        const unsigned char* bytes = static_cast<const unsigned char*>(p);
        for (std::size_t k = 0; k < n; ++k) h = (h ^ bytes[k]) * 1099511628211ull;
      };
      for (const auto& x : m.nodes) mix(x.data(), 3 * sizeof(double));
      for (const auto& tr : m.triangles) mix(tr.data(), 3 * sizeof(int));
      std::printf("  mesh checksum %016llx\n", static_cast<unsigned long long>(h));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
