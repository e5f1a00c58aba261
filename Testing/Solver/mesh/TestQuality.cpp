// SPDX-License-Identifier: GPL-3.0-or-later
// Triangle quality against hand-computed values, and the spacing statistics against brute force.
#include "jointmesh/mesh/Quality.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace jointmesh {
namespace {

const double kPi = std::acos(-1.0);

// A rigid motion, so every hand value is checked off the coordinate planes.
Vec3 Move(const Vec3& p) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  return rot * p + Vec3(10, -4, 2.5);
}

double Q(const Vec3& a, const Vec3& b, const Vec3& c) { return RadiusRatio(Move(a), Move(b), Move(c)); }
double A(const Vec3& a, const Vec3& b, const Vec3& c) { return MinimumAngleDeg(Move(a), Move(b), Move(c)); }

TEST(Quality, RadiusRatioOfHandComputedTriangles) {
  const double s3 = std::sqrt(3.0);
  // Equilateral: r_in = s / (2 sqrt 3), R = s / sqrt 3, q = 1.
  EXPECT_NEAR(Q({0, 0, 0}, {2, 0, 0}, {1, s3, 0}), 1.0, 1e-14);
  // Right isosceles, legs 1: r_in = (2 - sqrt 2) / 2, R = sqrt 2 / 2, q = 2 (sqrt 2 - 1).
  EXPECT_NEAR(Q({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 2.0 * (std::sqrt(2.0) - 1.0), 1e-14);
  // 3-4-5: r_in = (3 + 4 - 5) / 2 = 1, R = 5 / 2, q = 0.8.
  EXPECT_NEAR(Q({0, 0, 0}, {3, 0, 0}, {0, 4, 0}), 0.8, 1e-14);
  // 30-60-90 with sides 1, sqrt 3, 2: r_in = (1 + sqrt 3 - 2) / 2, R = 1, q = sqrt 3 - 1.
  EXPECT_NEAR(Q({0, 0, 0}, {s3, 0, 0}, {0, 1, 0}), s3 - 1.0, 1e-14);
  // Isosceles with apex 120 degrees, sides 1, 1, sqrt 3: r_in = (2 - sqrt 3) / 2 * tan 30 ...
  // area sqrt(3)/4, s = (2 + sqrt 3)/2, r_in = A / s, R = 1: q = 2 A / s = sqrt 3 / (2 + sqrt 3).
  EXPECT_NEAR(Q({0, 0, 0}, {s3, 0, 0}, {s3 / 2, 0.5, 0}), s3 / (2.0 + s3), 1e-14);
  // Scale and vertex order do not matter.
  EXPECT_NEAR(Q({0, 0, 0}, {0, 4e-3, 0}, {3e-3, 0, 0}), 0.8, 1e-12);
  // Degenerate: collinear and coincident points.
  EXPECT_NEAR(Q({0, 0, 0}, {1, 0, 0}, {2, 0, 0}), 0.0, 1e-15);
  EXPECT_EQ(RadiusRatio({1, 1, 1}, {1, 1, 1}, {2, 0, 0}), 0.0);
}

TEST(Quality, MinimumAngleOfHandComputedTriangles) {
  const double s3 = std::sqrt(3.0);
  EXPECT_NEAR(A({0, 0, 0}, {2, 0, 0}, {1, s3, 0}), 60.0, 1e-12);
  EXPECT_NEAR(A({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 45.0, 1e-12);
  EXPECT_NEAR(A({0, 0, 0}, {s3, 0, 0}, {0, 1, 0}), 30.0, 1e-12);
  EXPECT_NEAR(A({0, 0, 0}, {3, 0, 0}, {0, 4, 0}), std::atan(0.75) * 180.0 / kPi, 1e-12);  // 36.87
  // A 2 degree sliver: apex 176 degrees.
  const double t = 2.0 * kPi / 180.0;
  EXPECT_NEAR(A({0, 0, 0}, {2 * std::cos(t), 0, 0}, {std::cos(t), std::sin(t), 0}), 2.0, 1e-10);
  EXPECT_EQ(MinimumAngleDeg({0, 0, 0}, {0, 0, 0}, {1, 0, 0}), 0.0);
  EXPECT_NEAR(A({0, 0, 0}, {1, 0, 0}, {3, 0, 0}), 0.0, 1e-12);
}

TEST(Quality, StatisticsOfAHandMadeMesh) {
  const double s3 = std::sqrt(3.0);
  const double t = 5.0 * kPi / 180.0;
  const double u = 15.0 * kPi / 180.0;
  // 0-2: equilateral (side 2), 0,1,3: right isosceles (legs 2), 4-6: isosceles sliver with 5 degree base
  // angles, 7-9: isosceles with 15 degree base angles.
  const std::vector<Vec3> nodes{{0, 0, 0},
                                {2, 0, 0},
                                {1, s3, 0},
                                {0, -2, 0},
                                {10, 0, 0},
                                {10 + 12 * std::cos(t), 0, 0},
                                {10 + 6 * std::cos(t), 6 * std::sin(t), 0},
                                {20, 0, 0},
                                {22, 0, 0},
                                {21, std::tan(u), 0}};
  const std::vector<std::array<int, 3>> tris{{0, 1, 2}, {0, 3, 1}, {4, 5, 6}, {7, 8, 9}};
  const QualityStats s = ComputeQuality(nodes, tris);
  EXPECT_EQ(s.triangles, 4u);
  const double qRight = 2.0 * (std::sqrt(2.0) - 1.0);
  const double qSliver = RadiusRatio(nodes[4], nodes[5], nodes[6]);
  const double q15 = RadiusRatio(nodes[7], nodes[8], nodes[9]);
  EXPECT_LT(qSliver, q15);
  EXPECT_NEAR(s.meanQ, (1.0 + qRight + qSliver + q15) / 4.0, 1e-14);
  EXPECT_EQ(s.minQ, qSliver);
  EXPECT_EQ(s.p01Q, qSliver) << "ceil(0.04) - 1 = 0: the smallest";
  EXPECT_NEAR(s.minAngleDeg, 5.0, 1e-10) << "the sliver's base angles";
  EXPECT_EQ(s.anglesUnder10, 1u);
  EXPECT_EQ(s.anglesUnder20, 2u);
}

TEST(Quality, FirstPercentileByNearestRank) {
  // 250 triangles with distinct q: rank ceil(2.5) - 1 = 2, the third smallest.
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 3>> tris;
  std::vector<double> q;
  for (int k = 0; k < 250; ++k) {
    const int i = static_cast<int>(nodes.size());
    const double h = 0.05 + 0.01 * ((k * 37) % 250);  // apex heights in a shuffled order
    nodes.push_back({3.0 * k, 0, 0});
    nodes.push_back({3.0 * k + 1, 0, 0});
    nodes.push_back({3.0 * k + 0.5, h, 0});
    tris.push_back({i, i + 1, i + 2});
    q.push_back(RadiusRatio(nodes[i], nodes[i + 1], nodes[i + 2]));
  }
  std::sort(q.begin(), q.end());
  const QualityStats s = ComputeQuality(nodes, tris);
  EXPECT_EQ(s.p01Q, q[2]);
  EXPECT_EQ(s.minQ, q[0]);
  EXPECT_LT(q[0], q[2]);
}

TEST(Quality, SpacingOfKnownNodeSets) {
  // A 10 x 10 square grid of pitch 0.5: every nearest neighbour at 0.5.
  std::vector<Vec3> grid;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) grid.push_back(Move({0.5 * i, 0.5 * j, 0}));
  QualityStats s = ComputeQuality(grid, {});
  EXPECT_EQ(s.spacingNodes, 100u);
  EXPECT_NEAR(s.spacingMean, 0.5, 1e-12);
  EXPECT_NEAR(s.spacingCV, 0.0, 1e-9);
  // Pairs at 1 and at 3: mean 2, standard deviation 1.
  s = ComputeQuality({{0, 0, 0}, {1, 0, 0}, {10, 0, 0}, {10, 3, 0}}, {});
  EXPECT_NEAR(s.spacingMean, 2.0, 1e-14);
  EXPECT_NEAR(s.spacingCV, 0.5, 1e-14);
  // One node has no neighbour.
  s = ComputeQuality({{1, 2, 3}}, {});
  EXPECT_EQ(s.spacingNodes, 0u);
  EXPECT_EQ(s.spacingMean, 0.0);
}

TEST(Quality, SpacingByGroupSearchesOnlyTheSameGroup) {
  // Two parallel unit grids 0.1 apart: over all nodes the nearest is across (0.1); per face 1.
  std::vector<Vec3> nodes;
  std::vector<int> group;
  for (int g = 0; g < 2; ++g)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        nodes.push_back({1.0 * i, 1.0 * j, 0.1 * g});
        group.push_back(g);
      }
  EXPECT_NEAR(ComputeQuality(nodes, {}).spacingMean, 0.1, 1e-12);
  EXPECT_NEAR(ComputeQuality(nodes, {}, group).spacingMean, 1.0, 1e-12);
  // A group of one node has no neighbour and is left out.
  nodes.push_back({0.5, 0.5, 0});
  group.push_back(7);
  EXPECT_EQ(ComputeQuality(nodes, {}, group).spacingNodes, 72u);
}

TEST(Quality, GridNearestNeighbourEqualsBruteForce) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> nodes;
  std::vector<int> group;
  // Clustered and spread nodes, on planes and in the volume.
  for (int i = 0; i < 1500; ++i) {
    const double x = u(rng), y = u(rng);
    nodes.push_back(i % 3 == 0   ? Vec3(x, y, 0.3)
                    : i % 3 == 1 ? Vec3(5 * x, 0.2, 5 * y)
                                 : Vec3(x, y, u(rng)) * 0.01);
    group.push_back(i % 4);
  }
  for (const std::vector<int>& g : {std::vector<int>{}, group}) {
    std::vector<double> brute(nodes.size(), -1.0);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = 0; j < nodes.size(); ++j)
        if (i != j && (g.empty() || g[i] == g[j])) {
          const double d = (nodes[i] - nodes[j]).norm();
          if (brute[i] < 0 || d < brute[i]) brute[i] = d;
        }
    for (double cell : {0.0, 1e-3, 0.05, 10.0}) {
      const std::vector<double> grid = NearestNeighbourDistances(nodes, g, cell);
      ASSERT_EQ(grid.size(), nodes.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) ASSERT_EQ(grid[i], brute[i]) << i << " cell " << cell;
    }
  }
}

}  // namespace
}  // namespace jointmesh
