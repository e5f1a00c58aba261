// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume/BoxFaces.h"

#include "jointmesh/core/Diagnostics.h"
#include "mesh/TriangulateConstrained.h"
#include "volume/RefineBoxFace.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace jointmesh {
namespace {

using Edge = std::array<int, 2>;
constexpr double kFaceRadiusEdge = 1.1;  // the box faces' triangles' target (a smallest angle of 27 degrees)
constexpr int kFaceRounds = 12;

Edge Key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }
double Bound(const Box& box, int face) { return (face % 2) ? box.hi[face / 2] : box.lo[face / 2]; }

struct Builder {
  const std::vector<Vec3>& jointNodes;
  const Box& box;
  const SizeGrid& size;
  double tolerance;
  std::vector<int> mask;      ///< per joint node: bit f set when on box face f
  std::set<Edge> jointEdges;  ///< every joint-mesh edge
  BoxSurface out;

  Vec3 Position(int id) const {
    const std::size_t n = jointNodes.size();
    return id < static_cast<int>(n) ? jointNodes[static_cast<std::size_t>(id)]
                                    : out.nodes[static_cast<std::size_t>(id) - n];
  }
  int Add(const Vec3& p) {
    out.nodes.push_back(p);
    out.sizes.push_back(size.At(p));
    return static_cast<int>(jointNodes.size() + out.nodes.size() - 1);
  }
};

void ClassifyNodes(Builder& b) {
  const Box& box = b.box;
  b.mask.assign(b.jointNodes.size(), 0);
  for (std::size_t i = 0; i < b.jointNodes.size(); ++i) {
    const Vec3& p = b.jointNodes[i];
    for (int a = 0; a < 3; ++a) {
      if (!(p[a] >= box.lo[a] - b.tolerance && p[a] <= box.hi[a] + b.tolerance)) {
        std::ostringstream s;
        s << "MeshVolume: joint mesh node " << i << " (" << p.x() << ", " << p.y() << ", " << p.z()
          << ") is outside the domain box; clip the joints to the box (ClipToDomain) first";
        throw JointMeshError(s.str());
      }
      if (std::abs(p[a] - box.lo[a]) <= b.tolerance) b.mask[i] |= 1 << (2 * a);
      if (std::abs(p[a] - box.hi[a]) <= b.tolerance) b.mask[i] |= 1 << (2 * a + 1);
    }
  }
}

// The chain of nodes along box edge (axis a; the other two axes at sides sb, sc), corners included.
std::vector<int> EdgeChain(Builder& b, int a, int sb, int sc, std::map<int, int>& corners) {
  const int ab = (a + 1) % 3, ac = (a + 2) % 3;
  const int need = (1 << (2 * ab + sb)) | (1 << (2 * ac + sc));
  std::vector<std::pair<double, int>> fixed;
  for (int end = 0; end < 2; ++end) {
    const int corner = (end << a) | (sb << ab) | (sc << ac);
    auto it = corners.find(corner);
    if (it == corners.end()) {
      Vec3 p;
      for (int d = 0; d < 3; ++d) p[d] = ((corner >> d) & 1) ? b.box.hi[d] : b.box.lo[d];
      it = corners.emplace(corner, b.Add(p)).first;
    }
    fixed.emplace_back(b.Position(it->second)[a], it->second);
  }
  for (std::size_t i = 0; i < b.jointNodes.size(); ++i) {
    if ((b.mask[i] & need) != need) continue;
    const double t = b.jointNodes[i][a];
    if (std::abs(t - b.box.lo[a]) <= b.tolerance || std::abs(t - b.box.hi[a]) <= b.tolerance) continue;
    fixed.emplace_back(t, static_cast<int>(i));
  }
  std::sort(fixed.begin(), fixed.end());
  std::vector<int> chain{fixed.front().second};
  for (std::size_t k = 1; k < fixed.size(); ++k) {
    const int u = fixed[k - 1].second, v = fixed[k].second;
    const Vec3 p = b.Position(u), q = b.Position(v);
    const double h = std::min({b.size.At(p), b.size.At(q), b.size.At(0.5 * (p + q))});
    const int pieces =
        b.jointEdges.count(Key(u, v)) ? 1 : std::max(1, static_cast<int>(std::lround((q - p).norm() / h)));
    for (int s = 1; s < pieces; ++s) chain.push_back(b.Add(p + (q - p) * (static_cast<double>(s) / pieces)));
    chain.push_back(v);
  }
  return chain;
}

