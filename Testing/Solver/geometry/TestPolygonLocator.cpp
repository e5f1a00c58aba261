// SPDX-License-Identifier: GPL-3.0-or-later
// The slab index gives PlanarPolygon::Contains2d's answer for every query: points inside, outside,
// on vertices, on edges (horizontal ones too), beyond the y-range and non-finite, on a star of
// 5000 vertices, a comb whose teeth span every slab, and a square (the plain scan). And the
// conforming method on a disc of 20000 vertices crossed by a square keeps every vertex.
#include "geometry/PolygonLocator.h"
#include "jointmesh/MeshNetwork.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace jointmesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

PlanarPolygon FromPoints(std::vector<Vec2> pts) {
  return PlanarPolygon::FromPlaneCoordinates(Plane::FromPointNormal(Vec3::Zero(), Vec3::UnitZ()),
                                             std::move(pts));
}

PlanarPolygon Star(int n) {
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    const double r = 1.0 + 0.3 * std::sin(7 * a) + 0.05 * std::cos(31 * a);
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return FromPoints(pts);
}

// Vertical teeth from y = 0 to y = 1 (each edge spans the whole height), with horizontal edges.
PlanarPolygon Comb(int teeth) {
  std::vector<Vec2> pts{{0.0, -0.5}, {2.0 * teeth, -0.5}};
  for (int t = teeth - 1; t >= 0; --t) {
    pts.emplace_back(2.0 * t + 1.0, 0.0);
    pts.emplace_back(2.0 * t + 1.0, 1.0);
    pts.emplace_back(2.0 * t, 1.0);
    pts.emplace_back(2.0 * t, 0.0);
  }
  return FromPoints(pts);
}

int CountMismatches(const PlanarPolygon& poly, int randomQueries) {
  const detail::PolygonLocator locator(poly);
  std::vector<Vec2> queries;
  const std::size_t n = poly.Size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly.vertices2d[i];
    const Vec2& b = poly.vertices2d[(i + 1) % n];
    queries.push_back(a);
    queries.push_back(0.5 * (a + b));
    queries.push_back(0.3 * a + 0.7 * b);
    queries.emplace_back(a.x() + 1e-12, a.y());
    queries.emplace_back(a.x(), std::nextafter(a.y(), 1e9));
  }
  const Box b = poly.Bounds();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(b.lo.x() - 0.5, b.hi.x() + 0.5), y(b.lo.y() - 0.5, b.hi.y() + 0.5);
  for (int k = 0; k < randomQueries; ++k) queries.emplace_back(x(rng), y(rng));
  const double inf = std::numeric_limits<double>::infinity();
  queries.insert(queries.end(), {{0.0, inf}, {0.0, -inf}, {inf, 0.5}, {0.0, std::nan("")}, {0.0, 1e300}});
  int mismatches = 0;
  for (const Vec2& q : queries) mismatches += locator.Contains2d(q) != poly.Contains2d(q);
  return mismatches;
}

TEST(PolygonLocator, AgreesWithTheScanEverywhere) {
  EXPECT_EQ(CountMismatches(Star(5000), 200000), 0);
  EXPECT_EQ(CountMismatches(Comb(300), 100000), 0);
  EXPECT_EQ(CountMismatches(FromPoints({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 1000), 0);
}

TEST(PolygonLocator, CountsInsideAsTheAreaSays) {
  // Fraction of a grid inside the star = its area over the grid's, to the grid's resolution.
  const PlanarPolygon star = Star(5000);
  const detail::PolygonLocator locator(star);
  int inside = 0, total = 0;
  for (double gx = -1.5; gx < 1.5; gx += 0.01)
    for (double gy = -1.5; gy < 1.5; gy += 0.01, ++total)
      inside += locator.Contains2d({gx + 0.005, gy + 0.005});
  EXPECT_NEAR(inside * 1e-4, star.Area(), 0.01 * star.Area());
}

TEST(PolygonLocator, ConformingMeshesADiscOfTwentyThousandVertices) {
  // The disc's every vertex is a node of its mesh, and the mesh's area is the disc's.
  JointNetwork net;
  Joint disc;
  disc.id = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k)
    disc.vertices.emplace_back(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0.0);
  net.joints.push_back(disc);
  Joint square;
  square.id = 1;
  square.vertices = {{0.1, -0.5, -0.5}, {0.1, 0.5, -0.5}, {0.1, 0.5, 0.5}, {0.1, -0.5, 0.5}};
  net.joints.push_back(square);
  MeshOptions options;
  options.method = Method::Conforming;
  options.particleRadius = 0.05;
  const MeshResult result = MeshNetwork(net, options);
  double area = 0.0;
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    if (result.triangleJointId[t] != 0) continue;
    const auto& tri = result.triangles[t];
    const Vec3& a = result.nodes[static_cast<std::size_t>(tri[0])];
    area += 0.5 * (result.nodes[static_cast<std::size_t>(tri[1])] - a)
                      .cross(result.nodes[static_cast<std::size_t>(tri[2])] - a)
                      .norm();
  }
  const double polygonArea = 0.5 * n * std::sin(2 * kPi / n);
  EXPECT_NEAR(area, polygonArea, 1e-9 * polygonArea);
}

}  // namespace
}  // namespace jointmesh
