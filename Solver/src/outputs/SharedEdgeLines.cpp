// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/outputs/SharedEdgeLines.h"

#include "jointmesh/core/Diagnostics.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace jointmesh {
namespace {

using Edge = std::pair<int, int>;

/// Chains the edges of one pair: open chains from every node whose degree is not 2, then loops.
std::vector<std::vector<int>> Chain(const std::vector<Edge>& edges) {
  std::map<int, std::vector<int>> next;  // node -> neighbours, increasing
  for (const auto& [u, v] : edges) {
    next[u].push_back(v);
    next[v].push_back(u);
  }
  for (auto& [node, around] : next) std::sort(around.begin(), around.end());
  std::set<Edge> used;
  const auto walk = [&](int start, int second) {
    std::vector<int> chain{start};
    int previous = start, current = second;
    used.insert(std::minmax(start, second));
    chain.push_back(current);
    while (next[current].size() == 2 && current != start) {
      const int ahead = next[current][0] == previous ? next[current][1] : next[current][0];
      if (!used.insert(std::minmax(current, ahead)).second) break;
      previous = current;
      current = ahead;
      chain.push_back(current);
    }
    return chain;
  };
  std::vector<std::vector<int>> chains;
  for (int pass = 0; pass < 2; ++pass) {  // 0: from ends and junctions; 1: the loops left
    for (const auto& [node, around] : next) {
      if (pass == 0 && around.size() == 2) continue;
      for (int other : around)
        if (!used.count(std::minmax(node, other))) chains.push_back(walk(node, other));
    }
  }
  return chains;
}

}  // namespace

std::vector<IntersectionLine> SharedEdgeLines(const std::vector<std::array<int, 3>>& triangles,
                                              const std::vector<int>& triangleJointId) {
  if (triangleJointId.size() != triangles.size())
    throw JointMeshError("SharedEdgeLines: triangleJointId must have one value per triangle");
  std::map<Edge, std::set<int>> jointsOfEdge;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      jointsOfEdge[std::minmax(triangles[t][k], triangles[t][(k + 1) % 3])].insert(triangleJointId[t]);
  std::map<std::pair<int, int>, std::vector<Edge>> edgesOfPair;
  for (const auto& [edge, joints] : jointsOfEdge)
    for (auto a = joints.begin(); a != joints.end(); ++a)
      for (auto b = std::next(a); b != joints.end(); ++b) edgesOfPair[{*a, *b}].push_back(edge);
  std::vector<IntersectionLine> lines;
  for (const auto& [pair, edges] : edgesOfPair)
    for (std::vector<int>& chain : Chain(edges)) lines.push_back({pair.first, pair.second, std::move(chain)});
  return lines;
}

}  // namespace jointmesh
