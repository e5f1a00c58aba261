// SPDX-License-Identifier: GPL-3.0-or-later
// Prints the time to validate and to mesh one disc given as a polygon of 2e3, 2e4 and 2e5
// vertices (unit radius, crossed by a square joint), with both methods at r = 0.05. Issue 17:
// the per-vertex O(n^2) diameter and the O(n^2) self-intersection scan made 2e5 vertices run
// for hours. Usage: BenchBigPolygon [max vertices, default 200000] [max vertices for the
// conforming method, default 200000]. Not a test: it only prints.
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/geometry/PrepareNetwork.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

using namespace jointmesh;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

JointNetwork Disc(int n) {
  JointNetwork net;
  Joint disc;
  disc.id = 0;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / n;
    disc.vertices.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  net.joints.push_back(disc);
  Joint square;
  square.id = 1;
  square.vertices = {{0.1, -0.5, -0.5}, {0.1, 0.5, -0.5}, {0.1, 0.5, 0.5}, {0.1, -0.5, 0.5}};
  net.joints.push_back(square);
  return net;
}

}  // namespace

int main(int argc, char** argv) {
  const int maxN = argc > 1 ? std::atoi(argv[1]) : 200000;
  const int conformingMax = argc > 2 ? std::atoi(argv[2]) : 200000;
  for (int n = 2000; n <= maxN; n *= 10) {
    const JointNetwork net = Disc(n);
    const double t0 = Now();
    const NetworkGeometry g = PrepareNetwork(net, {});
    const double t1 = Now();
    std::printf("disc of %d vertices: %zu kept after validation, validation+intersection %.3f s\n", n,
                g.joints.empty() ? 0 : g.joints[0].polygon.Size(), t1 - t0);
    for (Method method : {Method::Conforming, Method::Paper}) {
      if (method == Method::Conforming && n > conformingMax) {
        std::printf("  Conforming skipped above %d vertices (its small-feature search floods)\n",
                    conformingMax);
        continue;
      }
      MeshOptions o;
      o.method = method;
      o.particleRadius = 0.05;
      const double t2 = Now();
      try {
        const MeshResult m = MeshNetwork(net, o);
        std::printf("  %-10s %zu nodes, %zu triangles, %.3f s\n",
                    method == Method::Paper ? "Paper" : "Conforming", m.nodes.size(), m.triangles.size(),
                    Now() - t2);
      } catch (const std::exception& e) {
        std::printf("  %-10s refused after %.3f s: %s\n", method == Method::Paper ? "Paper" : "Conforming",
                    Now() - t2, e.what());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
