// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper/MeshPaper.h"

#include "core/ProgressShares.h"
#include "core/StallWatch.h"
#include "core/Stopwatch.h"
#include "jointmesh/paper/SplitPaper.h"
#include "mesh/TriangulateFaces.h"
#include "paper/PaperDistributed.h"
#include "paper/PaperProgress.h"
#include "paper/PaperRecipes.h"
#include "paper/Seeding.h"
#include "relax/RelaxParticles.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace jointmesh {
namespace {

// The faces after the paper's splitting, with their polygons for the particle phases.
struct PaperFaces {
  SplitResult split;
  std::vector<PlanarPolygon> polygons;
  std::vector<double> radius;  // a radius per face (the size field), empty: one radius
};

PaperFaces SplitIntoFaces(const NetworkGeometry& geometry, const PaperOptions& paper, double r,
                          const std::vector<double>& jointRadius) {
  SplitOptions splitOptions;
  splitOptions.smallFaceEdge = paper.removeSmallFaces ? 4.0 * r : 0.0;
  if (paper.removeSmallFaces)
    for (double rj : jointRadius) splitOptions.jointSmallFaceEdge.push_back(4.0 * rj);
  PaperFaces faces{SplitPaper(geometry, splitOptions), {}, {}};
  faces.polygons.reserve(faces.split.faces.size());
  for (const Face& f : faces.split.faces) faces.polygons.push_back(f.polygon);
  if (!jointRadius.empty())
    for (const Face& f : faces.split.faces)
      faces.radius.push_back(jointRadius[static_cast<std::size_t>(f.joint)]);
  return faces;
}

Particles SeedFaces(const PaperFaces& paperFaces, const MeshOptions& options, double r, RunReport& report) {
  const std::vector<PlanarPolygon>& faces = paperFaces.polygons;
  SeedOptions seedOptions = options.paper.faithfulPaper
                                ? FaithfulPaperSeedOptions(r, options.randomSeed, options.numberOfThreads)
                                : PaperMethodSeedOptions(r, options.randomSeed, options.numberOfThreads);
  seedOptions.faceRadius = paperFaces.radius;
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
  return particles;
}

RelaxOptions FaceRelaxOptions(const MeshOptions& options, const PaperFaces& faces, double maxDiameter) {
  const SplitResult& split = faces.split;
  RelaxOptions relaxOptions =
      options.paper.faithfulPaper ? FaithfulPaperRelaxOptions() : PaperMethodRelaxOptions();
  relaxOptions.contact.faceRadius = faces.radius;
  relaxOptions.run.maxSteps = options.maximumNumberOfSteps;
  relaxOptions.run.convergenceOverlap = options.convergenceOverlap;
  relaxOptions.run.threads = options.numberOfThreads;
  relaxOptions.traction.maxDiameter = maxDiameter;  // E13 uses D_max of the input joints
  relaxOptions.traction.factor = options.paper.tractionFactor;
  // One E16 plane per joint: with a plane per face the halves of a split joint settle at
  // different offsets along the normal and slide over each other (dfn128: 1,345 overlapping
  // triangle pairs). The faithful path keeps the paper's plane per face.
  if (!options.paper.faithfulPaper)
    for (const Face& f : split.faces) relaxOptions.plane.group.push_back(f.joint);
  return relaxOptions;
}

void RelaxFaces(const PaperFaces& faces, const MeshOptions& options, double maxDiameter,
                const ProgressCallback& progress, const detail::RelaxExchange* exchange, Particles& particles,
                RunReport& report) {
  const RelaxOptions relaxOptions = FaceRelaxOptions(options, faces, maxDiameter);
  // The stall criterion rides on the progress call (one max overlap per check). Not on the
  // faithful path: the paper's damped dynamics plateau for thousands of steps and then converge
  // (dfn128 stalled at 4000 steps, 0.216 r).
  const int stallSteps = options.paper.faithfulPaper ? 0 : options.paper.stallSteps;
  detail::StallWatch stall(stallSteps / std::max(1, relaxOptions.run.checkInterval), 0.01);
  bool stalled = false;
  // The fraction reported follows the max overlap's approach to the criterion (steps / maxSteps
  // alone jumped from 1% to done on a run converging after 200 of 20,000 steps).
  detail::PaperProgress fractionDone(relaxOptions.run.convergenceOverlap);
  const RelaxReport relax = RelaxParticles(
      faces.polygons, particles, relaxOptions,
      [&](double fraction, double overlap) {
        if (progress && !progress(fractionDone.AtCheck(fraction, overlap), overlap)) return false;
        stalled = stallSteps > 0 && stall.Stalled(overlap);
        return !stalled;
      },
      exchange);
  report.steps = relax.steps;
  report.converged = relax.converged;
  report.aborted = relax.aborted && !stalled;
  report.stalled = stalled;
  report.maxOverlap = relax.maxOverlap;
  report.awakeParticleSteps = relax.awakeParticleSteps;
  if (exchange) {
    char line[240];
    std::snprintf(
        line, sizeof line,
        "halo on rank %d of %d: %.0f halo particles sent a step on average over %d steps, %.0f bytes "
        "sent in all (halo and %d neighbour-list builds)",
        exchange->rank, exchange->ranks, relax.haloParticleSteps / std::max(1, relax.steps), relax.steps,
        relax.bytesSent, relax.neighbourBuilds);
    report.diagnostics.push_back({Severity::Info, -1, -1, line});
  }
  if (relax.tractionReliefs > 0) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "traction relief: the max overlap stalled under E13's traction, so k_g was halved "
                  "%d time(s) from step %d, to %g of TractionFactor's",
                  relax.tractionReliefs, relax.firstReliefStep,
                  relax.finalTractionStiffness / relax.tractionStiffness);
    report.diagnostics.push_back({Severity::Info, -1, -1, line});
  }
  if (stalled) {
    report.diagnostics.push_back({Severity::Warning, -1, -1,
                                  "relaxation stalled: its max overlap did not improve by 1% in " +
                                      std::to_string(options.paper.stallSteps) + " steps; stopped after " +
                                      std::to_string(relax.steps) + " steps at " +
                                      std::to_string(relax.maxOverlap) + " r, above " +
                                      std::to_string(options.convergenceOverlap) + " r"});
  } else if (!relax.converged && !relax.aborted) {
    report.diagnostics.push_back({Severity::Warning, -1, -1,
                                  "relaxation hit the step limit (" + std::to_string(relax.steps) +
                                      " steps) with max overlap " + std::to_string(relax.maxOverlap) +
                                      " r, above " + std::to_string(options.convergenceOverlap) + " r"});
  }
}

