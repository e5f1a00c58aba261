// SPDX-License-Identifier: GPL-3.0-or-later
// Paper-mode splitting: hand-derived face counts and shapes, and on dfn128 an independent
// brute-force check (its own plane and interval math) that no two faces cross.
#include "TestSupport.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/paper/SplitPaper.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <tuple>

namespace jointmesh {
namespace {

using test::MakeJoint;

SplitResult Split(const JointNetwork& net, SplitOptions options = {}) {
  return SplitPaper(PrepareNetwork(net, {}), options);
}

double TotalArea(const std::vector<Face>& faces) {
  double a = 0.0;
  for (const Face& f : faces) a += f.polygon.Area();
  return a;
}

Box BoundsOf(const Face& f) { return f.polygon.Bounds(); }

void ExpectBox(const Box& b, const Vec3& lo, const Vec3& hi) {
  EXPECT_NEAR((b.lo - lo).norm(), 0.0, 1e-12) << b.lo.transpose();
  EXPECT_NEAR((b.hi - hi).norm(), 0.0, 1e-12) << b.hi.transpose();
}

TEST(SplitPaper, TwoJointsGiveThreeFaces) {
  // Joint 1 (x = 0, 6 x 6) comes first, so it is cut along the whole chord of z = 0 through it,
  // y in [-3,3]; joint 2 (z = 0, 4 x 4) stays whole: 3 faces, areas 18 + 18 + 16 = 52.
  const SplitResult r = Split(test::LoadCase("two_joints"));
  ASSERT_EQ(r.faces.size(), 3u);
  EXPECT_NEAR(TotalArea(r.faces), 52.0, 1e-12);
  EXPECT_EQ(r.faces[0].joint, 0);
  EXPECT_EQ(r.faces[1].joint, 0);
  EXPECT_EQ(r.faces[2].joint, 1);
  std::vector<Box> halves{BoundsOf(r.faces[0]), BoundsOf(r.faces[1])};
  std::sort(halves.begin(), halves.end(), [](const Box& a, const Box& b) { return a.lo.z() < b.lo.z(); });
  ExpectBox(halves[0], Vec3(0, -3, -3), Vec3(0, 3, 0));
  ExpectBox(halves[1], Vec3(0, -3, 0), Vec3(0, 3, 3));
  EXPECT_NEAR(r.faces[0].polygon.Area(), 18.0, 1e-12);
  EXPECT_NEAR(r.faces[1].polygon.Area(), 18.0, 1e-12);
  ExpectBox(BoundsOf(r.faces[2]), Vec3(-2, 0, 0), Vec3(2, 4, 0));
  for (const Face& f : r.faces) EXPECT_EQ(f.polygon.Size(), 4u);  // rectangles, no extra vertices
  EXPECT_TRUE(r.removed.empty());
}

TEST(SplitPaper, ThreeOrthogonalGivesSevenFaces) {
  // Joints 1, 2, 3 with normals x, y, z, all 4 x 4 about the origin. The lower joint of every
  // crossing pair is cut by the higher one's plane along its whole chord:
  //   joint 3 (z = 0) is cut by nobody: 1 face;
  //   joint 2 (y = 0) is cut by joint 3 along the x axis: 2 halves, which then touch joint 3;
  //   joint 1 (x = 0) is cut by joint 2 along the z axis and, both halves, by joint 3 along the
  //   y axis: 4 quadrants. The halves of joint 2 only touch joint 1 (on the z axis), no cut.
  // Total 4 + 2 + 1 = 7 faces.
  const SplitResult r = Split(test::LoadCase("three_orthogonal"));
  ASSERT_EQ(r.faces.size(), 7u);
  int perJoint[3] = {0, 0, 0};
  for (const Face& f : r.faces) ++perJoint[f.joint];
  EXPECT_EQ(perJoint[0], 4);
  EXPECT_EQ(perJoint[1], 2);
  EXPECT_EQ(perJoint[2], 1);
  for (const Face& f : r.faces)
    EXPECT_NEAR(f.polygon.Area(), f.joint == 0 ? 4.0 : f.joint == 1 ? 8.0 : 16.0, 1e-12);
}

TEST(SplitPaper, ThreeJointsOnOneLineGiveFiveFaces) {
  // x = 0, y = 0, x = y all contain the z axis. Joint 1 is cut by joint 2; its halves only touch
  // joint 3 (the cut is their boundary). Joint 2 is cut by joint 3. 2 + 2 + 1 faces.
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1}),
                MakeJoint(2, {-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1}),
                MakeJoint(3, {-0.5, -0.5, -1, 0.5, 0.5, -1, 0.5, 0.5, 1, -0.5, -0.5, 1})};
  const SplitResult r = Split(net);
  ASSERT_EQ(r.faces.size(), 5u);
  EXPECT_EQ(r.faces[4].joint, 2);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.faces[static_cast<std::size_t>(k)].polygon.Area(), 2.0, 1e-12);
}

