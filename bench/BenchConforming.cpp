// SPDX-License-Identifier: GPL-3.0-or-later
// Prints per-phase times, counts and quality of the conforming method for a network file
// (argv[1], e.g. Examples/Data/dfn128.csv) and for a generated network of hexagons sized for
// about 1,000,000 particles. Not a test: it only prints figures.
//
// Usage: BenchConforming [file.csv|hexagons:N|-] [radius=0.06] [steps=20000] [smoothing=100] [count=0 (E3)]
//                        [clearance=0.5] [hexagons=0] [threads=0] [refineRounds] [refineAngleDeg]
//                        [grading] [smoothingTolerance] [splitPasses]
//                        [starSweeps] [splitAngleDeg] [fire=0|1] [stallChecks] [stallImprovement]
//                        [maxRelaxSteps] [smoothingRetriangulate] [seeding=0 random|1 lattice]
//                        [seed] [latticeFit=0|1] [smoothingStep]
// hexagons > 0 also meshes that many random hexagons (3300 gives about 1e6 particles at r = 0.05).
#include "RandomHexagons.h"
#include "conforming/MeshConforming.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Bench(const char* name, const JointNetwork& net, double r, const MeshOptions& mo,
           const ConformingOptions& co) {
  const double t0 = Now();
  GeometryOptions go;
  go.clipToDomain = net.domain.has_value();
  const NetworkGeometry g = PrepareNetwork(net, go);
  const double t1 = Now();
  MeshOptions withConforming = mo;
  withConforming.conforming = co;
  const MeshResult m = MeshConforming(g, withConforming, r);
  const double t2 = Now();
  std::size_t features = 0, oneD = 0;
  for (const Diagnostic& d : m.report.diagnostics)
    features += d.message.find("small feature") != std::string::npos;
  for (char c : m.nodeBoundary) oneD += c;
  const QualityStats& q = m.report.quality;
  std::printf("%s: r %.4g, %zu joints, %zu segments, %zu nodes, %zu triangles, %zu small features\n", name, r,
              g.joints.size(), g.segments.size(), m.nodes.size(), m.triangles.size(), features);
  std::printf("  wall: prepare %.3f s, mesh %.3f s (graphs + 1D %.3f s)\n", t1 - t0, t2 - t1,
              m.report.secondsGeometry - g.secondsPairSearch - g.secondsIntersection);
  std::printf(
      "  summed over joints (thread-seconds): seed %.3f s, relax %.3f s, triangulate + smooth %.3f s\n",
      m.report.secondsSeed, m.report.secondsRelax, m.report.secondsTriangulate);
  std::printf("  relax: max steps %d, converged %d, max overlap %.3f r\n", m.report.steps,
              m.report.converged ? 1 : 0, m.report.maxOverlap);
  std::printf(
      "  quality: mean q %.4f, p01 q %.4f, min q %.4f, min angle %.2f deg, <20 deg %zu, <10 deg %zu\n",
      q.meanQ, q.p01Q, q.minQ, q.minAngleDeg, q.anglesUnder20, q.anglesUnder10);
  for (const Diagnostic& d : m.report.diagnostics)
    if (d.message.rfind("conforming:", 0) == 0) std::printf("  %s\n", d.message.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  auto arg = [&](int i, double def) { return argc > i ? std::atof(argv[i]) : def; };
  const double r = arg(2, 0.06);
  MeshOptions mo;
  mo.method = Method::Conforming;
  mo.maximumNumberOfSteps = static_cast<int>(arg(3, 20000));
  ConformingOptions co;
  co.smoothingIterations = static_cast<int>(arg(4, co.smoothingIterations));
  co.count = static_cast<InteriorCount>(static_cast<int>(arg(5, static_cast<int>(co.count))));
  co.edgeClearance = arg(6, co.edgeClearance);
  const int hexagons = static_cast<int>(arg(7, 0));
  mo.numberOfThreads = static_cast<int>(arg(8, 0));
  co.refineRounds = static_cast<int>(arg(9, co.refineRounds));
  co.refineAngleDeg = arg(10, co.refineAngleDeg);
  co.grading = arg(11, co.grading);
  co.smoothingTolerance = arg(12, co.smoothingTolerance);
  co.splitPasses = static_cast<int>(arg(13, co.splitPasses));
  co.starSweeps = static_cast<int>(arg(14, co.starSweeps));
  co.splitAngleDeg = arg(15, co.splitAngleDeg);
  if (argc > 16) co.relaxIntegrator = arg(16, 0) != 0 ? Integrator::Fire : Integrator::Damped;
  co.stallChecks = static_cast<int>(arg(17, co.stallChecks));
  co.stallImprovement = arg(18, co.stallImprovement);
  co.maxRelaxSteps = static_cast<int>(arg(19, co.maxRelaxSteps));
  co.smoothingRetriangulate = arg(20, co.smoothingRetriangulate);
  co.seeding = static_cast<ConformingSeeding>(static_cast<int>(arg(21, static_cast<int>(co.seeding))));
  mo.randomSeed = static_cast<std::uint32_t>(arg(22, static_cast<double>(mo.randomSeed)));
  co.latticeFit = arg(23, co.latticeFit ? 1 : 0) != 0;
  co.smoothingStep = arg(24, co.smoothingStep);
  const std::string source = argc > 1 ? argv[1] : "-";
  if (source.rfind("hexagons:", 0) == 0) {  // BenchMesh's hexagons:N, at the radius given
    const int n = std::atoi(source.c_str() + 9);
    Bench(source.c_str(), bench::RandomHexagons(n, bench::DefaultSide(n), 7), r, mo, co);
  } else if (source != "-") {
    Bench(argv[1], ReadNetworkFile(argv[1]).network, r, mo, co);
  }
  if (hexagons > 0)
    Bench("hexagons", bench::RandomHexagons(hexagons, bench::DefaultSide(hexagons), 7), 0.05, mo, co);
  return 0;
}