// Fill points of a face: a lattice of candidates, accepted in order of increasing size when no
// node, constraint midpoint or earlier point is closer than 0.8 h and the face's border is at least
// 0.5 h away.
void FillFace(Builder& b, int face, std::vector<int>& points, const std::vector<Edge>& edges) {
  const int a = face / 2, u = (a + 1) % 3, v = (a + 2) % 3;
  const double bound = Bound(b.box, face);
  const double w = b.box.hi[u] - b.box.lo[u], hgt = b.box.hi[v] - b.box.lo[v];
  std::vector<Vec2> occupied;
  for (int id : points) occupied.emplace_back(b.Position(id)[u], b.Position(id)[v]);
  for (const Edge& e : edges) {
    const Vec3 m = 0.5 * (b.Position(e[0]) + b.Position(e[1]));
    occupied.emplace_back(m[u], m[v]);
  }
  double hmin = 1e300;
  for (int id : points) hmin = std::min(hmin, b.size.At(b.Position(id)));
  const double spacing = std::max(0.5 * hmin, std::max(w, hgt) / 400.0);
  struct Candidate {
    double h;
    Vec3 p;
  };
  std::vector<Candidate> candidates;
  const int nu = static_cast<int>(w / spacing), nv = static_cast<int>(hgt / (spacing * 0.8660254037844386));
  for (int j = 1; j < nv; ++j)
    for (int i = 1; i < nu; ++i) {
      Vec3 p;
      p[a] = bound;
      p[u] = b.box.lo[u] + (i + 0.5 * (j % 2)) * spacing;
      p[v] = b.box.lo[v] + j * (hgt / nv);
      const double h = b.size.At(p);
      const double border =
          std::min({p[u] - b.box.lo[u], b.box.hi[u] - p[u], p[v] - b.box.lo[v], b.box.hi[v] - p[v]});
      if (border >= 0.5 * h) candidates.push_back({h, p});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.h < y.h; });
  const double cellSize = std::max(hmin, spacing);
  auto cellOf = [&](const Vec2& q) {
    return std::array<long, 2>{static_cast<long>(std::floor((q[0] - b.box.lo[u]) / cellSize)),
                               static_cast<long>(std::floor((q[1] - b.box.lo[v]) / cellSize))};
  };
  struct CellHash {
    std::size_t operator()(const std::array<long, 2>& c) const {
      return static_cast<std::size_t>(c[0]) * 73856093u ^ static_cast<std::size_t>(c[1]) * 19349663u;
    }
  };
  std::unordered_map<std::array<long, 2>, std::vector<Vec2>, CellHash> grid;
  for (const Vec2& q : occupied) grid[cellOf(q)].push_back(q);
  for (const Candidate& c : candidates) {
    const Vec2 q(c.p[u], c.p[v]);
    const double reach = 0.8 * c.h;
    const auto lo = cellOf(q - Vec2(reach, reach)), hi = cellOf(q + Vec2(reach, reach));
    bool free = true;
    for (long x = lo[0]; x <= hi[0] && free; ++x)
      for (long y = lo[1]; y <= hi[1] && free; ++y) {
        const auto it = grid.find({x, y});
        if (it == grid.end()) continue;
        for (const Vec2& o : it->second)
          if ((o - q).squaredNorm() < reach * reach) {
            free = false;
            break;
          }
      }
    if (!free) continue;
    grid[cellOf(q)].push_back(q);
    points.push_back(b.Add(c.p));
  }
}