TEST(SplitPaper, LShapeCutTwiceByOnePlane) {
  // The L of area 3 is crossed by x + y = 2.5 in two intervals (TestIntersection): the first
  // chord cuts off the triangle (0.5,2),(1,2),(1,1.5) of area 1/8, the second the triangle
  // (1.5,1),(2,1),(2,0.5) of area 1/8: 3 faces of the L plus the whole plane joint.
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 1, 2, 0, 0, 2, 0}),
                MakeJoint(2, {3.5, -1, -1, -1, 3.5, -1, -1, 3.5, 1, 3.5, -1, 1})};
  const SplitResult r = Split(net);
  ASSERT_EQ(r.faces.size(), 4u);
  std::vector<double> areas;
  for (const Face& f : r.faces)
    if (f.joint == 0) areas.push_back(f.polygon.Area());
  std::sort(areas.begin(), areas.end());
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_NEAR(areas[0], 0.125, 1e-12);
  EXPECT_NEAR(areas[1], 0.125, 1e-12);
  EXPECT_NEAR(areas[2], 2.75, 1e-12);
}

TEST(SplitPaper, ChordFromVertexToVertexAndFromVertexToEdge) {
  // The plane x = y cuts the unit square along its diagonal (vertex to vertex): two triangles of
  // area 1/2. The plane x + 2y = 1 runs from the vertex (1,0) to the edge point (0,1/2): a
  // triangle of area 1/4 and a quadrilateral of 3/4.
  for (const auto& [b, small, smallSize] :
       {std::tuple{MakeJoint(2, {-1, -1, -1, 2, 2, -1, 2, 2, 1, -1, -1, 1}), 0.5, 3u},
        std::tuple{MakeJoint(2, {3, -1, -1, -1, 1, -1, -1, 1, 1, 3, -1, 1}), 0.25, 3u}}) {
    JointNetwork net;
    net.joints = {MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}), b};
    const SplitResult r = Split(net);
    ASSERT_EQ(r.faces.size(), 3u);
    const Face& f0 = r.faces[0];
    const Face& f1 = r.faces[1];
    const Face& s = f0.polygon.Area() <= f1.polygon.Area() ? f0 : f1;
    const Face& l = f0.polygon.Area() <= f1.polygon.Area() ? f1 : f0;
    EXPECT_NEAR(s.polygon.Area(), small, 1e-12);
    EXPECT_NEAR(l.polygon.Area(), 1.0 - small, 1e-12);
    EXPECT_EQ(s.polygon.Size(), smallSize);
    EXPECT_EQ(s.polygon.Size() + l.polygon.Size(), small == 0.5 ? 6u : 7u);
  }
}

