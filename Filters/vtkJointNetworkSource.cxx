// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkSource.h"

#include "vtkJointNetworkOutput.h"
#include "vtkJointOptionChecks.h"

#include "jointmesh/inputs/StochasticNetwork.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <exception>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkJointNetworkSource);

// SizeLaw and Shape are cast to the solver's enumerations: the values must agree.

static_assert(vtkJointNetworkSource::CONSTANT == static_cast<int>(jointmesh::SizeDistribution::Constant) &&
                  vtkJointNetworkSource::UNIFORM == static_cast<int>(jointmesh::SizeDistribution::Uniform) &&
                  vtkJointNetworkSource::LOG_NORMAL ==
                      static_cast<int>(jointmesh::SizeDistribution::LogNormal) &&
                  vtkJointNetworkSource::POWER_LAW ==
                      static_cast<int>(jointmesh::SizeDistribution::TruncatedPowerLaw),
              "SizeLawType and jointmesh::SizeDistribution differ");
static_assert(vtkJointNetworkSource::DISK == static_cast<int>(jointmesh::JointShape::Disk) &&
                  vtkJointNetworkSource::RECTANGLE == static_cast<int>(jointmesh::JointShape::Rectangle),
              "ShapeType and jointmesh::JointShape differ");
static_assert(vtkJointNetworkSource::NO_T == static_cast<int>(jointmesh::TransmissivityModel::None) &&
                  vtkJointNetworkSource::CONSTANT_T ==
                      static_cast<int>(jointmesh::TransmissivityModel::Constant) &&
                  vtkJointNetworkSource::LOG_NORMAL_T ==
                      static_cast<int>(jointmesh::TransmissivityModel::LogNormal) &&
                  vtkJointNetworkSource::SIZE_CORRELATED_T ==
                      static_cast<int>(jointmesh::TransmissivityModel::SizeCorrelated),
              "TransmissivityModelType and jointmesh::TransmissivityModel differ");

namespace {

/// Names of the columns, for messages and PrintSelf (the XML table's labels).
constexpr const char* ParameterNames[vtkJointNetworkSource::NUMBER_OF_SET_PARAMETERS] = {
    "Count",     "P32",   "MeanDipDirection", "MeanDip",    "Spread",      "Kappa",
    "SizeLaw",   "Size",  "SizeMin",          "SizeMax",    "SizeLogMean", "SizeLogStdDev",
    "SizeAlpha", "Shape", "VertexCount",      "AspectRatio"};

bool IsWhole(double v, double lo, double hi) { return v >= lo && v <= hi && v == static_cast<int>(v); }

}  // namespace

std::array<double, vtkJointNetworkSource::NUMBER_OF_SET_PARAMETERS> vtkJointNetworkSource::DefaultSet() {
  const jointmesh::JointSetSpec set;
  std::array<double, NUMBER_OF_SET_PARAMETERS> row{};
  row[COUNT] = 0;
  row[P32] = 0;
  row[MEAN_DIP_DIRECTION] = 0;
  row[MEAN_DIP] = 0;
  row[SPREAD] = 10;
  row[KAPPA] = 0;  // 0: the uniform spread
  row[SIZE_LAW] = UNIFORM;
  row[SIZE_CONSTANT] = 1;
  row[SIZE_LOWER] = 1;
  row[SIZE_UPPER] = 2;
  row[SIZE_LOG_MEAN] = set.size.logMean;
  row[SIZE_LOG_STD_DEV] = set.size.logStdDev;
  row[SIZE_ALPHA] = set.size.alpha;
  row[SHAPE] = DISK;
  row[VERTEX_COUNT] = set.vertexCount;
  row[ASPECT_RATIO] = set.aspectRatio;
  return row;
}

