// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointParticleMesher.h"

#include "vtkJointDistributed.h"
#include "vtkJointMeshOutput.h"
#include "vtkJointNetworkConversion.h"
#include "vtkJointOptionChecks.h"
#include "vtkJointParticleMesherSizeField.h"
#include "vtkJointProperties.h"

#include "jointmesh/MeshNetwork.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

vtkStandardNewMacro(vtkJointParticleMesher);

namespace {

namespace names = vtkJointMeshArrayNames;

}  // namespace

std::string vtkJointParticleMesher::DescribeRelaxation(const jointmesh::RunReport& rep,
                                                       const jointmesh::MeshOptions& options) {
  char buf[256];
  if (options.method == jointmesh::Method::Conforming) {
    // The conforming relaxation has a fixed budget per joint: its fixed intersection nodes keep
    // some overlap, so it never meets the convergence criterion, and smoothing follows.
    const int budget = std::min(options.maximumNumberOfSteps, options.conforming.maxRelaxSteps);
    if (rep.aborted) {
      std::snprintf(buf, sizeof buf, "aborted after %d steps", rep.steps);
    } else if (budget <= 0) {
      std::snprintf(buf, sizeof buf, "off (step limit 0): the seeded particles are smoothed as they are");
    } else if (rep.steps == 0) {
      std::snprintf(buf, sizeof buf, "none: no joint has interior particles");
    } else {
      std::snprintf(buf, sizeof buf,
                    "%d steps per joint, fixed for the Conforming method (smoothing follows)", rep.steps);
    }
    return buf;
  }
  if (rep.aborted) {
    std::snprintf(buf, sizeof buf, "aborted after %d steps (max overlap %.3g r)", rep.steps, rep.maxOverlap);
  } else if (options.maximumNumberOfSteps == 0) {
    std::snprintf(buf, sizeof buf, "off (step limit 0): the seeded particles are triangulated as placed");
  } else if (rep.converged) {
    std::snprintf(buf, sizeof buf, "converged after %d steps (max overlap %.3g r, below %g r)", rep.steps,
                  rep.maxOverlap, options.convergenceOverlap);
  } else if (rep.stalled) {
    std::snprintf(
        buf, sizeof buf,
        "stalled after %d steps, not converged: the max overlap (%.3g r, criterion %g r) did not fall "
        "by 1%% in %d steps",
        rep.steps, rep.maxOverlap, options.convergenceOverlap, options.paper.stallSteps);
  } else {
    std::snprintf(buf, sizeof buf,
                  "step limit %d reached, not converged (max overlap %.3g r, criterion %g r)", rep.steps,
                  rep.maxOverlap, options.convergenceOverlap);
  }
  return buf;
}

