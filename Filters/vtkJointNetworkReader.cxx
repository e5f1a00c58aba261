// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkReader.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"
#include "vtkJointNetworkOutput.h"
#include "vtkJointOptionChecks.h"

#include "jointmesh/inputs/NetworkReaders.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <exception>

vtkStandardNewMacro(vtkJointNetworkReader);

// Format is cast to jointmesh::NetworkFormat: the values must agree.

static_assert(
    vtkJointNetworkReader::AUTO == static_cast<int>(jointmesh::NetworkFormat::Auto) &&
        vtkJointNetworkReader::PROJECT_CSV == static_cast<int>(jointmesh::NetworkFormat::ProjectCsv) &&
        vtkJointNetworkReader::POREPY_CSV == static_cast<int>(jointmesh::NetworkFormat::PorePyCsv) &&
        vtkJointNetworkReader::DISK_CSV == static_cast<int>(jointmesh::NetworkFormat::DiskCsv) &&
        vtkJointNetworkReader::FRACMAN_FAB == static_cast<int>(jointmesh::NetworkFormat::FracManFab) &&
        vtkJointNetworkReader::DFNWORKS_DAT == static_cast<int>(jointmesh::NetworkFormat::DfnWorksDat),
    "FormatType and jointmesh::NetworkFormat differ");

namespace {

void AddStrings(vtkFieldData* fd, const char* name, const std::vector<std::string>& values) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  for (const auto& v : values) a->InsertNextValue(v);
  fd->AddArray(a);
}

}  // namespace

vtkJointNetworkReader::vtkJointNetworkReader()
    : Format(AUTO), DiskVertexCount(jointmesh::ReadOptions{}.diskVertexCount) {
  this->SetNumberOfInputPorts(0);
}

vtkJointNetworkReader::~vtkJointNetworkReader() = default;

int vtkJointNetworkReader::CanReadFile(const char* fileName) {
  if (!fileName) return 0;
  try {
    jointmesh::DetectNetworkFormat(fileName);
    return 1;
  } catch (const std::exception&) {
    return 0;
  }
}

int vtkJointNetworkReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector) {
  // Any number of pieces may be asked for: piece 0 holds the network, the others are empty.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkJointNetworkReader::RequestData(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputVector) {
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (jointmesh_vtk::IsOtherPiece(outInfo)) {
    return 1;
  }
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "No FileName given.");
    return 0;
  }

  jointmesh_vtk::OptionChecks checks;
  checks
      .Enumeration("Format", this->Format,
                   {"Auto", "ProjectCsv", "PorePyCsv", "DiskCsv", "FracManFab", "DfnWorksDat"})
      .Integer("DiskVertexCount", this->DiskVertexCount, 3, 1000);
  if (!checks.Ok()) {
    vtkErrorMacro("Bad property:\n" << checks.Message() << "\nNothing is read.");
    return 0;
  }
  jointmesh::ReadOptions options;
  options.format = static_cast<jointmesh::NetworkFormat>(this->Format);
  options.diskVertexCount = this->DiskVertexCount;
  jointmesh::NetworkFile file;
  try {
    file = jointmesh::ReadNetworkFile(this->FileName, options);
  } catch (const std::exception& e) {
    // JointMeshError's text names the file and the line.
    vtkErrorMacro(<< e.what());
    return 0;
  }
  // Remarks: Info (a section skipped, tessellated fractures split into triangles) as plain text
  // of the output window, the rest as a warning.
  std::vector<jointmesh::Diagnostic> info, warnings;
  for (const auto& d : file.diagnostics)
    (d.severity == jointmesh::Severity::Info ? info : warnings).push_back(d);
  if (!info.empty()) {
    const std::string text = this->FileName + ":\n" + jointmesh_vtk::JoinMessages(info) + "\n";
    vtkOutputWindowDisplayText(text.c_str());
  }
  if (!warnings.empty()) {
    vtkWarningMacro(<< this->FileName << ":\n" << jointmesh_vtk::JoinMessages(warnings));
  }

  const auto skipped = jointmesh_vtk::NetworkToPolyData(file.network, file.properties, output);
  for (const auto& name : skipped) {
    vtkWarningMacro(<< this->FileName << ": the property \"" << name
                    << "\" is not output (its name is reserved or it has the wrong length)");
  }

  vtkFieldData* fd = output->GetFieldData();
  AddStrings(fd, vtkJointMeshArrayNames::NetworkFormat, {jointmesh::FormatName(file.format)});
  if (!file.setNames.empty()) {
    // SetNames[SetId] is the name of set SetId ("" for an id without a name), so that a set's
    // name is found by its id alone. An id outside [0, kMaxNamedSetId] has no slot: a warning.
    constexpr int kMaxNamedSetId = 100000;
    std::vector<std::string> names;
    for (const auto& [id, name] : file.setNames) {
      if (id < 0 || id > kMaxNamedSetId) {
        vtkWarningMacro(<< this->FileName << ": the name \"" << name << "\" of set " << id
                        << " is not output (SetNames is indexed by SetId, from 0 to " << kMaxNamedSetId
                        << ")");
        continue;
      }
      if (static_cast<size_t>(id) >= names.size()) names.resize(id + 1);
      names[id] = name;
    }
    if (!names.empty()) AddStrings(fd, vtkJointMeshArrayNames::SetNames, names);
  }
  if (!file.metadata.empty()) {
    std::vector<std::string> entries;
    for (const auto& [key, value] : file.metadata) {
      entries.push_back(key + " = " + value);
    }
    AddStrings(fd, vtkJointMeshArrayNames::Metadata, entries);
  }
  output->Squeeze();
  return 1;
}

void vtkJointNetworkReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Format: " << jointmesh::FormatName(static_cast<jointmesh::NetworkFormat>(this->Format))
     << "\n";
  os << indent << "DiskVertexCount: " << this->DiskVertexCount << "\n";
}
