// SPDX-License-Identifier: GPL-3.0-or-later
#include "conforming/MatchVertices.h"

namespace jointmesh {

std::vector<std::vector<int>> MatchVertices(const std::vector<JointGraph>& graphs, PointMatcher& matcher) {
  std::vector<std::vector<int>> globalOf(graphs.size());
  for (std::size_t k = 0; k < graphs.size(); ++k) {
    const JointGraph& g = graphs[k];
    globalOf[k].resize(g.vertices.size());
    for (std::size_t v = 0; v < g.vertices.size(); ++v) {
      int id = matcher.Find(g.vertices[v]);
      if (id < 0) id = matcher.Insert(g.vertices[v]);
      globalOf[k][v] = id;
    }
  }
  return globalOf;
}

}  // namespace jointmesh
