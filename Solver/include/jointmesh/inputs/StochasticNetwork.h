// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file StochasticNetwork.h
/// @brief Generates a stochastic joint network from set statistics (orientation, size, count or
/// intensity P32) in a domain box, as the paper's 128-joint example does. The VTK source in
/// Filters/ is a thin wrapper around GenerateNetwork.
///
/// Orientation convention: Orientation.h (x east, y north, z up; dip direction clockwise from north).
/// Reproducible: the same spec (seed included) gives the same network on every platform whose
/// libm gives the same std::log/std::cos/... results; random numbers come from std::mt19937_64 (its
/// sequence is fixed by the standard) through the project's own uniform and normal mappings.

#include "jointmesh/core/Types.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace jointmesh {

enum class OrientationDistribution {
  /// The paper's: dip direction and dip each perturbed uniformly in [-spread, +spread] degrees.
  UniformSpread,
  /// Fisher (von Mises-Fisher on the sphere) of concentration kappa around the mean pole.
  Fisher,
};

enum class SizeDistribution {
  Constant,   ///< size = value
  Uniform,    ///< uniform in [min, max]
  LogNormal,  ///< ln(size) normal of mean logMean and standard deviation logStdDev, kept in [min, max]
  TruncatedPowerLaw,  ///< density proportional to size^-(alpha + 1) on [min, max] (dfnWorks' "tpl")
};

enum class JointShape {
  Disk,       ///< a regular polygon of vertexCount vertices inscribed in the disk (an ellipse if aspect != 1)
  Rectangle,  ///< a rectangle
};

struct SizeSpec {
  SizeDistribution distribution = SizeDistribution::Constant;
  double value = 1.0;  ///< Constant: the size
  /// Uniform, LogNormal, TruncatedPowerLaw: smallest size (> 0 for Uniform and the power law;
  /// LogNormal: the default 0 means no lower truncation).
  double min = 0.0;
  /// Uniform, LogNormal, TruncatedPowerLaw: largest size (finite for Uniform and the power law;
  /// LogNormal: the default means no upper truncation; truncation is by rejection).
  double max = 1e300;
  double logMean = 0.0;    ///< LogNormal: mean of ln(size); the median size is exp(logMean)
  double logStdDev = 0.5;  ///< LogNormal: standard deviation of ln(size), >= 0
  double alpha = 2.0;      ///< TruncatedPowerLaw: exponent, > 0
};

/// How a set's joints get their transmissivity T (m^2/s), the models dfnWorks users know.
enum class TransmissivityModel {
  None,            ///< no hydraulic properties
  Constant,        ///< T = value
  LogNormal,       ///< ln T normal of mean logMean and standard deviation logStdDev
  SizeCorrelated,  ///< T = a r^b, r the joint's sampled size (m): the radius of a disk, the
                   ///< half-length along strike of a rectangle (dfnWorks' "correlated")
};

/// A set's hydraulic properties. Units: T in m^2/s, sizes in m.
struct HydraulicSpec {
  TransmissivityModel model = TransmissivityModel::None;
  double value = 1e-6;                   ///< Constant: T (m^2/s), > 0
  double logMean = -13.815510557964274;  ///< LogNormal: mean of ln T, default ln(1e-6)
  double logStdDev = 1.0;                ///< LogNormal: standard deviation of ln T, >= 0
  double a = 6.7e-9;                     ///< SizeCorrelated: T = a r^b, a > 0 (dfnWorks' example)
  double b = 1.4;                        ///< SizeCorrelated: exponent, finite
};

/// The fluid of the cubic law T = rho g e^3 / (12 mu); SI units. Defaults: water at 20 C.
struct FluidSpec {
  double density = 998.2;       ///< rho, kg/m^3
  double gravity = 9.80665;     ///< g, m/s^2
  double viscosity = 1.002e-3;  ///< mu, dynamic viscosity, Pa s
};

/// Hydraulic aperture e (m) of a transmissivity T (m^2/s) by the cubic law:
/// e = (12 mu T / (rho g))^(1/3).
double CubicLawAperture(double transmissivity, const FluidSpec& fluid);

/// One joint set.
struct JointSetSpec {
  /// Exactly one of count and p32 is used: count when p32 <= 0.
  int count = 10;
  /// Intensity P32 = joint area per unit volume of the domain (1/length). Joints are added one by
  /// one until the sum of their CLIPPED areas reaches p32 * domain volume, so the realised P32
  /// exceeds the request by less than one joint's area over the volume.
  double p32 = 0.0;

  double meanDipDirection = 0.0;  ///< degrees, clockwise from north
  double meanDip = 0.0;           ///< degrees, [0, 90]
  OrientationDistribution orientation = OrientationDistribution::UniformSpread;
  double spread = 0.0;  ///< UniformSpread: half-width of the uniform perturbation, degrees
  /// Fisher: concentration, > 0; 63% of the poles lie within about 81/sqrt(kappa) degrees of the mean.
  double kappa = 20.0;

  SizeSpec size;  ///< Disk: radius (semi-axis along strike); Rectangle: half-length along strike
  JointShape shape = JointShape::Disk;
  int vertexCount = 6;  ///< Disk: vertices of the polygon (>= 3); 6 is the paper's hexagon
  /// Semi-axis (half-length) along dip over the one along strike, > 0: 1 gives disks and squares.
  double aspectRatio = 1.0;
  /// Transmissivity model of the set's joints; drawn from a random stream of its own, so the
  /// geometry of a seed does not depend on it.
  HydraulicSpec hydraulics;
};

struct NetworkSpec {
  Box domain{Vec3::Zero(), Vec3::Constant(10.0)};  ///< centres are uniform in it; joints are clipped to it
  std::vector<JointSetSpec> sets;
  std::uint64_t seed = 1;         ///< same seed, same network
  int maxJointsPerSet = 1000000;  ///< guard for P32 sets: reaching it is an error, never a silent stop
  FluidSpec fluid;                ///< the fluid of the cubic-law apertures
};

/// Generates the network: joint ids 1..N in generation order, set by set; setId = set index + 1;
/// every joint clipped to spec.domain, which is also set as the network's domain. Each set has
/// its own random stream derived from the seed and the set index, so editing one set does not
/// change the others. Throws JointMeshError on an invalid spec (naming the set and the field).
JointNetwork GenerateNetwork(const NetworkSpec& spec);

/// Same, and `properties` gets per-joint values (name -> #joints values): "Size" (the sampled
/// size), "DipDirection", "Dip" (degrees, of the sampled pole) and "Area" (the clipped area);
/// when a set has a TransmissivityModel other than None, also "Transmissivity" (T, m^2/s),
/// "Aperture" (e, m, from the cubic law with spec.fluid) and "Permeability" (e^2 / 12, m^2),
/// NaN for the joints of sets without a model. The values of set k come from a stream of their
/// own (seed and k), one draw per joint: the same seed gives the same values and the same
/// geometry as without hydraulic properties.
JointNetwork GenerateNetwork(const NetworkSpec& spec, std::map<std::string, std::vector<double>>& properties);

}  // namespace jointmesh