void TriangulateFace(Builder& b, int face, const std::vector<std::vector<int>>& chains,
                     const std::vector<Edge>& traces) {
  const int a = face / 2, u = (a + 1) % 3, v = (a + 2) % 3;
  std::vector<int> points;
  std::set<int> seen;
  std::vector<Edge> boundary;
  for (const auto& chain : chains)
    for (std::size_t k = 0; k < chain.size(); ++k) {
      if (seen.insert(chain[k]).second) points.push_back(chain[k]);
      if (k > 0) boundary.push_back({chain[k - 1], chain[k]});
    }
  for (std::size_t i = 0; i < b.jointNodes.size(); ++i)
    if ((b.mask[i] >> face) & 1)
      if (seen.insert(static_cast<int>(i)).second) points.push_back(static_cast<int>(i));
  std::vector<Edge> constraintEdges = boundary;
  constraintEdges.insert(constraintEdges.end(), traces.begin(), traces.end());
  FillFace(b, face, points, constraintEdges);
  std::unordered_map<int, int> local;
  std::vector<Vec2> xy;
  for (int id : points) {
    local[id] = static_cast<int>(xy.size());
    xy.emplace_back(b.Position(id)[u], b.Position(id)[v]);
  }
  auto toLocal = [&](const std::vector<Edge>& edges) {
    std::vector<Edge> l;
    for (const Edge& e : edges) l.push_back({local.at(e[0]), local.at(e[1])});
    return l;
  };
  FaceMesh2 mesh{xy, toLocal(boundary), toLocal(traces), {}};
  TriangulateConstrained(mesh.xy, mesh.boundary, mesh.traces, mesh.triangles);
  // TetGen may not split a box-face triangle (-Y), and a tetrahedron on one is no better than it
  // (its circumradius is at least the triangle's, its shortest edge at most the triangle's): the
  // fill's badly shaped triangles made most of the bad tetrahedra at the box faces.
  const Vec2 lo(b.box.lo[u], b.box.lo[v]), hi(b.box.hi[u], b.box.hi[v]);
  RefineBoxFace(mesh, lo, hi, kFaceRadiusEdge, kFaceRounds);
  for (std::size_t i = xy.size(); i < mesh.xy.size(); ++i) {
    Vec3 p;
    p[a] = Bound(b.box, face);
    p[u] = mesh.xy[i][0];
    p[v] = mesh.xy[i][1];
    points.push_back(b.Add(p));
  }
  for (const auto& t : mesh.triangles)
    b.out.triangles.push_back({points[static_cast<std::size_t>(t[0])], points[static_cast<std::size_t>(t[1])],
                               points[static_cast<std::size_t>(t[2])]});
}

}  // namespace

BoxSurface TriangulateBoxFaces(const std::vector<Vec3>& nodes,
                               const std::vector<std::array<int, 3>>& triangles, const Box& box,
                               const SizeGrid& size, double tolerance) {
  Builder b{nodes, box, size, tolerance, {}, {}, {}};
  ClassifyNodes(b);
  std::vector<std::vector<Edge>> traces(6);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const int all = b.mask[static_cast<std::size_t>(tri[0])] & b.mask[static_cast<std::size_t>(tri[1])] &
                    b.mask[static_cast<std::size_t>(tri[2])];
    if (all) {
      std::ostringstream s;
      s << "MeshVolume: joint triangle " << t << " lies in a face of the domain box (a joint on the "
        << "box boundary is not supported)";
      throw JointMeshError(s.str());
    }
    for (std::size_t c = 0; c < 3; ++c) {
      const int p = tri[c], q = tri[(c + 1) % 3];
      const Edge e = Key(p, q);
      if (!b.jointEdges.insert(e).second) continue;
      const int common = b.mask[static_cast<std::size_t>(p)] & b.mask[static_cast<std::size_t>(q)];
      // On exactly one face: a trace; on two, the edge lies along a box edge (a chain piece).
      for (int f = 0; f < 6; ++f)
        if (common == (1 << f)) traces[static_cast<std::size_t>(f)].push_back(e);
    }
  }
  std::map<int, int> corners;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    int corner = 0, axes = 0;
    for (int d = 0; d < 3; ++d) {
      if ((b.mask[i] >> (2 * d)) & 1) ++axes;
      if ((b.mask[i] >> (2 * d + 1)) & 1) corner |= 1 << d, ++axes;
    }
    if (axes == 3) corners.emplace(corner, static_cast<int>(i));
  }
  // chains[f]: the chains of the four box edges around face f.
  std::vector<std::vector<std::vector<int>>> chains(6);
  for (int a = 0; a < 3; ++a)
    for (int sb = 0; sb < 2; ++sb)
      for (int sc = 0; sc < 2; ++sc) {
        const std::vector<int> chain = EdgeChain(b, a, sb, sc, corners);
        chains[static_cast<std::size_t>(2 * ((a + 1) % 3) + sb)].push_back(chain);
        chains[static_cast<std::size_t>(2 * ((a + 2) % 3) + sc)].push_back(chain);
      }
  for (int f = 0; f < 6; ++f)
    TriangulateFace(b, f, chains[static_cast<std::size_t>(f)], traces[static_cast<std::size_t>(f)]);
  return b.out;
}

}  // namespace jointmesh
