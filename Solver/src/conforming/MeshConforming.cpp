// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MeshConforming.h"

#include "conforming/AssembleConforming.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/JointContext.h"
#include "conforming/MeshJointInterior.h"
#include "conforming/RefineLocally.h"
#include "conforming/SharedPieces.h"
#include "conforming/SizeField.h"
#include "conforming/SmallFeatures.h"
#include "core/FreePages.h"
#include "core/ParallelErrors.h"
#include "core/ProgressShares.h"
#include "core/Stopwatch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

namespace jointmesh {
namespace {

std::vector<detail::PolygonLocator> Locators(const NetworkGeometry& geometry) {
  std::vector<detail::PolygonLocator> out;
  out.reserve(geometry.joints.size());
  for (const ValidJoint& j : geometry.joints) out.emplace_back(j.polygon);
  return out;
}

// The joints by their expected node count area / r_k^2, largest first (longest processing time
// first: the dynamic schedule then ends on small joints). With one radius that is the order by
// area; with the size field a small joint meshed finely comes before a big coarse one.
std::vector<int> LargestFirst(const NetworkGeometry& geometry, const std::vector<double>& radii) {
  std::vector<int> order(geometry.joints.size());
  std::vector<double> work(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    order[k] = static_cast<int>(k);
    work[k] = geometry.joints[k].polygon.Area() / (radii[k] * radii[k]);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return work[static_cast<std::size_t>(a)] > work[static_cast<std::size_t>(b)];
  });
  return order;
}

// The owner rank of every joint, by its expected node count area / (2 r_k)^2.
std::vector<int> JointOwners(const NetworkGeometry& geometry, const RankExchange& ex,
                             const std::vector<double>& radii) {
  std::vector<double> weights;
  weights.reserve(geometry.joints.size());
  for (std::size_t k = 0; k < geometry.joints.size(); ++k)
    weights.push_back(geometry.joints[k].polygon.Area() / (4 * radii[k] * radii[k]));
  return BalanceJoints(weights, std::max(ex.ranks, 1));
}

double LargestDiameter(const NetworkGeometry& geometry) {
  double dMax = 0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());
  return dMax;
}

// What every joint's steps read: the network's 1D nodes and the per-joint lists built from them
// (the shared splits change them between passes).
struct Network {
  Network(const NetworkGeometry& g, const MeshOptions& o, std::vector<double> r, Discretization1D oneD)
      : geometry(g),
        options(o),
        radii(std::move(r)),
        dMax(LargestDiameter(g)),
        d(std::move(oneD)),
        locators(Locators(g)),
        boundaryShared(SharedBoundaryPieces(d)),
        acute(AcuteWedges(g, d.features, radii)),
        order(LargestFirst(g, radii)),
        owner(JointOwners(g, o.distributed, radii)),
        threads(o.numberOfThreads > 0 ? o.numberOfThreads : omp_get_max_threads()) {}

  bool Owned(std::size_t k) const { return owner[k] == options.distributed.rank; }

  JointContext Joint(std::size_t k) const {
    return {geometry.joints[k], locators[k], k,    d,       d.joints[k],       boundaryShared[k],
            acute[k],           radii[k],    dMax, options, options.conforming};
  }

  const NetworkGeometry& geometry;
  const MeshOptions& options;
  const std::vector<double> radii;  // per joint: r, or half the size field's h_j
  const double dMax;                // the largest joint diameter
  Discretization1D d;
  std::vector<detail::PolygonLocator> locators;   // per joint
  std::vector<std::vector<char>> boundaryShared;  // per joint: SharedBoundaryPieces
  const std::vector<std::vector<AcuteWedge>> acute;
  const std::vector<int> order;  // joint indices, largest first (load balance)
  const std::vector<int> owner;  // per joint: the rank that meshes it (BalanceJoints)
  const int threads;             // OpenMP threads over joints
};

// body() for joint k; under MPI an exception from it is given the joint's id (the other ranks
// report it too, AgreeOnFailure). With one rank the exception passes unchanged.
template <class Body>
auto OnJoint(const Network& net, std::size_t k, Body&& body) -> decltype(body()) {
  if (net.options.distributed.ranks <= 1) return body();
  try {
    return body();
  } catch (const std::exception& e) {
    throw std::runtime_error("joint " + std::to_string(net.geometry.joints[k].id) + ": " + e.what());
  }
}

