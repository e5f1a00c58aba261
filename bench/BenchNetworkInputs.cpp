// SPDX-License-Identifier: GPL-3.0-or-later
// Prints figures for the network inputs: generation time and realised statistics of stochastic
// networks of growing size, and the time to write and read them back through the file readers.
// Usage: BenchNetworkInputs [largest joint count, default 100000]
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace jointmesh;

namespace {
double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double Area(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return 0.5 * n.norm();
}
}  // namespace

int main(int argc, char** argv) {
  const long largest = argc > 1 ? std::atol(argv[1]) : 100000;
  // The paper's example: 128 hexagonal joints in three sets in a 10 m cube, orientations random
  // within a range (here +-10 degrees around three mean orientations).
  NetworkSpec paper;
  const double ddir[3] = {30, 150, 270}, dip[3] = {80, 60, 20};
  const int count[3] = {43, 43, 42};
  for (int s = 0; s < 3; ++s) {
    JointSetSpec set;
    set.count = count[s];
    set.meanDipDirection = ddir[s];
    set.meanDip = dip[s];
    set.spread = 10;
    set.size.distribution = SizeDistribution::Uniform;
    set.size.min = 1.0;
    set.size.max = 2.5;
    paper.sets.push_back(set);
  }
  auto t0 = std::chrono::steady_clock::now();
  const JointNetwork net128 = GenerateNetwork(paper);
  std::printf("paper-like network: %zu joints in %.4f s\n", net128.joints.size(), Seconds(t0));

  std::printf("%10s %10s %12s %12s %12s %12s\n", "joints", "P32 asked", "P32 got", "generate s", "write s",
              "read s");
  for (long n = 1000; n <= largest; n *= 10) {
    // Disks of radius 0.5 (hexagon area 0.65) in a 10 m cube: P32 = n * 0.65 / 1000 asks about n joints.
    NetworkSpec spec;
    JointSetSpec set;
    set.p32 = n * 1.5 * std::sqrt(3.0) * 0.25 / 1000.0;
    set.orientation = OrientationDistribution::Fisher;
    set.kappa = 10;
    set.size.value = 0.5;
    set.count = 0;
    spec.sets = {set};
    spec.maxJointsPerSet = static_cast<int>(10 * n);
    t0 = std::chrono::steady_clock::now();
    const JointNetwork net = GenerateNetwork(spec);
    const double tg = Seconds(t0);
    double area = 0;
    for (const Joint& j : net.joints) area += Area(j.vertices);
    t0 = std::chrono::steady_clock::now();
    std::ostringstream out;
    WriteNetworkCsv(net, out);
    const double tw = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    std::istringstream in(out.str());
    const NetworkFile back = ReadNetworkStream(in, "bench.csv");
    const double tr = Seconds(t0);
    if (back.network.joints.size() != net.joints.size()) return 1;
    std::printf("%10zu %10.3f %12.4f %12.4f %12.4f %12.4f\n", net.joints.size(), set.p32, area / 1000.0, tg,
                tw, tr);
  }
  return 0;
}
