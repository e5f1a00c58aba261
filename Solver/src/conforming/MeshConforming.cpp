// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MeshConforming.h"

#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/JointContext.h"
#include "conforming/MeshJointInterior.h"
#include "conforming/RefineLocally.h"
#include "core/Stopwatch.h"
#include "jointmesh/mesh/Quality.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>

#include <omp.h>

namespace jointmesh {

MeshResult MeshConforming(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                          const ProgressCallback& progress) {
  const ConformingOptions& conf = options.conforming;
  if (!(radius > 0)) throw std::invalid_argument("MeshConforming: radius must be > 0");
  MeshResult result;
  RunReport& report = result.report;
  report.radius = radius;
  report.diagnostics = geometry.diagnostics;
  const detail::Stopwatch watch;

  const std::vector<JointGraph> graphs = BuildJointGraphs(geometry);
  Discretization1D d = DiscretizeGraphs(geometry, graphs, 2 * radius, 0.5, 20.0, conf.grading);
  report.diagnostics.insert(report.diagnostics.end(), d.diagnostics.begin(), d.diagnostics.end());
  report.secondsGeometry = geometry.secondsPairSearch + geometry.secondsIntersection + watch.Seconds();
  const std::size_t nJoints = geometry.joints.size();
  report.faces = nJoints;
  double dMax = 0;
  for (const ValidJoint& j : geometry.joints) dMax = std::max(dMax, j.polygon.Diameter());

  // --- Boundary pieces another joint uses too (a T-junction: one joint's boundary piece on the
  // other's intersection or boundary): local refinement must not split them.
  std::vector<std::vector<char>> boundaryShared(nJoints);
  auto findShared = [&]() {
    std::map<std::pair<int, int>, int> users;
    auto key = [&](const JointNodes1D& jn, const std::array<int, 2>& e) {
      const int a = jn.nodes[static_cast<std::size_t>(e[0])], b = jn.nodes[static_cast<std::size_t>(e[1])];
      return std::make_pair(std::min(a, b), std::max(a, b));
    };
    for (const JointNodes1D& jn : d.joints) {
      for (const auto& e : jn.boundaryEdges) ++users[key(jn, e)];
      for (const auto& e : jn.innerEdges) ++users[key(jn, e)];
    }
    for (std::size_t k = 0; k < nJoints; ++k) {
      boundaryShared[k].clear();
      for (const auto& e : d.joints[k].boundaryEdges)
        boundaryShared[k].push_back(users[key(d.joints[k], e)] > 1);
    }
  };
  findShared();
  // Acute graph angles of each joint: refinement leaves those wedges alone.
  const std::vector<std::vector<AcuteWedge>> acute = AcuteWedges(geometry, d.features, radius);

  // --- Interior of every joint, in parallel over joints (each joint is independent, so the
  // result does not depend on the thread count). Progress from the calling thread only.
  std::vector<JointMesh> meshes(nJoints);
  std::atomic<bool> aborted{false};
  std::atomic<std::size_t> done{0};
  std::vector<int> order(nJoints);  // largest joints first, for load balance
  for (std::size_t k = 0; k < nJoints; ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return geometry.joints[static_cast<std::size_t>(a)].polygon.Area() >
           geometry.joints[static_cast<std::size_t>(b)].polygon.Area();
  });
  const int threads = options.numberOfThreads > 0 ? options.numberOfThreads : 0;
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (int o = 0; o < static_cast<int>(nJoints); ++o) {
    const std::size_t k = static_cast<std::size_t>(order[static_cast<std::size_t>(o)]);
    auto keepGoing = [&]() {
      if (progress && omp_get_thread_num() == 0 && !aborted.load())
        if (!progress(
                static_cast<double>(done.load()) / static_cast<double>(std::max<std::size_t>(nJoints, 1)),
                0.0))
          aborted.store(true);
      return !aborted.load();
    };
    try {
      if (!aborted.load())
        meshes[k] = MeshJointInterior(
            {geometry.joints[k], k, d, d.joints[k], boundaryShared[k], acute[k], radius, dMax, options, conf},
            keepGoing);
    } catch (...) {
#pragma omp critical(jointmesh_conforming_failure)
      if (!failure) failure = std::current_exception();
    }
    ++done;
  }
  if (failure) std::rethrow_exception(failure);
  report.aborted = aborted.load();