TEST(SplitPaper, JointsAtOneDegreeSplitAlongTheWholeChord) {
  // A: z = 0, [-1,1]^2, first; B through the y axis, tilted 1 degree. A is cut along the y axis
  // over its whole chord y in [-1,1]: two halves of area 2 whose cut edge is x = 0 exactly.
  const double t = 3.14159265358979323846 / 180.0, cx = std::cos(t), sz = std::sin(t);
  JointNetwork net;
  net.joints = {MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                MakeJoint(2, {cx, -0.5, sz, cx, 0.5, sz, -cx, 0.5, -sz, -cx, -0.5, -sz})};
  const SplitResult r = Split(net);
  ASSERT_EQ(r.faces.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    const PlanarPolygon& p = r.faces[static_cast<std::size_t>(k)].polygon;
    EXPECT_NEAR(p.Area(), 2.0, 1e-12);
    EXPECT_EQ(p.Size(), 4u);
    int onCut = 0;
    for (const Vec3& v : p.vertices) onCut += std::abs(v.x()) < 1e-15 && std::abs(v.z()) < 1e-15;
    EXPECT_EQ(onCut, 2);
  }
  EXPECT_EQ(r.faces[2].joint, 1);
}

TEST(SplitPaper, TJunctionAndSharedEdgeAreNotCut) {
  JointNetwork net;
  net.joints = {MakeJoint(1, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                MakeJoint(2, {0, -0.5, 0, 0, 0.5, 0, 0, 0.5, 1, 0, -0.5, 1}),  // T on joint 1
                MakeJoint(3, {1, -1, 0, 1, 1, 0, 1, 1, 1, 1, -1, 1})};         // shares an edge
  EXPECT_EQ(Split(net).faces.size(), 3u);
}

TEST(SplitPaper, SliverOneBillionthFromAVertex) {
  // The plane x + y = 1e-9 cuts a triangle of area ~5e-19 off the unit square's corner.
  const double c = 1e-9;
  JointNetwork net;
  net.joints = {MakeJoint(1, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}),
                MakeJoint(2, {c + 1, -1, -1, -1, c + 1, -1, -1, c + 1, 1, c + 1, -1, 1})};
  const SplitResult r = Split(net);
  ASSERT_EQ(r.faces.size(), 3u);
  // Area from 3D cross products about the first vertex: the plane frame's origin is the
  // square's centre, so 2D coordinates carry ~1e-16 absolute rounding, too much for 5e-19.
  auto area3d = [](const PlanarPolygon& p) {
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 1; i + 1 < p.Size(); ++i)
      s += (p.vertices[i] - p.vertices[0]).cross(p.vertices[i + 1] - p.vertices[0]);
    return 0.5 * s.norm();
  };
  const double a0 = area3d(r.faces[0].polygon), a1 = area3d(r.faces[1].polygon);
  EXPECT_NEAR(std::min(a0, a1), 0.5 * c * c, 1e-24);
  EXPECT_NEAR(a0 + a1, 1.0, 1e-15);
  EXPECT_EQ(std::min(r.faces[0].polygon.Size(), r.faces[1].polygon.Size()), 3u);
  EXPECT_EQ(std::max(r.faces[0].polygon.Size(), r.faces[1].polygon.Size()), 5u);
  // The paper's small-face rule: both pieces have the 1.4e-9 chord as an edge, so both go, and
  // both are reported; joint 2 stays.
  SplitOptions options;
  options.smallFaceEdge = 1e-6;
  const SplitResult s = Split(net, options);
  ASSERT_EQ(s.faces.size(), 1u);
  EXPECT_EQ(s.faces[0].joint, 1);
  ASSERT_EQ(s.removed.size(), 2u);
  EXPECT_EQ(s.removed[0].jointId, 1);
  EXPECT_EQ(s.removed[1].jointId, 1);
  EXPECT_NEAR(s.removed[0].area + s.removed[1].area, 1.0, 1e-12);
  EXPECT_NE(s.removed[0].reason.find("shorter"), std::string::npos);
}

// ---- independent checker: no code shared with the splitter ----

struct CheckPlane {
  Vec3 n, o;
};

