// SPDX-License-Identifier: GPL-3.0-or-later
// RetriangulateConstrained (issue 18): the flips from the earlier triangles give exactly
// TriangulateConstrained's triangles from scratch, and it falls back where they cannot.
#include "mesh/RetriangulateConstrained.h"
#include "mesh/TriangulateConstrained.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace jointmesh {
namespace {

using Tris = std::vector<std::array<int, 3>>;
using Edges = std::vector<std::array<int, 2>>;

// A 2 x 1 rectangle, 0.1 apart along its boundary (points [0, 60)), an inner constraint from
// (0.5, 0.5) to (1.5, 0.5) (points 60 .. 70), and interior points on a 0.1 grid offset by 0.05,
// each moved at random by up to 0.02 (so at least 0.06 apart and from the constraints).
struct Domain {
  std::vector<Vec2> pts;
  Edges boundary, inner;
  std::size_t fixed = 0;
};

Domain Rectangle(unsigned seed) {
  Domain d;
  const Vec2 corners[4] = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  for (int s = 0; s < 4; ++s) {
    const Vec2 a = corners[s], b = corners[(s + 1) % 4];
    const int steps = static_cast<int>(std::lround((b - a).norm() / 0.1));
    for (int k = 0; k < steps; ++k) d.pts.push_back(a + (b - a) * (double(k) / steps));
  }
  const int nb = static_cast<int>(d.pts.size());
  for (int k = 0; k < nb; ++k) d.boundary.push_back({k, (k + 1) % nb});
  for (int k = 0; k <= 10; ++k) d.pts.push_back({0.5 + 0.1 * k, 0.5});
  for (int k = 0; k < 10; ++k) d.inner.push_back({nb + k, nb + k + 1});
  d.fixed = d.pts.size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      d.pts.push_back({0.05 + 0.1 * i + jitter(rng), 0.05 + 0.1 * j + jitter(rng)});
  return d;
}

TEST(RetriangulateConstrained, FlipsKnownQuad) {
  // The quad (0,0), (1,-0.5), (2,0), (1,0.5): the diagonal 0-2 is not Delaunay (the angles at 1
  // and 3 are 126.9 degrees each), 1-3 is.
  const std::vector<Vec2> pts{{0, 0}, {1, -0.5}, {2, 0}, {1, 0.5}};
  const Edges boundary{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  Tris tris{{0, 1, 2}, {0, 2, 3}};
  EXPECT_TRUE(RetriangulateConstrained(pts, boundary, {}, tris));
  EXPECT_EQ(tris, (Tris{{0, 1, 3}, {1, 2, 3}}));
  // With 0-2 a constraint nothing flips.
  tris = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_TRUE(RetriangulateConstrained(pts, boundary, {{0, 2}}, tris));
  EXPECT_EQ(tris, (Tris{{0, 1, 2}, {0, 2, 3}}));
}

TEST(RetriangulateConstrained, SmallMovesGiveTheTrianglesFromScratch) {
  Domain d = Rectangle(5);
  Tris tris;
  TriangulateConstrained(d.pts, d.boundary, d.inner, tris);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> move(-0.002, 0.002);
  int flipped = 0;
  for (int round = 0; round < 10; ++round) {
    for (std::size_t i = d.fixed; i < d.pts.size(); ++i) d.pts[i] += Vec2(move(rng), move(rng));
    Tris fresh;
    TriangulateConstrained(d.pts, d.boundary, d.inner, fresh);
    flipped += RetriangulateConstrained(d.pts, d.boundary, d.inner, tris) ? 1 : 0;
    ASSERT_EQ(tris, fresh) << "round " << round;
  }
  EXPECT_EQ(flipped, 10);  // moves of at most 0.02 in all against a spacing of 0.06 or more invert nothing
}

TEST(RetriangulateConstrained, NodeAcrossAnEdgeFallsBack) {
  Domain d = Rectangle(6);
  Tris tris;
  TriangulateConstrained(d.pts, d.boundary, d.inner, tris);
  // Interior point d.fixed to the other side of a far triangle: some triangle turns over.
  d.pts[d.fixed] = Vec2(2.0, 1.0) - d.pts[d.fixed] * 0.999 + Vec2(0.001, 0.001);
  Tris fresh;
  TriangulateConstrained(d.pts, d.boundary, d.inner, fresh);
  EXPECT_FALSE(RetriangulateConstrained(d.pts, d.boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
  // A node crossing the inner constraint also falls back.
  Domain e = Rectangle(7);
  TriangulateConstrained(e.pts, e.boundary, e.inner, tris);
  std::size_t nearest = e.fixed;
  for (std::size_t i = e.fixed; i < e.pts.size(); ++i)
    if ((e.pts[i] - Vec2(1.0, 0.45)).norm() < (e.pts[nearest] - Vec2(1.0, 0.45)).norm()) nearest = i;
  e.pts[nearest] = Vec2(2.0, 1.0) - e.pts[nearest];  // reflected through (1, 0.5)
  TriangulateConstrained(e.pts, e.boundary, e.inner, fresh);
  EXPECT_FALSE(RetriangulateConstrained(e.pts, e.boundary, e.inner, tris));
  EXPECT_EQ(tris, fresh);
}

TEST(RetriangulateConstrained, NewPointsAndSplitBoundaryPiecesAreInserted) {
  Domain d = Rectangle(8);
  Tris tris;
  TriangulateConstrained(d.pts, d.boundary, d.inner, tris);
  // Two interior points, and the bottom piece (0.3, 0)-(0.4, 0) split at its middle, as the local
  // refinement does.
  d.pts.push_back({0.77, 0.31});
  d.pts.push_back({1.23, 0.72});
  const int m = static_cast<int>(d.pts.size());
  d.pts.push_back({0.35, 0.0});
  Edges boundary;
  for (const auto& e : d.boundary)
    if (e[0] == 3 && e[1] == 4) {
      boundary.push_back({3, m});
      boundary.push_back({m, 4});
    } else {
      boundary.push_back(e);
    }
  Tris fresh;
  TriangulateConstrained(d.pts, boundary, d.inner, fresh);
  EXPECT_TRUE(RetriangulateConstrained(d.pts, boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
  // A new point outside the domain cannot be inserted: from scratch (it is left out there too).
  d.pts.push_back({2.5, 0.5});
  TriangulateConstrained(d.pts, boundary, d.inner, fresh);
  EXPECT_FALSE(RetriangulateConstrained(d.pts, boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
}

// A shared split of an intersection line: its piece (0.8, 0.5)-(0.9, 0.5) of the inner constraint
// split at its middle, a new point numbered after the others (as MeshConforming's split passes
// give it); both triangles on the piece are split, then flipped: the triangles from scratch.
TEST(RetriangulateConstrained, SplitInnerPiecesAreInserted) {
  for (unsigned seed : {11u, 12u, 13u}) {
    Domain d = Rectangle(seed);
    Tris tris;
    TriangulateConstrained(d.pts, d.boundary, d.inner, tris);
    const int nb = static_cast<int>(d.boundary.size()), a = nb + 3, b = nb + 4;
    ASSERT_EQ(d.pts[static_cast<std::size_t>(a)], Vec2(0.8, 0.5));
    const int m = static_cast<int>(d.pts.size());
    d.pts.push_back(0.5 * (d.pts[static_cast<std::size_t>(a)] + d.pts[static_cast<std::size_t>(b)]));
    Edges inner;
    for (const auto& e : d.inner)
      if (e[0] == a && e[1] == b) {
        inner.push_back({a, m});
        inner.push_back({m, b});
      } else {
        inner.push_back(e);
      }
    Tris fresh;
    TriangulateConstrained(d.pts, d.boundary, inner, fresh);
    Tris start = tris;
    EXPECT_TRUE(RetriangulateConstrained(d.pts, d.boundary, inner, start)) << "seed " << seed;
    EXPECT_EQ(start, fresh) << "seed " << seed;
    // The same split with the new point far off the piece (0.4 above it) turns a triangle over:
    // from scratch.
    d.pts.back() = Vec2(0.85, 0.9);
    TriangulateConstrained(d.pts, d.boundary, inner, fresh);
    start = tris;
    EXPECT_FALSE(RetriangulateConstrained(d.pts, d.boundary, inner, start)) << "seed " << seed;
    EXPECT_EQ(start, fresh) << "seed " << seed;
  }
}

TEST(RetriangulateConstrained, EmptyOrForeignTrianglesStartAfresh) {
  const Domain d = Rectangle(3);
  Tris fresh, tris;
  TriangulateConstrained(d.pts, d.boundary, d.inner, fresh);
  EXPECT_FALSE(RetriangulateConstrained(d.pts, d.boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
  tris = {{0, 1, 2}, {0, 2, 500}};  // out of range
  EXPECT_FALSE(RetriangulateConstrained(d.pts, d.boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
  tris = fresh;
  tris.pop_back();  // a hole: an open edge that is no boundary edge (or an unused point)
  EXPECT_FALSE(RetriangulateConstrained(d.pts, d.boundary, d.inner, tris));
  EXPECT_EQ(tris, fresh);
}

}  // namespace
}  // namespace jointmesh
