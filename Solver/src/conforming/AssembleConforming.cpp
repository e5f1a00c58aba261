// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/AssembleConforming.h"

#include "jointmesh/mesh/Quality.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace jointmesh {
namespace {

// The summary line's counts, summed over joints.
struct Totals {
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0, stalledJoints = 0, limitJoints = 0;
  std::size_t relaxSteps = 0, sweeps = 0, triangulations = 0;
  double secondsSmooth = 0;
};

// The 1D nodes, once each, owned by the lowest joint that has them.
void AddOneDNodes(const NetworkGeometry& geometry, const Discretization1D& d, MeshResult& result) {
  const std::size_t n1 = d.nodes.size();
  result.nodes = d.nodes;
  result.nodeFace.assign(n1, -1);
  result.nodeJointId.assign(n1, -1);
  result.nodeBoundary.assign(d.onBoundary.begin(), d.onBoundary.end());
  result.nodeOnIntersection.assign(d.onIntersection.begin(), d.onIntersection.end());
  for (std::size_t k = 0; k < d.joints.size(); ++k)
    for (int id : d.joints[k].nodes)
      if (result.nodeFace[static_cast<std::size_t>(id)] < 0) {
        result.nodeFace[static_cast<std::size_t>(id)] = static_cast<int>(k);
        result.nodeJointId[static_cast<std::size_t>(id)] = geometry.joints[k].id;
      }
}

// Joint k's interior nodes and its triangles (local ids: its 1D nodes, then its interior ones).
void AddJoint(std::size_t k, const ValidJoint& joint, const JointMesh& m, const JointNodes1D& jn,
              MeshResult& result) {
  const int base = static_cast<int>(result.nodes.size());
  for (const Vec2& q : m.interior) {
    result.nodes.push_back(joint.polygon.plane.Lift(q));
    result.nodeFace.push_back(static_cast<int>(k));
    result.nodeJointId.push_back(joint.id);
    result.nodeBoundary.push_back(m.interiorOnBoundary[static_cast<std::size_t>(&q - m.interior.data())]);
    result.nodeOnIntersection.push_back(0);
  }
  const int nLocal1D = static_cast<int>(jn.nodes.size());
  for (const auto& t : m.triangles) {
    std::array<int, 3> g{};
    for (int c = 0; c < 3; ++c)
      g[static_cast<std::size_t>(c)] =
          t[static_cast<std::size_t>(c)] < nLocal1D
              ? jn.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(c)])]
              : base + t[static_cast<std::size_t>(c)] - nLocal1D;
    result.triangles.push_back(g);
    result.triangleFace.push_back(static_cast<int>(k));
    result.triangleJointId.push_back(joint.id);
    result.triangleSetId.push_back(joint.setId);
  }
}

// What a joint's relaxation that did not converge reports: stalled, aborted, off, or at its limit.
std::string RelaxationNote(const JointMesh& m, const MeshOptions& options, Totals& totals) {
  const ConformingOptions& conf = options.conforming;
  char buf[192];
  if (m.stalled) {
    ++totals.stalledJoints;
    std::snprintf(buf, sizeof buf,
                  "relaxation stopped after %d steps, not converged: the max overlap (%.3g r) fell by less "
                  "than %g%% in the last %d checks",
                  m.relax.steps, m.relax.maxOverlap, 100.0 * conf.stallImprovement, conf.stallChecks);
  } else if (m.relax.aborted) {
    std::snprintf(buf, sizeof buf, "relaxation aborted after %d steps (max overlap %.3g r)", m.relax.steps,
                  m.relax.maxOverlap);
  } else if (m.relax.steps == 0) {
    std::snprintf(buf, sizeof buf,
                  "relaxation off (step limit 0): the seeded particles are smoothed as they are");
  } else {
    ++totals.limitJoints;
    std::snprintf(buf, sizeof buf,
                  "relaxation ran its %d steps (the step limit), not converged: max overlap %.3g r, above "
                  "%g r",
                  m.relax.steps, m.relax.maxOverlap, options.convergenceOverlap);
  }
  return buf;
}

// A joint's counts, relaxation outcome, diagnostics and thread-seconds, into the report.
void Tally(const ValidJoint& joint, const JointMesh& m, const MeshOptions& options, Totals& totals,
           RunReport& report) {
  totals.requested += m.requested;
  totals.seeded += m.seeded;
  totals.onLattice += m.onLattice;
  totals.removed += m.removed;
  report.steps = std::max(report.steps, m.relax.steps);
  report.maxOverlap = std::max(report.maxOverlap, m.relax.maxOverlap);
  if (m.seeded > 0 && !m.relax.converged) {
    report.converged = false;
    Diagnostic dg;
    dg.severity = Severity::Info;
    dg.jointId = joint.id;
    dg.message = RelaxationNote(m, options, totals);
    report.diagnostics.push_back(std::move(dg));
  }
  totals.relaxSteps += static_cast<std::size_t>(m.relax.steps);
  totals.sweeps += static_cast<std::size_t>(m.sweeps);
  totals.triangulations += static_cast<std::size_t>(m.triangulations);
  totals.secondsSmooth += m.secondsSmooth;
  report.diagnostics.insert(report.diagnostics.end(), m.diagnostics.begin(), m.diagnostics.end());
  report.secondsSeed += m.secondsSeed;
  report.secondsRelax += m.secondsRelax;
  report.secondsTriangulate += m.secondsTriangulate;
}

std::string SummaryLine(const Totals& t, std::size_t n1, std::size_t sharedSplits, std::size_t nJoints) {
  return "conforming: " + std::to_string(n1) + " 1D nodes, " + std::to_string(t.seeded) + " of " +
         std::to_string(t.requested) + " interior particles seeded (" + std::to_string(t.onLattice) +
         " on the lattice), " + std::to_string(t.removed) +
         " removed after relaxation (outside the joint or closer than the clearance to an edge), " +
         std::to_string(sharedSplits) + " shared 1D pieces split by the local refinement; relaxation " +
         std::to_string(t.relaxSteps) + " steps over " + std::to_string(nJoints) + " joints (" +
         std::to_string(t.stalledJoints) + " stopped on the stall criterion, " +
         std::to_string(t.limitJoints) + " at the step limit); smoothing " + std::to_string(t.sweeps) +
         " sweeps, " + std::to_string(t.triangulations) + " triangulations, " +
         std::to_string(t.secondsSmooth) + " thread-s";
}

}  // namespace

void AssembleConforming(const NetworkGeometry& geometry, const Discretization1D& d,
                        const std::vector<JointMesh>& meshes, const MeshOptions& options,
                        std::size_t sharedSplits, MeshResult& result) {
  RunReport& report = result.report;
  AddOneDNodes(geometry, d, result);
  report.converged = true;
  Totals totals;
  for (std::size_t k = 0; k < geometry.joints.size(); ++k) {
    AddJoint(k, geometry.joints[k], meshes[k], d.joints[k], result);
    Tally(geometry.joints[k], meshes[k], options, totals, report);
  }
  for (const IntersectionPolyline& pl : d.polylines)
    result.intersections.push_back({geometry.joints[static_cast<std::size_t>(pl.jointA)].id,
                                    geometry.joints[static_cast<std::size_t>(pl.jointB)].id, pl.nodes});
  report.particles = result.nodes.size();
  result.triangleQuality = RadiusRatios(result.nodes, result.triangles);
  report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
  Diagnostic summary;
  summary.message = SummaryLine(totals, d.nodes.size(), sharedSplits, geometry.joints.size());
  report.diagnostics.push_back(std::move(summary));
}

}  // namespace jointmesh
