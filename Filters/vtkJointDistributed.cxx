// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointDistributed.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointNetworkConversion.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <numeric>
#include <vector>

namespace jointmesh_vtk {
namespace names = vtkJointMeshArrayNames;

namespace {

vtkMultiProcessController* Parallel() {
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

vtkSmartPointer<vtkIdTypeArray> Ids(const char* name, const std::vector<std::int64_t>& ids, std::size_t n) {
  auto a = vtkSmartPointer<vtkIdTypeArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i)
    a->SetValue(static_cast<vtkIdType>(i), ids.size() == n ? ids[i] : static_cast<vtkIdType>(i));
  return a;
}

}  // namespace

vtkSmartPointer<vtkPolyData> GatherToAll(vtkPolyData* input) {
  vtkMultiProcessController* controller = Parallel();
  if (!controller) return input;
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(input, pieces);
  vtkNew<vtkAppendPolyData> append;
  int added = 0;
  for (const auto& piece : pieces) {
    auto* pd = vtkPolyData::SafeDownCast(piece);
    if (pd && pd->GetNumberOfCells() > 0) {
      append->AddInputData(pd);
      ++added;
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  if (added == 0) return result;
  append->Update();
  result->ShallowCopy(append->GetOutput());
  // The network's field data (SetNames, DomainBounds, ...) as the first rank that has cells had it.
  for (const auto& piece : pieces) {
    auto* pd = vtkPolyData::SafeDownCast(piece);
    if (pd && pd->GetNumberOfCells() > 0) {
      result->GetFieldData()->ShallowCopy(pd->GetFieldData());
      break;
    }
  }
  return result;
}

jointmesh::RankExchange ControllerExchange() {
  jointmesh::RankExchange ex;
  vtkMultiProcessController* c = Parallel();
  if (!c) return ex;
  ex.rank = c->GetLocalProcessId();
  ex.ranks = c->GetNumberOfProcesses();
  const int ranks = ex.ranks;
  ex.allGather = [c, ranks](const std::vector<int>& v) {
    const int n = static_cast<int>(v.size());
    std::vector<int> lengths(static_cast<std::size_t>(ranks));
    c->AllGather(&n, lengths.data(), 1);
    std::vector<vtkIdType> counts(lengths.begin(), lengths.end()), offsets(counts.size(), 0);
    for (std::size_t k = 1; k < counts.size(); ++k) offsets[k] = offsets[k - 1] + counts[k - 1];
    std::vector<int> all(
        static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), vtkIdType{0})));
    const int dummy = 0;
    c->AllGatherV(v.empty() ? &dummy : v.data(), all.empty() ? nullptr : all.data(), n, counts.data(),
                  offsets.data());
    return all;
  };
  ex.sumAll = [c](const std::vector<double>& v) {
    std::vector<double> sum(v.size(), 0.0);
    if (!v.empty())
      c->AllReduce(v.data(), sum.data(), static_cast<vtkIdType>(v.size()), vtkCommunicator::SUM_OP);
    return sum;
  };
  return ex;
}

void AddGlobalIds(const jointmesh::MeshResult& r, int rank, vtkPolyData* mesh, vtkPolyData* nodes) {
  const std::size_t n = r.nodes.size();
  vtkSmartPointer<vtkIdTypeArray> nodeIds = Ids(names::GlobalNodeIds, r.nodeGlobalId, n);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfValues(static_cast<vtkIdType>(n));
  const bool owned = r.nodeOwnerRank.size() == n;
  for (std::size_t i = 0; i < n; ++i)
    ghosts->SetValue(static_cast<vtkIdType>(i),
                     owned && r.nodeOwnerRank[i] != rank ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  for (vtkPolyData* pd : {mesh, nodes}) {
    pd->GetPointData()->SetGlobalIds(nodeIds);
    pd->GetPointData()->AddArray(ghosts);
  }
  mesh->GetCellData()->SetGlobalIds(Ids(names::GlobalCellIds, r.triangleGlobalId, r.triangles.size()));
}

void AddRankReport(const jointmesh::MeshResult& r, const jointmesh::RankExchange& ex, vtkFieldData* fd) {
  AddFieldValue(fd, names::NumberOfRanks, ex.ranks);
  AddFieldValue(fd, names::Rank, ex.rank);
  const std::size_t triangles = r.globalTriangles > 0 ? r.globalTriangles : r.triangles.size();
  AddFieldValue(fd, names::NumberOfTriangles, static_cast<int>(triangles));
  AddFieldValue(fd, names::RankNumberOfParticles, static_cast<int>(r.nodes.size()));
  AddFieldValue(fd, names::RankNumberOfTriangles, static_cast<int>(r.triangles.size()));
  std::vector<double> seconds(static_cast<std::size_t>(ex.ranks), 0.0);
  seconds[static_cast<std::size_t>(ex.rank)] = r.report.secondsTotal;
  if (ex.ranks > 1) seconds = ex.sumAll(seconds);
  vtkNew<vtkDoubleArray> a;
  a->SetName(names::RankSecondsTotal);
  for (double s : seconds) a->InsertNextValue(s);
  fd->AddArray(a);
}

}  // namespace jointmesh_vtk
