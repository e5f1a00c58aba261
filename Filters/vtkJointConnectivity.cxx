// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointConnectivity.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"
#include "vtkJointOptionChecks.h"
#include "vtkJointProperties.h"

#include "jointmesh/geometry/JointConnectivity.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkJointConnectivity);

namespace {

namespace names = vtkJointMeshArrayNames;

vtkSmartPointer<vtkIntArray> NamedIntArray(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

/// The joints that the Keep/Remove options keep.
std::vector<bool> KeptJoints(const jointmesh::JointConnectivity& c, bool largest, bool boundary,
                             bool isolated) {
  std::vector<bool> kept(c.clusterId.size(), true);
  for (std::size_t j = 0; j < kept.size(); ++j) {
    if (largest && c.clusterId[j] != 0) kept[j] = false;
    if (boundary && !c.boundaryConnected[j]) kept[j] = false;
    if (isolated && c.isolated[j]) kept[j] = false;
  }
  return kept;
}

/// The kept joints as polygons with the input's cell arrays and the connectivity arrays.
void FillJoints(vtkPolyData* input, const std::map<int, vtkIdType>& cellOf,
                const jointmesh::NetworkGeometry& geometry, const jointmesh::JointConnectivity& c,
                const std::vector<bool>& kept, vtkPolyData* out) {
  const auto n = static_cast<vtkIdType>(std::count(kept.begin(), kept.end(), true));
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = out->GetCellData();
  for (const char* own : {names::JointId, names::SetId, names::ClusterId, names::ClusterSize, names::Isolated,
                          names::BoundaryConnected}) {
    outCD->CopyFieldOff(own);
  }
  outCD->CopyAllocate(inCD, n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  auto jointId = NamedIntArray(names::JointId, n);
  auto setId = NamedIntArray(names::SetId, n);
  auto clusterId = NamedIntArray(names::ClusterId, n);
  auto clusterSize = NamedIntArray(names::ClusterSize, n);
  auto isolated = NamedIntArray(names::Isolated, n);
  auto boundary = NamedIntArray(names::BoundaryConnected, n);
  std::vector<vtkIdType> ids;
  vtkIdType cell = 0;
  for (std::size_t j = 0; j < geometry.joints.size(); ++j) {
    if (!kept[j]) continue;
    const jointmesh::ValidJoint& joint = geometry.joints[j];
    ids.clear();
    for (const auto& p : joint.polygon.vertices) ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    outCD->CopyData(inCD, cellOf.at(joint.id), cell);
    jointId->SetValue(cell, joint.id);
    setId->SetValue(cell, joint.setId);
    clusterId->SetValue(cell, c.clusterId[j]);
    clusterSize->SetValue(cell, c.clusterSize[j]);
    isolated->SetValue(cell, c.isolated[j] ? 1 : 0);
    boundary->SetValue(cell, c.boundaryConnected[j] ? 1 : 0);
    ++cell;
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  for (vtkIntArray* a :
       {jointId.Get(), setId.Get(), clusterId.Get(), clusterSize.Get(), isolated.Get(), boundary.Get()}) {
    outCD->AddArray(a);
  }
  outCD->SetActiveScalars(names::ClusterId);
}

void FillEdges(const jointmesh::JointConnectivity& c, vtkTable* table) {
  const auto n = static_cast<vtkIdType>(c.edges.size());
  auto a = NamedIntArray(names::EdgeJointA, n);
  auto b = NamedIntArray(names::EdgeJointB, n);
  vtkNew<vtkDoubleArray> length;
  length->SetName(names::EdgeLength);
  length->SetNumberOfValues(n);
  for (vtkIdType e = 0; e < n; ++e) {
    const jointmesh::ConnectivityEdge& edge = c.edges[static_cast<std::size_t>(e)];
    a->SetValue(e, c.jointIds[static_cast<std::size_t>(edge.jointA)]);
    b->SetValue(e, c.jointIds[static_cast<std::size_t>(edge.jointB)]);
    length->SetValue(e, edge.length);
  }
  table->AddColumn(a);
  table->AddColumn(b);
  table->AddColumn(length);
}

void AddSummary(const jointmesh::ConnectivitySummary& s, const std::vector<int>& removed,
                const std::vector<int>& skipped, vtkFieldData* fd) {
  using jointmesh_vtk::AddFieldValue;
  AddFieldValue(fd, names::NumberOfClusters, s.numberOfClusters);
  AddFieldValue(fd, names::LargestClusterSize, s.largestClusterSize);
  AddFieldValue(fd, names::NumberOfIsolated, s.numberOfIsolated);
  AddFieldValue(fd, names::NumberOfBoundaryConnectedClusters, s.numberOfBoundaryConnectedClusters);
  AddFieldValue(fd, names::BoundaryConnectedJointFraction, s.boundaryConnectedJointFraction);
  AddFieldValue(fd, names::BoundaryConnectedAreaFraction, s.boundaryConnectedAreaFraction);
  jointmesh_vtk::AddFieldValues(fd, names::RemovedJointIds, removed);
  AddFieldValue(fd, names::NumberOfRemovedJoints, static_cast<int>(removed.size()));
  jointmesh_vtk::AddFieldValues(fd, names::SkippedJointIds, skipped);
}

std::string JoinIds(const std::vector<int>& ids) {
  std::ostringstream s;
  for (std::size_t i = 0; i < ids.size() && i < 20; ++i) s << (i ? ", " : "") << ids[i];
  if (ids.size() > 20) s << ", ... (" << ids.size() << " in all)";
  return s.str();
}

}  // namespace

vtkJointConnectivity::vtkJointConnectivity() {
  const jointmesh::ConnectivityOptions defaults;
  this->SetNumberOfOutputPorts(2);
  this->BoundaryXMin = (defaults.boundaryFaces & jointmesh::kXMin) != 0;
  this->BoundaryXMax = (defaults.boundaryFaces & jointmesh::kXMax) != 0;
  this->BoundaryYMin = (defaults.boundaryFaces & jointmesh::kYMin) != 0;
  this->BoundaryYMax = (defaults.boundaryFaces & jointmesh::kYMax) != 0;
  this->BoundaryZMin = (defaults.boundaryFaces & jointmesh::kZMin) != 0;
  this->BoundaryZMax = (defaults.boundaryFaces & jointmesh::kZMax) != 0;
  this->FaceTolerance = defaults.faceTolerance;
  this->PointContactsConnect = defaults.pointContactsConnect;
  this->KeepLargestCluster = false;
  this->KeepBoundaryConnected = false;
  this->RemoveIsolated = false;
}

vtkJointConnectivity::~vtkJointConnectivity() = default;

void vtkJointConnectivity::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  auto onOff = [](bool b) { return b ? "On" : "Off"; };
  os << indent << "BoundaryXMin: " << onOff(this->BoundaryXMin) << "\n";
  os << indent << "BoundaryXMax: " << onOff(this->BoundaryXMax) << "\n";
  os << indent << "BoundaryYMin: " << onOff(this->BoundaryYMin) << "\n";
  os << indent << "BoundaryYMax: " << onOff(this->BoundaryYMax) << "\n";
  os << indent << "BoundaryZMin: " << onOff(this->BoundaryZMin) << "\n";
  os << indent << "BoundaryZMax: " << onOff(this->BoundaryZMax) << "\n";
  os << indent << "FaceTolerance: " << this->FaceTolerance << "\n";
  os << indent << "PointContactsConnect: " << onOff(this->PointContactsConnect) << "\n";
  os << indent << "KeepLargestCluster: " << onOff(this->KeepLargestCluster) << "\n";
  os << indent << "KeepBoundaryConnected: " << onOff(this->KeepBoundaryConnected) << "\n";
  os << indent << "RemoveIsolated: " << onOff(this->RemoveIsolated) << "\n";
}

unsigned vtkJointConnectivity::BoundaryFaceMask() const {
  return (this->BoundaryXMin ? jointmesh::kXMin : 0u) | (this->BoundaryXMax ? jointmesh::kXMax : 0u) |
         (this->BoundaryYMin ? jointmesh::kYMin : 0u) | (this->BoundaryYMax ? jointmesh::kYMax : 0u) |
         (this->BoundaryZMin ? jointmesh::kZMin : 0u) | (this->BoundaryZMax ? jointmesh::kZMax : 0u);
}

int vtkJointConnectivity::FillOutputPortInformation(int port, vtkInformation* info) {
  if (port > 1) return 0;
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkJointConnectivity::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector) {
  vtkPolyData* localInput = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* joints = vtkPolyData::GetData(outputVector, 0);
  vtkTable* edges = vtkTable::GetData(outputVector, 1);
  if (!localInput || !joints || !edges) {
    vtkErrorMacro("Missing input or output data.");
    return 0;
  }
  jointmesh_vtk::OptionChecks checks;
  checks.Number("FaceTolerance", this->FaceTolerance, 0.0, 1.0);
  if (!this->CheckProperties(checks, "analysed")) return 0;
  bool isRoot = true;
  int ranks = 0;
  vtkSmartPointer<vtkPolyData> input = jointmesh_vtk::GatherToRoot(localInput, isRoot, ranks);
  if (!isRoot || input->GetNumberOfCells() == 0) return 1;

  if (!this->CheckArrays(input, "analysed")) return 0;
  std::set<int> repeated;
  const std::map<int, vtkIdType> cellOf = jointmesh_vtk::InputCellOfJoint(input, &repeated);
  if (!repeated.empty()) {
    vtkErrorMacro("Several polygon cells share JointId "
                  << *repeated.begin() << " (" << repeated.size()
                  << " ids in all): is this a mesh? Joint Connectivity "
                     "works on joint networks, one polygon per joint "
                     "(run it before the mesher).");
    return 0;
  }
  jointmesh_vtk::InputJoints in = jointmesh_vtk::ReadJoints(input);
  if (!this->ReportCellsThatAreNotJoints(jointmesh_vtk::JoinMessages(in.errors), "analyse")) return 0;

  const jointmesh::GeometryOptions geometryOptions = this->GeometryOptionsFromProperties();
  jointmesh::ConnectivityOptions options;
  options.boundaryFaces = this->BoundaryFaceMask();
  options.faceTolerance = this->FaceTolerance;
  options.pointContactsConnect = this->PointContactsConnect;
  if (this->KeepBoundaryConnected && options.boundaryFaces == 0) {
    vtkErrorMacro("KeepBoundaryConnected needs at least one boundary face (BoundaryXMin ... BoundaryZMax).");
    return 0;
  }

  jointmesh::NetworkGeometry geometry;
  jointmesh::JointConnectivity c;
  try {
    // The geometry (validation, pairwise intersections) is the first half of the progress.
    geometry = jointmesh::PrepareNetwork(in.network, geometryOptions,
                                         [this](double f) { this->UpdateProgress(0.5 * f); });
    c = jointmesh::ComputeConnectivity(geometry, options);
  } catch (const jointmesh::JointMeshError& e) {
    vtkErrorMacro("Cannot compute the connectivity: " << e.what());
    return 0;
  } catch (const std::exception& e) {
    vtkErrorMacro("Internal error of the solver: " << e.what());
    return 0;
  }
  if (!geometry.diagnostics.empty()) vtkWarningMacro(<< jointmesh_vtk::JoinMessages(geometry.diagnostics));

  const std::vector<bool> kept =
      KeptJoints(c, this->KeepLargestCluster, this->KeepBoundaryConnected, this->RemoveIsolated);
  std::vector<int> removed;
  for (std::size_t j = 0; j < kept.size(); ++j)
    if (!kept[j]) removed.push_back(c.jointIds[j]);
  std::set<int> present(c.jointIds.begin(), c.jointIds.end());
  std::set<int> skippedSet(in.badJointIds.begin(), in.badJointIds.end());  // cells that are not joints
  for (const auto& entry : cellOf)
    if (!present.count(entry.first)) skippedSet.insert(entry.first);  // rejected, or outside the domain
  const std::vector<int> skipped(skippedSet.begin(), skippedSet.end());
  if (!removed.empty()) vtkWarningMacro("Removed " << removed.size() << " joint(s): " << JoinIds(removed));

  FillJoints(input, cellOf, geometry, c, kept, joints);
  joints->GetFieldData()->PassData(input->GetFieldData());
  AddSummary(c.summary, removed, skipped, joints->GetFieldData());
  FillEdges(c, edges);
  joints->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}
