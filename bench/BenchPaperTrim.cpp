// SPDX-License-Identifier: GPL-3.0-or-later
// Trimming of the Paper method's per-face triangulations, measured on relaxed nodes without
// relaxing again: the first run of MeshNetwork (Paper) writes its nodes to a file, later runs read
// them back and triangulate them with each given boundary edge factor (in r).
// Usage: BenchPaperTrim network.csv nodes.bin [cloud edge factor in r ...] [--edge boundary edge
//        factor in r] [--svg face file.svg]
// Prints per factor: triangles, nodes in no triangle (all, and those with a same-face neighbour
// within the factor), faces that are not one disk, mean / p01 q, angles under 20 degrees, and
// triangle area against the convex hull of each face's nodes.
#include "IndependentChecks.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/mesh/Quality.h"
#include "jointmesh/paper/SplitPaper.h"
#include "mesh/TriangulateFaces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace jointmesh;

bool ReadNodes(const std::string& path, Particles& p) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&p.radius), sizeof p.radius);
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  for (std::uint64_t i = 0; i < n && in; ++i) {
    double xyz[3];
    int face = 0;
    char boundary = 0;
    in.read(reinterpret_cast<char*>(xyz), sizeof xyz);
    in.read(reinterpret_cast<char*>(&face), sizeof face);
    in.read(&boundary, 1);
    p.Add(Vec3(xyz[0], xyz[1], xyz[2]), face, boundary != 0);
  }
  return static_cast<bool>(in) && p.Size() == n;
}

void WriteNodes(const std::string& path, const MeshResult& m) {
  std::ofstream out(path, std::ios::binary);
  const std::uint64_t n = m.nodes.size();
  out.write(reinterpret_cast<const char*>(&m.report.radius), sizeof m.report.radius);
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const double xyz[3] = {m.nodes[i].x(), m.nodes[i].y(), m.nodes[i].z()};
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    out.write(reinterpret_cast<const char*>(&m.nodeFace[i]), sizeof(int));
    out.write(&m.nodeBoundary[i], 1);
  }
}

using test::ConvexHullArea;
using test::Cross;

// Pairs of overlapping triangles of different faces of one joint (coplanar halves of a split
// joint), measured in the plane of the first face of the joint.
std::size_t SisterOverlaps(const std::vector<PlanarPolygon>& faces, const std::vector<int>& jointOf,
                           const Particles& p, const TriangleMesh& mesh) {
  std::vector<Vec3> nodes(p.Size());
  for (std::size_t i = 0; i < p.Size(); ++i) nodes[i] = p.Position(i);
  std::vector<int> triangleJoint(mesh.face.size());
  for (std::size_t t = 0; t < mesh.face.size(); ++t) triangleJoint[t] = jointOf[mesh.face[t]];
  std::map<int, int> firstFace;
  for (int f = 0; f < static_cast<int>(jointOf.size()); ++f) firstFace.emplace(jointOf[f], f);
  std::set<std::size_t> involved;
  const std::size_t count = test::CountSameJointOverlaps(
      nodes, mesh.triangles, mesh.face, triangleJoint, p.radius,
      [&](int joint) -> const Plane& { return faces[firstFace.at(joint)].plane; },
      [&](std::size_t t) { involved.insert(t); });
  std::printf("  triangles in an overlapping pair: %zu\n", involved.size());
  return count;
}

// Writes the faces of one joint as SVG (plane coordinates of `face`, in r): polygons, kept
// triangles (one colour per face), nodes (boundary particles red, interior green; large rings:
// nodes in no triangle).
void WriteSvg(const std::string& path, const std::vector<PlanarPolygon>& faces,
              const std::vector<int>& jointOf, const Particles& p, const TriangleMesh& mesh, int face) {
  const double r = p.radius;
  const Plane& plane = faces[face].plane;
  auto inJoint = [&](int f) { return jointOf[f] == jointOf[face]; };
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (std::size_t i = 0; i < p.Size(); ++i)
    if (inJoint(p.face[i])) {
      const Vec2 q = plane.Project(p.Position(i)) / r;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  const double s = 10.0;  // pixels per r
  auto X = [&](const Vec2& q) { return (q.x() / r - lo.x() + 2) * s; };
  auto Y = [&](const Vec2& q) { return (hi.y() - q.y() / r + 2) * s; };
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << (hi.x() - lo.x() + 4) * s << "' height='"
      << (hi.y() - lo.y() + 4) * s << "'>\n";
  const char* colours[] = {"black", "magenta", "orange", "cyan", "brown", "gray"};
  std::vector<char> used(p.Size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!inJoint(mesh.face[t])) continue;
    out << "<polygon fill='none' stroke='" << colours[mesh.face[t] % 6] << "' stroke-width='0.5' points='";
    for (int v : mesh.triangles[t]) {
      used[static_cast<std::size_t>(v)] = 1;
      const Vec2 q = plane.Project(p.Position(static_cast<std::size_t>(v)));
      out << X(q) << "," << Y(q) << " ";
    }
    out << "'/>\n";
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!inJoint(static_cast<int>(f))) continue;
    out << "<polygon fill='none' stroke='blue' stroke-width='1' points='";
    for (const Vec3& v : faces[f].vertices) out << X(plane.Project(v)) << "," << Y(plane.Project(v)) << " ";
    out << "'/>\n";
  }
  for (std::size_t i = 0; i < p.Size(); ++i) {
    if (!inJoint(p.face[i])) continue;
    const Vec2 q = plane.Project(p.Position(i));
    out << "<circle cx='" << X(q) << "' cy='" << Y(q) << "' r='" << (used[i] ? 2 : 5) << "' fill='"
        << (p.boundary[i] ? "red" : "green") << "'/>\n";
  }
  out << "</svg>\n";
}