// After a parallel region whose failures must reach every rank before the next collective: with
// one rank the first exception as it was thrown; with several, every rank throws the same
// JointMeshError when any rank failed (AgreeOnFailure, collective).
void RethrowOnEveryRank(detail::ParallelErrors& errors, const RankExchange& ex) {
  if (ex.ranks <= 1) {
    errors.Rethrow();
    return;
  }
  std::string failure;
  try {
    errors.Rethrow();
  } catch (const std::exception& e) {
    failure = e.what();
    if (failure.empty()) failure = "unknown error";
  } catch (...) {
    failure = "unknown error";
  }
  AgreeOnFailure(ex, failure);
}

// Every joint's interior, in parallel over joints (each joint is independent, so the result
// does not depend on the thread count). Progress from the calling thread only (OpenMP's thread
// 0), at the relaxation's checks and after each of its joints: the finished joints' share of the
// total work, a joint weighing its area in r^2 (about its node count; joints run largest first,
// so a count of joints would run ahead of the time), from kDiscretizationEnd to kInteriorsEnd.
std::vector<JointMesh> MeshInteriors(const Network& net, const ProgressCallback& progress, bool& abortedOut) {
  using Shares = detail::ProgressShares;
  const std::size_t nJoints = net.geometry.joints.size();
  std::vector<JointMesh> meshes(nJoints);
  std::vector<unsigned long long> work(nJoints);
  unsigned long long totalWork = 0;
  for (std::size_t k = 0; k < nJoints; ++k) {
    const double area = net.geometry.joints[k].polygon.Area() / (net.radii[k] * net.radii[k]);
    work[k] = 1 + static_cast<unsigned long long>(std::clamp(area, 0.0, 1e15));
    totalWork += work[k];
  }
  std::atomic<bool> aborted{false};
  std::atomic<unsigned long long> done{0};
  detail::ParallelErrors errors;
  const auto report = [&]() {
    if (!progress || omp_get_thread_num() != 0 || aborted.load()) return;
    const double fraction = static_cast<double>(done.load()) / static_cast<double>(std::max(totalWork, 1ULL));
    if (!progress(
            Shares::kDiscretizationEnd + (Shares::kInteriorsEnd - Shares::kDiscretizationEnd) * fraction,
            0.0))
      aborted.store(true);
  };
#pragma omp parallel for schedule(dynamic, 1) num_threads(net.threads)
  for (int o = 0; o < static_cast<int>(nJoints); ++o) {
    const std::size_t k = static_cast<std::size_t>(net.order[static_cast<std::size_t>(o)]);
    errors.Run([&] {
      const std::function<bool()> keepGoing = [&]() {
        report();
        return !aborted.load();
      };
      if (!aborted.load() && net.Owned(k))
        meshes[k] = OnJoint(net, k, [&] {
          if (net.geometry.joints[k].id == net.options.distributed.failJointIdForTesting)
            throw std::runtime_error("failed on purpose (RankExchange::failJointIdForTesting)");
          return MeshJointInterior(net.Joint(k), keepGoing);
        });
    });
    done += work[k];
    errors.Run(report);
  }
  RethrowOnEveryRank(errors, net.options.distributed);
  abortedOut = aborted.load();
  return meshes;
}

// The union of every rank's split requests, sorted, without repeats (the requests themselves
// with one rank).
std::vector<std::array<int, 2>> AllRequests(const RankExchange& ex, std::vector<std::array<int, 2>> own) {
  if (ex.ranks <= 1) return own;
  std::vector<int> flat;
  flat.reserve(2 * own.size());
  for (const auto& q : own) flat.insert(flat.end(), q.begin(), q.end());
  const std::vector<int> all = ex.allGather(flat);
  std::vector<std::array<int, 2>> requests;
  for (std::size_t i = 0; i + 1 < all.size(); i += 2) requests.push_back({all[i], all[i + 1]});
  std::sort(requests.begin(), requests.end());
  requests.erase(std::unique(requests.begin(), requests.end()), requests.end());
  return requests;
}