CheckPlane NewellPlane(const std::vector<Vec3>& p) {
  Vec3 n = Vec3::Zero(), c = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    n += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
              (a.x() - b.x()) * (a.y() + b.y()));
    c += a;
  }
  return {n.normalized(), c / static_cast<double>(p.size())};
}

using Intervals = std::vector<std::pair<double, double>>;

// Where polygon p (convex or not) covers the line of direction d in plane q, shifted slightly to
// one side: crossing points of the edges whose ends lie on different sides, paired in order.
// Vertices within eps of q count as lying on the `zeroAbove` side.
Intervals Sweep(const std::vector<Vec3>& p, const CheckPlane& q, const Vec3& d, double eps, bool zeroAbove) {
  auto above = [&](const Vec3& v) {
    const double s = (v - q.o).dot(q.n);
    return std::abs(s) <= eps ? zeroAbove : s > 0.0;
  };
  std::vector<double> ts;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    if (above(a) == above(b)) continue;
    const double sa = (a - q.o).dot(q.n), sb = (b - q.o).dot(q.n);
    const double f = sa != sb ? std::clamp(sa / (sa - sb), 0.0, 1.0) : 0.5;
    ts.push_back((a + f * (b - a)).dot(d));
  }
  std::sort(ts.begin(), ts.end());
  Intervals r;
  for (std::size_t i = 0; i + 1 < ts.size(); i += 2) r.emplace_back(ts[i], ts[i + 1]);
  return r;
}

Intervals Intersect(const Intervals& a, const Intervals& b) {
  Intervals r;
  for (const auto& x : a)
    for (const auto& y : b)
      if (std::min(x.second, y.second) > std::max(x.first, y.first))
        r.emplace_back(std::max(x.first, y.first), std::min(x.second, y.second));
  return r;
}

// Longest stretch of the planes' line through the interior of both polygons (covered on both
// sides of the line in each): > 0 means they cross. -1 when they do not both reach the line.
double CrossingLength(const std::vector<Vec3>& p, const CheckPlane& pp, const std::vector<Vec3>& q,
                      const CheckPlane& qp) {
  Vec3 d = pp.n.cross(qp.n);
  if (d.norm() < 1e-9) return -1.0;  // (nearly) parallel planes do not cross here
  d.normalize();
  const double eps = 1e-9;  // coordinates are O(10): far above rounding, far below features
  const Intervals a = Intersect(Sweep(p, qp, d, eps, true), Sweep(p, qp, d, eps, false));
  const Intervals b = Intersect(Sweep(q, pp, d, eps, true), Sweep(q, pp, d, eps, false));
  if (a.empty() || b.empty()) return -1.0;
  double longest = 0.0;
  for (const auto& z : Intersect(a, b)) longest = std::max(longest, z.second - z.first);
  return longest;
}

// Brute force over all face pairs of different joints: no pair crosses by more than 1e-7.
// Also checks every face lies in its joint's plane.
int CheckNoFacesCross(const NetworkGeometry& g, const SplitResult& r) {
  const int nj = static_cast<int>(g.joints.size());
  std::vector<CheckPlane> planes;
  std::vector<Vec3> lo, hi;  // face bounds, to skip far pairs quickly
  for (const Face& f : r.faces) {
    lo.push_back(f.polygon.vertices[0]);
    hi.push_back(f.polygon.vertices[0]);
    for (const Vec3& v : f.polygon.vertices)
      lo.back() = lo.back().cwiseMin(v), hi.back() = hi.back().cwiseMax(v);
    if (f.joint < 0 || f.joint >= nj) {
      ADD_FAILURE() << "face with joint index " << f.joint;
      return 0;
    }
    planes.push_back(NewellPlane(f.polygon.vertices));
    const CheckPlane jp = NewellPlane(g.joints[static_cast<std::size_t>(f.joint)].polygon.vertices);
    for (const Vec3& v : f.polygon.vertices) EXPECT_NEAR((v - jp.o).dot(jp.n), 0.0, 1e-12);
  }
  int crossings = 0, checked = 0;
  for (std::size_t i = 0; i < r.faces.size(); ++i) {
    for (std::size_t j = i + 1; j < r.faces.size(); ++j) {
      if (r.faces[i].joint == r.faces[j].joint) continue;
      if ((lo[i].array() > hi[j].array()).any() || (lo[j].array() > hi[i].array()).any()) continue;
      const double len =
          CrossingLength(r.faces[i].polygon.vertices, planes[i], r.faces[j].polygon.vertices, planes[j]);
      if (len < 0.0) continue;
      ++checked;
      if (len > 1e-7) {
        ++crossings;
        ADD_FAILURE() << "faces " << i << " and " << j << " (joints " << r.faces[i].joint << ", "
                      << r.faces[j].joint << ") cross over " << len;
      }
    }
  }
  EXPECT_EQ(crossings, 0);
  return checked;  // face pairs whose closures both reach the line
}

