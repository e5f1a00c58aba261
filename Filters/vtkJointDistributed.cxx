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
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numeric>
#include <string>
#include <utility>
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

// The run report's times, and the name of their per-rank array.
const std::pair<const char*, const char*> kTimes[] = {
    {names::SecondsGeometry, names::RankSecondsGeometry},
    {names::SecondsSeed, names::RankSecondsSeed},
    {names::SecondsRelax, names::RankSecondsRelax},
    {names::SecondsTriangulate, names::RankSecondsTriangulate},
    {names::SecondsTotal, names::RankSecondsTotal}};

// The figures reduced over ranks by their minimum, maximum and sum, each also kept as this rank's
// own under Rank<name>.
const char* const kMinimumFigures[] = {names::QualityMinimum, names::MinimumAngle};
const char* const kMaximumFigures[] = {names::NumberOfSteps, names::MaximumOverlap};
// NumberOfIntersectionNodes stays last: ReduceFigures replaces it by the owned nodes.
const char* const kSumFigures[] = {names::TrianglesUnder20Degrees,     names::TrianglesUnder10Degrees,
                                   names::TrianglesUnder25Degrees,     names::TrianglesUnder25Explained,
                                   names::TrianglesUnder25Unexplained, names::NumberOfIntersectionLines,
                                   names::NumberOfIntersectionNodes};