vtkJointNetworkSource::vtkJointNetworkSource()
    : DomainBounds{0, 10, 0, 10, 0, 10}, RandomSeed(1), MaximumJointsPerSet(100000) {
  this->SetNumberOfInputPorts(0);
  // One source of defaults for the hydraulic properties: the solver's.
  const jointmesh::HydraulicSpec h;
  const jointmesh::FluidSpec fluid;
  this->TransmissivityModel = static_cast<int>(h.model);
  this->Transmissivity = h.value;
  this->TransmissivityLogMean = h.logMean;
  this->TransmissivityLogStdDev = h.logStdDev;
  this->TransmissivityCoefficient = h.a;
  this->TransmissivityExponent = h.b;
  this->FluidDensity = fluid.density;
  this->FluidViscosity = fluid.viscosity;
  this->Gravity = fluid.gravity;
  // The paper's 128-joint example (Examples/Data/README.md, dfn128).
  const double counts[3] = {43, 43, 42}, ddirs[3] = {0, 120, 240}, dips[3] = {30, 60, 80};
  for (int k = 0; k < 3; ++k) {
    auto row = DefaultSet();
    row[COUNT] = counts[k];
    row[MEAN_DIP_DIRECTION] = ddirs[k];
    row[MEAN_DIP] = dips[k];
    this->Sets.push_back(row);
  }
}

void vtkJointNetworkSource::RemoveAllSets() {
  if (this->Sets.empty()) return;
  this->Sets.clear();
  this->Modified();
}

void vtkJointNetworkSource::AddSet(double count, double p32, double meanDipDirection, double meanDip,
                                   double spread, double kappa, double sizeLaw, double size, double sizeMin,
                                   double sizeMax, double sizeLogMean, double sizeLogStdDev, double sizeAlpha,
                                   double shape, double vertexCount, double aspectRatio) {
  this->Sets.push_back({count, p32, meanDipDirection, meanDip, spread, kappa, sizeLaw, size, sizeMin, sizeMax,
                        sizeLogMean, sizeLogStdDev, sizeAlpha, shape, vertexCount, aspectRatio});
  this->Modified();
}

void vtkJointNetworkSource::SetNumberOfSets(int n) {
  const std::size_t size = static_cast<std::size_t>(n < 0 ? 0 : n);
  if (size == this->Sets.size()) return;
  this->Sets.resize(size, DefaultSet());
  this->Modified();
}

int vtkJointNetworkSource::GetNumberOfSets() const { return static_cast<int>(this->Sets.size()); }

void vtkJointNetworkSource::SetSetParameter(int set, int parameter, double value) {
  if (set < 0 || set >= this->GetNumberOfSets() || parameter < 0 || parameter >= NUMBER_OF_SET_PARAMETERS) {
    vtkErrorMacro("SetSetParameter(" << set << ", " << parameter << "): no such set or parameter ("
                                     << this->GetNumberOfSets() << " sets)");
    return;
  }
  double& cell = this->Sets[static_cast<std::size_t>(set)][static_cast<std::size_t>(parameter)];
  if (cell == value) return;
  cell = value;
  this->Modified();
}

double vtkJointNetworkSource::GetSetParameter(int set, int parameter) const {
  if (set < 0 || set >= this->GetNumberOfSets() || parameter < 0 || parameter >= NUMBER_OF_SET_PARAMETERS) {
    vtkErrorWithObjectMacro(const_cast<vtkJointNetworkSource*>(this),
                            "GetSetParameter(" << set << ", " << parameter << "): no such set or parameter ("
                                               << this->GetNumberOfSets() << " sets)");
    return 0;
  }
  return this->Sets[static_cast<std::size_t>(set)][static_cast<std::size_t>(parameter)];
}

void vtkJointNetworkSource::RemoveAllSetHydraulics() {
  if (this->SetHydraulics.empty()) return;
  this->SetHydraulics.clear();
  this->Modified();
}

void vtkJointNetworkSource::AddSetHydraulics(double model, double transmissivity, double logMean,
                                             double logStdDev, double coefficient, double exponent) {
  this->SetHydraulics.push_back({model, transmissivity, logMean, logStdDev, coefficient, exponent});
  this->Modified();
}

int vtkJointNetworkSource::GetNumberOfSetHydraulics() const {
  return static_cast<int>(this->SetHydraulics.size());
}

double vtkJointNetworkSource::GetSetHydraulicsParameter(int row, int parameter) const {
  if (row < 0 || row >= this->GetNumberOfSetHydraulics() || parameter < 0 ||
      parameter >= NUMBER_OF_SET_HYDRAULIC_PARAMETERS) {
    vtkErrorWithObjectMacro(const_cast<vtkJointNetworkSource*>(this), "GetSetHydraulicsParameter("
                                                                          << row << ", " << parameter
                                                                          << "): no such row or parameter");
    return 0;
  }
  return this->SetHydraulics[static_cast<std::size_t>(row)][static_cast<std::size_t>(parameter)];
}