void StoreNodes(const NetworkGeometry& geometry, const PaperFaces& faces, const Particles& particles,
                MeshResult& result) {
  const SplitResult& split = faces.split;
  const std::size_t n = particles.Size();
  // The size field's point array Size: each node's 2 r_f.
  result.nodeSize.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    result.nodeSize[i] =
        2.0 * (faces.radius.empty() ? result.report.radius
                                    : faces.radius[static_cast<std::size_t>(particles.face[i])]);
  result.nodes.resize(n);
  result.nodeFace.assign(particles.face.begin(), particles.face.end());
  result.nodeBoundary.assign(particles.boundary.begin(), particles.boundary.end());
  result.nodeJointId.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.nodes[i] = particles.Position(i);
    result.nodeJointId[i] = geometry.joints[split.faces[particles.face[i]].joint].id;
  }
}

// Nodes the relaxation threw out of their face's node cloud (the cloud rule of
// TriangulationOptions): kept as nodes, in no triangle. One warning for the run, listing the
// faces, so a large network does not drown the report.
void ReportIsolatedNodes(const NetworkGeometry& geometry, const SplitResult& split,
                         const TriangulationReport& triangulation, double cloudEdgeFactor,
                         RunReport& report) {
  if (triangulation.isolated.empty()) return;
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
  std::snprintf(factor, sizeof factor, "%g", cloudEdgeFactor);
  report.diagnostics.push_back(
      {Severity::Warning, -1, -1,
       std::to_string(total) + " nodes on " + std::to_string(triangulation.isolated.size()) +
           " faces are in no triangle (no Delaunay triangle of their face with all edges within " + factor +
           " r: thrown out of the node cloud by the relaxation): " + list});
}