TEST(SplitPaper, Dfn128NoTwoFacesCrossAndAreaIsKept) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("dfn128"), {});
  ASSERT_EQ(g.joints.size(), 128u);
  const SplitResult r = SplitPaper(g, {});
  double input = 0.0;
  for (const ValidJoint& j : g.joints) input += j.polygon.Area();
  EXPECT_NEAR(TotalArea(r.faces), input, 1e-9 * input);
  EXPECT_NEAR(input, 682.973824512533, 1e-9 * input);  // Examples/Data/dfn128.json
  EXPECT_GT(r.faces.size(), g.joints.size());

  EXPECT_GT(CheckNoFacesCross(g, r), 0);
  // Also show the checker sees crossings: the input joints themselves do cross.
  int inputCrossings = 0;
  for (std::size_t i = 0; i < g.joints.size(); ++i)
    for (std::size_t j = i + 1; j < g.joints.size(); ++j) {
      const auto& p = g.joints[i].polygon.vertices;
      const auto& q = g.joints[j].polygon.vertices;
      inputCrossings += CrossingLength(p, NewellPlane(p), q, NewellPlane(q)) > 1e-7;
    }
  int segmentCrossings = 0;
  for (const IntersectionSegment& s : g.segments) segmentCrossings += s.kind == ContactKind::Crossing;
  EXPECT_GT(inputCrossings, 50);
  EXPECT_EQ(inputCrossings, segmentCrossings);
  std::cout << "dfn128: " << r.faces.size() << " faces, " << inputCrossings << " crossing joint pairs\n";
}

TEST(SplitPaper, IntegerGridNetworkFullOfExactDegeneracies) {
  // One axis-aligned rectangle with integer corners in each plane x = k, y = k, z = k
  // (k = 0..4): edges lying in other joints' planes, T-junctions, shared corners and edges,
  // several joints on one line, all exact. Rectangles cut by axis planes stay rectangles.
  // Thirty random networks.
  int kinds[5] = {0, 0, 0, 0, 0};
  int checked = 0;
  std::size_t extraFaces = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    JointNetwork net;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> coord(-1, 5);
    int id = 1;
    for (int axis = 0; axis < 3; ++axis)
      for (int k = 0; k <= 4; ++k) {
        int a0 = coord(rng), a1 = coord(rng), b0 = coord(rng), b1 = coord(rng);
        if (a0 == a1) ++a1;
        if (b0 == b1) ++b1;
        if (a0 > a1) std::swap(a0, a1);
        if (b0 > b1) std::swap(b0, b1);
        Joint j;
        j.id = id++;
        for (const auto& [a, b] :
             {std::pair{a0, b0}, std::pair{a1, b0}, std::pair{a1, b1}, std::pair{a0, b1}}) {
          Vec3 p;
          p[axis] = k;
          p[(axis + 1) % 3] = a;
          p[(axis + 2) % 3] = b;
          j.vertices.push_back(p);
        }
        net.joints.push_back(j);
      }
    const NetworkGeometry g = PrepareNetwork(net, {});
    const SplitResult r = SplitPaper(g, {});
    double input = 0.0;
    for (const ValidJoint& j : g.joints) input += j.polygon.Area();
    EXPECT_NEAR(TotalArea(r.faces), input, 1e-12 * input);
    for (const Face& f : r.faces) {
      EXPECT_EQ(f.polygon.Size(), 4u);
      const double a = f.polygon.Area();
      EXPECT_NEAR(a, std::round(a), 1e-12);  // unit grid: every piece has an integer area
    }
    checked += CheckNoFacesCross(g, r);
    extraFaces += r.faces.size() - g.joints.size();
    for (const IntersectionSegment& s : g.segments) ++kinds[static_cast<int>(s.kind)];
  }
  std::cout << "grids: crossing " << kinds[0] << ", T " << kinds[1] << ", shared edge " << kinds[2]
            << ", point " << kinds[3] << "\n";
  EXPECT_GT(checked, 0);
  EXPECT_GT(extraFaces, 0u);
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);  // the case does exercise the degenerate contacts
  EXPECT_GT(kinds[3], 0);
}