double FieldValue(vtkFieldData* fd, const char* name) {
  vtkDataArray* a = fd->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

// `value` under `name`, an int when the array there is one (a count), else a double.
void SetFigure(vtkFieldData* fd, const std::string& name, double value, bool integer) {
  if (integer)
    AddFieldValue(fd, name.c_str(), static_cast<int>(value));
  else
    AddFieldValue(fd, name.c_str(), value);
}

bool IsInteger(vtkFieldData* fd, const char* name) { return vtkIntArray::SafeDownCast(fd->GetArray(name)); }

// The 1st percentile of the whole network's radius ratios by nearest rank, exactly as one rank
// computes it (sorted position ceil(0.01 T) - 1 of T triangles): every rank contributes its
// ceil(0.01 T) smallest values (the global ones are among them), all-gathered.
double GlobalP01(const std::vector<double>& quality, std::size_t triangles, vtkMultiProcessController* c) {
  if (triangles == 0) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(0.01 * static_cast<double>(triangles)));
  std::vector<double> low(quality);
  const std::size_t mine = std::min(k, low.size());
  std::partial_sort(low.begin(), low.begin() + static_cast<std::ptrdiff_t>(mine), low.end());
  low.resize(mine);
  const int ranks = c->GetNumberOfProcesses();
  const auto n = static_cast<vtkIdType>(mine);
  std::vector<vtkIdType> counts(static_cast<std::size_t>(ranks)), offsets(counts.size(), 0);
  c->AllGather(&n, counts.data(), 1);
  for (std::size_t i = 1; i < counts.size(); ++i) offsets[i] = offsets[i - 1] + counts[i - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  const double dummy = 0.0;
  c->AllGatherV(low.empty() ? &dummy : low.data(), all.empty() ? nullptr : all.data(), n, counts.data(),
                offsets.data());
  std::sort(all.begin(), all.end());
  return all.empty() ? 0.0 : all[std::min(k, all.size()) - 1];
}

// Collective: the report's quality, intersection and diagnostic figures of the whole network on
// every rank (this rank's own kept under Rank<name>): minimum and maximum exactly, counts summed
// (an intersection node once, by its owner), the mean from the summed radius ratios, the 1st
// percentile exactly (GlobalP01). NumberOfSmallFeatures needs nothing: the 1D discretisation,
// where small features are found, is the same on every rank.
void ReduceFigures(const jointmesh::MeshResult& r, vtkMultiProcessController* c, std::size_t triangles,
                   vtkFieldData* fd) {
  const bool empty = r.triangles.empty();
  std::vector<double> mins, maxs, sums;
  for (const char* name : kMinimumFigures) mins.push_back(empty ? VTK_DOUBLE_MAX : FieldValue(fd, name));
  for (const char* name : kMaximumFigures) maxs.push_back(FieldValue(fd, name));
  for (const char* name : kSumFigures) sums.push_back(FieldValue(fd, name));
  // The intersection nodes this rank owns (the piece's figure counts the ghost copies too).
  double ownedOnIntersection = 0.0;
  // (The Paper method marks no intersection node: nodeOnIntersection is empty.)
  for (std::size_t i = 0; i < r.nodeOnIntersection.size() && i < r.nodes.size(); ++i)
    if (r.nodeOnIntersection[i] == 1 &&
        (r.nodeOwnerRank.size() != r.nodes.size() || r.nodeOwnerRank[i] == c->GetLocalProcessId()))
      ownedOnIntersection += 1.0;
  sums.back() = ownedOnIntersection;
  sums.push_back(std::accumulate(r.triangleQuality.begin(), r.triangleQuality.end(), 0.0));
  std::vector<double> minAll(mins.size()), maxAll(maxs.size()), sumAll(sums.size());
  c->AllReduce(mins.data(), minAll.data(), static_cast<vtkIdType>(mins.size()), vtkCommunicator::MIN_OP);
  c->AllReduce(maxs.data(), maxAll.data(), static_cast<vtkIdType>(maxs.size()), vtkCommunicator::MAX_OP);
  c->AllReduce(sums.data(), sumAll.data(), static_cast<vtkIdType>(sums.size()), vtkCommunicator::SUM_OP);
  const double p01 = GlobalP01(r.triangleQuality, triangles, c);
  const auto keep = [&](const char* name) {
    SetFigure(fd, std::string("Rank") + name, FieldValue(fd, name), IsInteger(fd, name));
  };
  for (const char* name : {names::QualityMean, names::QualityP01}) keep(name);
  for (std::size_t i = 0; i < mins.size(); ++i) {
    keep(kMinimumFigures[i]);
    SetFigure(fd, kMinimumFigures[i], triangles > 0 ? minAll[i] : 0.0, IsInteger(fd, kMinimumFigures[i]));
  }
  for (std::size_t i = 0; i < maxs.size(); ++i) {
    keep(kMaximumFigures[i]);
    SetFigure(fd, kMaximumFigures[i], maxAll[i], IsInteger(fd, kMaximumFigures[i]));
  }
  for (std::size_t i = 0; i < std::size(kSumFigures); ++i) {
    keep(kSumFigures[i]);
    SetFigure(fd, kSumFigures[i], sumAll[i], IsInteger(fd, kSumFigures[i]));
  }
  AddFieldValue(fd, names::QualityMean, triangles > 0 ? sumAll.back() / static_cast<double>(triangles) : 0.0);
  AddFieldValue(fd, names::QualityP01, p01);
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
  // Test hook (Python.MPIConforming.FailureOnOneRank): the joint of this id fails on its owner.
  if (const char* fail = std::getenv("JOINTMESH_FAIL_JOINT_FOR_TESTING"))
    ex.failJointIdForTesting = std::atoi(fail);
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

GlobalIdArrays TakeGlobalIds(jointmesh::MeshResult& r, int rank) {
  const std::size_t n = r.nodes.size();
  GlobalIdArrays ids;
  // Each solver array released once converted: at most one of them twice in memory.
  ids.nodeIds = Ids(names::GlobalNodeIds, r.nodeGlobalId, n);
  std::vector<std::int64_t>().swap(r.nodeGlobalId);
  ids.ghosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
  ids.ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ids.ghosts->SetNumberOfValues(static_cast<vtkIdType>(n));
  const bool owned = r.nodeOwnerRank.size() == n;
  for (std::size_t i = 0; i < n; ++i)
    ids.ghosts->SetValue(static_cast<vtkIdType>(i),
                         owned && r.nodeOwnerRank[i] != rank ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  std::vector<int>().swap(r.nodeOwnerRank);
  ids.cellIds = Ids(names::GlobalCellIds, r.triangleGlobalId, r.triangles.size());
  std::vector<std::int64_t>().swap(r.triangleGlobalId);
  return ids;
}

void AttachGlobalIds(const GlobalIdArrays& ids, vtkPolyData* mesh, vtkPolyData* nodes) {
  for (vtkPolyData* pd : {mesh, nodes}) {
    pd->GetPointData()->SetGlobalIds(ids.nodeIds);
    pd->GetPointData()->AddArray(ids.ghosts);
  }
  mesh->GetCellData()->SetGlobalIds(ids.cellIds);
}

void AddRankReport(const jointmesh::MeshResult& r, const jointmesh::RankExchange& ex, vtkFieldData* fd) {
  AddFieldValue(fd, names::NumberOfRanks, ex.ranks);
  AddFieldValue(fd, names::Rank, ex.rank);
  const std::size_t triangles = r.globalTriangles > 0 ? r.globalTriangles : r.triangles.size();
  AddFieldValue(fd, names::NumberOfTriangles, static_cast<int>(triangles));
  AddFieldValue(fd, names::RankNumberOfParticles, static_cast<int>(r.nodes.size()));
  AddFieldValue(fd, names::RankNumberOfTriangles, static_cast<int>(r.triangles.size()));
  vtkMultiProcessController* c = ex.ranks > 1 ? Parallel() : nullptr;
  // The times: one value per rank (this rank's at index Rank), the global figure their maximum.
  for (const auto& [name, rankName] : kTimes) {
    std::vector<double> seconds(static_cast<std::size_t>(ex.ranks), 0.0);
    seconds[static_cast<std::size_t>(ex.rank)] = FieldValue(fd, name);
    if (c) seconds = ex.sumAll(seconds);
    vtkNew<vtkDoubleArray> a;
    a->SetName(rankName);
    for (double s : seconds) a->InsertNextValue(s);
    fd->AddArray(a);
    if (c) AddFieldValue(fd, name, *std::max_element(seconds.begin(), seconds.end()));
  }
  if (c) ReduceFigures(r, c, triangles, fd);
}

}  // namespace jointmesh_vtk