// `owner` (several ranks): the faces of other ranks, which have no particles here, are not
// reported as getting no triangle.
void TriangulateNodes(const NetworkGeometry& geometry, const PaperFaces& faces, const Particles& particles,
                      int threads, const detail::RelaxExchange* owner, MeshResult& result) {
  RunReport& report = result.report;
  TriangleMesh mesh;
  TriangulationOptions triangulationOptions;
  triangulationOptions.numberOfThreads = threads;
  triangulationOptions.faceRadius = faces.radius;  // the cloud rule at each face's r_f (size field)
  const TriangulationReport triangulation =
      TriangulateFaces(faces.polygons, particles, triangulationOptions, mesh);
  for (int f : triangulation.degenerateFaces) {
    if (owner && owner->faceOwner[static_cast<std::size_t>(f)] != owner->rank) continue;
    report.diagnostics.push_back({Severity::Warning, geometry.joints[faces.split.faces[f].joint].id, -1,
                                  "face " + std::to_string(f) + " got no triangle (too few nodes)"});
  }
  ReportIsolatedNodes(geometry, faces.split, triangulation, triangulationOptions.cloudEdgeFactor, report);
  result.triangles = std::move(mesh.triangles);
  result.triangleFace = std::move(mesh.face);
  result.triangleJointId.resize(result.triangles.size());
  result.triangleSetId.resize(result.triangles.size());
  result.triangleQuality.resize(result.triangles.size());
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    const ValidJoint& joint = geometry.joints[faces.split.faces[result.triangleFace[t]].joint];
    result.triangleJointId[t] = joint.id;
    result.triangleSetId[t] = joint.setId;
    const auto& tri = result.triangles[t];
    result.triangleQuality[t] = RadiusRatio(result.nodes[tri[0]], result.nodes[tri[1]], result.nodes[tri[2]]);
  }
  report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
}

}  // namespace

MeshResult MeshPaper(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                     double maxDiameter, const std::vector<double>& jointRadius,
                     const ProgressCallback& progress) {
  MeshResult result;
  RunReport& report = result.report;
  report.radius = radius;
  report.diagnostics = geometry.diagnostics;

  detail::Stopwatch watch;
  const PaperFaces faces = SplitIntoFaces(geometry, options.paper, radius, jointRadius);
  report.smallestSize = report.largestSize = 2.0 * radius;
  if (!faces.radius.empty()) {
    report.smallestSize = 2.0 * *std::min_element(faces.radius.begin(), faces.radius.end());
    report.largestSize = 2.0 * *std::max_element(faces.radius.begin(), faces.radius.end());
  }
  report.removedFaces = faces.split.removed;
  report.faces = faces.split.faces.size();
  report.secondsGeometry = watch.Lap();
  // The phases before the relaxation report their end (maxOverlap 0: not a relaxation check);
  // their answer is not asked, the relaxation's first check honours an abort.
  if (progress) progress(detail::ProgressShares::kPaperSplitEnd, 0.0);

  Particles particles = SeedFaces(faces, options, radius, report);
  report.secondsSeed = watch.Lap();
  if (progress) progress(detail::ProgressShares::kPaperSeedEnd, 0.0);

  // Several ranks: every rank split and seeded every face alike; the joints are shared out.
  const bool distributed = detail::PaperDistributed(options.distributed);
  detail::PaperOwnership own;
  if (distributed) {
    own = detail::OwnPaperJoints(options.distributed, geometry, faces.split, particles);
    result.jointOwnerRank = own.jointOwner;
  }
  const detail::RelaxExchange* exchange = distributed ? &own.relax : nullptr;
  RelaxFaces(faces, options, maxDiameter, progress, exchange, particles, report);
  report.secondsRelax = watch.Lap();

  // After the relaxation the run is past stopping (an abort stops the relaxation only): the
  // callback's answer is not asked for; an aborted run reports nothing more.
  const bool reportProgress = progress && !report.aborted;
  if (reportProgress) progress(detail::PaperProgress::RelaxationDone(), report.maxOverlap);
  const std::size_t allParticles = particles.Size();
  if (distributed) particles = detail::OwnedParticles(particles, own.relax, result.nodeGlobalId);
  StoreNodes(geometry, faces, particles, result);
  if (distributed) {
    // A failure on one rank only (the triangulation is the rank's own) reaches every rank
    // before the numbering's collective.
    std::string failure;
    try {
      if (!report.aborted)
        TriangulateNodes(geometry, faces, particles, options.numberOfThreads, exchange, result);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    AgreeOnFailure(options.distributed, failure);
  } else if (!report.aborted) {
    TriangulateNodes(geometry, faces, particles, options.numberOfThreads, exchange, result);
  }
  if (distributed) detail::NumberPaperPiece(options.distributed, own.relax, allParticles, result);
  report.secondsTriangulate = watch.Lap();
  if (reportProgress) progress(1.0, report.maxOverlap);
  return result;
}

}  // namespace jointmesh
