// SPDX-License-Identifier: GPL-3.0-or-later
#include "jointmesh/inputs/StochasticNetwork.h"

#include "core/Random.h"
#include "geometry/ClipPolygonToBox.h"
#include "geometry/Orientation.h"
#include "jointmesh/core/Diagnostics.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace jointmesh {
namespace {

using detail::kPi;

[[noreturn]] void Invalid(std::size_t set, const std::string& why) {
  throw JointMeshError("network spec: set " + std::to_string(set + 1) + ": " + why);
}

void Check(const JointSetSpec& s, std::size_t i) {
  if (s.p32 <= 0 && s.count < 0) Invalid(i, "count is negative");
  if (!std::isfinite(s.p32)) Invalid(i, "p32 is not finite");
  if (s.shape == JointShape::Disk && s.vertexCount < 3) Invalid(i, "vertexCount must be at least 3");
  if (!(s.aspectRatio > 0) || !std::isfinite(s.aspectRatio)) Invalid(i, "aspectRatio must be positive");
  if (s.orientation == OrientationDistribution::Fisher && !(s.kappa > 0))
    Invalid(i, "kappa must be positive");
  if (s.orientation == OrientationDistribution::UniformSpread && !(s.spread >= 0))
    Invalid(i, "spread must be >= 0");
  if (!std::isfinite(s.meanDipDirection) || !(s.meanDip >= 0 && s.meanDip <= 90)) {
    Invalid(i, "meanDip must be in [0, 90] and meanDipDirection finite");
  }
  const SizeSpec& z = s.size;
  switch (z.distribution) {
    case SizeDistribution::Constant:
      if (!(z.value > 0) || !std::isfinite(z.value)) Invalid(i, "size value must be positive");
      break;
    case SizeDistribution::Uniform:
      if (!(z.min > 0 && z.min <= z.max && std::isfinite(z.max)))
        Invalid(i, "uniform size needs 0 < min <= max < inf");
      break;
    case SizeDistribution::LogNormal:
      if (!(z.logStdDev >= 0) || !std::isfinite(z.logMean) || !(z.min >= 0 && z.min < z.max)) {
        Invalid(i, "log-normal size needs logStdDev >= 0 and 0 <= min < max");
      }
      break;
    case SizeDistribution::TruncatedPowerLaw:
      if (!(z.alpha > 0) || !(z.min > 0 && z.min < z.max && std::isfinite(z.max))) {
        Invalid(i, "truncated power law needs alpha > 0 and 0 < min < max < inf");
      }
      break;
  }
}

void CheckHydraulics(const HydraulicSpec& h, std::size_t i) {
  switch (h.model) {
    case TransmissivityModel::None:
      break;
    case TransmissivityModel::Constant:
      if (!(h.value > 0) || !std::isfinite(h.value)) Invalid(i, "constant transmissivity must be positive");
      break;
    case TransmissivityModel::LogNormal:
      if (!std::isfinite(h.logMean) || !(h.logStdDev >= 0) || !std::isfinite(h.logStdDev)) {
        Invalid(i, "log-normal transmissivity needs a finite logMean and 0 <= logStdDev < inf");
      }
      break;
    case TransmissivityModel::SizeCorrelated:
      if (!(h.a > 0) || !std::isfinite(h.a) || !std::isfinite(h.b)) {
        Invalid(i, "size-correlated transmissivity T = a r^b needs a > 0 and a finite b");
      }
      break;
  }
}

/// The transmissivity of a joint of size `size` (one draw from `rng` for every model, so that
/// the stream advances alike whatever the model).
double SampleTransmissivity(const HydraulicSpec& h, double size, detail::Random& rng) {
  const double z = rng.Normal();
  switch (h.model) {
    case TransmissivityModel::Constant:
      return h.value;
    case TransmissivityModel::LogNormal:
      return std::exp(h.logMean + h.logStdDev * z);
    case TransmissivityModel::SizeCorrelated:
      return h.a * std::pow(size, h.b);
    case TransmissivityModel::None:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The hydraulic arrays of `properties`, filled as the joints are made.
struct HydraulicColumns {
  std::vector<double>* transmissivity = nullptr;
  std::vector<double>* aperture = nullptr;
  std::vector<double>* permeability = nullptr;

  void Add(double t, const FluidSpec& fluid) {
    if (!transmissivity) return;
    const double e = std::isnan(t) ? t : CubicLawAperture(t, fluid);
    transmissivity->push_back(t);
    aperture->push_back(e);
    permeability->push_back(e * e / 12.0);
  }
};

HydraulicColumns HydraulicArrays(const NetworkSpec& spec,
                                 std::map<std::string, std::vector<double>>& properties) {
  HydraulicColumns c;
  bool any = false;
  for (const auto& s : spec.sets) any = any || s.hydraulics.model != TransmissivityModel::None;
  for (const char* name : {"Transmissivity", "Aperture", "Permeability"}) {
    if (any) {
      properties[name].clear();
    } else {
      properties.erase(name);
    }
  }
  if (!any) return c;
  const FluidSpec& f = spec.fluid;
  if (!(f.density > 0 && f.gravity > 0 && f.viscosity > 0) ||
      !std::isfinite(f.density * f.gravity * f.viscosity)) {
    throw JointMeshError("network spec: the fluid's density, gravity and viscosity must be positive");
  }
  c.transmissivity = &properties["Transmissivity"];
  c.aperture = &properties["Aperture"];
  c.permeability = &properties["Permeability"];
  return c;
}

double SampleSize(const SizeSpec& z, detail::Random& rng, std::size_t set) {
  switch (z.distribution) {
    case SizeDistribution::Constant:
      return z.value;
    case SizeDistribution::Uniform:
      return rng.Uniform(z.min, z.max);
    case SizeDistribution::LogNormal:
      // Truncation by rejection; a window holding almost no probability is a spec error, not a hang.
      for (int tries = 0; tries < 100000; ++tries) {
        const double r = std::exp(z.logMean + z.logStdDev * rng.Normal());
        if (r >= z.min && r <= z.max && r > 0) return r;
      }
      Invalid(set, "log-normal size: [min, max] holds almost none of the distribution");
    case SizeDistribution::TruncatedPowerLaw: {
      // Inverse of the CDF F(r) = (1 - (min/r)^alpha) / (1 - (min/max)^alpha).
      const double u = rng.Uniform();
      const double q = std::pow(z.min / z.max, z.alpha);
      return z.min * std::pow(1.0 - u * (1.0 - q), -1.0 / z.alpha);
    }
  }
  return z.value;
}

/// An upward unit pole drawn from the set's orientation distribution.
Vec3 SamplePole(const JointSetSpec& s, detail::Random& rng) {
  if (s.orientation == OrientationDistribution::UniformSpread) {
    const double a = s.meanDipDirection + s.spread * (2.0 * rng.Uniform() - 1.0);
    const double d = s.meanDip + s.spread * (2.0 * rng.Uniform() - 1.0);
    // The pole formula holds for any angles; a dip pushed past 0 or 90 is the same plane as its
    // reflection, and the upward flip below picks that.
    Vec3 n = PoleFromDip(a, d);
    return n.z() < 0 ? Vec3(-n) : n;
  }
  // Fisher: the cosine w of the angle to the mean pole has density ~ exp(kappa w) on [-1, 1];
  // inverse CDF w = 1 + ln(u + (1 - u) e^(-2 kappa)) / kappa, with u in (0, 1] so the log is finite.
  const double u = rng.UniformOpenZero();
  const double w = std::max(-1.0, 1.0 + std::log(u + (1.0 - u) * std::exp(-2.0 * s.kappa)) / s.kappa);
  const double phi = 2.0 * kPi * rng.Uniform();
  const double sw = std::sqrt(std::max(0.0, 1.0 - w * w));
  const Vec3 mean = PoleFromDip(s.meanDipDirection, s.meanDip);
  Vec3 e1, e2;
  DipFrame(mean, e1, e2);  // any orthonormal frame around the mean pole will do
  const Vec3 n = (w * mean + sw * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
  return n.z() < 0 ? Vec3(-n) : n;
}

double PolygonArea(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return 0.5 * n.norm();
}

}  // namespace

JointNetwork GenerateNetwork(const NetworkSpec& spec,
                             std::map<std::string, std::vector<double>>& properties) {
  const Box& box = spec.domain;
  if (!box.IsValid() || ((box.hi - box.lo).array() <= 0).any()) {
    throw JointMeshError("network spec: the domain box needs lo < hi on every axis");
  }
  for (std::size_t i = 0; i < spec.sets.size(); ++i) {
    Check(spec.sets[i], i);
    CheckHydraulics(spec.sets[i].hydraulics, i);
  }
  const double volume = (box.hi - box.lo).prod();
  const double merge = 1e-12 * (box.hi - box.lo).norm();

  JointNetwork network;
  network.domain = box;
  std::vector<double>& sizes = properties["Size"];
  std::vector<double>& dipDirections = properties["DipDirection"];
  std::vector<double>& dips = properties["Dip"];
  std::vector<double>& areas = properties["Area"];
  sizes.clear(), dipDirections.clear(), dips.clear(), areas.clear();
  HydraulicColumns hydraulic = HydraulicArrays(spec, properties);

  for (std::size_t si = 0; si < spec.sets.size(); ++si) {
    const JointSetSpec& s = spec.sets[si];
    detail::Random rng(spec.seed ^ detail::SplitMix64(0xA5A5A5A5ull + si));
    // The hydraulic values have a stream of their own: the geometry does not depend on them.
    detail::Random hydraulicRng(spec.seed ^ detail::SplitMix64(0x4859445261756C69ull + si));
    const bool byIntensity = s.p32 > 0;
    const double targetArea = s.p32 * volume;
    double area = 0;
    int made = 0;
    while (byIntensity ? area < targetArea : made < s.count) {
      if (made >= spec.maxJointsPerSet) {
        Invalid(si, "reached maxJointsPerSet = " + std::to_string(spec.maxJointsPerSet) + " with P32 " +
                        std::to_string(area / volume) + " of the requested " + std::to_string(s.p32));
      }
      const Vec3 centre(rng.Uniform(box.lo.x(), box.hi.x()), rng.Uniform(box.lo.y(), box.hi.y()),
                        rng.Uniform(box.lo.z(), box.hi.z()));
      const Vec3 pole = SamplePole(s, rng);
      const double size = SampleSize(s.size, rng, si);
      const double alongDip = size * s.aspectRatio;
      std::vector<Vec3> polygon = s.shape == JointShape::Disk
                                      ? EllipsePolygon(centre, pole, alongDip, size, s.vertexCount)
                                      : RectanglePolygon(centre, pole, alongDip, size);
      polygon = ClipPolygonToBox(polygon, box, merge);
      // The centre is inside the box, so the clipped polygon has positive area; a degenerate
      // result (centre exactly on a face, polygon in that face's plane...) is drawn again.
      if (polygon.size() < 3) continue;
      Joint joint;
      joint.id = static_cast<int>(network.joints.size()) + 1;
      joint.setId = static_cast<int>(si) + 1;
      joint.vertices = std::move(polygon);
      const double a = PolygonArea(joint.vertices);
      double ddir = 0, dip = 0;
      DipFromPole(pole, ddir, dip);
      sizes.push_back(size);
      dipDirections.push_back(ddir);
      dips.push_back(dip);
      areas.push_back(a);
      hydraulic.Add(SampleTransmissivity(s.hydraulics, size, hydraulicRng), spec.fluid);
      area += a;
      ++made;
      network.joints.push_back(std::move(joint));
    }
  }
  return network;
}

double CubicLawAperture(double transmissivity, const FluidSpec& fluid) {
  return std::cbrt(12.0 * fluid.viscosity * transmissivity / (fluid.density * fluid.gravity));
}

JointNetwork GenerateNetwork(const NetworkSpec& spec) {
  std::map<std::string, std::vector<double>> unused;
  return GenerateNetwork(spec, unused);
}

}  // namespace jointmesh
