// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/Mesher.h"

#include "jointmesh/ConformingMesher.h"
#include "jointmesh/Quality.h"
#include "jointmesh/Relaxation.h"
#include "jointmesh/Seeding.h"
#include "jointmesh/Triangulation.h"

#include "StallWatch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace jointmesh {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void CheckOptions(const MeshOptions& o) {
  auto bad = [](const std::string& why) { throw JointMeshError("invalid option: " + why); };
  if (!(o.particleRadius >= 0.0) || !std::isfinite(o.particleRadius)) bad("ParticleRadius must be >= 0");
  if (o.maximumNumberOfSteps < 0) bad("MaximumNumberOfSteps must be >= 0");
  if (!(o.convergenceOverlap >= kMinConvergenceOverlap && o.convergenceOverlap <= kMaxConvergenceOverlap))
    bad("ConvergenceOverlap must be in [" + std::to_string(kMinConvergenceOverlap) + ", " +
        std::to_string(kMaxConvergenceOverlap) + "], got " + std::to_string(o.convergenceOverlap));
  if (o.numberOfThreads < 0) bad("NumberOfThreads must be >= 0");
  if (o.stallSteps < 0) bad("StallSteps must be >= 0");
  if (!(o.tractionFactor >= kMinTractionFactor && o.tractionFactor <= kMaxTractionFactor))
    bad("TractionFactor must be in [" + std::to_string(kMinTractionFactor) + ", " +
        std::to_string(kMaxTractionFactor) + "], got " + std::to_string(o.tractionFactor));
  if (!(o.planarityTolerance >= 0.0)) bad("PlanarityTolerance must be >= 0");
  if (o.clipToDomain && o.domain && !o.domain->IsValid()) bad("DomainBounds must have min <= max");
}

}  // namespace

SeedOptions FaithfulPaperSeedOptions(double radius, std::uint32_t seed, int threads) {
  SeedOptions o;
  o.radius = radius;
  o.seed = seed;
  o.threads = threads;
  return o;
}

SeedOptions PaperMethodSeedOptions(double radius, std::uint32_t seed, int threads) {
  SeedOptions o = FaithfulPaperSeedOptions(radius, seed, threads);
  // A start near the crystalline minimum, without the two rows of a split chord on top of each
  // other: the random start quenches into a disordered packing whose force chains keep the max
  // overlap near 0.2 r for thousands of steps (docs/RELAXATION.md).
  o.interior = SeedOptions::Interior::JitteredHexagonal;
  o.sharedEdgeOffset = 1.0;
  // The whole face that a split chord crosses starts with its particles 1.8 r (3D) from the
  // chord's rows, so they do not sit on the line between the two rows (a saddle they leave
  // slowly) and the gap is nearly open from the start. With one plane per joint (the faces of a
  // joint can no longer dodge along the normal) dfn128 needs a median of 280 steps over 16
  // seeds (170-1020) against 410 (200-1300, 14 seeds) with 1.4 r (docs/RELAXATION.md).
  o.crossFaceDistance = 1.8;
  return o;
}

RelaxOptions PaperMethodRelaxOptions() {
  RelaxOptions o;
  // FIRE keeps the collective motion that spreads the crowded faces, which damping or
  // per-particle quenching kill; dt up to 0.6 and alpha 0.2 measured best on dfn128 (median
  // steps over six seeds 175 against 370 with Bitzek's alpha 0.1 on one lattice realisation,
  // 275 against 305 on another). Contact and global damping off: FIRE's mixing and restarts
  // take the energy out.
  UseMeasuredFire(o);
  // Split faces: boundary particles that reach E15 slide along it; E14 holds after the plane
  // projection; small faces squeezed between crossing faces do not tumble (< 4 degrees).
  o.slideAtInPlaneLimit = true;
  o.keepPlaneWithinNormalLimit = true;
  o.maxNormalTurn = 3.0;
  // Verlet skin 1.5 r: with sleeping faces the steps got cheap and the list builds dominated;
  // dfn128 (seeds 1 and 10, 180 and 240 steps): 49-51 builds and 0.97-1.08 s of relaxation
  // with 1 r, 32-33 builds and 0.64-0.65 s with 1.5 r, 24-26 builds and 0.59-0.64 s with 2 r.
  o.skin = 1.5;
  // The last part of a run is a few hot spots where faces meet: the balanced faces around them
  // sleep. dfn128 over 16 seeds: a median of 121 full-step equivalents (100-162) against 280
  // steps (170-1020) awake (docs/RELAXATION.md).
  o.sleepingFaces = true;
  return o;
}

RelaxOptions FaithfulPaperRelaxOptions() {
  RelaxOptions o;
  // The split chords' coincident rows throw particles to their E15 limit, and the crowded spots
  // oscillate at the damping's stability edge: without these two the run never converges.
  o.slideAtInPlaneLimit = true;
  o.quenchVelocity = true;
  return o;
}