namespace {

void FillReport(const jointmesh::MeshResult& r, const jointmesh::MeshOptions& options,
                const std::vector<int>& skipped, vtkFieldData* fd) {
  using jointmesh_vtk::AddFieldValue;
  const jointmesh::RunReport& rep = r.report;
  AddFieldValue(fd, names::Method, static_cast<int>(options.method));
  AddFieldValue(fd, names::ParticleRadius, rep.radius);
  AddFieldValue(fd, names::NumberOfParticles, static_cast<int>(rep.particles));
  AddFieldValue(fd, names::NumberOfFaces, static_cast<int>(rep.faces));
  AddFieldValue(fd, names::NumberOfSteps, rep.steps);
  vtkNew<vtkStringArray> relaxation;
  relaxation->SetName(names::Relaxation);
  // The Paper method on several ranks: this rank's halo figures follow (an Info line of the run).
  std::string relaxed = vtkJointParticleMesher::DescribeRelaxation(rep, options);
  for (const jointmesh::Diagnostic& d : rep.diagnostics)
    if (d.message.rfind("halo on rank ", 0) == 0) relaxed += "; " + d.message;
  relaxation->InsertNextValue(relaxed);
  fd->AddArray(relaxation);
  // Converged is the Paper method's criterion; the Conforming relaxation has none (it runs its
  // fixed steps), so it gets no Converged at all rather than a 0 that reads like a failure.
  if (options.method == jointmesh::Method::Paper) AddFieldValue(fd, names::Converged, rep.converged ? 1 : 0);
  AddFieldValue(fd, names::Aborted, rep.aborted ? 1 : 0);
  AddFieldValue(fd, names::MaximumOverlap, rep.maxOverlap);
  AddFieldValue(fd, names::SmallestSize, rep.smallestSize);
  AddFieldValue(fd, names::LargestSize, rep.largestSize);
  AddFieldValue(fd, names::SecondsGeometry, rep.secondsGeometry);
  AddFieldValue(fd, names::SecondsSeed, rep.secondsSeed);
  AddFieldValue(fd, names::SecondsRelax, rep.secondsRelax);
  AddFieldValue(fd, names::SecondsTriangulate, rep.secondsTriangulate);
  AddFieldValue(fd, names::SecondsTotal, rep.secondsTotal);
  AddFieldValue(fd, names::QualityMinimum, rep.quality.minQ);
  AddFieldValue(fd, names::QualityMean, rep.quality.meanQ);
  AddFieldValue(fd, names::QualityP01, rep.quality.p01Q);
  AddFieldValue(fd, names::MinimumAngle, rep.quality.minAngleDeg);
  AddFieldValue(fd, names::TrianglesUnder20Degrees, static_cast<int>(rep.quality.anglesUnder20));
  AddFieldValue(fd, names::TrianglesUnder10Degrees, static_cast<int>(rep.quality.anglesUnder10));
  if (options.method == jointmesh::Method::Conforming) {
    const jointmesh::SmallFeatureCounts& sf = rep.smallFeatures;
    AddFieldValue(fd, names::SmallAngleFeatures, static_cast<int>(sf.smallAngle));
    AddFieldValue(fd, names::SmallSizeFeatures, static_cast<int>(sf.smallSize));
    AddFieldValue(fd, names::TrianglesUnder25Degrees, static_cast<int>(sf.trianglesUnder25));
    AddFieldValue(fd, names::TrianglesUnder25Explained, static_cast<int>(sf.explained));
    AddFieldValue(fd, names::TrianglesUnder25Unexplained, static_cast<int>(sf.unexplained));
    AddFieldValue(fd, names::SpacingVariation, rep.quality.spacingCVJointMedian);
  }
  int lines = 0;
  for (const auto& line : r.intersections) lines += line.nodes.size() >= 2 ? 1 : 0;
  AddFieldValue(fd, names::NumberOfIntersectionLines, lines);
  AddFieldValue(fd, names::NumberOfIntersectionNodes,
                static_cast<int>(std::count(r.nodeOnIntersection.begin(), r.nodeOnIntersection.end(), 1)));
  // The conforming discretisation reports each small feature as a warning starting so.
  int small = 0;
  for (const auto& d : rep.diagnostics) small += d.message.rfind("small feature:", 0) == 0 ? 1 : 0;
  AddFieldValue(fd, names::NumberOfSmallFeatures, small);
  jointmesh_vtk::AddFieldValues(fd, names::SkippedJointIds, skipped);
  // Accounting (RunReport): every input joint in one of MeshedJointIds, SkippedJointIds (with
  // SkippedJointReasons, one a skipped id) and RemovedJointIds (with RemovedJointRules).
  jointmesh_vtk::AddFieldValues(fd, names::MeshedJointIds, rep.meshedJointIds);
  vtkNew<vtkStringArray> reasons, rules;
  reasons->SetName(names::SkippedJointReasons);
  rules->SetName(names::RemovedJointRules);
  for (int id : skipped) {
    const auto it = std::find_if(rep.skippedJoints.begin(), rep.skippedJoints.end(),
                                 [id](const jointmesh::DroppedJoint& d) { return d.jointId == id; });
    reasons->InsertNextValue(it != rep.skippedJoints.end() ? it->why : "not a polygon joint cell");
  }
  std::vector<int> removedJoints;
  for (const auto& d : rep.removedJoints) removedJoints.push_back(d.jointId), rules->InsertNextValue(d.why);
  jointmesh_vtk::AddFieldValues(fd, names::RemovedJointIds, removedJoints);
  fd->AddArray(reasons);
  fd->AddArray(rules);
  std::vector<int> removed;
  for (const auto& f : rep.removedFaces) removed.push_back(f.jointId);
  jointmesh_vtk::AddFieldValues(fd, names::RemovedFaceJointIds, removed);
}

std::string JoinIds(const std::vector<int>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  return s;
}

/// The skipped joints: the input cells that are not joints and the joints the solver skipped
/// (RunReport::skippedJoints); sorted, each once.
std::vector<int> SkippedJointIds(const std::vector<int>& badJointIds, const jointmesh::MeshResult& result) {
  std::vector<int> skipped = badJointIds;  // the solver's own list: negative ids too, never a meshed one
  for (const auto& d : result.report.skippedJoints) skipped.push_back(d.jointId);
  std::sort(skipped.begin(), skipped.end());
  skipped.erase(std::unique(skipped.begin(), skipped.end()), skipped.end());
  return skipped;
}

using Outputs = jointmesh_vtk::MeshOutputs;

Outputs GetOutputs(vtkInformationVector* outputVector) {
  return {vtkPolyData::GetData(outputVector, 0), vtkPolyData::GetData(outputVector, 1),
          vtkPolyData::GetData(outputVector, 2)};
}

/// Every output on the solver's nodes (one vtkPoints shared by the three), the run report as
/// field data of the mesh. The report first (it reads the result's quality and node arrays, and
/// is collective with several ranks), then the mesh, whose arrays the outputs take from
/// `result` (MoveResultToOutputs: no second copy of the mesh at the peak).
void WriteOutputs(jointmesh::MeshResult& result, const jointmesh::MeshOptions& options,
                  const std::vector<int>& skipped, const Outputs& out) {
  FillReport(result, options, skipped, out.mesh->GetFieldData());
  jointmesh_vtk::AddRankReport(result, options.distributed, out.mesh->GetFieldData());
  const jointmesh_vtk::GlobalIdArrays ids = jointmesh_vtk::TakeGlobalIds(result, options.distributed.rank);
  jointmesh_vtk::MoveResultToOutputs(result, ids, out);
  out.mesh->Squeeze();
  out.nodes->Squeeze();
  out.intersections->Squeeze();
}

/// The joint ids of a JointId array (the outputs' own, written by MoveResultToOutputs).
std::vector<int> JointIds(vtkDataSetAttributes* attributes) {
  auto* a = vtkIntArray::SafeDownCast(attributes->GetArray(names::JointId));
  if (!a) return {};
  return std::vector<int>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

/// The input's per-joint cell arrays on every output: the triangles and nodes by their JointId
/// (a node shared by several joints has the lowest joint's id), the intersection lines as
/// `<name>A` and `<name>B`. Returns the names not added because an array of that name exists.
std::vector<std::string> CarryJointProperties(const jointmesh::MeshResult& r,
                                              const jointmesh_vtk::JointProperties& properties,
                                              const Outputs& out) {
  std::vector<std::string> clashes;
  if (properties.arrays.empty()) return clashes;
  // The result's JointId arrays are the outputs' now (WriteOutputs).
  jointmesh_vtk::AddJointProperties(properties, JointIds(out.mesh->GetCellData()), "",
                                    out.mesh->GetCellData(), clashes);
  jointmesh_vtk::AddJointProperties(properties, JointIds(out.nodes->GetPointData()), "",
                                    out.nodes->GetPointData(), clashes);
  std::vector<int> jointA, jointB;
  for (const jointmesh::IntersectionLine& line : r.intersections) {
    if (line.nodes.size() < 2) continue;  // as FillIntersections
    jointA.push_back(line.jointIdA);
    jointB.push_back(line.jointIdB);
  }
  jointmesh_vtk::AddJointProperties(properties, jointA, "A", out.intersections->GetCellData(), clashes);
  jointmesh_vtk::AddJointProperties(properties, jointB, "B", out.intersections->GetCellData(), clashes);
  return clashes;
}

/// The names of the arrays the mesher writes itself on any output (input arrays of these names
/// are not carried; JointId and SetId are read as the joints' ids).
const std::vector<std::string>& OwnArrayNames() {
  static const std::vector<std::string> own = {names::FaceId,         names::Quality,       names::Boundary,
                                               names::OnIntersection, names::JointA,        names::JointB,
                                               names::GlobalNodeIds,  names::GlobalCellIds, names::Kind};
  return own;
}

}  // namespace

vtkJointParticleMesher::vtkJointParticleMesher() {
  this->SetNumberOfOutputPorts(3);
  // One source of defaults: the solver's options.
  const jointmesh::MeshOptions defaults;
  this->Method = static_cast<int>(defaults.method);
  this->ParticleRadius = defaults.particleRadius;
  this->RandomSeed = static_cast<int>(defaults.randomSeed);
  this->MaximumNumberOfSteps = defaults.maximumNumberOfSteps;
  this->StallSteps = defaults.paper.stallSteps;
  this->ConvergenceOverlap = defaults.convergenceOverlap;
  this->TractionFactor = defaults.paper.tractionFactor;
  this->NumberOfThreads = defaults.numberOfThreads;
  this->MaximumNumberOfNodes = defaults.maximumNumberOfNodes;
  this->RemoveSmallFaces = defaults.paper.removeSmallFaces;
  this->FaithfulPaper = defaults.paper.faithfulPaper;
  const jointmesh::SizeFieldOptions& field = defaults.sizeField;
  this->SizeFieldMode = static_cast<int>(field.mode);
  this->ElementsAcross = field.elementsAcross;
  this->MinimumSize = field.minimumSize;
  this->MaximumSize = field.maximumSize;
  this->IntersectionRefinement = field.intersectionRefinement;
  this->SizeGradation = field.gradation;
  // The geometry properties (DomainBounds, ClipToDomain, SkipBadJoints, PlanarityTolerance) and
  // their defaults (jointmesh::GeometryOptions) are vtkJointNetworkAlgorithm's.
}

vtkJointParticleMesher::~vtkJointParticleMesher() = default;

void vtkJointParticleMesher::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: "
     << (this->Method == PAPER        ? "Paper"
         : this->Method == CONFORMING ? "Conforming"
                                      : "Unknown")
     << "\n";
  os << indent << "ParticleRadius: " << this->ParticleRadius << "\n";
  os << indent << "ParticleRadiusUsed: " << this->ParticleRadiusUsed << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "StallSteps: " << this->StallSteps << "\n";
  os << indent << "ConvergenceOverlap: " << this->ConvergenceOverlap << "\n";
  os << indent << "TractionFactor: " << this->TractionFactor << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MaximumNumberOfNodes: " << this->MaximumNumberOfNodes << "\n";
  os << indent << "RemoveSmallFaces: " << (this->RemoveSmallFaces ? "On" : "Off") << "\n";
  os << indent << "FaithfulPaper: " << (this->FaithfulPaper ? "On" : "Off") << "\n";
  os << indent << "SizeFieldMode: " << this->SizeFieldMode << "\n";
  os << indent << "ElementsAcross: " << this->ElementsAcross << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "SizeArrayName: " << this->SizeArrayName << "\n";
  os << indent << "IntersectionRefinement: " << this->IntersectionRefinement << "\n";
  os << indent << "SizeGradation: " << this->SizeGradation << "\n";
}

