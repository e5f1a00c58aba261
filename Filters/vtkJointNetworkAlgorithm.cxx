// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkAlgorithm.h"

#include "vtkJointNetworkConversion.h"
#include "vtkJointOptionChecks.h"

#include "jointmesh/geometry/PrepareNetwork.h"

vtkJointNetworkAlgorithm::vtkJointNetworkAlgorithm() {
  const jointmesh::GeometryOptions defaults;
  // No domain by default: an empty box (min above max).
  for (int i = 0; i < 3; ++i) {
    this->DomainBounds[2 * i] = 0.0;
    this->DomainBounds[2 * i + 1] = -1.0;
  }
  this->ClipToDomain = defaults.clipToDomain;
  this->SkipBadJoints = defaults.skipBadJoints;
  this->PlanarityTolerance = defaults.validation.planarityTolerance;
}

vtkJointNetworkAlgorithm::~vtkJointNetworkAlgorithm() = default;

void vtkJointNetworkAlgorithm::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DomainBounds: (" << this->DomainBounds[0] << ", " << this->DomainBounds[1] << ", "
     << this->DomainBounds[2] << ", " << this->DomainBounds[3] << ", " << this->DomainBounds[4] << ", "
     << this->DomainBounds[5] << ")\n";
  os << indent << "ClipToDomain: " << (this->ClipToDomain ? "On" : "Off") << "\n";
  os << indent << "SkipBadJoints: " << (this->SkipBadJoints ? "On" : "Off") << "\n";
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
}

bool vtkJointNetworkAlgorithm::ReportCellsThatAreNotJoints(const std::string& messages, const char* verb) {
  if (messages.empty()) return true;
  if (!this->SkipBadJoints) {
    vtkErrorMacro("The input has cells that are not joints (turn SkipBadJoints on to " << verb
                                                                                       << " the others):\n"
                                                                                       << messages);
    return false;
  }
  vtkWarningMacro("Skipped cells that are not joints:\n" << messages);
  return true;
}

bool vtkJointNetworkAlgorithm::CheckProperties(jointmesh_vtk::OptionChecks& checks, const char* done) {
  checks.Finite("DomainBounds", this->DomainBounds, 6)
      .Number("PlanarityTolerance", this->PlanarityTolerance, 0.0, 1.0);
  if (checks.Ok()) return true;
  vtkErrorMacro("Bad property:\n" << checks.Message() << "\nNothing is " << done << ".");
  return false;
}

bool vtkJointNetworkAlgorithm::CheckArrays(vtkPolyData* input, const char* done) {
  std::string arrayError;
  if (jointmesh_vtk::CheckInputArrays(input, arrayError)) return true;
  vtkErrorMacro("Bad input: " << arrayError << ". Nothing is " << done << ".");
  return false;
}

jointmesh::GeometryOptions vtkJointNetworkAlgorithm::GeometryOptionsFromProperties() const {
  jointmesh::GeometryOptions options;
  options.validation.planarityTolerance = this->PlanarityTolerance;
  options.clipToDomain = this->ClipToDomain;
  options.skipBadJoints = this->SkipBadJoints;
  options.domain = jointmesh_vtk::DomainFromBounds(this->DomainBounds);
  return options;
}
