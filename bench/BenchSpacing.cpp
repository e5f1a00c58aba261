// SPDX-License-Identifier: GPL-3.0-or-later
// Where the conforming mesh's node-spacing variation comes from (issue 12: the coefficient of
// variation of each node's nearest-neighbour distance over the local size, per joint, median over
// the joints). For a network file (argv[1]) at radius argv[2] (0: automatic) and seed argv[3],
// prints the report's value, then each class of node with its count, mean and standard deviation
// of d / h over its joint's mean d / h, and its share of the joints' summed squared deviations (from each
// joint's mean): 1D nodes whose nearest neighbour is a 1D node (the along-edge spacing) or an interior node,
// and interior nodes by their distance in mesh edges from the nearest 1D node (1, 2, 3+). The
// nearest neighbour is taken among the node's mesh neighbours in the joint (the exact one in a
// Delaunay mesh); the per-joint median from those distances is printed beside the report's.
// Not a test: it only prints figures.
//
// Usage: BenchSpacing file.csv|hexagons:N [radius=0] [seed=1] [option=value...] (maxRelaxSteps,
// smoothingIterations, refineRounds, starSweeps, smoothingScale, edgeClearance)
#include "RandomHexagons.h"
#include "conforming/BuildJointGraphs.h"
#include "conforming/DiscretizeGraphs.h"
#include "conforming/MeshConforming.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/inputs/NetworkReaders.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace jointmesh;

