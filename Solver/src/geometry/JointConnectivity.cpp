// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/geometry/JointConnectivity.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <numeric>
#include <string>

namespace jointmesh {

namespace {

/// Union-find with path halving; the root of a set is its smallest element.
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      auto& p = parent[static_cast<std::size_t>(a)];
      p = parent[static_cast<std::size_t>(p)];
      a = p;
    }
    return a;
  }
  void Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<int> parent;
};

bool Connects(const IntersectionSegment& s, const ConnectivityOptions& options) {
  const bool point = s.kind == ContactKind::Point || s.p0 == s.p1;
  return !point || options.pointContactsConnect;
}

/// The edges: one per pair with connecting segments (segments are ordered by pair).
std::vector<ConnectivityEdge> BuildEdges(const NetworkGeometry& geometry,
                                         const ConnectivityOptions& options) {
  std::vector<ConnectivityEdge> edges;
  for (const IntersectionSegment& s : geometry.segments) {
    if (!Connects(s, options)) continue;
    const int a = std::min(s.jointA, s.jointB);
    const int b = std::max(s.jointA, s.jointB);
    if (edges.empty() || edges.back().jointA != a || edges.back().jointB != b) edges.push_back({a, b, 0.0});
    edges.back().length += (s.p1 - s.p0).norm();
  }
  // PrepareNetwork orders segments by pair already; sort and merge in case a caller did not.
  std::stable_sort(edges.begin(), edges.end(), [](const ConnectivityEdge& x, const ConnectivityEdge& y) {
    return x.jointA != y.jointA ? x.jointA < y.jointA : x.jointB < y.jointB;
  });
  std::vector<ConnectivityEdge> merged;
  for (const ConnectivityEdge& e : edges) {
    if (!merged.empty() && merged.back().jointA == e.jointA && merged.back().jointB == e.jointB) {
      merged.back().length += e.length;
    } else {
      merged.push_back(e);
    }
  }
  return merged;
}

/// Bit f of the result: the polygon has a vertex on box face f or beyond it.
unsigned TouchedFaces(const PlanarPolygon& polygon, const Box& box, double tolerance) {
  unsigned faces = 0;
  for (const Vec3& p : polygon.vertices) {
    for (int axis = 0; axis < 3; ++axis) {
      if (p[axis] <= box.lo[axis] + tolerance) faces |= 1u << (2 * axis);
      if (p[axis] >= box.hi[axis] - tolerance) faces |= 1u << (2 * axis + 1);
    }
  }
  return faces;
}

Box ChosenBox(const NetworkGeometry& geometry, const ConnectivityOptions& options) {
  const std::optional<Box> box = options.domain ? options.domain : geometry.domain;
  if (!box) {
    throw JointMeshError(
        "connectivity: boundary faces are chosen but there is no domain box (set one, "
        "or give the network a domain)");
  }
  if (!box->IsValid()) throw JointMeshError("connectivity: the domain box is invalid (a min above its max)");
  return *box;
}

}  // namespace

JointConnectivity ComputeConnectivity(const NetworkGeometry& geometry, const ConnectivityOptions& options) {
  if (!(options.faceTolerance >= 0.0)) throw JointMeshError("connectivity: faceTolerance must be >= 0");
  if (options.boundaryFaces & ~0x3Fu)
    throw JointMeshError("connectivity: boundaryFaces has bits beyond z-max");
  const std::size_t n = geometry.joints.size();
  JointConnectivity c;
  c.edges = BuildEdges(geometry, options);
  DisjointSets sets(n);
  for (const ConnectivityEdge& e : c.edges) sets.Join(e.jointA, e.jointB);

  // Clusters by root; the root is the smallest joint index of its cluster.
  std::vector<int> rootSize(n, 0);
  for (std::size_t j = 0; j < n; ++j) ++rootSize[static_cast<std::size_t>(sets.Find(static_cast<int>(j)))];
  std::vector<int> roots;
  for (std::size_t j = 0; j < n; ++j)
    if (sets.Find(static_cast<int>(j)) == static_cast<int>(j)) roots.push_back(static_cast<int>(j));
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) {
    return rootSize[static_cast<std::size_t>(a)] > rootSize[static_cast<std::size_t>(b)];
  });
  std::vector<int> idOfRoot(n, -1);
  for (std::size_t k = 0; k < roots.size(); ++k)
    idOfRoot[static_cast<std::size_t>(roots[k])] = static_cast<int>(k);

  // Faces each cluster touches.
  std::vector<unsigned> clusterFaces(roots.size(), 0);
  Box box;
  if (options.boundaryFaces != 0) box = ChosenBox(geometry, options);
  const double tolerance = options.faceTolerance * (box.hi - box.lo).maxCoeff();

  c.clusterId.resize(n);
  c.clusterSize.resize(n);
  c.isolated.resize(n);
  c.jointIds.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int root = sets.Find(static_cast<int>(j));
    c.clusterId[j] = idOfRoot[static_cast<std::size_t>(root)];
    c.clusterSize[j] = rootSize[static_cast<std::size_t>(root)];
    c.isolated[j] = c.clusterSize[j] == 1;
    c.jointIds[j] = geometry.joints[j].id;
    if (options.boundaryFaces != 0) {
      clusterFaces[static_cast<std::size_t>(c.clusterId[j])] |=
          TouchedFaces(geometry.joints[j].polygon, box, tolerance);
    }
  }

  ConnectivitySummary& s = c.summary;
  s.numberOfClusters = static_cast<int>(roots.size());
  s.largestClusterSize = roots.empty() ? 0 : rootSize[static_cast<std::size_t>(roots.front())];
  s.numberOfIsolated = static_cast<int>(std::count(c.isolated.begin(), c.isolated.end(), true));
  for (unsigned faces : clusterFaces) {
    if (options.boundaryFaces != 0 && (faces & options.boundaryFaces) == options.boundaryFaces) {
      ++s.numberOfBoundaryConnectedClusters;
    }
  }
  c.boundaryConnected.resize(n);
  double area = 0.0, connectedArea = 0.0;
  int connectedJoints = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const unsigned faces = clusterFaces[static_cast<std::size_t>(c.clusterId[j])];
    c.boundaryConnected[j] =
        options.boundaryFaces != 0 && (faces & options.boundaryFaces) == options.boundaryFaces;
    const double a = geometry.joints[j].polygon.Area();
    area += a;
    if (c.boundaryConnected[j]) {
      connectedArea += a;
      ++connectedJoints;
    }
  }
  s.boundaryConnectedJointFraction = n ? static_cast<double>(connectedJoints) / static_cast<double>(n) : 0.0;
  s.boundaryConnectedAreaFraction = area > 0.0 ? connectedArea / area : 0.0;
  return c;
}

void WriteConnectivityEdgesCsv(const JointConnectivity& connectivity, std::ostream& out) {
  out << "joint_a,joint_b,length\n";
  std::array<char, 64> buffer{};
  for (const ConnectivityEdge& e : connectivity.edges) {
    const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), e.length);
    out << connectivity.jointIds[static_cast<std::size_t>(e.jointA)] << ','
        << connectivity.jointIds[static_cast<std::size_t>(e.jointB)] << ','
        << std::string(buffer.data(), r.ptr) << '\n';
  }
}

}  // namespace jointmesh
