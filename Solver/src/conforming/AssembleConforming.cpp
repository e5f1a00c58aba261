// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/AssembleConforming.h"

#include "core/FreePages.h"
#include "jointmesh/mesh/Quality.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <omp.h>

namespace jointmesh {
namespace {

// The summary line's counts, summed over joints.
struct Totals {
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0, stalledJoints = 0, limitJoints = 0;
  std::size_t relaxSteps = 0, sweeps = 0, triangulations = 0;
  double secondsSmooth = 0;
};

// The 1D nodes of this rank's joints (all of them with one rank), once each, in global order;
// nodeFace is the lowest joint that has the node, which also names its owner rank. Returns per
// global 1D node its index in the piece (-1 when no joint of this rank has it).
std::vector<int> AddOneDNodes(const NetworkGeometry& geometry, const Discretization1D& d, int rank,
                              MeshResult& result) {
  const std::size_t n1 = d.nodes.size();
  std::vector<int> lowest(n1, -1);
  std::vector<char> here(n1, 0);
  for (std::size_t k = 0; k < d.joints.size(); ++k)
    for (int id : d.joints[k].nodes) {
      const auto i = static_cast<std::size_t>(id);
      if (lowest[i] < 0) lowest[i] = static_cast<int>(k);
      if (result.jointOwnerRank[k] == rank) here[i] = 1;
    }
  std::vector<int> local(n1, -1);
  for (std::size_t i = 0; i < n1; ++i) {
    if (!here[i]) continue;
    local[i] = static_cast<int>(result.nodes.size());
    const auto k = static_cast<std::size_t>(lowest[i]);
    result.nodes.push_back(d.nodes[i]);
    result.nodeFace.push_back(lowest[i]);
    result.nodeJointId.push_back(geometry.joints[k].id);
    result.nodeBoundary.push_back(d.onBoundary[i]);
    result.nodeOnIntersection.push_back(d.onIntersection[i]);
    result.nodeGlobalId.push_back(static_cast<std::int64_t>(i));
    result.nodeOwnerRank.push_back(result.jointOwnerRank[k]);
  }
  return local;
}

// Where joint k's interior nodes and triangles start in the global numbering.
struct Offsets {
  std::int64_t node = 0, triangle = 0;
};

// Joint k's interior nodes and its triangles (local ids: its 1D nodes, then its interior ones).
void AddJoint(std::size_t k, const ValidJoint& joint, const JointMesh& m, const JointNodes1D& jn,
              const std::vector<int>& local1D, Offsets first, MeshResult& result) {
  const int base = static_cast<int>(result.nodes.size());
  for (const Vec2& q : m.interior) {
    const auto i = static_cast<std::size_t>(&q - m.interior.data());
    result.nodes.push_back(joint.polygon.plane.Lift(q));
    result.nodeFace.push_back(static_cast<int>(k));
    result.nodeJointId.push_back(joint.id);
    result.nodeBoundary.push_back(m.interiorOnBoundary[i]);
    result.nodeOnIntersection.push_back(0);
    result.nodeGlobalId.push_back(first.node + static_cast<std::int64_t>(i));
    result.nodeOwnerRank.push_back(result.jointOwnerRank[k]);
  }
  // The joint's own boundary 1D nodes the star smoothing slid (no other joint has them).
  for (const auto& [i, q] : m.moved1D)
    result.nodes[static_cast<std::size_t>(
        local1D[static_cast<std::size_t>(jn.nodes[static_cast<std::size_t>(i)])])] =
        joint.polygon.plane.Lift(q);
  const int nLocal1D = static_cast<int>(jn.nodes.size());
  for (const auto& t : m.triangles) {
    std::array<int, 3> g{};
    for (std::size_t c = 0; c < 3; ++c)
      g[c] = t[c] < nLocal1D ? local1D[static_cast<std::size_t>(jn.nodes[static_cast<std::size_t>(t[c])])]
                             : base + t[c] - nLocal1D;
    result.triangleGlobalId.push_back(first.triangle + (&t - m.triangles.data()));
    result.triangles.push_back(g);
    result.triangleFace.push_back(static_cast<int>(k));
    result.triangleJointId.push_back(joint.id);
    result.triangleSetId.push_back(joint.setId);
  }
}

// Every joint's first global interior node and triangle: the 1D nodes first, then the joints in
// order, from every rank's counts of its own joints (summed over ranks).
std::vector<Offsets> GlobalOffsets(const std::vector<JointMesh>& meshes, const MeshOptions& options,
                                   std::size_t n1, const std::vector<int>& owner, MeshResult& result) {
  const std::size_t nJ = meshes.size();
  std::vector<double> counts(2 * nJ, 0.0);
  for (std::size_t k = 0; k < nJ; ++k)
    if (owner[k] == options.distributed.rank) {
      counts[k] = static_cast<double>(meshes[k].interior.size());
      counts[nJ + k] = static_cast<double>(meshes[k].triangles.size());
    }
  if (options.distributed.ranks > 1) counts = options.distributed.sumAll(counts);
  std::vector<Offsets> first(nJ);
  Offsets next{static_cast<std::int64_t>(n1), 0};
  for (std::size_t k = 0; k < nJ; ++k) {
    first[k] = next;
    next.node += static_cast<std::int64_t>(counts[k]);
    next.triangle += static_cast<std::int64_t>(counts[nJ + k]);
  }
  result.globalNodes = static_cast<std::size_t>(next.node);
  result.globalTriangles = static_cast<std::size_t>(next.triangle);
  return first;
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

// The result's arrays at their final sizes for this rank (an upper bound for the 1D nodes), so
// they never grow by doubling (a copy of each array at once at the peak).
void Reserve(const std::vector<JointMesh>& meshes, std::size_t n1, const std::vector<int>& owner, int rank,
             MeshResult& result) {
  std::size_t nodes = n1, tris = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k)
    if (owner[k] == rank) {
      nodes += meshes[k].interior.size();
      tris += meshes[k].triangles.size();
    }
  result.nodes.reserve(nodes);
  result.nodeFace.reserve(nodes);
  result.nodeJointId.reserve(nodes);
  result.nodeBoundary.reserve(nodes);
  result.nodeOnIntersection.reserve(nodes);
  result.nodeGlobalId.reserve(nodes);
  result.nodeOwnerRank.reserve(nodes);
  result.triangles.reserve(tris);
  result.triangleFace.reserve(tris);
  result.triangleJointId.reserve(tris);
  result.triangleSetId.reserve(tris);
  result.triangleGlobalId.reserve(tris);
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
                        std::vector<JointMesh>& meshes, const MeshOptions& options, std::size_t sharedSplits,
                        MeshResult& result) {
  RunReport& report = result.report;
  const int rank = options.distributed.rank;
  const std::vector<int>& owner = result.jointOwnerRank;
  const std::vector<Offsets> first = GlobalOffsets(meshes, options, d.nodes.size(), owner, result);
  Reserve(meshes, d.nodes.size(), owner, rank, result);
  const std::vector<int> local1D = AddOneDNodes(geometry, d, rank, result);
  report.converged = true;
  Totals totals;
  for (std::size_t k = 0; k < geometry.joints.size(); ++k) {
    if (owner[k] != rank) continue;
    AddJoint(k, geometry.joints[k], meshes[k], d.joints[k], local1D, first[k], result);
    Tally(geometry.joints[k], meshes[k], options, totals, report);
    // The joint's working data goes as soon as it is in the result (issue 18: the peak was the
    // result plus every joint's mesh); its pages go back to the system every few joints.
    meshes[k] = JointMesh();
    if (k % 64 == 63) detail::ReleaseFreePages();
  }
  detail::ReleaseFreePages();
  // Each intersection line once over the ranks: in the piece of its first joint's owner.
  for (const IntersectionPolyline& pl : d.polylines) {
    if (owner[static_cast<std::size_t>(pl.jointA)] != rank) continue;
    std::vector<int> nodes;
    for (int id : pl.nodes) nodes.push_back(local1D[static_cast<std::size_t>(id)]);
    result.intersections.push_back({geometry.joints[static_cast<std::size_t>(pl.jointA)].id,
                                    geometry.joints[static_cast<std::size_t>(pl.jointB)].id, nodes});
  }
  report.particles = result.globalNodes;
  Diagnostic summary;
  summary.message = SummaryLine(totals, d.nodes.size(), sharedSplits, geometry.joints.size());
  report.diagnostics.push_back(std::move(summary));
}

void AddQuality(const MeshOptions& options, MeshResult& result) {
  // The figures first: ComputeQuality's working lists (24 bytes a node) are freed before the
  // radius ratios (8 bytes a triangle) are kept.
  result.report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
  // Per triangle in parallel (RadiusRatios' values; it was a serial pass at the end of the run).
  const std::int64_t nTri = static_cast<std::int64_t>(result.triangles.size());
  result.triangleQuality.resize(result.triangles.size());
#pragma omp parallel for schedule(static) \
    num_threads(options.numberOfThreads > 0 ? options.numberOfThreads : omp_get_max_threads())
  for (std::int64_t t = 0; t < nTri; ++t) {
    const auto& tri = result.triangles[static_cast<std::size_t>(t)];
    result.triangleQuality[static_cast<std::size_t>(t)] = RadiusRatio(
        result.nodes[static_cast<std::size_t>(tri[0])], result.nodes[static_cast<std::size_t>(tri[1])],
        result.nodes[static_cast<std::size_t>(tri[2])]);
  }
}

}  // namespace jointmesh