double AutomaticRadius(double dMax) {
  const double r = dMax / 60.0;
  if (!(r > 0.0) || !std::isfinite(r)) return 0.0;
  const double scale = std::pow(10.0, std::floor(std::log10(r)));
  // The small nudge keeps exact decimal values (0.1 -> 0.1) from rounding one digit down.
  return std::floor(r / scale * (1.0 + 1e-12)) * scale;
}

namespace {

MeshResult MeshNetworkPhases(const JointNetwork& network, const MeshOptions& options,
                             const ProgressCallback& progress) {
  MeshResult result;
  RunReport& report = result.report;

  auto start = Clock::now();
  GeometryOptions geometryOptions;
  geometryOptions.validation.planarityTolerance = options.planarityTolerance;
  geometryOptions.clipToDomain = options.clipToDomain;
  geometryOptions.domain = options.domain;
  geometryOptions.skipBadJoints = options.skipBadJoints;
  const NetworkGeometry geometry = PrepareNetwork(network, geometryOptions);
  report.diagnostics = geometry.diagnostics;
  if (geometry.joints.empty()) {
    report.secondsGeometry = SecondsSince(start);
    return result;
  }

  double dMax = 0.0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  const double r = options.particleRadius > 0.0 ? options.particleRadius : AutomaticRadius(dMax);
  report.radius = r;
  if (dMax / r > 1e5) {
    throw JointMeshError("ParticleRadius " + std::to_string(r) + " is absurdly small for joints up to " +
                         std::to_string(dMax) + " across (more than 1e5 particles per diameter)");
  }

  // Conforming method (issue 5): the joints are meshed whole on their intersection graphs by
  // MeshConforming, whose secondsGeometry already holds the pair search and the intersections;
  // add the rest of PrepareNetwork, measured before the run (not after it: that would count the
  // whole conforming run as geometry).
  if (options.method == Method::Conforming) {
    const double secondsPrepare = SecondsSince(start);
    result = MeshConforming(geometry, options, r, progress);
    result.report.secondsGeometry +=
        secondsPrepare - geometry.secondsPairSearch - geometry.secondsIntersection;
    return result;
  }

  SplitOptions splitOptions;
  splitOptions.smallFaceEdge = options.removeSmallFaces ? 4.0 * r : 0.0;
  SplitResult split = SplitPaper(geometry, splitOptions);
  report.removedFaces = split.removed;
  report.faces = split.faces.size();
  std::vector<PlanarPolygon> faces;
  faces.reserve(split.faces.size());
  for (const Face& f : split.faces) faces.push_back(f.polygon);
  report.secondsGeometry = SecondsSince(start);

  start = Clock::now();
  const SeedOptions seedOptions =
      options.faithfulPaper ? FaithfulPaperSeedOptions(r, options.randomSeed, options.numberOfThreads)
                            : PaperMethodSeedOptions(r, options.randomSeed, options.numberOfThreads);
  SeedReport seedReport;
  Particles particles = SeedParticles(faces, seedOptions, seedReport);
  report.particles = particles.Size();
  // Faces that missed particles are named one by one; the r_min fallback (common with the
  // split-chord offset: the offset rows take room on small faces) is summed up in one warning.
  std::size_t lowered = 0;
  for (const Diagnostic& d : seedReport.warnings) {
    if (d.message.find("r_min lowered") != std::string::npos) {
      ++lowered;
      continue;
    }
    report.diagnostics.push_back(d);
  }
  if (lowered > 0) {
    report.diagnostics.push_back(
        {Severity::Warning, -1, -1,
         "seeding lowered r_min (E4) on " + std::to_string(lowered) + " of " + std::to_string(faces.size()) +
             " faces to place every particle, down to " + std::to_string(seedReport.minDistanceUsed) + " r"});
  }
  report.secondsSeed = SecondsSince(start);

  start = Clock::now();
  RelaxOptions relaxOptions = options.faithfulPaper ? FaithfulPaperRelaxOptions() : PaperMethodRelaxOptions();
  relaxOptions.maxSteps = options.maximumNumberOfSteps;
  relaxOptions.convergenceOverlap = options.convergenceOverlap;
  relaxOptions.threads = options.numberOfThreads;
  relaxOptions.maxDiameter = dMax;  // E13 uses D_max of the input joints
  relaxOptions.tractionFactor = options.tractionFactor;
  // One E16 plane per joint: with a plane per face the halves of a split joint settle at
  // different offsets along the normal and slide over each other (dfn128: 1,345 overlapping
  // triangle pairs). The faithful path keeps the paper's plane per face.
  if (!options.faithfulPaper)
    for (const Face& f : split.faces) relaxOptions.planeGroup.push_back(f.joint);

  // The stall criterion rides on the progress call (one max overlap per check). Not on the
  // faithful path: the paper's damped dynamics plateau for thousands of steps and then converge
  // (dfn128 stalled at 4000 steps, 0.216 r).
  const int stallSteps = options.faithfulPaper ? 0 : options.stallSteps;
  detail::StallWatch stall(stallSteps / std::max(1, relaxOptions.checkInterval), 0.01);
  bool stalled = false;
  const RelaxReport relax =
      RelaxParticles(faces, particles, relaxOptions, [&](double fraction, double overlap) {
        if (progress && !progress(fraction, overlap)) return false;
        stalled = stallSteps > 0 && stall.Stalled(overlap);
        return !stalled;
      });
  report.steps = relax.steps;
  report.converged = relax.converged;
  report.aborted = relax.aborted && !stalled;
  report.stalled = stalled;
  report.maxOverlap = relax.maxOverlap;
  report.awakeParticleSteps = relax.awakeParticleSteps;
  if (stalled) {
    report.diagnostics.push_back({Severity::Warning, -1, -1,
                                  "relaxation stalled: its max overlap did not improve by 1% in " +
                                      std::to_string(options.stallSteps) + " steps; stopped after " +
                                      std::to_string(relax.steps) + " steps at " +
                                      std::to_string(relax.maxOverlap) + " r, above " +
                                      std::to_string(options.convergenceOverlap) + " r"});
  } else if (!relax.converged && !relax.aborted) {
    report.diagnostics.push_back({Severity::Warning, -1, -1,
                                  "relaxation hit the step limit (" + std::to_string(relax.steps) +
                                      " steps) with max overlap " + std::to_string(relax.maxOverlap) +
                                      " r, above " + std::to_string(options.convergenceOverlap) + " r"});
  }
  report.secondsRelax = SecondsSince(start);

  start = Clock::now();
  const std::size_t n = particles.Size();
  result.nodes.resize(n);
  result.nodeFace.assign(particles.face.begin(), particles.face.end());
  result.nodeBoundary.assign(particles.boundary.begin(), particles.boundary.end());
  result.nodeJointId.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.nodes[i] = particles.Position(i);
    result.nodeJointId[i] = geometry.joints[split.faces[particles.face[i]].joint].id;
  }
  if (!report.aborted) {
    TriangleMesh mesh;
    TriangulationOptions triangulationOptions;
    triangulationOptions.numberOfThreads = options.numberOfThreads;
    const TriangulationReport triangulation = TriangulateFaces(faces, particles, triangulationOptions, mesh);
    for (int f : triangulation.degenerateFaces) {
      report.diagnostics.push_back({Severity::Warning, geometry.joints[split.faces[f].joint].id, -1,
                                    "face " + std::to_string(f) + " got no triangle (too few nodes)"});
    }
    // Nodes the relaxation threw out of their face's node cloud (the cloud rule of
    // TriangulationOptions): kept as nodes, in no triangle. One warning for the run, listing the
    // faces, so a large network does not drown the report.
    if (!triangulation.isolated.empty()) {
      std::size_t total = 0;
      std::string list;
      for (const IsolatedNodes& entry : triangulation.isolated) {
        total += entry.nodes;
        if (!list.empty()) list += ", ";
        list += "face " + std::to_string(entry.face) + " (joint " +
                std::to_string(geometry.joints[split.faces[entry.face].joint].id) +
                "): " + std::to_string(entry.nodes);
      }
      char factor[32];
      std::snprintf(factor, sizeof factor, "%g", triangulationOptions.cloudEdgeFactor);
      report.diagnostics.push_back(
          {Severity::Warning, -1, -1,
           std::to_string(total) + " nodes on " + std::to_string(triangulation.isolated.size()) +
               " faces are in no triangle (no Delaunay triangle of their face with all edges within " +
               factor + " r: thrown out of the node cloud by the relaxation): " + list});
    }
    result.triangles = std::move(mesh.triangles);
    result.triangleFace = std::move(mesh.face);
    result.triangleJointId.resize(result.triangles.size());
    result.triangleSetId.resize(result.triangles.size());
    result.triangleQuality.resize(result.triangles.size());
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
      const ValidJoint& joint = geometry.joints[split.faces[result.triangleFace[t]].joint];
      result.triangleJointId[t] = joint.id;
      result.triangleSetId[t] = joint.setId;
      const auto& tri = result.triangles[t];
      result.triangleQuality[t] =
          RadiusRatio(result.nodes[tri[0]], result.nodes[tri[1]], result.nodes[tri[2]]);
    }
    report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
  }
  report.secondsTriangulate = SecondsSince(start);
  return result;
}

}  // namespace

MeshResult MeshNetwork(const JointNetwork& network, const MeshOptions& options,
                       const ProgressCallback& progress) {
  CheckOptions(options);
  const Clock::time_point start = Clock::now();
  MeshResult result = MeshNetworkPhases(network, options, progress);
  result.report.secondsTotal = SecondsSince(start);
  return result;
}

}  // namespace jointmesh