TEST(SplitPaper, DenseRandomHexagons) {
  // 300 hexagons of radius 1 in a 4^3 box: about 300 pi^2 / 64 = 46 crossings per joint.
  JointNetwork net;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3 c(4 * uni(rng), 4 * uni(rng), 4 * uni(rng));
    const Vec3 n = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    Joint j;
    j.id = i;
    for (int k = 0; k < 6; ++k)
      j.vertices.push_back(c + std::cos(k * 1.0471975511965976) * u + std::sin(k * 1.0471975511965976) * v);
    net.joints.push_back(j);
  }
  const NetworkGeometry g = PrepareNetwork(net, {});
  const SplitResult r = SplitPaper(g, {});
  double input = 0.0;
  for (const ValidJoint& j : g.joints) input += j.polygon.Area();
  EXPECT_NEAR(TotalArea(r.faces), input, 1e-9 * input);
  EXPECT_GT(CheckNoFacesCross(g, r), 0);
  std::cout << "dense: " << g.segments.size() << " segments, " << r.faces.size() << " faces\n";
}

TEST(SplitPaper, DenseRandomStarsNonConvex) {
  // 150 six-pointed stars (12 vertices, radii 1 and 0.5) in a 3^3 box: lines cross the stars
  // in several intervals, and the pieces are non-convex.
  JointNetwork net;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < 150; ++i) {
    const Vec3 c(3 * uni(rng), 3 * uni(rng), 3 * uni(rng));
    const Vec3 n = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    Joint j;
    j.id = i;
    for (int k = 0; k < 12; ++k) {
      const double a = k * 0.52359877559829882, r = k % 2 ? 0.5 : 1.0;
      j.vertices.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
    }
    net.joints.push_back(j);
  }
  const NetworkGeometry g = PrepareNetwork(net, {});
  std::size_t multi = 0;  // pairs met in more than one segment
  for (std::size_t s = 1; s < g.segments.size(); ++s)
    multi +=
        g.segments[s].jointA == g.segments[s - 1].jointA && g.segments[s].jointB == g.segments[s - 1].jointB;
  EXPECT_GT(multi, 10u);
  const SplitResult r = SplitPaper(g, {});
  double input = 0.0;
  for (const ValidJoint& j : g.joints) input += j.polygon.Area();
  EXPECT_NEAR(TotalArea(r.faces), input, 1e-9 * input);
  EXPECT_GT(CheckNoFacesCross(g, r), 0);
}

// Testing/Data/porepy_benchmark_3d_case_3.csv: the domain box, then one polygon a line.
JointNetwork ReadPorePyCsv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  JointNetwork net;
  std::string line;
  for (int id = 0; std::getline(in, line);) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string tok; std::getline(ss, tok, ',');) v.push_back(std::stod(tok));
    if (id++ == 0) {
      net.domain = Box{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
      continue;
    }
    Joint j;
    j.id = id - 1;
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) j.vertices.emplace_back(v[i], v[i + 1], v[i + 2]);
    net.joints.push_back(j);
  }
  return net;
}

