// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/MeshNetwork.h"

#include "conforming/MeshConforming.h"
#include "conforming/SizeField.h"
#include "core/Constants.h"
#include "core/ProgressShares.h"
#include "core/Stopwatch.h"
#include "paper/MeshPaper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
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
  if (!(o.maximumNumberOfNodes >= 1.0)) bad("MaximumNumberOfNodes must be >= 1");
  if (!(o.geometry.validation.planarityTolerance >= 0.0)) bad("PlanarityTolerance must be >= 0");
  const SizeFieldOptions& f = o.sizeField;
  if (!(f.elementsAcross > 0) || !std::isfinite(f.elementsAcross)) bad("ElementsAcross must be > 0");
  if (!(f.minimumSize >= 0) || !std::isfinite(f.minimumSize)) bad("MinimumSize must be >= 0");
  if (!(f.maximumSize >= 0) || !std::isfinite(f.maximumSize)) bad("MaximumSize must be >= 0");
  if (f.maximumSize > 0 && f.maximumSize < f.minimumSize) bad("MaximumSize must be 0 or >= MinimumSize");
  if (!(f.intersectionRefinement >= 1) || !std::isfinite(f.intersectionRefinement))
    bad("IntersectionRefinement must be >= 1");
  if (!(f.gradation > 0) || !std::isfinite(f.gradation)) bad("SizeGradation must be > 0");
  if (o.geometry.clipToDomain && o.geometry.domain && !o.geometry.domain->IsValid())
    bad("DomainBounds must have min <= max");
}

double LargestDiameter(const NetworkGeometry& geometry) {
  double dMax = 0.0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  return dMax;
}

// The resource guard: refuses before seeding (or the 1D discretisation) allocates anything that
// grows with 1 / r^2.
// With the size field each joint counts at its own h_j / 2 (the intersection refinement's extra
// nodes are not counted), `sizes` = 2r otherwise.
void CheckResources(const NetworkGeometry& geometry, const std::vector<double>& sizes, double maximumNodes) {
  double nodes = 0.0, r = INFINITY;
  for (std::size_t k = 0; k < geometry.joints.size(); ++k) {
    const double rk = 0.5 * sizes[k];
    r = std::min(r, rk);
    nodes += geometry.joints[k].polygon.Area() / (detail::kPi * rk * rk) +
             geometry.joints[k].polygon.Perimeter() / (2.0 * rk);
  }
  if (nodes <= maximumNodes) return;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "ParticleRadius %.6g needs about %.3g nodes on %zu joints (about %.3g GB of memory), "
                "above MaximumNumberOfNodes %.6g: raise ParticleRadius or MaximumNumberOfNodes",
                r, nodes, geometry.joints.size(), nodes * kBytesPerNodeEstimate / 1e9, maximumNodes);
  throw JointMeshError(buf);
}

// Precision: a node can only sit on the doubles near its coordinates, spaced ulp(|x|) apart
// (0.125 at 1e15). Refused when that spacing exceeds 1% of r (the mesh would be visibly
// snapped), a Warning above 1e-6 r. No internal recentring: the result is in the input's
// coordinates, and shifting them would round every vertex (not exact-preserving).
std::optional<Diagnostic> CheckPrecision(const NetworkGeometry& geometry, double r) {
  double m = 0.0;
  for (const ValidJoint& j : geometry.joints)
    for (const Vec3& v : j.polygon.vertices) m = std::max(m, v.cwiseAbs().maxCoeff());
  const double ulp = std::nextafter(m, std::numeric_limits<double>::infinity()) - m;
  if (!(ulp > 1e-6 * r)) return std::nullopt;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "coordinates up to %.3g are resolved only to %.3g (the spacing of doubles there), %.3g times "
                "the particle radius %.3g: move the network near the origin",
                m, ulp, ulp / r, r);
  if (ulp > 1e-2 * r) throw JointMeshError(std::string("precision lost: ") + buf);
  return Diagnostic{Severity::Warning, -1, -1, std::string("precision: ") + buf};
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
  // The size field's h_j per joint: the Conforming method's base sizes, the Paper method's
  // radius per face (h_j / 2 for every face of joint j; the uniform mode keeps the one radius).
  const std::vector<double> sizes = options.sizeField.Active()
                                        ? JointBaseSizes(geometry, options.sizeField, r)
                                        : std::vector<double>(geometry.joints.size(), 2 * r);
  CheckResources(geometry, sizes, options.maximumNumberOfNodes);
  const std::optional<Diagnostic> precision = CheckPrecision(geometry, r);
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
    if (precision) result.report.diagnostics.push_back(*precision);
    return result;
  }
  std::vector<double> jointRadius;
  if (options.sizeField.mode != SizeFieldMode::Uniform)
    for (double h : sizes) jointRadius.push_back(0.5 * h);
  MeshResult result = MeshPaper(geometry, options, r, dMax, jointRadius, progress);
  result.report.secondsGeometry += secondsPrepare;
  if (options.sizeField.intersectionRefinement > 1.0)
    result.report.diagnostics.push_back(
        {Severity::Warning, -1, -1,
         "IntersectionRefinement: the Paper method has one size per joint (every face of a joint "
         "at h_j / 2); the refinement near intersections is the Conforming method's"});
  if (precision) result.report.diagnostics.push_back(*precision);
  return result;
}