namespace {

constexpr int kClasses = 7;
const char* const kClassName[kClasses] = {"1D, nearest 1D, plain",        "1D, nearest 1D, a graph vertex",
                                          "1D, nearest 1D, a split node", "1D, nearest interior",
                                          "interior, next to a 1D node",  "interior, 2 edges from 1D",
                                          "interior, 3+ edges from 1D"};

struct ClassStats {
  std::size_t n = 0;
  double sum = 0, sum2 = 0, dev2 = 0, raw = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: BenchSpacing file.csv|hexagons:N [radius] [seed] [option=value...]\n");
    return 1;
  }
  const std::string src = argv[1];
  JointNetwork net = src.rfind("hexagons:", 0) == 0
                         ? bench::RandomHexagons(std::atoi(src.c_str() + 9),
                                                 bench::DefaultSide(std::atoi(src.c_str() + 9)), 7)
                         : ReadNetworkFile(src).network;
  double r = argc > 2 ? std::atof(argv[2]) : 0.0;
  GeometryOptions go;
  go.clipToDomain = net.domain.has_value();
  const NetworkGeometry g = PrepareNetwork(net, go);
  MeshOptions mo;
  mo.method = Method::Conforming;
  if (argc > 3) mo.randomSeed = static_cast<std::uint64_t>(std::atoll(argv[3]));
  // Then option=value pairs of ConformingOptions, to see each stage's share.
  for (int a = 4; a < argc; ++a) {
    const std::string arg = argv[a];
    const std::size_t eq = arg.find('=');
    const std::string key = arg.substr(0, eq);
    const double v = eq == std::string::npos ? 0 : std::atof(arg.c_str() + eq + 1);
    ConformingOptions& c = mo.conforming;
    if (key == "maxRelaxSteps")
      c.maxRelaxSteps = static_cast<int>(v);
    else if (key == "smoothingIterations")
      c.smoothingIterations = static_cast<int>(v);
    else if (key == "refineRounds")
      c.refineRounds = static_cast<int>(v);
    else if (key == "starSweeps")
      c.starSweeps = static_cast<int>(v);
    else if (key == "smoothingScale")
      c.smoothingScale = v;
    else if (key == "hexCount")
      c.count = v > 0 ? InteriorCount::Hexagonal : InteriorCount::E3;
    else if (key == "latticeFit")
      c.latticeFit = v > 0;
    else if (key == "latticeSpacingMin")
      c.latticeSpacingMin = v;
    else if (key == "edgeClearance")
      c.edgeClearance = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 1;
    }
  }
  double dMax = 0;
  for (const ValidJoint& j : g.joints) dMax = std::max(dMax, j.polygon.Diameter());
  if (!(r > 0)) r = AutomaticRadius(dMax);
  const std::clock_t start = std::clock();
  const MeshResult m = MeshConforming(g, mo, r);
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  const std::size_t nNodes = m.nodes.size();
  const Discretization1D d = DiscretizeGraphs(g, BuildJointGraphs(g), 2 * r);
  std::vector<char> is1D(nNodes, 0);
  for (std::size_t i = 0; i < nNodes; ++i) is1D[i] = m.nodeOnIntersection[i] || m.nodeBoundary[i];

  int faces = 0;
  for (int f : m.triangleFace) faces = std::max(faces, f + 1);
  std::vector<std::vector<std::size_t>> byFace(static_cast<std::size_t>(faces));
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    byFace[static_cast<std::size_t>(m.triangleFace[t])].push_back(t);
  std::vector<std::array<ClassStats, kClasses>> jointStats;
  std::vector<double> cvs;
  std::vector<double> nearest(nNodes), hops(nNodes);
  std::vector<int> nearestIs1D(nNodes), seen(nNodes, -1);
  for (int f = 0; f < faces; ++f) {
    std::vector<int> nodes;
    std::vector<std::vector<int>> adj;
    std::vector<int> local(0);
    auto id = [&](int v) {
      if (seen[static_cast<std::size_t>(v)] != f) {
        seen[static_cast<std::size_t>(v)] = f;
        hops[static_cast<std::size_t>(v)] = static_cast<double>(nodes.size());  // local index, reused below
        nodes.push_back(v);
        adj.emplace_back();
      }
      return static_cast<int>(hops[static_cast<std::size_t>(v)]);
    };
    for (std::size_t t : byFace[static_cast<std::size_t>(f)])
      for (int k = 0; k < 3; ++k) {
        const int a = id(m.triangles[t][k]), b = id(m.triangles[t][(k + 1) % 3]);
        adj[static_cast<std::size_t>(a)].push_back(b);
        adj[static_cast<std::size_t>(b)].push_back(a);
      }
    const std::size_t n = nodes.size();
    if (n < 2) continue;
    std::vector<double> x(n);
    std::vector<int> cls(n), hop(n, -1), queue;
    for (std::size_t i = 0; i < n; ++i)
      if (is1D[static_cast<std::size_t>(nodes[i])]) hop[i] = 0, queue.push_back(static_cast<int>(i));
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int j : adj[static_cast<std::size_t>(queue[q])])
        if (hop[static_cast<std::size_t>(j)] < 0)
          hop[static_cast<std::size_t>(j)] = hop[static_cast<std::size_t>(queue[q])] + 1, queue.push_back(j);
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t v = static_cast<std::size_t>(nodes[i]);
      double best = INFINITY;
      int bestJ = -1;
      for (int j : adj[i]) {
        const double d =
            (m.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(j)])] - m.nodes[v]).norm();
        if (d < best) best = d, bestJ = j;
      }
      x[i] = best / m.nodeSize[v];
      const bool nb1D = is1D[static_cast<std::size_t>(nodes[static_cast<std::size_t>(bestJ)])] != 0;
      const auto kind = [&](std::size_t w) {  // 0 plain 1D node, 1 graph vertex, 2 added by a split
        const auto gid = static_cast<std::size_t>(m.nodeGlobalId[w]);
        return gid >= d.nodes.size() ? 2 : d.isVertex[gid] ? 1 : 0;
      };
      const std::size_t nb = static_cast<std::size_t>(nodes[static_cast<std::size_t>(bestJ)]);
      cls[i] = is1D[v] ? (nb1D ? std::max(kind(v), kind(nb)) : 3) : std::min(hop[i], 3) + 3;
      sum += x[i];
      sum2 += x[i] * x[i];
    }
    const double mean = sum / static_cast<double>(n);
    cvs.push_back(std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)) / mean);
    std::array<ClassStats, kClasses>& stats = jointStats.emplace_back();
    for (std::size_t i = 0; i < n; ++i) {
      ClassStats& s = stats[static_cast<std::size_t>(cls[i])];
      ++s.n;
      s.sum += x[i] / mean;
      s.sum2 += (x[i] / mean) * (x[i] / mean);
      s.dev2 += (x[i] - mean) * (x[i] - mean);
      s.raw += x[i];
    }
  }
  // The classes summed over the joints between the quartiles of the CV (the median's company;
  // a few joints graded at small features have sizes far from their spacing).
  std::vector<double> sorted = cvs;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = sorted[sorted.size() / 4], q3 = sorted[3 * sorted.size() / 4];
  std::array<ClassStats, kClasses> stats{};
  for (std::size_t j = 0; j < cvs.size(); ++j)
    if (cvs[j] >= q1 && cvs[j] <= q3)
      for (int c = 0; c < kClasses; ++c) {
        ClassStats& to = stats[static_cast<std::size_t>(c)];
        const ClassStats& from = jointStats[j][static_cast<std::size_t>(c)];
        to.n += from.n, to.sum += from.sum, to.sum2 += from.sum2, to.dev2 += from.dev2, to.raw += from.raw;
      }
  std::nth_element(cvs.begin(), cvs.begin() + static_cast<std::ptrdiff_t>((cvs.size() - 1) / 2), cvs.end());
  double dev2 = 0;
  for (const ClassStats& s : stats) dev2 += s.dev2;
  std::printf(
      "%s r %.4f seed %llu: nodes %zu, triangles %zu, mean q %.4f, p01 q %.4f, MeshConforming CPU %.3f s\n",
      src.c_str(), r, static_cast<unsigned long long>(mo.randomSeed), nNodes, m.triangles.size(),
      m.report.quality.meanQ, m.report.quality.p01Q, cpu);
  std::printf("spacing cv per joint (median): report %.4f, from mesh neighbours %.4f\n",
              m.report.quality.spacingCVJointMedian, cvs[(cvs.size() - 1) / 2]);
  std::printf("by class, over the joints between the quartiles %.4f and %.4f of the cv:\n", q1, q3);
  for (int c = 0; c < kClasses; ++c) {
    const ClassStats& s = stats[static_cast<std::size_t>(c)];
    const double mean = s.n ? s.sum / static_cast<double>(s.n) : 0;
    const double sd = s.n ? std::sqrt(std::max(0.0, s.sum2 / static_cast<double>(s.n) - mean * mean)) : 0;
    std::printf(
        "  %-30s %7zu nodes, d/h over the joint's mean: mean %.4f sd %.4f, share of the squared deviations "
        "%5.1f%%; d/h mean %.4f\n",
        kClassName[c], s.n, mean, sd, 100 * s.dev2 / dev2, s.n ? s.raw / static_cast<double>(s.n) : 0);
  }
  return 0;
}