TEST(SplitPaper, PorePyBenchmark3dCase3) {
  // Fracture 1 (z = 0.5, x in [0.05,0.95], y in [0.25,2]) meets: 2 (x = 0.5, y in [0.05,0.3])
  // crossing over y in [0.25,0.3]; 3 with its lower edge (y = 1, z = 0.5) inside it, a
  // T-junction of length 0.9; the slanted 5 and 6 (from x = 0.23 / 0.17 at y = 1.9 to 0.17 /
  // 0.23 at y = 2.2) crossing up to its edge y = 2, length sqrt(0.06^2 + 0.3^2) / 3; the
  // vertical 7 and 8 (x = 0.77 / 0.83, y from 1.9) crossing over 0.1. 5 and 6 cross each other
  // on the vertical x = 0.2, y = 2.05, z in [0.3,0.7]. Fracture 4 (z from 0.48 down) touches
  // nothing.
  GeometryOptions options;
  options.clipToDomain = true;
  const NetworkGeometry g =
      PrepareNetwork(ReadPorePyCsv(test::TestDataPath("porepy_benchmark_3d_case_3.csv")), options);
  ASSERT_EQ(g.joints.size(), 8u);
  EXPECT_TRUE(g.diagnostics.empty());  // all inside the domain
  struct Expected {
    int a, b;
    ContactKind kind;
    double length;
  };
  const double slanted = std::sqrt(0.06 * 0.06 + 0.3 * 0.3) / 3.0;
  const std::vector<Expected> expected{
      {1, 2, ContactKind::Crossing, 0.05},    {1, 3, ContactKind::TJunction, 0.9},
      {1, 5, ContactKind::Crossing, slanted}, {1, 6, ContactKind::Crossing, slanted},
      {1, 7, ContactKind::Crossing, 0.1},     {1, 8, ContactKind::Crossing, 0.1},
      {5, 6, ContactKind::Crossing, 0.4}};
  ASSERT_EQ(g.segments.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const IntersectionSegment& s = g.segments[k];
    EXPECT_EQ(g.joints[static_cast<std::size_t>(s.jointA)].id, expected[k].a);
    EXPECT_EQ(g.joints[static_cast<std::size_t>(s.jointB)].id, expected[k].b);
    EXPECT_EQ(s.kind, expected[k].kind);
    EXPECT_NEAR((s.p1 - s.p0).norm(), expected[k].length, 1e-12);
  }
  EXPECT_TRUE(g.segments[1].onBoundaryB);  // the T lies on fracture 3's edge
  const SplitResult r = SplitPaper(g, {});
  double input = 0.0;
  for (const ValidJoint& j : g.joints) input += j.polygon.Area();
  EXPECT_NEAR(TotalArea(r.faces), input, 1e-12 * input);
  CheckNoFacesCross(g, r);  // here every remaining contact has one face touching by its boundary
  // Fracture 5 (lower than 6) is cut in two by 6; 2..4 and 6..8 cross no higher fracture.
  int perJoint[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const Face& f : r.faces) ++perJoint[f.joint];
  EXPECT_GT(perJoint[0], 1);
  for (int k = 1; k < 8; ++k) EXPECT_EQ(perJoint[k], k == 4 ? 2 : 1) << "fracture " << k + 1;
}

TEST(SplitPaper, Deterministic) {
  const NetworkGeometry g = PrepareNetwork(test::LoadCase("dfn128"), {});
  const SplitResult a = SplitPaper(g, {}), b = SplitPaper(g, {});
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    EXPECT_EQ(a.faces[i].joint, b.faces[i].joint);
    EXPECT_EQ(a.faces[i].polygon.vertices, b.faces[i].polygon.vertices);
  }
}

}  // namespace
}  // namespace jointmesh
