// SPDX-License-Identifier: GPL-3.0-or-later
// Seeding and relaxation figures: per phase time, steps, particle-steps per second, on 1 and 2
// threads, for dfn128 (r = 0.06) and for the same network at a radius giving about 1,000,000
// particles. The joints are used whole as faces (no splitting here).
//
// Usage: BenchRelax path/to/dfn128.csv [r_big (default 0.015)] [big max steps (default 20000)]
//        [dt] [c_n] [c_g]   (the last three override the relaxer defaults, for tuning)

#include "jointmesh/geometry/Validation.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "paper/Seeding.h"
#include "relax/RelaxParticles.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Mean and coefficient of variation of the nearest same-face neighbour distance, in r.
void Spacing(const Particles& p, double& mean, double& cv) {
  const double r = p.radius;
  const double h = 4.0 * r;
  std::vector<std::vector<std::size_t>> byFace;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (static_cast<std::size_t>(p.face[i]) >= byFace.size())
      byFace.resize(static_cast<std::size_t>(p.face[i]) + 1);
    byFace[static_cast<std::size_t>(p.face[i])].push_back(i);
  }
  double s = 0.0, s2 = 0.0;
  std::size_t count = 0;
  for (const auto& ids : byFace) {
    // Brute force in cells of a hash map would be faster; faces are small enough for a sort.
    for (std::size_t a = 0; a < ids.size(); ++a) {
      double best = 1e300;
      for (std::size_t b = 0; b < ids.size(); ++b) {
        if (a == b) continue;
        const double d = (p.Position(ids[a]) - p.Position(ids[b])).squaredNorm();
        if (d < best) best = d;
      }
      if (best < 1e300 && best < h * h * 100) {
        const double d = std::sqrt(best) / r;
        s += d;
        s2 += d * d;
        ++count;
      }
    }
  }
  mean = s / static_cast<double>(count);
  cv = std::sqrt(std::max(0.0, s2 / static_cast<double>(count) - mean * mean)) / mean;
}

void Run(const std::vector<PlanarPolygon>& faces, double r, int maxSteps, const RelaxOptions& base,
         bool spacing) {
  for (int threads : {1, 2}) {
    if (std::getenv("JM_BENCH_ONE") && threads == 2) break;
    SeedOptions so;
    so.radius = r;
    so.threads = threads;
    SeedReport sr;
    const std::clock_t c0 = std::clock();
    const double t0 = Now();
    Particles p = SeedParticles(faces, so, sr);
    const double t1 = Now();
    const std::clock_t c1 = std::clock();
    RelaxOptions ro = base;
    ro.run.threads = threads;
    ro.run.maxSteps = maxSteps;
    const bool trace = std::getenv("JM_BENCH_TRACE") != nullptr;
    const RelaxReport rr = RelaxParticles(faces, p, ro, [&](double f, double m) {
      if (trace) std::printf("      step %.0f max overlap %.4f\n", f * ro.run.maxSteps, m);
      return true;
    });
    const double t2 = Now();
    const std::clock_t c2 = std::clock();
    const double cpuSeed = static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
    const double cpuRelax = static_cast<double>(c2 - c1) / CLOCKS_PER_SEC;
    std::printf(
        "  r=%.4g threads=%d particles=%zu (requested %zu, fallbacks %zu)\n"
        "    seed  %.3f s wall (%.3f s CPU, all threads)\n"
        "    relax %.3f s wall (%.3f s CPU), steps %d, converged %d, max overlap %.4f r (initial %.3f), list "
        "builds %d,\n"
        "          %.2f M particle-steps/s wall (%.2f M per CPU-second), max normal turn %.3f deg, clamps "
        "E14 %zu E15 %zu\n",
        r, threads, p.Size(), sr.requested, sr.fallbacks, t1 - t0, cpuSeed, t2 - t1, cpuRelax, rr.steps,
        rr.converged ? 1 : 0, rr.maxOverlap, rr.initialMaxOverlap, rr.neighbourBuilds,
        static_cast<double>(p.Size()) * rr.steps / (t2 - t1) * 1e-6,
        static_cast<double>(p.Size()) * rr.steps / cpuRelax * 1e-6, rr.maxNormalTurn, rr.normalClamps,
        rr.inPlaneClamps);
    if (spacing && threads == 1) {
      double mean = 0.0, cv = 0.0;
      Spacing(p, mean, cv);
      std::printf("    nearest-neighbour spacing mean %.4f r, CV %.4f\n", mean, cv);
    }
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s dfn128.csv [r_big] [big_max_steps] [dt] [c_n] [c_g]\n", argv[0]);
    return 2;
  }
  const JointNetwork net = ReadNetworkCsv(argv[1]);
  const ValidationResult v = ValidateNetwork(net, ValidationOptions{});
  std::vector<PlanarPolygon> faces;
  for (const ValidJoint& j : v.joints) faces.push_back(j.polygon);
  const double rBig = argc > 2 ? std::atof(argv[2]) : 0.015;
  const int bigSteps = argc > 3 ? std::atoi(argv[3]) : 20000;
  RelaxOptions base;
  if (argc > 4) base.integrator.timeStep = std::atof(argv[4]);
  if (argc > 5) base.contact.normalDamping = std::atof(argv[5]);
  if (argc > 6) base.contact.globalDamping = std::atof(argv[6]);
  if (argc > 7) base.integrator.maxStepDisplacement = std::atof(argv[7]);
  if (std::getenv("JM_BENCH_SKIN")) base.speed.skin = std::atof(std::getenv("JM_BENCH_SKIN"));
  const int smallSteps = std::getenv("JM_BENCH_STEPS") ? std::atoi(std::getenv("JM_BENCH_STEPS")) : 20000;
  base.run.checkInterval = std::getenv("JM_BENCH_CHECK") ? std::atoi(std::getenv("JM_BENCH_CHECK")) : 10;
  std::printf("dfn128: %zu faces (whole joints); dt %.3g, c_n %.3g, c_g %.3g\n", faces.size(),
              base.integrator.timeStep, base.contact.normalDamping, base.contact.globalDamping);
  Run(faces, 0.06, smallSteps, base, true);
  if (rBig > 0.0) {
    std::printf("dfn128 scaled (smaller radius):\n");
    Run(faces, rBig, bigSteps, base, false);
  }
  return 0;
}