// Issue 18: a joint finished again after shared splits started from scratch (its numbering had
// changed). Its new 1D nodes come after its old ones (SplitSharedPieces), so the triangles of
// its smoothed nodes are renumbered (interior ids shift by the new 1D nodes) and given to
// FinishJoint, whose flips put the new nodes in (RetriangulateConstrained): the same
// constrained Delaunay triangles, without the triangulation from scratch.
void StartFromSmoothTriangles(std::size_t n1Before, std::size_t n1Now, JointMesh& m) {
  const int from = static_cast<int>(n1Before), shift = static_cast<int>(n1Now - n1Before);
  m.triangles.swap(m.smoothTriangles);
  m.smoothTriangles.clear();
  for (auto& t : m.triangles)
    for (int& v : t)
      if (v >= from) v += shift;
}

// Shared pieces the local refinement of some joint wanted split: split in every joint that has
// them, then the joints that changed are finished again from their smoothed interior nodes, in
// parallel. Repeated while requests come, at most conf.splitPasses times. Returns the splits.
// Progress (observation only) at the start of each pass, up to kSplitPassesEnd.
std::size_t SplitPasses(Network& net, std::vector<JointMesh>& meshes, const ProgressCallback& progress) {
  using Shares = detail::ProgressShares;
  const std::size_t nJoints = net.geometry.joints.size();
  const int passes = net.options.conforming.splitPasses;
  std::size_t splits = 0;
  for (int pass = 0; pass < passes; ++pass) {
    if (progress)
      progress(Shares::kInteriorsEnd + (Shares::kSplitPassesEnd - Shares::kInteriorsEnd) * pass / passes,
               0.0);
    // Under MPI every rank's requests (its own joints') are merged, so that every rank splits
    // the same pieces and keeps the same 1D nodes.
    const std::vector<std::array<int, 2>> requests =
        AllRequests(net.options.distributed, CollectRequests(meshes));
    if (requests.empty()) break;
    std::vector<char> changed(nJoints, 0);
    std::vector<std::size_t> n1Before(nJoints);
    for (std::size_t k = 0; k < nJoints; ++k) n1Before[k] = net.d.joints[k].nodes.size();
    splits += SplitSharedPieces(requests, net.d, changed);
    net.boundaryShared = SharedBoundaryPieces(net.d);
    for (JointMesh& m : meshes) m.requests.clear();
    detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) num_threads(net.threads)
    for (int o = 0; o < static_cast<int>(nJoints); ++o) {
      const std::size_t k = static_cast<std::size_t>(net.order[static_cast<std::size_t>(o)]);
      if (!changed[k] || !net.Owned(k)) continue;
      errors.Run([&] {
        const detail::Stopwatch watch;
        OnJoint(net, k, [&] {
          StartFromSmoothTriangles(n1Before[k], net.d.joints[k].nodes.size(), meshes[k]);
          FinishJoint(net.Joint(k), meshes[k]);
          return 0;
        });
        meshes[k].secondsTriangulate += watch.Seconds();
      });
    }
    // Before the next pass's collective: a joint that failed on one rank stops every rank.
    RethrowOnEveryRank(errors, net.options.distributed);
  }
  return splits;
}

// MeshResult::nodeSize: a 1D node's DiscretizeGraphs size, an interior node its joint's
// SizeField there; and the report's smallest and largest of them. AssembleConforming puts every
// joint's interior nodes one after the other, so they are found as runs of one nodeFace (a few
// per joint at most), not as a list of node indices (8 bytes a node at the peak).
void NodeSizes(const Network& net, MeshResult& result) {
  const std::size_t n = result.nodes.size(), n1 = net.d.nodes.size();
  result.nodeSize.assign(n, 0.0);
  struct Run {
    std::size_t first, end;
  };
  std::vector<std::vector<Run>> byJoint(net.geometry.joints.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = static_cast<std::size_t>(result.nodeGlobalId[i]);
    if (g < n1) {
      result.nodeSize[i] = net.d.nodeSize[g];
      continue;
    }
    std::vector<Run>& runs = byJoint[static_cast<std::size_t>(result.nodeFace[i])];
    if (!runs.empty() && runs.back().end == i)
      ++runs.back().end;
    else
      runs.push_back({i, i + 1});
  }
  // Joints in parallel, largest first (each writes only its own nodes' sizes).
  detail::ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 1) num_threads(net.threads)
  for (int o = 0; o < static_cast<int>(byJoint.size()); ++o) {
    const std::size_t k = static_cast<std::size_t>(net.order[static_cast<std::size_t>(o)]);
    if (byJoint[k].empty()) continue;
    errors.Run([&] {
      const JointContext ctx = net.Joint(k);
      const SizeField size(ctx);
      for (const Run& run : byJoint[k])
        for (std::size_t i = run.first; i < run.end; ++i)
          result.nodeSize[i] = size.At(ctx.joint.polygon.plane.Project(result.nodes[i]));
    });
  }
  errors.Rethrow();
  if (n == 0) return;
  const auto [lo, hi] = std::minmax_element(result.nodeSize.begin(), result.nodeSize.end());
  result.report.smallestSize = *lo;
  result.report.largestSize = *hi;
}

}  // namespace

