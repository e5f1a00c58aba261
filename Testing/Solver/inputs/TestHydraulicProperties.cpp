// SPDX-License-Identifier: GPL-3.0-or-later
// The hydraulic properties of GenerateNetwork: constant, log-normal and size-correlated
// transmissivity, the cubic-law aperture, reproducibility, and geometry that does not depend on
// them.
#include "jointmesh/core/Diagnostics.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointmesh {
namespace {

using Properties = std::map<std::string, std::vector<double>>;

NetworkSpec OneSet(int count, TransmissivityModel model) {
  NetworkSpec spec;
  spec.seed = 11;
  JointSetSpec s;
  s.count = count;
  s.size.distribution = SizeDistribution::Uniform;
  s.size.min = 0.5;
  s.size.max = 3.0;
  s.spread = 20;
  s.hydraulics.model = model;
  spec.sets = {s};
  return spec;
}

/// The cubic law written out: T = rho g e^3 / (12 mu).
double TransmissivityOfAperture(double e, const FluidSpec& f) {
  return f.density * f.gravity * e * e * e / (12.0 * f.viscosity);
}

TEST(HydraulicProperties, NoModelNoArrays) {
  Properties p;
  GenerateNetwork(OneSet(20, TransmissivityModel::None), p);
  EXPECT_EQ(p.count("Transmissivity"), 0u);
  EXPECT_EQ(p.count("Aperture"), 0u);
  EXPECT_EQ(p.count("Permeability"), 0u);
}

TEST(HydraulicProperties, ConstantIsExact) {
  NetworkSpec spec = OneSet(50, TransmissivityModel::Constant);
  spec.sets[0].hydraulics.value = 2.5e-7;
  Properties p;
  const JointNetwork net = GenerateNetwork(spec, p);
  ASSERT_EQ(p["Transmissivity"].size(), net.joints.size());
  for (double t : p["Transmissivity"]) EXPECT_EQ(t, 2.5e-7);
}

TEST(HydraulicProperties, CubicLawApertureByHand) {
  // Water at 20 C: e = (12 * 1.002e-3 * 1e-6 / (998.2 * 9.80665))^(1/3) = 1.07095e-4 m.
  const FluidSpec water;
  const double e = CubicLawAperture(1e-6, water);
  EXPECT_NEAR(e, std::cbrt(12.0 * 1.002e-3 * 1e-6 / (998.2 * 9.80665)), 1e-20);
  EXPECT_NEAR(e, 1.07095e-4, 1e-9);
  EXPECT_NEAR(TransmissivityOfAperture(e, water), 1e-6, 1e-18);

  NetworkSpec spec = OneSet(40, TransmissivityModel::LogNormal);
  Properties p;
  GenerateNetwork(spec, p);
  const auto& t = p["Transmissivity"];
  ASSERT_EQ(p["Aperture"].size(), t.size());
  ASSERT_EQ(p["Permeability"].size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ei = p["Aperture"][i];
    EXPECT_EQ(ei, CubicLawAperture(t[i], water));
    EXPECT_NEAR(TransmissivityOfAperture(ei, water), t[i], 1e-12 * t[i]);
    EXPECT_EQ(p["Permeability"][i], ei * ei / 12.0);
  }
}

TEST(HydraulicProperties, LogNormalMeanAndStdDevOfLnT) {
  NetworkSpec spec = OneSet(2000, TransmissivityModel::LogNormal);
  spec.domain = Box{Vec3::Zero(), Vec3::Constant(100.0)};
  spec.sets[0].hydraulics.logMean = std::log(3e-7);
  spec.sets[0].hydraulics.logStdDev = 0.8;
  Properties p;
  GenerateNetwork(spec, p);
  const auto& t = p["Transmissivity"];
  ASSERT_EQ(t.size(), 2000u);
  double sum = 0, sum2 = 0;
  for (double v : t) {
    sum += std::log(v);
    sum2 += std::log(v) * std::log(v);
  }
  const double n = static_cast<double>(t.size());
  const double mean = sum / n;
  const double sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  // Standard errors: 0.8 / sqrt(2000) = 0.018 for the mean, about 0.013 for the std; 4 of each.
  EXPECT_NEAR(mean, std::log(3e-7), 0.072);
  EXPECT_NEAR(sd, 0.8, 0.052);
}

TEST(HydraulicProperties, SizeCorrelatedIsExact) {
  NetworkSpec spec = OneSet(100, TransmissivityModel::SizeCorrelated);
  spec.sets[0].hydraulics.a = 6.7e-9;
  spec.sets[0].hydraulics.b = 1.4;
  Properties p;
  GenerateNetwork(spec, p);
  ASSERT_EQ(p["Transmissivity"].size(), p["Size"].size());
  for (std::size_t i = 0; i < p["Size"].size(); ++i) {
    EXPECT_EQ(p["Transmissivity"][i], 6.7e-9 * std::pow(p["Size"][i], 1.4));
  }
}

TEST(HydraulicProperties, SameSeedSameValuesAndTheGeometryDoesNotDependOnThem) {
  Properties none, a, b, c;
  const JointNetwork plain = GenerateNetwork(OneSet(60, TransmissivityModel::None), none);
  const JointNetwork withA = GenerateNetwork(OneSet(60, TransmissivityModel::LogNormal), a);
  const JointNetwork withB = GenerateNetwork(OneSet(60, TransmissivityModel::LogNormal), b);
  NetworkSpec other = OneSet(60, TransmissivityModel::LogNormal);
  other.seed = 12;
  GenerateNetwork(other, c);
  EXPECT_EQ(a["Transmissivity"], b["Transmissivity"]);
  EXPECT_NE(a["Transmissivity"], c["Transmissivity"]);
  ASSERT_EQ(plain.joints.size(), withA.joints.size());
  for (std::size_t j = 0; j < plain.joints.size(); ++j) {
    EXPECT_EQ(plain.joints[j].vertices, withA.joints[j].vertices) << "joint " << j;
  }
  EXPECT_EQ(none["Size"], a["Size"]);
}

TEST(HydraulicProperties, SetsWithoutAModelGetNaN) {
  NetworkSpec spec = OneSet(10, TransmissivityModel::Constant);
  spec.sets.push_back(spec.sets[0]);
  spec.sets[1].hydraulics.model = TransmissivityModel::None;
  Properties p;
  const JointNetwork net = GenerateNetwork(spec, p);
  ASSERT_EQ(p["Transmissivity"].size(), net.joints.size());
  for (std::size_t j = 0; j < net.joints.size(); ++j) {
    EXPECT_EQ(std::isnan(p["Transmissivity"][j]), net.joints[j].setId == 2) << "joint " << j;
    EXPECT_EQ(std::isnan(p["Aperture"][j]), net.joints[j].setId == 2) << "joint " << j;
  }
}

TEST(HydraulicProperties, InvalidParametersNameTheSet) {
  NetworkSpec spec = OneSet(10, TransmissivityModel::Constant);
  spec.sets[0].hydraulics.value = -1;
  try {
    GenerateNetwork(spec);
    ADD_FAILURE() << "no error";
  } catch (const JointMeshError& e) {
    EXPECT_NE(std::string(e.what()).find("set 1: constant transmissivity"), std::string::npos) << e.what();
  }
  spec.sets[0].hydraulics.model = TransmissivityModel::SizeCorrelated;
  spec.sets[0].hydraulics.a = 0;
  EXPECT_THROW(GenerateNetwork(spec), JointMeshError);
  spec.sets[0].hydraulics.a = 1e-9;
  spec.fluid.viscosity = 0;
  EXPECT_THROW(GenerateNetwork(spec), JointMeshError);
}

}  // namespace
}  // namespace jointmesh