void Measure(const std::vector<PlanarPolygon>& faces, const std::vector<int>& jointOf, const Particles& p,
             double factor, double edge, int svgFace, const std::string& svgPath) {
  const double r = p.radius;
  std::printf("cloud rule %.2f r, boundary edge rule %.2f r:\n", factor, edge);
  TriangulationOptions o;
  o.cloudEdgeFactor = factor;
  o.maxBoundaryEdgeFactor = edge;
  TriangleMesh mesh;
  const auto t0 = std::chrono::steady_clock::now();
  const TriangulationReport rep = TriangulateFaces(faces, p, o, mesh);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Vec3> nodes(p.Size());
  for (std::size_t i = 0; i < p.Size(); ++i) nodes[i] = p.Position(i);
  const QualityStats q = ComputeQuality(nodes, mesh.triangles, p.face);
  const std::vector<double> nn = NearestNeighbourDistances(nodes, p.face);
  std::vector<char> used(p.Size(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[static_cast<std::size_t>(v)] = 1;
  // Unused nodes that are a corner of a triangle of same-face nodes pairwise within the factor
  // (brute force over a grid of factor-wide cells).
  std::size_t unusedInShortTriangle = 0;
  {
    const double d = factor * r, d2 = d * d;
    std::map<std::array<long, 4>, std::vector<int>> grid;
    auto key = [&](std::size_t i) {
      return std::array<long, 4>{
          static_cast<long>(std::floor(nodes[i].x() / d)), static_cast<long>(std::floor(nodes[i].y() / d)),
          static_cast<long>(std::floor(nodes[i].z() / d)), static_cast<long>(p.face[i])};
    };
    for (std::size_t i = 0; i < p.Size(); ++i) grid[key(i)].push_back(static_cast<int>(i));
    for (std::size_t i = 0; i < p.Size() && factor > 0.0; ++i) {
      if (used[i]) continue;
      std::vector<int> near;
      const auto k = key(i);
      for (long a = -1; a <= 1; ++a)
        for (long b = -1; b <= 1; ++b)
          for (long c = -1; c <= 1; ++c) {
            const auto it = grid.find({k[0] + a, k[1] + b, k[2] + c, k[3]});
            if (it == grid.end()) continue;
            for (int j : it->second)
              if (j != static_cast<int>(i) &&
                  (nodes[static_cast<std::size_t>(j)] - nodes[i]).squaredNorm() <= d2)
                near.push_back(j);
          }
      bool found = false;
      for (std::size_t a = 0; a < near.size() && !found; ++a)
        for (std::size_t b = a + 1; b < near.size() && !found; ++b)
          found = (nodes[static_cast<std::size_t>(near[a])] - nodes[static_cast<std::size_t>(near[b])])
                      .squaredNorm() <= d2;
      if (found) ++unusedInShortTriangle;
    }
  }
  std::printf("  unused nodes in a short triangle of same-face nodes (brute force): %zu\n",
              unusedInShortTriangle);
  // Where the nodes in no triangle are: inside their face polygon, or outside it and how far.
  {
    std::vector<double> outside;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < p.Size(); ++i) {
      if (used[i]) continue;
      const PlanarPolygon& poly = faces[static_cast<std::size_t>(p.face[i])];
      const Vec2 at = poly.plane.Project(nodes[i]);
      if (poly.Contains2d(at)) {
        ++inside;
        continue;
      }
      double d = 1e300;
      for (std::size_t k = 0; k < poly.Size(); ++k) {
        const Vec2 a = poly.vertices2d[k], ab = poly.vertices2d[(k + 1) % poly.Size()] - a;
        const double t = std::clamp((at - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        d = std::min(d, (a + t * ab - at).norm());
      }
      outside.push_back(d / r);
    }
    std::sort(outside.begin(), outside.end());
    std::printf(
        "  nodes in no triangle: %zu inside their polygon, %zu outside (median %.2f r out, max %.2f r)\n",
        inside, outside.size(), outside.empty() ? 0.0 : outside[outside.size() / 2],
        outside.empty() ? 0.0 : outside.back());
  }
  std::size_t unused = 0, unusedNear = 0, far = 0;
  std::map<int, int> unusedNearByFace;
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const bool near = nn[i] >= 0.0 && nn[i] <= factor * r;
    if (!near) ++far;
    if (used[i]) continue;
    ++unused;
    if (near) {
      ++unusedNear;
      ++unusedNearByFace[p.face[i]];
    }
  }
  // Per face: topology (V - E + F, boundary loops) and area against the node hull.
  std::vector<std::vector<int>> trisOf(faces.size()), nodesOf(faces.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) trisOf[mesh.face[t]].push_back(static_cast<int>(t));
  for (std::size_t i = 0; i < p.Size(); ++i) nodesOf[p.face[i]].push_back(static_cast<int>(i));
  std::size_t notDisk = 0, overused = 0, pinched = 0, pieces = 0, longBoundary = 0;
  double worst = 1.0, areaSum = 0.0, hullSum = 0.0;
  int worstFace = -1;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::map<std::pair<int, int>, int> edges, directed;
    std::map<int, int> verts;
    double area = 0.0;
    for (int t : trisOf[f]) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
      Vec2 xy[3];
      for (int k = 0; k < 3; ++k) {
        ++verts[tri[k]];
        ++edges[{std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3])}];
        ++directed[{tri[k], tri[(k + 1) % 3]}];
        xy[k] = faces[f].plane.Project(nodes[static_cast<std::size_t>(tri[k])]);
      }
      area += 0.5 * std::abs(Cross(xy[0], xy[1], xy[2]));
    }
    for (const auto& [e, c] : edges)
      if (c > 2) ++overused;
    const long euler = static_cast<long>(verts.size()) - static_cast<long>(edges.size()) +
                       static_cast<long>(trisOf[f].size());
    if (!trisOf[f].empty() && euler != 1) ++notDisk;
    std::map<int, int> outs;
    for (const auto& [e, c] : directed)
      if (!directed.count({e.second, e.first})) {
        ++outs[e.first];
        if ((nodes[static_cast<std::size_t>(e.first)] - nodes[static_cast<std::size_t>(e.second)]).norm() >
            factor * r * (1 + 1e-9))
          ++longBoundary;
      }
    for (const auto& [v, c] : outs)
      if (c > 1) ++pinched;
    pieces += euler > 1 ? static_cast<std::size_t>(euler - 1) : 0;
    std::vector<Vec2> pts;
    for (int i : nodesOf[f]) pts.push_back(faces[f].plane.Project(nodes[static_cast<std::size_t>(i)]));
    const double hull = ConvexHullArea(pts);
    areaSum += area;
    hullSum += hull;
    if (hull > 0.0 && area / hull < worst) {
      worst = area / hull;
      worstFace = static_cast<int>(f);
    }
  }
  if (svgFace >= 0 && svgFace < static_cast<int>(faces.size()))
    WriteSvg(svgPath, faces, jointOf, p, mesh, svgFace);
  std::size_t isolatedTotal = 0;
  for (const IsolatedNodes& n : rep.isolated) isolatedTotal += n.nodes;
  std::vector<IsolatedNodes> top = rep.isolated;
  std::sort(top.begin(), top.end(), [](const IsolatedNodes& a, const IsolatedNodes& b) {
    return a.nodes > b.nodes || (a.nodes == b.nodes && a.face < b.face);
  });
  std::printf("  overlapping triangle pairs between faces of one joint: %zu\n",
              SisterOverlaps(faces, jointOf, p, mesh));
  std::printf("  most isolated nodes:");
  for (std::size_t k = 0; k < std::min<std::size_t>(8, top.size()); ++k) {
    std::size_t n = 0;
    for (int fi : p.face) n += fi == top[k].face;
    std::printf(" face %d: %zu of %zu;", top[k].face, top[k].nodes, n);
  }
  std::printf("\n");
  std::printf(
      "  %.3f s, triangles %zu, trimmed %zu, no triangle %zu (of which "
      "with a neighbour within "
      "%.2f r: %zu, on %zu faces), nodes without such a neighbour %zu\n"
      "  faces not a disk %zu (extra pieces %zu), pinched vertices %zu, boundary edges > factor %zu, edges "
      "in > 2 "
      "triangles %zu, area / hull: total %.4f, worst %.4f (face %d)\n"
      "  isolated (report) %zu on %zu faces\n"
      "  mean q %.4f, p01 q %.4f, min q %.4f, angles < 20: %zu, < 10: %zu\n",
      seconds, mesh.triangles.size(), rep.trimmedTriangles, unused, factor, unusedNear,
      unusedNearByFace.size(), far, notDisk, pieces, pinched, longBoundary, overused, areaSum / hullSum,
      worst, worstFace, isolatedTotal, rep.isolated.size(), q.meanQ, q.p01Q, q.minQ, q.anglesUnder20,
      q.anglesUnder10);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s network.csv nodes.bin [maxBoundaryEdge in r ...]\n", argv[0]);
    return 2;
  }
  try {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const JointNetwork network = ReadNetworkCsv(argv[1]);
    Particles p;
    if (!ReadNodes(argv[2], p)) {
      MeshOptions options;
      options.method = Method::Paper;
      const MeshResult m = MeshNetwork(network, options);
      std::printf("relaxed: %zu nodes, %d steps, max overlap %.3f r, mean q %.4f; writing %s\n",
                  m.nodes.size(), m.report.steps, m.report.maxOverlap, m.report.quality.meanQ, argv[2]);
      WriteNodes(argv[2], m);
      p = Particles();
      if (!ReadNodes(argv[2], p)) throw JointMeshError("cannot read back " + std::string(argv[2]));
    }
    // The faces MeshNetwork relaxed with its default options.
    const NetworkGeometry geometry = PrepareNetwork(network, {});
    const SplitResult split = SplitPaper(geometry, {});
    std::vector<PlanarPolygon> faces;
    std::vector<int> jointOf;
    for (const Face& f : split.faces) {
      faces.push_back(f.polygon);
      jointOf.push_back(static_cast<int>(f.joint));
    }
    std::printf("%s: %zu faces, %zu nodes, r %.4g\n", argv[1], faces.size(), p.Size(), p.radius);
    {
      // Where the relaxed clouds sit: normal offset from the face plane, in-plane shift of the
      // node centroid from the polygon centroid (in r).
      std::vector<double> off(faces.size(), 0.0), cnt(faces.size(), 0.0);
      std::vector<Vec2> mean(faces.size(), Vec2::Zero());
      for (std::size_t i = 0; i < p.Size(); ++i) {
        const int f = p.face[i];
        off[f] += faces[f].plane.SignedDistance(p.Position(i));
        mean[f] += faces[f].plane.Project(p.Position(i));
        cnt[f] += 1.0;
      }
      double maxOff = 0.0, maxShift = 0.0;
      for (std::size_t f = 0; f < faces.size(); ++f) {
        if (cnt[f] == 0.0) continue;
        Vec2 c = Vec2::Zero();
        for (const Vec2& v : faces[f].vertices2d) c += v;
        c /= static_cast<double>(faces[f].Size());
        maxOff = std::max(maxOff, std::abs(off[f] / cnt[f]) / p.radius);
        maxShift = std::max(maxShift, (mean[f] / cnt[f] - c).norm() / p.radius);
        if (static_cast<int>(f) == 94 || static_cast<int>(f) < 3)
          std::printf("face %zu: normal offset %.3f r, centroid shift %.3f r\n", f,
                      off[f] / cnt[f] / p.radius, (mean[f] / cnt[f] - c).norm() / p.radius);
      }
      std::printf("largest mean normal offset %.3f r, largest centroid shift %.3f r\n", maxOff, maxShift);
    }
    std::vector<double> factors;
    int svgFace = -1;
    double edge = TriangulationOptions{}.maxBoundaryEdgeFactor;
    std::string svgPath;
    for (int i = 3; i < argc; ++i) {
      if (std::string(argv[i]) == "--svg" && i + 2 < argc) {
        svgFace = std::atoi(argv[i + 1]);
        svgPath = argv[i + 2];
        i += 2;
      } else if (std::string(argv[i]) == "--edge" && i + 1 < argc) {
        edge = std::atof(argv[++i]);
      } else {
        factors.push_back(std::atof(argv[i]));
      }
    }
    if (factors.empty()) factors = {3.0};
    for (double f : factors) Measure(faces, jointOf, p, f, edge, svgFace, svgPath);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
