// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The benchmarks' synthetic network: N regular hexagons of circumradius in [rMin, rMax] (default
// [0.75, 1.25]), random
// centres in [0, side]^3 and isotropic normals. For thin disks of radius R a disk meets on average
// N pi^2 R^3 / side^3 others (excluded volume pi^2 R^3): DefaultSide(N) gives about 4.

#include "jointmesh/core/Types.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <utility>

namespace jointmesh::bench {

inline double DefaultSide(int n) { return std::cbrt(n * M_PI * M_PI / 4.0); }

// Benchmark input only: std distributions are implementation-defined, so the network is the same
// for a seed with one standard library, not across them (the solver's GenerateNetwork is portable).
inline JointNetwork RandomHexagons(int n, double side, unsigned seed, double rMin = 0.75,
                                   double rMax = 1.25) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  JointNetwork net;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(side * uni(rng), side * uni(rng), side * uni(rng));
    const Vec3 normal = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
    const double r = rMin + (rMax - rMin) * uni(rng), phase = 2.0 * M_PI * uni(rng);
    Joint j;
    j.id = i + 1;
    j.setId = 1;
    for (int k = 0; k < 6; ++k) {
      const double a = phase + k * M_PI / 3.0;
      j.vertices.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
    }
    net.joints.push_back(std::move(j));
  }
  return net;
}

// Issue 18's dense network: n hexagons of circumradius in [1, 2.5] in a 20 m box (n = 1000: about
// 2,000 intersection lines, 390,000 nodes at E1's radius).
inline JointNetwork DenseHexagons(int n, unsigned seed = 18) {
  return RandomHexagons(n, 20.0, seed, 1.0, 2.5);
}

}  // namespace jointmesh::bench