  // --- Shared pieces the local refinement of some joint wanted split: split them in every
  // joint that has them (one new 1D node at the 3D midpoint, each joint's 2D position the
  // midpoint of its own 2D ends, the intersection polylines too), then finish the joints that
  // changed again from their smoothed interior nodes. Repeated while requests come.
  std::size_t globalSplits = 0;
  for (int pass = 0; pass < conf.splitPasses && !report.aborted; ++pass) {
    std::vector<std::array<int, 2>> requests;
    for (const JointMesh& m : meshes) requests.insert(requests.end(), m.requests.begin(), m.requests.end());
    for (auto& q : requests)
      if (q[0] > q[1]) std::swap(q[0], q[1]);
    std::sort(requests.begin(), requests.end());
    requests.erase(std::unique(requests.begin(), requests.end()), requests.end());
    if (requests.empty()) break;
    std::vector<char> changed(nJoints, 0);
    // Which joints and polylines have each requested piece (increasing index): a split only
    // touches those, instead of every edge of every joint per request. Splitting one piece never
    // creates or removes another requested one (new pieces end at new nodes), so the lists hold.
    auto requestIndex = [&](int a, int b) -> std::ptrdiff_t {
      const std::array<int, 2> q{std::min(a, b), std::max(a, b)};
      const auto it = std::lower_bound(requests.begin(), requests.end(), q);
      return it != requests.end() && *it == q ? it - requests.begin() : -1;
    };
    std::vector<std::vector<std::size_t>> jointsWith(requests.size()), polylinesWith(requests.size());
    for (std::size_t k = 0; k < nJoints; ++k) {
      const JointNodes1D& jn = d.joints[k];
      for (const auto* edges : {&jn.boundaryEdges, &jn.innerEdges})
        for (const auto& e : *edges) {
          const std::ptrdiff_t r = requestIndex(jn.nodes[static_cast<std::size_t>(e[0])],
                                                jn.nodes[static_cast<std::size_t>(e[1])]);
          auto& list = jointsWith[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
          if (r >= 0 && (list.empty() || list.back() != k)) list.push_back(k);
        }
    }
    for (std::size_t l = 0; l < d.polylines.size(); ++l) {
      const auto& nodes = d.polylines[l].nodes;
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
        const std::ptrdiff_t r = requestIndex(nodes[i], nodes[i + 1]);
        auto& list = polylinesWith[static_cast<std::size_t>(std::max<std::ptrdiff_t>(r, 0))];
        if (r >= 0 && (list.empty() || list.back() != l)) list.push_back(l);
      }
    }
    for (std::size_t qi = 0; qi < requests.size(); ++qi) {
      const auto& q = requests[qi];
      const int id = static_cast<int>(d.nodes.size());
      const Vec3 mid =
          0.5 * (d.nodes[static_cast<std::size_t>(q[0])] + d.nodes[static_cast<std::size_t>(q[1])]);
      bool inner = false, boundary = false, used = false;
      for (std::size_t k : jointsWith[qi]) {
        JointNodes1D& jn = d.joints[k];
        for (int list = 0; list < 2; ++list) {
          auto& edges = list == 0 ? jn.boundaryEdges : jn.innerEdges;
          for (std::size_t e = 0; e < edges.size(); ++e) {
            const int a = jn.nodes[static_cast<std::size_t>(edges[e][0])];
            const int b = jn.nodes[static_cast<std::size_t>(edges[e][1])];
            if (std::min(a, b) != q[0] || std::max(a, b) != q[1]) continue;
            const int lm = static_cast<int>(jn.nodes.size());
            jn.nodes.push_back(id);
            jn.nodes2d.push_back(0.5 * (jn.nodes2d[static_cast<std::size_t>(edges[e][0])] +
                                        jn.nodes2d[static_cast<std::size_t>(edges[e][1])]));
            const int second = edges[e][1];
            edges[e][1] = lm;
            edges.push_back({lm, second});
            (list == 0 ? boundary : inner) = true;
            used = true;
            changed[k] = 1;
            break;
          }
        }
      }
      if (!used) continue;
      d.nodes.push_back(mid);
      d.onBoundary.push_back(boundary ? 1 : 0);
      d.onIntersection.push_back(inner ? 1 : 0);
      d.isVertex.push_back(0);
      d.nodeSize.push_back(
          0.5 * (d.nodes[static_cast<std::size_t>(q[0])] - d.nodes[static_cast<std::size_t>(q[1])]).norm());
      for (std::size_t l : polylinesWith[qi]) {
        IntersectionPolyline& pl = d.polylines[l];
        for (std::size_t i = 0; i + 1 < pl.nodes.size(); ++i)
          if (std::min(pl.nodes[i], pl.nodes[i + 1]) == q[0] &&
              std::max(pl.nodes[i], pl.nodes[i + 1]) == q[1]) {
            pl.nodes.insert(pl.nodes.begin() + static_cast<std::ptrdiff_t>(i) + 1, id);
            d.onIntersection.back() = 1;
            break;
          }
      }
      ++globalSplits;
    }
    findShared();
    for (JointMesh& m : meshes) m.requests.clear();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
    for (int o = 0; o < static_cast<int>(nJoints); ++o) {
      const std::size_t k = static_cast<std::size_t>(order[static_cast<std::size_t>(o)]);
      if (!changed[k]) continue;
      const detail::Stopwatch finishWatch;
      FinishJoint(
          {geometry.joints[k], k, d, d.joints[k], boundaryShared[k], acute[k], radius, dMax, options, conf},
          meshes[k]);
      meshes[k].secondsTriangulate += finishWatch.Seconds();
    }
  }

