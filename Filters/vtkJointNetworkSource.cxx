// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkSource.h"

#include "vtkJointNetworkOutput.h"

#include "jointmesh/StochasticNetwork.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <exception>
#include <sstream>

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

namespace {

template <typename T>
void Fill3(T* v, T a, T b, T c) {
  v[0] = a, v[1] = b, v[2] = c;
}

}  // namespace

vtkJointNetworkSource::vtkJointNetworkSource()
    : DomainBounds{0, 10, 0, 10, 0, 10}, RandomSeed(1), MaximumJointsPerSet(100000) {
  this->SetNumberOfInputPorts(0);
  // The paper's 128-joint example (Examples/Data/README.md, dfn128).
  Fill3(this->Count, 43, 43, 42);
  Fill3(this->P32, 0.0, 0.0, 0.0);
  Fill3(this->MeanDipDirection, 0.0, 120.0, 240.0);
  Fill3(this->MeanDip, 30.0, 60.0, 80.0);
  Fill3(this->Spread, 10.0, 10.0, 10.0);
  Fill3(this->Kappa, 0.0, 0.0, 0.0);
  Fill3(this->SizeLaw, int{UNIFORM}, int{UNIFORM}, int{UNIFORM});
  Fill3(this->Size, 1.0, 1.0, 1.0);
  Fill3(this->SizeMin, 1.0, 1.0, 1.0);
  Fill3(this->SizeMax, 2.0, 2.0, 2.0);
  const jointmesh::SizeSpec size;
  Fill3(this->SizeLogMean, size.logMean, size.logMean, size.logMean);
  Fill3(this->SizeLogStdDev, size.logStdDev, size.logStdDev, size.logStdDev);
  Fill3(this->SizeAlpha, size.alpha, size.alpha, size.alpha);
  Fill3(this->Shape, int{DISK}, int{DISK}, int{DISK});
  const jointmesh::JointSetSpec set;
  Fill3(this->VertexCount, set.vertexCount, set.vertexCount, set.vertexCount);
  Fill3(this->AspectRatio, set.aspectRatio, set.aspectRatio, set.aspectRatio);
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

  jointmesh::NetworkSpec spec;
  const double* b = this->DomainBounds;
  spec.domain.lo = {b[0], b[2], b[4]};
  spec.domain.hi = {b[1], b[3], b[5]};
  spec.seed = static_cast<std::uint64_t>(this->RandomSeed);
  spec.maxJointsPerSet = this->MaximumJointsPerSet;
  // Unused sets stay in the spec with count 0 so that every set keeps its own random stream.
  spec.sets.resize(3);
  for (int k = 0; k < 3; ++k) {
    jointmesh::JointSetSpec& s = spec.sets[static_cast<std::size_t>(k)];
    s.count = 0;
    if (this->Count[k] == 0 && this->P32[k] == 0) continue;
    if (this->SizeLaw[k] < CONSTANT || this->SizeLaw[k] > POWER_LAW || this->Shape[k] < DISK ||
        this->Shape[k] > RECTANGLE) {
      vtkErrorMacro("set " << k + 1 << ": SizeLaw must be 0..3 and Shape 0..1 (got " << this->SizeLaw[k]
                           << " and " << this->Shape[k] << ")");
      return 0;
    }
    s.count = this->Count[k];
    s.p32 = this->P32[k];
    s.meanDipDirection = this->MeanDipDirection[k];
    s.meanDip = this->MeanDip[k];
    s.orientation = this->Kappa[k] > 0 ? jointmesh::OrientationDistribution::Fisher
                                       : jointmesh::OrientationDistribution::UniformSpread;
    s.spread = this->Spread[k];
    s.kappa = this->Kappa[k];
    s.size.distribution = static_cast<jointmesh::SizeDistribution>(this->SizeLaw[k]);
    s.size.value = this->Size[k];
    s.size.min = this->SizeMin[k];
    s.size.max = this->SizeMax[k];
    s.size.logMean = this->SizeLogMean[k];
    s.size.logStdDev = this->SizeLogStdDev[k];
    s.size.alpha = this->SizeAlpha[k];
    s.shape = static_cast<jointmesh::JointShape>(this->Shape[k]);
    s.vertexCount = this->VertexCount[k];
    s.aspectRatio = this->AspectRatio[k];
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
  auto row = [&os, indent](const char* name, const auto* v, int n = 3) {
    os << indent << name << ":";
    for (int i = 0; i < n; ++i) os << " " << v[i];
    os << "\n";
  };
  row("Count", this->Count);
  row("P32", this->P32);
  row("MeanDipDirection", this->MeanDipDirection);
  row("MeanDip", this->MeanDip);
  row("Spread", this->Spread);
  row("Kappa", this->Kappa);
  row("SizeLaw", this->SizeLaw);
  row("Size", this->Size);
  row("SizeMin", this->SizeMin);
  row("SizeMax", this->SizeMax);
  row("SizeLogMean", this->SizeLogMean);
  row("SizeLogStdDev", this->SizeLogStdDev);
  row("SizeAlpha", this->SizeAlpha);
  row("Shape", this->Shape);
  row("VertexCount", this->VertexCount);
  row("AspectRatio", this->AspectRatio);
  row("DomainBounds", this->DomainBounds, 6);
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "MaximumJointsPerSet: " << this->MaximumJointsPerSet << "\n";
}