vtkJointNetworkSource::~vtkJointNetworkSource() = default;

int vtkJointNetworkSource::RequestInformation(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector) {
  // Any number of pieces may be asked for: piece 0 holds the network, the others are empty.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkJointNetworkSource::RequestData(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputVector) {
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (jointmesh_vtk::IsOtherPiece(outInfo)) return 1;

  jointmesh_vtk::OptionChecks checks;
  checks.Finite("DomainBounds", this->DomainBounds, 6)
      .Enumeration("TransmissivityModel", this->TransmissivityModel,
                   {"None", "Constant", "LogNormal", "SizeCorrelated"})
      .Finite("Transmissivity", this->Transmissivity)
      .Finite("TransmissivityLogMean", this->TransmissivityLogMean)
      .Finite("TransmissivityLogStdDev", this->TransmissivityLogStdDev)
      .Finite("TransmissivityCoefficient", this->TransmissivityCoefficient)
      .Finite("TransmissivityExponent", this->TransmissivityExponent)
      .Finite("FluidDensity", this->FluidDensity)
      .Finite("FluidViscosity", this->FluidViscosity)
      .Finite("Gravity", this->Gravity);
  for (const auto& row : this->Sets) checks.Finite("Sets", row.data(), static_cast<int>(row.size()));
  if (!checks.Ok()) {
    vtkErrorMacro("Bad property:\n" << checks.Message() << "\nNo network is made.");
    return 0;
  }
  jointmesh::NetworkSpec spec;
  const double* b = this->DomainBounds;
  spec.domain.lo = {b[0], b[2], b[4]};
  spec.domain.hi = {b[1], b[3], b[5]};
  spec.seed = static_cast<std::uint64_t>(this->RandomSeed);
  spec.maxJointsPerSet = this->MaximumJointsPerSet;
  spec.fluid.density = this->FluidDensity;
  spec.fluid.viscosity = this->FluidViscosity;
  spec.fluid.gravity = this->Gravity;
  jointmesh::HydraulicSpec hydraulics;
  hydraulics.model = static_cast<jointmesh::TransmissivityModel>(this->TransmissivityModel);
  hydraulics.value = this->Transmissivity;
  hydraulics.logMean = this->TransmissivityLogMean;
  hydraulics.logStdDev = this->TransmissivityLogStdDev;
  hydraulics.a = this->TransmissivityCoefficient;
  hydraulics.b = this->TransmissivityExponent;
  if (this->SetHydraulics.size() > this->Sets.size()) {
    vtkErrorMacro("SetHydraulics has " << this->SetHydraulics.size() << " rows but Sets only "
                                       << this->Sets.size() << ": a row would apply to no set");
    return 0;
  }
  // Unused sets stay in the spec with count 0 so that every set keeps its own random stream.
  spec.sets.resize(this->Sets.size());
  for (std::size_t k = 0; k < this->Sets.size(); ++k) {
    const auto& row = this->Sets[k];
    jointmesh::JointSetSpec& s = spec.sets[k];
    s.count = 0;
    s.hydraulics = hydraulics;
    if (k < this->SetHydraulics.size()) {
      const auto& h = this->SetHydraulics[k];
      if (!IsWhole(h[HYDRAULIC_MODEL], NO_T, SIZE_CORRELATED_T)) {
        vtkErrorMacro("set " << k + 1 << ": the SetHydraulics Model must be a whole number in [" << NO_T
                             << ", " << SIZE_CORRELATED_T << "] (got " << h[HYDRAULIC_MODEL] << ")");
        return 0;
      }
      s.hydraulics.model = static_cast<jointmesh::TransmissivityModel>(static_cast<int>(h[HYDRAULIC_MODEL]));
      s.hydraulics.value = h[HYDRAULIC_TRANSMISSIVITY];
      s.hydraulics.logMean = h[HYDRAULIC_LOG_MEAN];
      s.hydraulics.logStdDev = h[HYDRAULIC_LOG_STD_DEV];
      s.hydraulics.a = h[HYDRAULIC_COEFFICIENT];
      s.hydraulics.b = h[HYDRAULIC_EXPONENT];
    }
    if (row[COUNT] == 0 && row[P32] == 0) continue;
    // The whole-number columns; the solver checks the rest.
    const struct {
      int column;
      double lo, hi;
    } whole[] = {{COUNT, 0, VTK_INT_MAX},
                 {SIZE_LAW, CONSTANT, POWER_LAW},
                 {SHAPE, DISK, RECTANGLE},
                 {VERTEX_COUNT, 3, VTK_INT_MAX}};
    for (const auto& w : whole) {
      if (!IsWhole(row[static_cast<std::size_t>(w.column)], w.lo, w.hi)) {
        vtkErrorMacro("set " << k + 1 << ": " << ParameterNames[w.column] << " must be a whole number in ["
                             << w.lo << ", " << w.hi << "] (got " << row[static_cast<std::size_t>(w.column)]
                             << ")");
        return 0;
      }
    }
    s.count = static_cast<int>(row[COUNT]);
    s.p32 = row[P32];
    s.meanDipDirection = row[MEAN_DIP_DIRECTION];
    s.meanDip = row[MEAN_DIP];
    s.orientation = row[KAPPA] > 0 ? jointmesh::OrientationDistribution::Fisher
                                   : jointmesh::OrientationDistribution::UniformSpread;
    s.spread = row[SPREAD];
    s.kappa = row[KAPPA];
    s.size.distribution = static_cast<jointmesh::SizeDistribution>(static_cast<int>(row[SIZE_LAW]));
    s.size.value = row[SIZE_CONSTANT];
    s.size.min = row[SIZE_LOWER];
    s.size.max = row[SIZE_UPPER];
    s.size.logMean = row[SIZE_LOG_MEAN];
    s.size.logStdDev = row[SIZE_LOG_STD_DEV];
    s.size.alpha = row[SIZE_ALPHA];
    s.shape = static_cast<jointmesh::JointShape>(static_cast<int>(row[SHAPE]));
    s.vertexCount = static_cast<int>(row[VERTEX_COUNT]);
    s.aspectRatio = row[ASPECT_RATIO];
  }

  std::map<std::string, std::vector<double>> properties;
  jointmesh::JointNetwork network;
  try {
    network = jointmesh::GenerateNetwork(spec, properties);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  jointmesh_vtk::NetworkToPolyData(network, properties, output);
  output->Squeeze();
  return 1;
}

void vtkJointNetworkSource::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  auto row = [&os, indent](const char* name, const auto* v, int n) {
    os << indent << name << ":";
    for (int i = 0; i < n; ++i) os << " " << v[i];
    os << "\n";
  };
  os << indent << "Sets (" << this->Sets.size() << "):";
  for (const char* name : ParameterNames) os << " " << name;
  os << "\n";
  for (std::size_t k = 0; k < this->Sets.size(); ++k) {
    const std::string label = "  set " + std::to_string(k + 1);
    row(label.c_str(), this->Sets[k].data(), NUMBER_OF_SET_PARAMETERS);
  }
  for (std::size_t k = 0; k < this->SetHydraulics.size(); ++k) {
    const std::string label = "  SetHydraulics set " + std::to_string(k + 1);
    row(label.c_str(), this->SetHydraulics[k].data(), NUMBER_OF_SET_HYDRAULIC_PARAMETERS);
  }
  row("DomainBounds", this->DomainBounds, 6);
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "MaximumJointsPerSet: " << this->MaximumJointsPerSet << "\n";
  os << indent << "TransmissivityModel: " << this->TransmissivityModel << "\n";
  os << indent << "Transmissivity: " << this->Transmissivity << "\n";
  os << indent << "TransmissivityLogMean: " << this->TransmissivityLogMean << "\n";
  os << indent << "TransmissivityLogStdDev: " << this->TransmissivityLogStdDev << "\n";
  os << indent << "TransmissivityCoefficient: " << this->TransmissivityCoefficient << "\n";
  os << indent << "TransmissivityExponent: " << this->TransmissivityExponent << "\n";
  os << indent << "FluidDensity: " << this->FluidDensity << "\n";
  os << indent << "FluidViscosity: " << this->FluidViscosity << "\n";
  os << indent << "Gravity: " << this->Gravity << "\n";
}
