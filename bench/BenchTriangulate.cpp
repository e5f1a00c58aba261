// SPDX-License-Identifier: GPL-3.0-or-later
// Triangulation and quality timing: prints seconds per 100k nodes for many faces (parallel over
// faces) and for one large face, on 1 and 2 threads. Usage: BenchTriangulate [total nodes]
#include "jointmesh/mesh/Quality.h"
#include "mesh/TriangulateFaces.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace {

using namespace jointmesh;

// A square face of side `side` in a plane through `origin`, nodes on a jittered hexagonal
// lattice of spacing 1.9r, boundary nodes every 2r drifting 0.3r in and out.
void AddFace(const Vec3& origin, const Vec3& normal, double side, int index, std::mt19937& rng,
             std::vector<PlanarPolygon>& faces, Particles& p) {
  const double r = p.radius;
  faces.push_back(PlanarPolygon::FromPlaneCoordinates(Plane::FromPointNormal(origin, normal),
                                                      {{0, 0}, {side, 0}, {side, side}, {0, side}}));
  const PlanarPolygon& f = faces.back();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = static_cast<int>(std::ceil(side / (2 * r)));
  for (int e = 0; e < 4; ++e) {
    const Vec2 a = f.vertices2d[e], b = f.vertices2d[(e + 1) % 4];
    const Vec2 t = (b - a).normalized();
    for (int k = 0; k < m; ++k)
      p.Add(f.plane.Lift(a + (b - a) * (double(k) / m) + 0.3 * r * u(rng) * Vec2(t.y(), -t.x())), index,
            true);
  }
  const double h = 1.9 * r, dy = h * std::sqrt(3.0) / 2;
  for (double y = 0.8 * h; y < side - 0.8 * h; y += dy)
    for (double x = 0.8 * h + (std::lround(y / dy) % 2 ? h / 2 : 0); x < side - 0.8 * h; x += h)
      p.Add(f.plane.Lift(Vec2(x + 0.1 * r * u(rng), y + 0.1 * r * u(rng))), index, false);
}

double Seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Run(const char* name, const std::vector<PlanarPolygon>& faces, const Particles& p) {
  std::vector<Vec3> nodes(p.Size());
  for (std::size_t i = 0; i < p.Size(); ++i) nodes[i] = p.Position(i);
  const double per = 1e5 / static_cast<double>(p.Size());
  for (int threads : {1, 2}) {
    TriangulationOptions o;
    o.numberOfThreads = threads;
    // The synthetic boundary rows sit up to about 3.4r from the lattice (wider than a relaxed
    // packing): the cloud rule at 4r and the boundary edge rule at 3r keep them, as in the
    // triangulation tests (the default 3r would leave about 0.1% of the nodes out).
    o.cloudEdgeFactor = 4.0;
    o.maxBoundaryEdgeFactor = 3.0;
    TriangleMesh mesh;
    auto t0 = std::chrono::steady_clock::now();
    const TriangulationReport rep = TriangulateFaces(faces, p, o, mesh);
    const double tTri = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const QualityStats q = ComputeQuality(nodes, mesh.triangles);
    const double tQ = Seconds(t0);
    std::printf(
        "%-10s %3zu faces %8zu nodes %8zu triangles  threads %d  triangulate %.3f s (%.4f s/100k nodes)"
        "  quality %.3f s (%.4f s/100k)  trimmed %zu unused %zu  meanQ %.4f p01Q %.4f <20deg %zu\n",
        name, faces.size(), p.Size(), mesh.triangles.size(), threads, tTri, tTri * per, tQ, tQ * per,
        rep.trimmedTriangles, rep.unusedNodes, q.meanQ, q.p01Q, q.anglesUnder20);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const double total = argc > 1 ? std::atof(argv[1]) : 1e6;
  std::mt19937 rng(1);
  {
    // Many faces of about 10k nodes each, tilted differently.
    std::vector<PlanarPolygon> faces;
    Particles p;
    p.radius = 0.01;
    const int count = std::max(1, static_cast<int>(total / 1e4));
    for (int f = 0; f < count; ++f)
      AddFace(Vec3(f, 0.5 * f, 0), Vec3(std::cos(f), std::sin(f), 0.5), 1.8, f, rng, faces, p);
    Run("many", faces, p);
  }
  {
    std::vector<PlanarPolygon> faces;
    Particles p;
    p.radius = 0.01;
    AddFace(Vec3::Zero(), Vec3(1, 2, 3), 0.019 * std::sqrt(total * std::sqrt(3.0) / 2), 0, rng, faces, p);
    Run("one", faces, p);
  }
  return 0;
}