MeshResult MeshConforming(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                          const ProgressCallback& progress) {
  if (!(radius > 0)) throw std::invalid_argument("MeshConforming: radius must be > 0");
  MeshResult result;
  RunReport& report = result.report;
  report.radius = radius;
  report.diagnostics = geometry.diagnostics;
  const detail::Stopwatch watch;

  // The phases' ends on the progress scale (observation: abort is asked in MeshInteriors).
  const auto phaseDone = [&](double fraction) {
    if (progress) progress(fraction, 0.0);
  };
  std::vector<JointGraph> graphs = BuildJointGraphs(geometry);
  phaseDone(detail::ProgressShares::kGraphsEnd);
  // The size field (issue 12): each joint meshed at its own radius h_j / 2, the 1D nodes graded.
  GradedSizes sizes;
  const bool field = options.sizeField.Active();
  std::vector<double> radii(geometry.joints.size(), radius);
  if (field) {
    sizes.jointSpacing = JointBaseSizes(geometry, options.sizeField, radius);
    sizes.intersectionRefinement = options.sizeField.intersectionRefinement;
    sizes.gradation = options.sizeField.gradation;
    for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 0.5 * sizes.jointSpacing[k];
  }
  Discretization1D d = DiscretizeGraphs(geometry, graphs, 2 * radius, kSmallSizeFactor, kSmallAngleDeg,
                                        options.conforming.grading, field ? &sizes : nullptr);
  std::vector<JointGraph>().swap(graphs);  // in `d` now
  phaseDone(detail::ProgressShares::kDiscretizationEnd);
  report.diagnostics.insert(report.diagnostics.end(), d.diagnostics.begin(), d.diagnostics.end());
  report.secondsGeometry = geometry.secondsPairSearch + geometry.secondsIntersection + watch.Seconds();
  report.faces = geometry.joints.size();
  Network net(geometry, options, std::move(radii), std::move(d));

  std::vector<JointMesh> meshes = MeshInteriors(net, progress, report.aborted);
  // An abort on one rank stops every rank before the collective split passes.
  const RankExchange& ex = options.distributed;
  if (ex.ranks > 1) report.aborted = ex.sumAll({report.aborted ? 1.0 : 0.0})[0] > 0;
  const std::size_t splits = report.aborted ? 0 : SplitPasses(net, meshes, progress);
  for (JointMesh& m : meshes) std::vector<std::array<int, 3>>().swap(m.smoothTriangles);
  if (!report.aborted) phaseDone(detail::ProgressShares::kSplitPassesEnd);
  result.jointOwnerRank = net.owner;
  AssembleConforming(geometry, net.d, meshes, options, splits, result);
  NodeSizes(net, result);
  // Issue 12: the small features and the triangles under 25 degrees they explain (before the
  // 1D discretisation, which holds the features, is released).
  std::vector<double> spacing(net.radii.size());
  for (std::size_t k = 0; k < spacing.size(); ++k) spacing[k] = 2 * net.radii[k];
  report.smallFeatures = CountSmallFeatures(net.d.features, result, spacing);
  // The 1D discretisation and the joints' locators are not read again: released before the
  // quality figures, whose working lists are the run's memory peak.
  net.d = Discretization1D();
  std::vector<detail::PolygonLocator>().swap(net.locators);
  std::vector<std::vector<char>>().swap(net.boundaryShared);
  detail::ReleaseFreePages();
  AddQuality(options, result);
  // The node spacing's variation per joint (after AddQuality, which sets the quality figures).
  report.quality.spacingCVJointMedian =
      JointSpacingVariation(result.nodes, result.triangles, result.triangleFace, result.nodeSize);
  return result;
}

}  // namespace jointmesh
