// SPDX-License-Identifier: GPL-3.0-or-later
// Tuning bench for the Paper method's relaxation of split faces: SplitPaper -> SeedParticles ->
// RelaxParticles (options from the command line) -> TriangulateFaces, with a trace of the max
// overlap and figures on what is left at the end (worst pairs, E14 excess, spacing, quality).
//
// Usage: BenchPaperRelax network.csv|hexagons:N radius threads [key=value ...]
//   hexagons:N is BenchMesh's synthetic network (bench/RandomHexagons.h); radius 0 = E1's.
//   base: MeshNetwork's Paper-method options (PaperMethodSeedOptions / PaperMethodRelaxOptions),
//         or with paper=1 SeedOptions{} and RelaxOptions{} (the paper's placement, damped relaxer)
//   relax keys: steps dt cn cg quench slide fire dtmax dtmin alpha falpha finc fdec delay
//         perface e14 turn kg relief (Traction::reliefSteps) reliefx kgmin e15 group (1: one E16 plane per
//         joint, the default; 0: per face, the default with paper=1) sleep skin conv
//   seed keys: seed rmin hex (1 lattice) jitter chord (shared-edge offset, r) cross (r)
//   split key: small (1: the paper's small-face rule, faces with an edge under 4 r removed)
//   output: trace=N (max overlap every N checks) worst=N faces=N
//           timing=1: the relaxer's passes timed (RelaxStep.h's PassTiming): thread-seconds
//           in the parallel regions, inside work units, and lost at forks and barriers
#include "IndependentChecks.h"
#include "RandomHexagons.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/mesh/Quality.h"
#include "jointmesh/paper/SplitPaper.h"
#include "mesh/TriangulateFaces.h"
#include "paper/PaperRecipes.h"
#include "paper/Seeding.h"
#include "relax/NeighbourList.h"
#include "relax/RelaxParticles.h"
#include "relax/RelaxStep.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The process's CPU time (all threads): less sensitive than wall time to a loaded machine.
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s network.csv radius threads [key=value ...]\n", argv[0]);
    return 2;
  }
  std::map<std::string, double> kv;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos) continue;
    kv[a.substr(0, eq)] = std::atof(a.substr(eq + 1).c_str());
  }
  auto get = [&](const char* k, double d) { return kv.count(k) ? kv[k] : d; };
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  const std::string source = argv[1];
  const std::string prefix = "hexagons:";
  JointNetwork network;
  if (source.rfind(prefix, 0) == 0) {
    const int count = std::atoi(source.c_str() + prefix.size());
    network = bench::RandomHexagons(count, bench::DefaultSide(count), 7);  // as BenchMesh
  } else {
    network = ReadNetworkCsv(source);
  }
  const int threads = std::atoi(argv[3]);
  const NetworkGeometry geometry = PrepareNetwork(network, GeometryOptions{});
  double dMax = 0.0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  const double r = std::atof(argv[2]) > 0.0 ? std::atof(argv[2]) : AutomaticRadius(dMax);
  SplitOptions splitOptions;
  if (get("small", 0) > 0.5) splitOptions.smallFaceEdge = 4.0 * r;  // the paper's small-face rule
  const SplitResult split = SplitPaper(geometry, splitOptions);
  std::vector<PlanarPolygon> faces;
  for (const Face& f : split.faces) faces.push_back(f.polygon);
  std::printf("%s: %zu joints, r %.4g, D_max %.4g, faces removed by the small-face rule %zu\n", argv[1],
              network.joints.size(), r, dMax, split.removed.size());

  SeedOptions so = PaperMethodSeedOptions(r, 1, threads);
  if (get("paper", 0) > 0.5) {  // the paper's own seeding and the plain damped relaxer as the base
    so = SeedOptions{};
    so.radius = r;
  }
  so.seed = static_cast<std::uint32_t>(get("seed", so.seed));
  so.threads = threads;
  so.minDistanceFactor = get("rmin", so.minDistanceFactor);
  so.interior = get("hex", so.interior == SeedOptions::Interior::JitteredHexagonal) > 0.5
                    ? SeedOptions::Interior::JitteredHexagonal
                    : SeedOptions::Interior::PaperRandom;
  so.latticeJitter = get("jitter", so.latticeJitter);
  so.sharedEdgeOffset = get("chord", so.sharedEdgeOffset);
  so.crossFaceDistance = get("cross", so.crossFaceDistance);
  SeedReport sr;
  double t0 = Now();
  Particles p = SeedParticles(faces, so, sr);
  const double tSeed = Now() - t0;

  RelaxOptions ro = get("paper", 0) > 0.5 ? RelaxOptions{} : PaperMethodRelaxOptions();
  ro.run.threads = threads;
  ro.traction.maxDiameter = dMax;
  ro.run.maxSteps = static_cast<int>(get("steps", ro.run.maxSteps));
  ro.integrator.timeStep = get("dt", ro.integrator.timeStep);
  ro.contact.normalDamping = get("cn", ro.contact.normalDamping);
  ro.contact.globalDamping = get("cg", ro.contact.globalDamping);
  ro.integrator.quenchVelocity = get("quench", ro.integrator.quenchVelocity) > 0.5;
  ro.limits.slideAtInPlaneLimit = get("slide", ro.limits.slideAtInPlaneLimit) > 0.5;
  ro.integrator.kind =
      get("fire", ro.integrator.kind == Integrator::Fire) > 0.5 ? Integrator::Fire : Integrator::Damped;
  ro.integrator.fire.maxTimeStep = get("dtmax", ro.integrator.fire.maxTimeStep);
  ro.integrator.fire.minTimeStep = get("dtmin", ro.integrator.fire.minTimeStep);
  ro.integrator.fire.alphaStart = get("alpha", ro.integrator.fire.alphaStart);
  ro.integrator.fire.alphaDecay = get("falpha", ro.integrator.fire.alphaDecay);
  ro.integrator.fire.increase = get("finc", ro.integrator.fire.increase);
  ro.integrator.fire.decrease = get("fdec", ro.integrator.fire.decrease);
  ro.integrator.fire.delay = static_cast<int>(get("delay", ro.integrator.fire.delay));
  ro.integrator.fire.perFace = get("perface", ro.integrator.fire.perFace) > 0.5;
  ro.plane.maxNormalTurn = get("turn", ro.plane.maxNormalTurn);
  ro.traction.factor = get("kg", ro.traction.factor);
  ro.traction.reliefSteps = static_cast<int>(get("relief", ro.traction.reliefSteps));
  ro.traction.reliefMultiplier = get("reliefx", ro.traction.reliefMultiplier);
  ro.traction.minimumFactor = get("kgmin", ro.traction.minimumFactor);
  // One E16 plane per joint (RelaxOptions::Plane::group), as MeshNetwork's Paper method; group=0:
  // the paper's plane per face (the faithful path's).
  if (get("group", get("paper", 0) > 0.5 ? 0 : 1) != 0)
    for (const Face& f : split.faces) ro.plane.group.push_back(f.joint);
  ro.run.convergenceOverlap = get("conv", ro.run.convergenceOverlap);
  ro.limits.inPlaneOffset = get("e15", ro.limits.inPlaneOffset);
  ro.plane.keepWithinNormalLimit = get("e14", ro.plane.keepWithinNormalLimit) > 0.5;
  ro.speed.skin = get("skin", ro.speed.skin);
  ro.speed.sleepingFaces = get("sleep", ro.speed.sleepingFaces) > 0.5;
  const int trace = static_cast<int>(get("trace", 0));
  const Particles initial = p;
  int calls = 0;
  jointmesh::detail::PassTiming& timing = jointmesh::detail::RelaxPassTiming();
  timing = jointmesh::detail::PassTiming{};
  timing.enabled = get("timing", 0) > 0.5;
  t0 = Now();
  const double cpu0 = CpuSeconds();
  const RelaxReport rr = RelaxParticles(faces, p, ro, [&](double, double m) {
    ++calls;
    if (trace > 0 && calls % trace == 0)
      std::printf("  step %d: max overlap %.3f r\n", calls * ro.run.checkInterval, m);
    return true;
  });
  const double tRelax = Now() - t0;
  const double cpuRelax = CpuSeconds() - cpu0;

  std::printf(
      "faces %zu, particles %zu, seed %.3f s (fallbacks %zu, faces warned %zu, smallest r_min %.3f r)\n",
      faces.size(), p.Size(), tSeed, sr.fallbacks, sr.warnings.size(), sr.minDistanceUsed);
  if (get("warnings", 0) > 0.5)
    for (const Diagnostic& d : sr.warnings) std::printf("  %s\n", d.message.c_str());
  std::printf(
      "relax: %d steps (%s), max overlap %.3f r (initial %.3f), %.3f s, %.1f M particle-steps/s, builds %d, "
      "E14 clamps %zu, E14 plane corrections %zu, E15 clamps %zu, FIRE restarts %d, final dt %.3f, normal "
      "turn %.2f deg, awake particle-steps %.1f%%\n",
      rr.steps, rr.converged ? "converged" : "NOT converged", rr.maxOverlap, rr.initialMaxOverlap, tRelax,
      1e-6 * double(p.Size()) * rr.steps / tRelax, rr.neighbourBuilds, rr.normalClamps, rr.planeCorrections,
      rr.inPlaneClamps, rr.fireRestarts, rr.finalTimeStep, rr.maxNormalTurn,
      100.0 * rr.awakeParticleSteps / std::max(1.0, double(p.Size()) * rr.steps));
  std::printf("traction: k_g %.3g -> %.3g k_n, %d reliefs (first at step %d)\n", rr.tractionStiffness,
              rr.finalTractionStiffness, rr.tractionReliefs, rr.firstReliefStep);
  std::printf("neighbour builds: %.3f s, %.0f%% of the relaxation\n", rr.neighbourBuildSeconds,
              100.0 * rr.neighbourBuildSeconds / tRelax);
  std::printf("relax CPU %.3f s (all threads), %.1f M particle-steps per CPU-second\n", cpuRelax,
              1e-6 * double(p.Size()) * rr.steps / cpuRelax);
  if (timing.enabled)
    for (int pass = 0; pass < 2; ++pass) {
      const double region = timing.regionThreadSeconds[pass], busy = timing.busySeconds[pass];
      std::printf(
          "%s pass: %lld regions, %.3f thread-s in regions, %.3f in work units, %.3f lost (%.0f%%, %.1f us "
          "per region)\n",
          pass == 0 ? "gather" : "group", timing.regions[pass], region, busy, region - busy,
          100.0 * (region - busy) / std::max(1e-12, region),
          1e6 * (region - busy) / std::max(1LL, timing.regions[pass]));
    }

  {
    // Checksum of the relaxed positions (for bitwise comparisons of code changes).
    double sum = 0.0;
    for (std::size_t i = 0; i < p.Size(); ++i)
      sum += (p.x[i] + 2.0 * p.y[i] + 3.0 * p.z[i]) * double(i % 7 + 1);
    std::printf("position checksum %.17g\n", sum);
  }
  {
    // The relaxed state's neighbour list and contacts: what a step reads (the roofline's bytes).
    jointmesh::detail::NeighbourList list;
    const double rr0 = p.radius, cutoff = (2.0 + std::max(0.05, ro.speed.skin)) * rr0;
    list.Build(p.x.data(), p.y.data(), p.z.data(), p.Size(), cutoff, threads);
    std::size_t contacts = 0;
    for (std::size_t i = 0; i < p.Size(); ++i)
      for (int k = list.Start()[i]; k < list.Start()[i + 1]; ++k) {
        const std::size_t j = static_cast<std::size_t>(list.Index()[static_cast<std::size_t>(k)]);
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
        contacts += dx * dx + dy * dy + dz * dz < 4.0 * rr0 * rr0;
      }
    std::printf("list at the end: %.2f neighbours a particle (cutoff %.2f r), %.2f contacts\n",
                double(list.Index().size()) / double(p.Size()), cutoff / r,
                double(contacts) / double(p.Size()));
  }
  // E14 against the joint plane, E15 from the start, and the worst pairs.
  double e14 = 0.0, e15 = 0.0;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const PlanarPolygon& jp = geometry.joints[static_cast<std::size_t>(split.faces[p.face[i]].joint)].polygon;
    e14 = std::max(e14, std::abs(jp.plane.SignedDistance(p.Position(i))) / r);
    const Vec3 e = p.Position(i) - initial.Position(i);
    const Vec3 n0 = faces[static_cast<std::size_t>(p.face[i])].plane.normal;
    e15 = std::max(e15, (e - e.dot(n0) * n0).norm() / r);
  }
  {
    // Particles held at the E15 limit (offset >= 9.9 r), by face: where the in-plane slack ran out.
    std::map<int, int> atLimit;
    int boundaryAtLimit = 0, total = 0;
    for (std::size_t i = 0; i < p.Size(); ++i) {
      const Vec3 e = p.Position(i) - initial.Position(i);
      const Vec3 n0 = faces[static_cast<std::size_t>(p.face[i])].plane.normal;
      if ((e - e.dot(n0) * n0).norm() / r < 9.9) continue;
      ++atLimit[p.face[i]];
      ++total;
      boundaryAtLimit += p.boundary[i] ? 1 : 0;
    }
    std::printf("at the E15 limit: %d particles (%d boundary) on %zu faces:", total, boundaryAtLimit,
                atLimit.size());
    int shown = 0;
    for (const auto& [f, count] : atLimit)
      if (shown++ < 12) std::printf(" face %d: %d", f, count);
    std::printf("\n");
  }
  // Every contact once (the independent pair search of the tests), kept per particle for the
  // worst-pair details and the force chain below.
  std::vector<std::vector<std::size_t>> contactsOf(p.Size());
  struct Pair {
    double delta;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  std::map<int, double> faceMax;
  test::ForPairsCloser(p, 2 * r, [&](std::size_t i, std::size_t j, double d) {
    contactsOf[i].push_back(j);
    contactsOf[j].push_back(i);
    const double delta = (2 * r - d) / r;
    faceMax[p.face[i]] = std::max(faceMax[p.face[i]], delta);
    if (delta > 0.15) pairs.push_back({delta, i, j});
  });
  std::vector<int> contacts(p.Size(), 0);
  for (std::size_t i = 0; i < p.Size(); ++i) contacts[i] = static_cast<int>(contactsOf[i].size());
  // Each face's fitted normal against its initial one, in degrees (faces of at least 3 particles).
  std::map<int, double> turnOf;
  {
    std::map<int, std::vector<Vec3>> pts;
    for (std::size_t i = 0; i < p.Size(); ++i) pts[p.face[i]].push_back(p.Position(i));
    for (const auto& [f, v] : pts) {
      if (v.size() < 3) continue;
      const double c = std::min(
          1.0, std::abs(test::FitPlane(v).normal.dot(faces[static_cast<std::size_t>(f)].plane.normal)));
      turnOf[f] = std::acos(c) * 180 / 3.14159265358979;
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.delta > b.delta; });
  std::printf("E14 max %.4f r (joint plane), E15 max %.3f r; pairs > 0.15 r: %zu\n", e14, e15, pairs.size());
  for (std::size_t k = 0; k < std::min<std::size_t>(pairs.size(), get("worst", 8)); ++k) {
    const Pair& q = pairs[k];
    auto disp = [&](std::size_t i, bool normal) {
      const Vec3 e = p.Position(i) - initial.Position(i);
      const Vec3 n0 = faces[static_cast<std::size_t>(p.face[i])].plane.normal;
      return (normal ? std::abs(e.dot(n0)) : (e - e.dot(n0) * n0).norm()) / r;
    };
    std::printf("  %.3f r: moved %.2f/%.2f r, normal %.2f/%.2f r; ", q.delta, disp(q.i, false),
                disp(q.j, false), disp(q.i, true), disp(q.j, true));
    std::printf("faces %d/%d (joints %d/%d), boundary %d/%d, contacts %d/%d\n", p.face[q.i], p.face[q.j],
                geometry.joints[static_cast<std::size_t>(split.faces[p.face[q.i]].joint)].id,
                geometry.joints[static_cast<std::size_t>(split.faces[p.face[q.j]].joint)].id, p.boundary[q.i],
                p.boundary[q.j], contacts[q.i], contacts[q.j]);
  }

  {
    // Faces by their max overlap: particle count, area, and the area fraction they would pack.
    std::map<int, std::size_t> count;
    for (std::size_t i = 0; i < p.Size(); ++i) ++count[p.face[i]];
    std::vector<std::pair<double, int>> worstFaces;
    for (const auto& [f, m] : faceMax) worstFaces.push_back({m, f});
    std::sort(worstFaces.rbegin(), worstFaces.rend());
    for (std::size_t k = 0; k < std::min<std::size_t>(worstFaces.size(), get("faces", 6)); ++k) {
      const int f = worstFaces[k].second;
      const PlanarPolygon& poly = faces[static_cast<std::size_t>(f)];
      std::printf(
          "  face %d (joint %d): max overlap %.3f r, %zu particles, area %.1f r^2, diameter %.1f r, "
          "N pi r^2 / S %.3f, normal turn %.2f deg\n",
          f, geometry.joints[static_cast<std::size_t>(split.faces[f].joint)].id, worstFaces[k].first,
          count[f], poly.Area() / (r * r), poly.Diameter() / r,
          double(count[f]) * 3.14159265 * r * r / poly.Area(), turnOf.count(f) ? turnOf.at(f) : 0.0);
    }
  }
  {
    // By face diameter (in r): faces, their mean max overlap, the faces at or above the
    // criterion, and E13's predicted centre squeeze factor D^2 / (24 D_max) (hexagonal packing
    // under the accumulated traction, k_g at the start).
    const double dMaxR = dMax / r, factor = ro.traction.factor;
    std::map<int, std::tuple<int, double, int>> bins;
    for (const auto& [f, m] : faceMax) {
      const double d = faces[static_cast<std::size_t>(f)].Diameter() / r;
      auto& b = bins[std::min(7, static_cast<int>(d / 10))];
      ++std::get<0>(b);
      std::get<1>(b) += m;
      std::get<2>(b) += m >= ro.run.convergenceOverlap;
    }
    for (const auto& [k, b] : bins) {
      const double mid = 10.0 * k + 5.0;
      std::printf(
          "  faces %2d-%s r across: %5d, mean max overlap %.3f r, %d at or above %.2f r; E13 centre "
          "squeeze at %.0f r: %.3f r\n",
          10 * k, k == 7 ? "  " : std::to_string(10 * k + 10).c_str(), std::get<0>(b),
          std::get<1>(b) / std::get<0>(b), std::get<2>(b), ro.run.convergenceOverlap, mid,
          factor * mid * mid / (24.0 * dMaxR));
    }
  }
  {
    // Faces whose fitted normal turned most.
    std::map<int, std::size_t> sizes;
    for (std::size_t i = 0; i < p.Size(); ++i) ++sizes[p.face[i]];
    std::vector<std::tuple<double, int, std::size_t>> turns;
    for (const auto& [f, t] : turnOf) turns.push_back({t, f, sizes[f]});
    std::sort(turns.rbegin(), turns.rend());
    std::size_t over4 = 0;
    for (const auto& t : turns) over4 += std::get<0>(t) >= 4.0;
    std::printf("faces turned >= 4 deg: %zu;", over4);
    for (std::size_t k = 0; k < std::min<std::size_t>(turns.size(), 5); ++k)
      std::printf(
          " face %d (%zu particles, area %.1f r^2): %.2f deg;", std::get<1>(turns[k]), std::get<2>(turns[k]),
          faces[static_cast<std::size_t>(std::get<1>(turns[k]))].Area() / (r * r), std::get<0>(turns[k]));
    std::printf("\n");
  }
  {
    // Pairs above the criterion by kind, and how many faces they touch: same face (interior,
    // with a boundary particle), the other half of a split joint, another joint; members at the
    // E15 limit (offset >= 9.9 r) and on faces held at the normal-turn bound.
    const double crit = ro.run.convergenceOverlap;
    std::map<int, bool> atTurn;
    if (ro.plane.maxNormalTurn > 0)
      for (const auto& [f, t] : turnOf) atTurn[f] = t > ro.plane.maxNormalTurn - 0.01;
    auto atE15 = [&](std::size_t i) {
      const Vec3 e = p.Position(i) - initial.Position(i);
      const Vec3 n0 = faces[static_cast<std::size_t>(p.face[i])].plane.normal;
      return (e - e.dot(n0) * n0).norm() / r >= 9.9;
    };
    std::size_t interior = 0, withBoundary = 0, sameJoint = 0, otherJoint = 0, clamped = 0, turned = 0;
    std::map<int, int> faceHits;
    for (const Pair& q : pairs) {
      if (q.delta < crit) continue;
      const int fi = p.face[q.i], fj = p.face[q.j];
      if (fi == fj)
        (p.boundary[q.i] || p.boundary[q.j] ? withBoundary : interior)++;
      else if (split.faces[fi].joint == split.faces[fj].joint)
        ++sameJoint;
      else
        ++otherJoint;
      clamped += atE15(q.i) || atE15(q.j);
      turned += atTurn[fi] || atTurn[fj];
      ++faceHits[fi];
      ++faceHits[fj];
    }
    std::printf(
        "pairs >= %.2f r: same face interior %zu, same face with boundary %zu, split halves %zu, other "
        "joints %zu; "
        "with an E15-limit member %zu, on a face at the turn bound %zu; faces involved %zu\n",
        crit, interior, withBoundary, sameJoint, otherJoint, clamped, turned, faceHits.size());
  }
  if (!pairs.empty() && get("detail", 0) > 0.5) {
    // Every contact of the two particles of the worst pair.
    for (std::size_t i : {pairs.front().i, pairs.front().j}) {
      std::printf("  particle %zu (face %d, boundary %d):", i, p.face[i], p.boundary[i]);
      for (std::size_t j : contactsOf[i]) {
        const double d = (p.Position(i) - p.Position(j)).norm();
        std::printf(" [%zu face %d b%d %.3f r]", j, p.face[j], p.boundary[j], (2 * r - d) / r);
      }
      std::printf("\n");
    }
  }
  if (!pairs.empty() && get("chain", 0) > 0.5) {
    // The force chain through the worst pair: from each end, follow the most overlapped contact
    // that continues the line (direction within 35 degrees), and say what every member is.
    auto describe = [&](std::size_t i, double delta) {
      const Vec3 e = p.Position(i) - initial.Position(i);
      const Vec3 n0 = faces[static_cast<std::size_t>(p.face[i])].plane.normal;
      std::printf("    %zu: face %d b%d, overlap %.3f r, E15 offset %.2f r, E14 offset %.2f r, contacts %d\n",
                  i, p.face[i], p.boundary[i], delta, (e - e.dot(n0) * n0).norm() / r, e.dot(n0) / r,
                  contacts[i]);
    };
    const Pair& w = pairs.front();
    for (int side = 0; side < 2; ++side) {
      std::size_t prev = side == 0 ? w.i : w.j, cur = side == 0 ? w.j : w.i;
      std::printf("  chain from %zu through %zu:\n", prev, cur);
      describe(prev, w.delta);
      describe(cur, w.delta);
      for (int k = 0; k < 30; ++k) {
        const Vec3 dir = (p.Position(cur) - p.Position(prev)).normalized();
        std::size_t best = cur;
        double bestDelta = 0.02;
        for (std::size_t j : contactsOf[cur]) {
          const Vec3 e = p.Position(j) - p.Position(cur);
          const double delta = (2 * r - e.norm()) / r;
          if (e.normalized().dot(dir) > 0.82 && delta > bestDelta) {
            bestDelta = delta;
            best = j;
          }
        }
        if (best == cur) break;
        describe(best, bestDelta);
        prev = cur;
        cur = best;
      }
    }
  }
  t0 = Now();
  TriangleMesh mesh;
  TriangulationOptions to;
  to.numberOfThreads = threads;
  TriangulateFaces(faces, p, to, mesh);
  const double tTri = Now() - t0;
  std::vector<Vec3> nodes(p.Size());
  for (std::size_t i = 0; i < p.Size(); ++i) nodes[i] = p.Position(i);
  const QualityStats q = ComputeQuality(nodes, mesh.triangles, p.face);
  {
    std::vector<int> triangleJoint(mesh.face.size());
    for (std::size_t t = 0; t < mesh.face.size(); ++t) triangleJoint[t] = split.faces[mesh.face[t]].joint;
    std::set<std::size_t> involved;
    const std::size_t overlaps = test::CountSameJointOverlaps(
        nodes, mesh.triangles, mesh.face, triangleJoint, r,
        [&](int joint) -> const Plane& {
          return geometry.joints[static_cast<std::size_t>(joint)].polygon.plane;
        },
        [&](std::size_t t) { involved.insert(t); });
    std::printf("overlapping triangle pairs between faces of one joint: %zu (%zu triangles)\n", overlaps,
                involved.size());
  }
  std::printf(
      "triangulate %.3f s: mean q %.4f, p01 q %.4f, min q %.4f, <20: %zu, <10: %zu, spacing %.4f r (cv "
      "%.4f)\n",
      tTri, q.meanQ, q.p01Q, q.minQ, q.anglesUnder20, q.anglesUnder10, q.spacingMean / r, q.spacingCV);
  return 0;
}