  // --- Assembly: the 1D nodes once, then each joint's interior nodes.
  const std::size_t n1 = d.nodes.size();
  result.nodes = d.nodes;
  result.nodeFace.assign(n1, -1);
  result.nodeJointId.assign(n1, -1);
  result.nodeBoundary.assign(d.onBoundary.begin(), d.onBoundary.end());
  result.nodeOnIntersection.assign(d.onIntersection.begin(), d.onIntersection.end());
  for (std::size_t k = 0; k < nJoints; ++k)
    for (int id : d.joints[k].nodes)
      if (result.nodeFace[static_cast<std::size_t>(id)] < 0) {
        result.nodeFace[static_cast<std::size_t>(id)] = static_cast<int>(k);
        result.nodeJointId[static_cast<std::size_t>(id)] = geometry.joints[k].id;
      }
  report.converged = true;
  std::size_t requested = 0, seeded = 0, removed = 0, onLattice = 0, stalledJoints = 0, limitJoints = 0;
  std::size_t relaxSteps = 0, sweeps = 0, triangulations = 0;
  double secondsSmooth = 0;
  for (std::size_t k = 0; k < nJoints; ++k) {
    const ValidJoint& joint = geometry.joints[k];
    const JointMesh& m = meshes[k];
    const JointNodes1D& jn = d.joints[k];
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
    requested += m.requested;
    seeded += m.seeded;
    onLattice += m.onLattice;
    removed += m.removed;
    report.steps = std::max(report.steps, m.relax.steps);
    report.maxOverlap = std::max(report.maxOverlap, m.relax.maxOverlap);
    if (m.seeded > 0 && !m.relax.converged) {
      report.converged = false;
      Diagnostic dg;
      dg.severity = Severity::Info;
      dg.jointId = joint.id;
      char buf[192];
      if (m.stalled) {
        ++stalledJoints;
        std::snprintf(
            buf, sizeof buf,
            "relaxation stopped after %d steps, not converged: the max overlap (%.3g r) fell by less "
            "than %g%% in the last %d checks",
            m.relax.steps, m.relax.maxOverlap, 100.0 * conf.stallImprovement, conf.stallChecks);
      } else if (m.relax.aborted) {
        std::snprintf(buf, sizeof buf, "relaxation aborted after %d steps (max overlap %.3g r)",
                      m.relax.steps, m.relax.maxOverlap);
      } else if (m.relax.steps == 0) {
        std::snprintf(buf, sizeof buf,
                      "relaxation off (step limit 0): the seeded particles are smoothed as they are");
      } else {
        ++limitJoints;
        std::snprintf(
            buf, sizeof buf,
            "relaxation ran its %d steps (the step limit), not converged: max overlap %.3g r, above "
            "%g r",
            m.relax.steps, m.relax.maxOverlap, options.convergenceOverlap);
      }
      dg.message = buf;
      report.diagnostics.push_back(std::move(dg));
    }
    relaxSteps += static_cast<std::size_t>(m.relax.steps);
    sweeps += static_cast<std::size_t>(m.sweeps);
    triangulations += static_cast<std::size_t>(m.triangulations);
    secondsSmooth += m.secondsSmooth;
    report.diagnostics.insert(report.diagnostics.end(), m.diagnostics.begin(), m.diagnostics.end());
    report.secondsSeed += m.secondsSeed;
    report.secondsRelax += m.secondsRelax;
    report.secondsTriangulate += m.secondsTriangulate;
  }
  for (const IntersectionPolyline& pl : d.polylines)
    result.intersections.push_back({geometry.joints[static_cast<std::size_t>(pl.jointA)].id,
                                    geometry.joints[static_cast<std::size_t>(pl.jointB)].id, pl.nodes});
  report.particles = result.nodes.size();
  result.triangleQuality = RadiusRatios(result.nodes, result.triangles);
  report.quality = ComputeQuality(result.nodes, result.triangles, result.nodeFace);
  Diagnostic summary;
  summary.message =
      "conforming: " + std::to_string(n1) + " 1D nodes, " + std::to_string(seeded) + " of " +
      std::to_string(requested) + " interior particles seeded (" + std::to_string(onLattice) +
      " on the lattice), " + std::to_string(removed) +
      " removed after relaxation (outside the joint or closer than the clearance to an edge), " +
      std::to_string(globalSplits) + " shared 1D pieces split by the local refinement; relaxation " +
      std::to_string(relaxSteps) + " steps over " + std::to_string(nJoints) + " joints (" +
      std::to_string(stalledJoints) + " stopped on the stall criterion, " + std::to_string(limitJoints) +
      " at the step limit); smoothing " + std::to_string(sweeps) + " sweeps, " +
      std::to_string(triangulations) + " triangulations, " + std::to_string(secondsSmooth) + " thread-s";
  report.diagnostics.push_back(std::move(summary));
  return result;
}

}  // namespace jointmesh
