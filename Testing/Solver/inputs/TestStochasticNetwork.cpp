// SPDX-License-Identifier: GPL-3.0-or-later
// Stochastic network generator: the statistics of the output against the requested distributions
// (orientation, intensity P32, sizes), the geometry of single joints, box clipping, and
// reproducibility. Every check is computed from the output vertices where it can be.
#include "geometry/ClipPolygonToBox.h"
#include "geometry/Orientation.h"
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/geometry/Validation.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace jointmesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 AreaVector(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return 0.5 * n;
}
double Area(const std::vector<Vec3>& v) { return AreaVector(v).norm(); }
Vec3 UpwardNormal(const std::vector<Vec3>& v) {
  const Vec3 n = AreaVector(v).normalized();
  return n.z() < 0 ? Vec3(-n) : n;
}
double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / kPi;
}
double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double x = p * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[i];
}

JointSetSpec DiskSet(int count, double size) {
  JointSetSpec s;
  s.count = count;
  s.size.value = size;
  return s;
}

TEST(Orientation, PoleAndFrameByHand) {
  EXPECT_NEAR((PoleFromDip(90, 90) - Vec3(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((PoleFromDip(180, 90) - Vec3(0, -1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((PoleFromDip(0, 45) - Vec3(0, std::sqrt(0.5), std::sqrt(0.5))).norm(), 0, 1e-15);
  double a = 0, d = 0;
  DipFromPole(Vec3(-0.5, -0.5, -std::sqrt(0.5)), a, d);  // downward given: flipped
  EXPECT_NEAR(a, 45, 1e-12);
  EXPECT_NEAR(d, 45, 1e-12);
  DipFromPole(Vec3(-1, 0, 0), a, d);
  EXPECT_NEAR(a, 270, 1e-12);
  EXPECT_NEAR(d, 90, 1e-12);
  Vec3 downDip, strike;
  DipFrame(PoleFromDip(0, 45), downDip, strike);  // dips north: down-dip is north and down
  EXPECT_NEAR((downDip - Vec3(0, std::sqrt(0.5), -std::sqrt(0.5))).norm(), 0, 1e-15);
  EXPECT_NEAR((strike - Vec3(-1, 0, 0)).norm(), 0, 1e-15);  // right-hand rule: strike 270
}

TEST(ClipPolygonToBox, SquareAndDiamondByHand) {
  const Box unit{Vec3::Zero(), Vec3::Ones()};
  // The square [-1, 2]^2 at z = 0.5 clips to the unit square.
  const std::vector<Vec3> big{{-1, -1, 0.5}, {2, -1, 0.5}, {2, 2, 0.5}, {-1, 2, 0.5}};
  const std::vector<Vec3> c = ClipPolygonToBox(big, unit);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(Area(c), 1.0, 1e-15);
  for (const Vec3& p : c) EXPECT_EQ(p.z(), 0.5);
  EXPECT_GT(AreaVector(c).z(), 0);  // orientation kept
  // A diamond centred at the corner (1, 1): a quarter of it remains, area 2 / 4.
  const std::vector<Vec3> diamond{{0, 1, 0.5}, {1, 0, 0.5}, {2, 1, 0.5}, {1, 2, 0.5}};
  const std::vector<Vec3> q = ClipPolygonToBox(diamond, unit);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_NEAR(Area(q), 0.5, 1e-15);
  // A vertical square crossing the box's top and side: the part inside x <= 1, z <= 1.
  const std::vector<Vec3> wall{{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {1.5, 0.5, 1.5}, {0.5, 0.5, 1.5}};
  EXPECT_NEAR(Area(ClipPolygonToBox(wall, unit)), 0.25, 1e-15);
  // Outside or only touching: empty.
  EXPECT_TRUE(ClipPolygonToBox({{2, 2, 2}, {3, 2, 2}, {3, 3, 2}}, unit).empty());
  EXPECT_TRUE(ClipPolygonToBox({{1, 0, 0}, {2, 0, 0}, {2, 1, 0}}, unit).empty());
}

TEST(StochasticNetwork, IdsSetsAndClippingToTheDomain) {
  NetworkSpec spec;
  spec.domain = Box{Vec3(-5, 0, 2), Vec3(5, 4, 6)};
  spec.sets = {DiskSet(30, 3.0), DiskSet(20, 1.0)};
  spec.sets[1].vertexCount = 9;
  const JointNetwork net = GenerateNetwork(spec);
  ASSERT_EQ(net.joints.size(), 50u);
  ASSERT_TRUE(net.domain.has_value());
  EXPECT_EQ(net.domain->lo, spec.domain.lo);
  int clipped = 0;
  for (std::size_t i = 0; i < 50; ++i) {
    const Joint& j = net.joints[i];
    EXPECT_EQ(j.id, static_cast<int>(i) + 1);
    EXPECT_EQ(j.setId, i < 30 ? 1 : 2);
    for (const Vec3& p : j.vertices) {
      EXPECT_TRUE((p.array() >= spec.domain.lo.array() - 1e-12).all() &&
                  (p.array() <= spec.domain.hi.array() + 1e-12).all());
    }
    // Clipping puts new vertices exactly on a box face; a joint with none there is whole.
    bool onFace = false;
    for (const Vec3& p : j.vertices) {
      onFace = onFace || (p.array() == spec.domain.lo.array()).any() ||
               (p.array() == spec.domain.hi.array()).any();
    }
    if (!onFace) {
      // Unclipped: a hexagon of circumradius 3, area (6/2) 9 sin(60 deg); a 9-gon of circumradius 1,
      // area (9/2) sin(40 deg).
      EXPECT_EQ(j.vertices.size(), i < 30 ? 6u : 9u);
      EXPECT_NEAR(Area(j.vertices), i < 30 ? 27 * std::sin(kPi / 3) : 4.5 * std::sin(40 * kPi / 180), 1e-12);
    }
    clipped += onFace;
  }
  EXPECT_GT(clipped, 25);  // radius-3 hexagons in a 10 x 4 x 4 box: most are cut
  EXPECT_LT(clipped, 50);
}

TEST(StochasticNetwork, RectangleAndEllipseShapes) {
  NetworkSpec spec;
  spec.domain = Box{Vec3::Constant(-1e3), Vec3::Constant(1e3)};  // nothing clipped (|coordinates| up to 1e3)
  JointSetSpec r = DiskSet(5, 1.0);
  r.shape = JointShape::Rectangle;
  r.aspectRatio = 2.0;
  r.meanDipDirection = 90;
  r.meanDip = 90;  // vertical, striking north-south (strike 0 deg): strike axis is y
  JointSetSpec e = DiskSet(5, 1.0);
  e.vertexCount = 40;
  e.aspectRatio = 0.5;
  spec.sets = {r, e};
  const JointNetwork net = GenerateNetwork(spec);
  for (int i = 0; i < 5; ++i) {
    const std::vector<Vec3>& v = net.joints[i].vertices;
    ASSERT_EQ(v.size(), 4u);
    // Half-length 1 along strike, 2 along dip: edges 2 (along y) and 4 (along z), area 8.
    EXPECT_NEAR(Area(v), 8.0, 1e-9);
    EXPECT_NEAR((v[1] - v[0]).norm(), 2.0, 1e-12);
    EXPECT_NEAR(std::abs((v[1] - v[0]).y()), 2.0, 1e-12);
    EXPECT_NEAR((v[2] - v[1]).norm(), 4.0, 1e-12);
    EXPECT_NEAR(std::abs((v[2] - v[1]).z()), 4.0, 1e-12);
    EXPECT_NEAR((UpwardNormal(v) - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  }
  // A 40-gon inscribed in an ellipse of semi-axes 0.5 and 1: area (40/2) * 0.5 * sin(2 pi / 40).
  EXPECT_NEAR(Area(net.joints[7].vertices), 20 * 0.5 * std::sin(2 * kPi / 40), 1e-9);
}

TEST(StochasticNetwork, FisherMeanAndConcentration) {
  NetworkSpec spec;
  spec.seed = 2024;
  JointSetSpec s = DiskSet(5000, 0.3);
  s.orientation = OrientationDistribution::Fisher;
  s.kappa = 20;
  s.meanDipDirection = 120;
  s.meanDip = 35;
  spec.sets = {s};
  const JointNetwork net = GenerateNetwork(spec);
  ASSERT_EQ(net.joints.size(), 5000u);
  Vec3 sum = Vec3::Zero();
  for (const Joint& j : net.joints) sum += UpwardNormal(j.vertices);
  // Requested pole, by hand: (sin35 sin120, sin35 cos120, cos35).
  const Vec3 mean(0.5735764364 * 0.8660254038, 0.5735764364 * -0.5, 0.8191520443);
  const double error = AngleDeg(sum, mean);
  EXPECT_LT(error, 1.0);
  // Fisher's estimate of kappa, (N - 1) / (N - R), must match the request: a wrong sampler (e.g.
  // uniform angle instead of the Fisher law) gets the mean right and this wrong.
  const double kappa = (5000.0 - 1.0) / (5000.0 - sum.norm());
  EXPECT_NEAR(kappa, 20.0, 1.0);
  // Share within 15 degrees of the mean: (1 - exp(-kappa (1 - cos 15))) / (1 - exp(-2 kappa)).
  int within = 0;
  for (const Joint& j : net.joints) within += AngleDeg(UpwardNormal(j.vertices), mean) < 15.0;
  const double expected = 1.0 - std::exp(-20.0 * (1.0 - std::cos(15 * kPi / 180)));
  EXPECT_NEAR(within / 5000.0, expected, 0.02);
  std::printf(
      "Fisher kappa 20, 5000 joints: mean off by %.3f deg, kappa estimate %.2f, within 15 deg %.3f (law "
      "%.3f)\n",
      error, kappa, within / 5000.0, expected);
}

TEST(StochasticNetwork, UniformSpreadStaysInItsWindow) {
  NetworkSpec spec;
  JointSetSpec s = DiskSet(2000, 0.3);
  s.meanDipDirection = 200;
  s.meanDip = 50;
  s.spread = 10;
  spec.sets = {s};
  const JointNetwork net = GenerateNetwork(spec);
  double lo = 1e9, hi = -1e9, dlo = 1e9, dhi = -1e9;
  for (const Joint& j : net.joints) {
    const Vec3 n = UpwardNormal(j.vertices);
    const double dip = std::acos(n.z()) * 180 / kPi;
    double ddir = std::atan2(n.x(), n.y()) * 180 / kPi;
    if (ddir < 0) ddir += 360;
    lo = std::min(lo, ddir), hi = std::max(hi, ddir), dlo = std::min(dlo, dip), dhi = std::max(dhi, dip);
  }
  EXPECT_GE(lo, 190 - 1e-9);
  EXPECT_LE(hi, 210 + 1e-9);
  EXPECT_GE(dlo, 40 - 1e-9);
  EXPECT_LE(dhi, 60 + 1e-9);
  // 2000 uniform draws reach within 0.1 degree of both ends of the window.
  EXPECT_LT(lo, 190.1);
  EXPECT_GT(hi, 209.9);
  EXPECT_LT(dlo, 40.1);
  EXPECT_GT(dhi, 59.9);
}

TEST(StochasticNetwork, RealisedP32MatchesTheRequest) {
  NetworkSpec spec;
  spec.domain = Box{Vec3::Zero(), Vec3(10, 8, 5)};  // volume 400
  JointSetSpec a = DiskSet(0, 1.0);
  a.p32 = 0.8;
  a.orientation = OrientationDistribution::Fisher;
  a.meanDip = 70;
  JointSetSpec b = DiskSet(0, 1.0);
  b.p32 = 0.3;
  b.shape = JointShape::Rectangle;
  b.size.distribution = SizeDistribution::Uniform;
  b.size.min = 0.5;
  b.size.max = 1.5;
  spec.sets = {a, b};
  const JointNetwork net = GenerateNetwork(spec);
  double area[2] = {0, 0};
  for (const Joint& j : net.joints) area[j.setId - 1] += Area(j.vertices);
  const double requested[2] = {0.8, 0.3};
  for (int s = 0; s < 2; ++s) {
    const double p32 = area[s] / 400.0;
    EXPECT_GE(p32, requested[s]);
    EXPECT_LT(std::abs(p32 - requested[s]) / requested[s], 0.05);
    std::printf("set %d: P32 requested %.3f realised %.4f\n", s + 1, requested[s], p32);
  }
}

TEST(StochasticNetwork, LogNormalSizePercentiles) {
  NetworkSpec spec;
  JointSetSpec s = DiskSet(4000, 1.0);
  s.size.distribution = SizeDistribution::LogNormal;
  s.size.logMean = std::log(2.0);
  s.size.logStdDev = 0.4;
  spec.sets = {s};
  std::map<std::string, std::vector<double>> props;
  const JointNetwork net = GenerateNetwork(spec, props);
  const std::vector<double>& r = props.at("Size");
  ASSERT_EQ(r.size(), 4000u);
  // Median exp(mu) = 2; quartiles exp(mu -+ 0.6744898 sigma).
  EXPECT_NEAR(Quantile(r, 0.5) / 2.0, 1.0, 0.03);
  EXPECT_NEAR(Quantile(r, 0.25) / (2.0 * std::exp(-0.6744898 * 0.4)), 1.0, 0.03);
  EXPECT_NEAR(Quantile(r, 0.75) / (2.0 * std::exp(0.6744898 * 0.4)), 1.0, 0.03);
  // The sizes are those of the joints: an unclipped hexagon has circumradius = size.
  int checked = 0;
  for (std::size_t i = 0; i < net.joints.size(); ++i) {
    if (std::abs(props.at("Area")[i] - 1.5 * std::sqrt(3.0) * r[i] * r[i]) < 1e-9 * r[i] * r[i]) {
      const Vec3 c = (net.joints[i].vertices[0] + net.joints[i].vertices[3]) / 2;
      EXPECT_NEAR((net.joints[i].vertices[1] - c).norm(), r[i], 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // Truncation: every size in [min, max].
  s.size.min = 1.5;
  s.size.max = 2.5;
  spec.sets = {s};
  GenerateNetwork(spec, props);
  for (double x : props.at("Size")) EXPECT_TRUE(x >= 1.5 && x <= 2.5) << x;
}

TEST(StochasticNetwork, TruncatedPowerLawCdf) {
  NetworkSpec spec;
  JointSetSpec s = DiskSet(4000, 1.0);
  s.size.distribution = SizeDistribution::TruncatedPowerLaw;
  s.size.alpha = 1.5;
  s.size.min = 1.0;
  s.size.max = 10.0;
  spec.sets = {s};
  std::map<std::string, std::vector<double>> props;
  GenerateNetwork(spec, props);
  const std::vector<double>& r = props.at("Size");
  // F(x) = (1 - (min/x)^alpha) / (1 - (min/max)^alpha), compared with the empirical CDF.
  for (double x : {1.2, 1.5, 2.0, 3.0, 5.0, 8.0}) {
    const double law = (1 - std::pow(1.0 / x, 1.5)) / (1 - std::pow(0.1, 1.5));
    const double seen = std::count_if(r.begin(), r.end(), [x](double v) { return v <= x; }) / 4000.0;
    EXPECT_NEAR(seen, law, 0.03) << "at " << x;
  }
  EXPECT_GE(*std::min_element(r.begin(), r.end()), 1.0);
  EXPECT_LE(*std::max_element(r.begin(), r.end()), 10.0);
}

TEST(StochasticNetwork, SameSeedSameNetworkOtherSeedOther) {
  NetworkSpec spec;
  JointSetSpec s = DiskSet(200, 1.0);
  s.orientation = OrientationDistribution::Fisher;
  s.size.distribution = SizeDistribution::LogNormal;
  spec.sets = {s, s};
  spec.seed = 7;
  const JointNetwork a = GenerateNetwork(spec);
  const JointNetwork b = GenerateNetwork(spec);
  spec.seed = 8;
  const JointNetwork c = GenerateNetwork(spec);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    EXPECT_EQ(a.joints[i].vertices, b.joints[i].vertices);
    differ += a.joints[i].vertices != c.joints[i].vertices;
  }
  EXPECT_EQ(differ, 400);
  // Two identical sets still differ: each has its own stream.
  EXPECT_NE(a.joints[0].vertices, a.joints[200].vertices);
}

TEST(StochasticNetwork, EveryGeneratedJointPassesValidation) {
  // Large joints in a small box: most are clipped, some to slivers at edges and corners. The
  // mesher must accept all of them.
  NetworkSpec spec;
  spec.domain = Box{Vec3::Zero(), Vec3(4, 3, 2)};
  JointSetSpec a = DiskSet(1500, 1.0);
  a.size.distribution = SizeDistribution::TruncatedPowerLaw;
  a.size.min = 0.2;
  a.size.max = 6;
  a.size.alpha = 1.2;
  a.orientation = OrientationDistribution::Fisher;
  a.kappa = 2;
  JointSetSpec b = a;
  b.shape = JointShape::Rectangle;
  b.aspectRatio = 3;
  JointSetSpec c = a;  // axis-aligned planes: clipping along box faces and edges
  c.orientation = OrientationDistribution::UniformSpread;
  c.meanDip = 90;
  c.spread = 0;
  spec.sets = {a, b, c};
  const JointNetwork net = GenerateNetwork(spec);
  const ValidationResult v = ValidateNetwork(net, {});
  EXPECT_EQ(v.joints.size(), 4500u);
  for (const Diagnostic& d : v.diagnostics) ADD_FAILURE() << Format(d);
}

TEST(StochasticNetwork, BadSpecsAreRefusedByName) {
  auto message = [](const NetworkSpec& spec) -> std::string {
    try {
      GenerateNetwork(spec);
    } catch (const JointMeshError& e) {
      return e.what();
    }
    return "(no error)";
  };
  NetworkSpec spec;
  spec.sets = {DiskSet(3, 1.0), DiskSet(3, 1.0)};
  spec.sets[1].vertexCount = 2;
  EXPECT_NE(message(spec).find("set 2: vertexCount"), std::string::npos);
  spec.sets[1] = DiskSet(3, 1.0);
  spec.sets[1].orientation = OrientationDistribution::Fisher;
  spec.sets[1].kappa = 0;
  EXPECT_NE(message(spec).find("set 2: kappa"), std::string::npos);
  spec.sets[1] = DiskSet(3, 1.0);
  spec.sets[1].size.distribution = SizeDistribution::TruncatedPowerLaw;
  spec.sets[1].size.min = 0;
  EXPECT_NE(message(spec).find("set 2: truncated power law"), std::string::npos);
  spec.sets[1] = DiskSet(3, 1.0);
  spec.domain.hi.x() = spec.domain.lo.x();
  EXPECT_NE(message(spec).find("domain box"), std::string::npos);
  // A P32 beyond the joint budget is an error, never a short network.
  NetworkSpec dense;
  dense.sets = {DiskSet(0, 0.01)};
  dense.sets[0].p32 = 100;
  dense.maxJointsPerSet = 50;
  EXPECT_NE(message(dense).find("set 1: reached maxJointsPerSet = 50"), std::string::npos);
}

}  // namespace
}  // namespace jointmesh