int vtkJointParticleMesher::FillOutputPortInformation(int port, vtkInformation* info) {
  if (port > 2) return 0;
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

jointmesh::MeshOptions vtkJointParticleMesher::MeshOptionsFromProperties() {
  jointmesh::MeshOptions options;
  options.method = static_cast<jointmesh::Method>(this->Method);
  options.particleRadius = this->ParticleRadius;
  options.randomSeed = static_cast<std::uint32_t>(this->RandomSeed);
  options.maximumNumberOfSteps = this->MaximumNumberOfSteps;
  options.paper.stallSteps = this->StallSteps;
  options.convergenceOverlap = this->ConvergenceOverlap;
  options.paper.tractionFactor = this->TractionFactor;
  options.numberOfThreads = this->NumberOfThreads;
  options.maximumNumberOfNodes = this->MaximumNumberOfNodes;
  options.geometry = this->GeometryOptionsFromProperties();
  options.paper.removeSmallFaces = this->RemoveSmallFaces;
  options.paper.faithfulPaper = this->FaithfulPaper;
  options.sizeField.mode = static_cast<jointmesh::SizeFieldMode>(this->SizeFieldMode);
  options.sizeField.elementsAcross = this->ElementsAcross;
  options.sizeField.minimumSize = this->MinimumSize;
  options.sizeField.maximumSize = this->MaximumSize;
  options.sizeField.intersectionRefinement = this->IntersectionRefinement;
  options.sizeField.gradation = this->SizeGradation;
  return options;
}

void vtkJointParticleMesher::WarnAboutIgnoredProperties(const jointmesh::JointNetwork& network,
                                                        const jointmesh::MeshOptions& options) {
  if (this->ClipToDomain && !options.geometry.domain && !network.domain) {
    vtkWarningMacro(
        "ClipToDomain is on but neither DomainBounds nor the input's DomainBounds "
        "field array gives a domain: the joints are not clipped.");
  }
  if (this->RemoveSmallFaces && this->Method == CONFORMING) {
    vtkWarningMacro(
        "RemoveSmallFaces applies to the Paper method only: the Conforming method keeps "
        "every joint and reports its small features (NumberOfSmallFeatures).");
  }
  if (this->FaithfulPaper && this->Method == CONFORMING) {
    vtkWarningMacro("FaithfulPaper applies to the Paper method only: ignored for Conforming.");
  }
}

bool vtkJointParticleMesher::RunSolver(const jointmesh::JointNetwork& network,
                                       const jointmesh::MeshOptions& options, jointmesh::MeshResult& result) {
  // The solver may call back from its worker threads: only the calling thread touches the
  // pipeline's progress; every thread may read the abort flag.
  const std::thread::id caller = std::this_thread::get_id();
  auto progress = [this, caller](double fraction, double) {
    if (std::this_thread::get_id() == caller) this->UpdateProgress(std::clamp(fraction, 0.0, 1.0));
    return !this->GetAbortExecute();
  };
  try {
    result = jointmesh::MeshNetwork(network, options, progress);
  } catch (const jointmesh::JointMeshError& e) {
    std::string text = e.what();
    if (!e.Diagnostics.empty() && text.find(e.Diagnostics.front().message) == std::string::npos) {
      text += "\n" + jointmesh_vtk::JoinMessages(e.Diagnostics);
    }
    vtkErrorMacro("Cannot mesh the network: " << text);
    return false;
  } catch (const std::exception& e) {
    vtkErrorMacro("Internal error of the solver: " << e.what());
    return false;
  }
  return true;
}

void vtkJointParticleMesher::WarnAboutRun(const std::vector<int>& skipped,
                                          const jointmesh::MeshOptions& options,
                                          const jointmesh::MeshResult& result) {
  if (!skipped.empty()) {
    vtkWarningMacro("Skipped " << skipped.size() << " bad joint(s): " << JoinIds(skipped) << "\n"
                               << jointmesh_vtk::JoinMessages(result.report.diagnostics));
  }
  if (!result.report.removedJoints.empty()) {
    std::string list;
    for (const auto& d : result.report.removedJoints)
      list += "\n  joint " + std::to_string(d.jointId) + ": " + d.why;
    vtkWarningMacro("Removed " << result.report.removedJoints.size() << " joint(s) by a rule:" << list);
  }
  if (!result.report.removedFaces.empty()) {
    vtkWarningMacro("Removed " << result.report.removedFaces.size()
                               << " small face(s) (RemoveSmallFaces is on).");
  }
  // CONFORMING runs its fixed steps (its fixed 1D nodes keep some overlap): only an abort is
  // worth a warning; the paper's method, which must converge, also warns when it did not.
  const bool paperUnconverged =
      this->Method == PAPER && !result.report.converged && options.maximumNumberOfSteps > 0;
  if (result.report.aborted || paperUnconverged) {
    vtkWarningMacro("Relaxation: " << DescribeRelaxation(result.report, options) << ".");
  }
}

int vtkJointParticleMesher::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector) {
  vtkPolyData* localInput = vtkPolyData::GetData(inputVector[0], 0);
  const Outputs out = GetOutputs(outputVector);
  this->ParticleRadiusUsed = 0.0;
  if (!localInput || !out.mesh || !out.nodes || !out.intersections) {
    vtkErrorMacro("Missing input or output poly data.");
    return 0;
  }
  jointmesh_vtk::OptionChecks checks;
  checks.Enumeration("Method", this->Method, {"Paper", "Conforming"})
      .Number("ConvergenceOverlap", this->ConvergenceOverlap, 0.001, 1.0)
      .Number("TractionFactor", this->TractionFactor, 0.0, 0.2)
      .Integer("MaximumNumberOfSteps", this->MaximumNumberOfSteps, 0, VTK_INT_MAX)
      .Integer("StallSteps", this->StallSteps, 0, VTK_INT_MAX)
      .Integer("NumberOfThreads", this->NumberOfThreads, 0, 1024)
      .Integer("RandomSeed", this->RandomSeed, 0, VTK_INT_MAX)
      .Enumeration("SizeFieldMode", this->SizeFieldMode, {"Uniform", "By Joint Size", "From Array"})
      .Number("ElementsAcross", this->ElementsAcross, 0.0, VTK_DOUBLE_MAX)
      .Number("MinimumSize", this->MinimumSize, 0.0, VTK_DOUBLE_MAX)
      .Number("MaximumSize", this->MaximumSize, 0.0, VTK_DOUBLE_MAX)
      .Number("IntersectionRefinement", this->IntersectionRefinement, 1.0, VTK_DOUBLE_MAX)
      .Number("SizeGradation", this->SizeGradation, 0.0, VTK_DOUBLE_MAX);
  if (!this->CheckProperties(checks, "meshed")) return 0;
  if (!(this->ParticleRadius >= 0.0) || !std::isfinite(this->ParticleRadius)) {
    vtkErrorMacro("ParticleRadius is " << this->ParticleRadius
                                       << ": give a radius above 0, or 0 for the automatic radius "
                                          "(D_max / 60). Nothing is meshed.");
    return 0;
  }

  // Issue 15: every rank gets every joint and meshes its share (Conforming: joints balanced by
  // weight; Paper: a spatial partition, relaxed with a halo of the neighbouring ranks' particles).
  vtkSmartPointer<vtkPolyData> input = jointmesh_vtk::GatherToAll(localInput);
  if (input->GetNumberOfCells() == 0) {
    return 1;  // empty outputs
  }

  if (!this->CheckArrays(input, "meshed")) return 0;
  jointmesh_vtk::InputJoints joints = jointmesh_vtk::ReadJoints(input);
  if (!this->ReportCellsThatAreNotJoints(jointmesh_vtk::JoinMessages(joints.errors), "mesh")) {
    return 0;
  }

  jointmesh_vtk::JointProperties properties;
  std::string propertyError;
  if (!jointmesh_vtk::CollectJointProperties(input, OwnArrayNames(), properties, propertyError)) {
    vtkErrorMacro(<< propertyError << ". Nothing is meshed.");
    return 0;
  }

  jointmesh::MeshOptions options = this->MeshOptionsFromProperties();
  if (this->SizeFieldMode == FROM_ARRAY) {
    std::string sizeError;
    if (!jointmesh_vtk::JointSizesFromArray(input, this->SizeArrayName, properties.cellOfJoint,
                                            joints.network, options.sizeField.jointSizes, sizeError)) {
      vtkErrorMacro(<< sizeError << ". Nothing is meshed.");
      return 0;
    }
  }
  options.distributed = jointmesh_vtk::ControllerExchange();
  this->WarnAboutIgnoredProperties(joints.network, options);
  jointmesh::MeshResult result;
  if (!this->RunSolver(joints.network, options, result)) return 0;

  const std::vector<int> skipped = SkippedJointIds(joints.badJointIds, result);
  this->WarnAboutRun(skipped, options, result);
  // The network's field data (SetNames, NetworkFormat, ...) on every output; the run
  // report, written after, replaces an input array of the same name.
  for (vtkPolyData* pd : {out.mesh, out.nodes, out.intersections}) {
    jointmesh_vtk::PassFieldData(input->GetFieldData(), pd->GetFieldData());
  }
  WriteOutputs(result, options, skipped, out);
  std::vector<std::string> notCarried = properties.shadowed;
  for (const auto& name : CarryJointProperties(result, properties, out)) notCarried.push_back(name);
  for (const auto& name : notCarried) {
    vtkWarningMacro("The input cell array \"" << name
                                              << "\" is not carried to the outputs: the mesher writes an "
                                                 "array of that name itself.");
  }
  this->ParticleRadiusUsed = result.report.radius;
  this->UpdateProgress(1.0);
  return 1;
}