// Every input joint into exactly one of meshed / skipped / removed (RunReport). A joint with
// triangles is meshed (for a repeated id, its first joint); otherwise its first Error names why it
// was skipped; otherwise a Warning that it lies outside the domain, or a removed face, names the
// rule; otherwise it was valid but got no triangle at this radius (a Warning is added).
void AccountForJoints(const JointNetwork& network, RunReport& report,
                      const std::vector<int>& triangleJointId) {
  const std::set<int> withTriangles(triangleJointId.begin(), triangleJointId.end());
  std::map<int, std::string> error, outside;
  for (const Diagnostic& d : report.diagnostics) {
    if (d.severity == Severity::Error) error.emplace(d.jointId, d.message);
    if (d.severity == Severity::Warning && d.message.find("outside the domain") != std::string::npos)
      outside.emplace(d.jointId, d.message);
  }
  std::set<int> smallFaces;
  for (const RemovedFace& f : report.removedFaces) smallFaces.insert(f.jointId);
  std::set<int> seen;
  std::vector<Diagnostic> tooSmall;
  for (const Joint& j : network.joints) {
    const bool first = seen.insert(j.id).second;
    if (first && withTriangles.count(j.id)) {
      report.meshedJointIds.push_back(j.id);
    } else if (!first) {
      report.skippedJoints.push_back({j.id, "duplicate joint id"});
    } else if (error.count(j.id)) {
      report.skippedJoints.push_back({j.id, error.at(j.id)});
    } else if (outside.count(j.id)) {
      report.removedJoints.push_back({j.id, "ClipToDomain: " + outside.at(j.id)});
    } else if (smallFaces.count(j.id)) {
      report.removedJoints.push_back({j.id, "RemoveSmallFaces: every face of it has an edge < 4r"});
    } else {
      const std::string why =
          "too small for ParticleRadius " + std::to_string(report.radius) + ": no triangle";
      report.removedJoints.push_back({j.id, why});
      tooSmall.push_back({Severity::Warning, j.id, -1, why});
    }
  }
  report.diagnostics.insert(report.diagnostics.end(), tooSmall.begin(), tooSmall.end());
}

}  // namespace

double EstimateNumberOfNodes(const NetworkGeometry& geometry, double r) {
  double n = 0.0;
  for (const ValidJoint& j : geometry.joints)
    n += j.polygon.Area() / (detail::kPi * r * r) + j.polygon.Perimeter() / (2.0 * r);
  return n;
}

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
  if (!result.report.aborted) {
    // On several ranks a joint's triangles are in its owner's piece only: the joints with
    // triangles are gathered, or every rank would report the others' joints as too small.
    std::vector<int> meshed = result.triangleJointId;
    if (options.distributed.ranks > 1 && options.distributed.allGather) {
      std::sort(meshed.begin(), meshed.end());
      meshed.erase(std::unique(meshed.begin(), meshed.end()), meshed.end());
      meshed = options.distributed.allGather(meshed);
    }
    AccountForJoints(network, result.report, meshed);
  }
  result.report.secondsTotal = watch.Seconds();
  return result;
}

}  // namespace jointmesh
