// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/MeshNetwork.h"

#include "conforming/MeshConforming.h"
#include "core/ProgressShares.h"
#include "core/Stopwatch.h"
#include "paper/MeshPaper.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace jointmesh {
namespace {

void CheckOptions(const MeshOptions& o) {
  auto bad = [](const std::string& why) { throw JointMeshError("invalid option: " + why); };
  if (!(o.particleRadius >= 0.0) || !std::isfinite(o.particleRadius)) bad("ParticleRadius must be >= 0");
  if (o.maximumNumberOfSteps < 0) bad("MaximumNumberOfSteps must be >= 0");
  if (!(o.convergenceOverlap >= kMinConvergenceOverlap && o.convergenceOverlap <= kMaxConvergenceOverlap))
    bad("ConvergenceOverlap must be in [" + std::to_string(kMinConvergenceOverlap) + ", " +
        std::to_string(kMaxConvergenceOverlap) + "], got " + std::to_string(o.convergenceOverlap));
  if (o.numberOfThreads < 0) bad("NumberOfThreads must be >= 0");
  if (o.paper.stallSteps < 0) bad("StallSteps must be >= 0");
  if (!(o.paper.tractionFactor >= kMinTractionFactor && o.paper.tractionFactor <= kMaxTractionFactor))
    bad("TractionFactor must be in [" + std::to_string(kMinTractionFactor) + ", " +
        std::to_string(kMaxTractionFactor) + "], got " + std::to_string(o.paper.tractionFactor));
  if (!(o.geometry.validation.planarityTolerance >= 0.0)) bad("PlanarityTolerance must be >= 0");
  if (o.geometry.clipToDomain && o.geometry.domain && !o.geometry.domain->IsValid())
    bad("DomainBounds must have min <= max");
}

double LargestDiameter(const NetworkGeometry& geometry) {
  double dMax = 0.0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  return dMax;
}

MeshResult MeshNetworkPhases(const JointNetwork& network, const MeshOptions& options,
                             const ProgressCallback& progress) {
  detail::Stopwatch watch;
  // The geometry's share of the progress; its answer (abort) is asked from the meshing on.
  const NetworkGeometry geometry = PrepareNetwork(network, options.geometry, [&](double fraction) {
    if (progress) progress(detail::ProgressShares::kGeometryEnd * fraction, 0.0);
  });
  if (geometry.joints.empty()) {
    MeshResult result;
    result.report.diagnostics = geometry.diagnostics;
    result.report.secondsGeometry = watch.Seconds();
    return result;
  }

  const double dMax = LargestDiameter(geometry);
  const double r = options.particleRadius > 0.0 ? options.particleRadius : AutomaticRadius(dMax);
  if (dMax / r > 1e5) {
    throw JointMeshError("ParticleRadius " + std::to_string(r) + " is absurdly small for joints up to " +
                         std::to_string(dMax) + " across (more than 1e5 particles per diameter)");
  }

  // MeshConforming's secondsGeometry already holds the pair search and the intersections; add
  // the rest of PrepareNetwork, measured before the run (not after it: that would count the whole
  // conforming run as geometry). MeshPaper's holds the splitting.
  const double secondsPrepare = watch.Seconds();
  if (options.method == Method::Conforming) {
    MeshResult result = MeshConforming(geometry, options, r, progress);
    result.report.secondsGeometry +=
        secondsPrepare - geometry.secondsPairSearch - geometry.secondsIntersection;
    return result;
  }
  MeshResult result = MeshPaper(geometry, options, r, dMax, progress);
  result.report.secondsGeometry += secondsPrepare;
  return result;
}

}  // namespace

double AutomaticRadius(double dMax) {
  const double r = dMax / 60.0;
  if (!(r > 0.0) || !std::isfinite(r)) return 0.0;
  const double scale = std::pow(10.0, std::floor(std::log10(r)));
  // The small nudge keeps exact decimal values (0.1 -> 0.1) from rounding one digit down.
  return std::floor(r / scale * (1.0 + 1e-12)) * scale;
}

MeshResult MeshNetwork(const JointNetwork& network, const MeshOptions& options,
                       const ProgressCallback& progress) {
  CheckOptions(options);
  const detail::Stopwatch watch;
  MeshResult result = MeshNetworkPhases(network, options, progress);
  result.report.secondsTotal = watch.Seconds();
  return result;
}

}  // namespace jointmesh
