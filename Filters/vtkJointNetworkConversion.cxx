// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkJointNetworkConversion.h"

#include "vtkJointMeshArrayNames.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jointmesh_vtk {

namespace names = vtkJointMeshArrayNames;

namespace {

/// A one-component cell array with one value per cell, or null.
vtkDataArray* CellIdArray(vtkPolyData* input, const char* name) {
  vtkDataArray* a = input->GetCellData()->GetArray(name);
  if (a && a->GetNumberOfComponents() == 1 && a->GetNumberOfTuples() == input->GetNumberOfCells()) {
    return a;
  }
  return nullptr;
}

bool CheckIdArray(vtkPolyData* input, const char* name, bool required, std::string& error) {
  vtkAbstractArray* abstract = input->GetCellData()->GetAbstractArray(name);
  std::ostringstream msg;
  msg << "the input cell array " << name;
  if (!abstract) {
    if (!required) return true;
    msg << " is missing";
    error = msg.str();
    return false;
  }
  vtkDataArray* a = vtkDataArray::SafeDownCast(abstract);
  const vtkIdType nCells = input->GetNumberOfCells();
  if (!a) {
    msg << " is a " << abstract->GetClassName() << ", not a numeric array";
  } else if (a->GetNumberOfComponents() != 1) {
    msg << " has " << a->GetNumberOfComponents() << " components: an id array has one";
  } else if (a->GetNumberOfTuples() != nCells) {
    msg << " has " << a->GetNumberOfTuples() << " values for " << nCells << " cells: one per cell";
  } else {
    for (vtkIdType c = 0; c < nCells; ++c) {
      const double v = a->GetComponent(c, 0);
      const char* why = !std::isfinite(v)                    ? "not a finite number"
                        : v != std::floor(v)                 ? "not an integer"
                        : v < VTK_INT_MIN || v > VTK_INT_MAX ? "outside the int range"
                                                             : nullptr;
      if (why) {
        msg << " has " << v << " at cell " << c << ": " << why << " (ids are integers from " << VTK_INT_MIN
            << " to " << VTK_INT_MAX << ")";
        error = msg.str();
        return false;
      }
    }
    return true;
  }
  error = msg.str();
  return false;
}

void ReportNonPolygons(vtkCellArray* cells, vtkIdType firstCell, const char* what, vtkDataArray* ids,
                       InputJoints& out) {
  for (vtkIdType k = 0; k < cells->GetNumberOfCells(); ++k) {
    const vtkIdType cell = firstCell + k;
    const int id = ids ? static_cast<int>(ids->GetTuple1(cell)) : static_cast<int>(cell);
    std::ostringstream msg;
    msg << "input cell " << cell << " is " << what << ", not a polygon (joints must be polygon cells)";
    out.errors.push_back({jointmesh::Severity::Error, id, -1, msg.str()});
    out.badJointIds.push_back(id);
  }
}

}  // namespace

bool CheckInputArrays(vtkPolyData* input, std::string& error, bool idsRequired) {
  if (!CheckIdArray(input, names::JointId, idsRequired, error) ||
      !CheckIdArray(input, names::SetId, idsRequired, error)) {
    return false;
  }
  if (vtkAbstractArray* abstract = input->GetFieldData()->GetAbstractArray(names::DomainBounds)) {
    vtkDataArray* b = vtkDataArray::SafeDownCast(abstract);
    bool ok = b && b->GetNumberOfValues() == 6;
    for (int i = 0; ok && i < 6; ++i)
      ok = std::isfinite(b->GetComponent(i / b->GetNumberOfComponents(), i % b->GetNumberOfComponents()));
    if (!ok) {
      error = std::string("the input field array ") + names::DomainBounds +
              " must be 6 finite numbers (xmin, xmax, ymin, ymax, zmin, zmax)";
      return false;
    }
  }
  return true;
}

InputJoints ReadJoints(vtkPolyData* input) {
  InputJoints out;
  if (!input) return out;
  vtkDataArray* jointIds = CellIdArray(input, names::JointId);
  vtkDataArray* setIds = CellIdArray(input, names::SetId);
  vtkPoints* points = input->GetPoints();
  const vtkIdType numPoints = points ? points->GetNumberOfPoints() : 0;

  // vtkPolyData numbers its cells verts, lines, polys, strips.
  const vtkIdType nVerts = input->GetNumberOfVerts();
  const vtkIdType nLines = input->GetNumberOfLines();
  const vtkIdType nPolys = input->GetNumberOfPolys();
  ReportNonPolygons(input->GetVerts(), 0, "a vertex", jointIds, out);
  ReportNonPolygons(input->GetLines(), nVerts, "a line", jointIds, out);
  ReportNonPolygons(input->GetStrips(), nVerts + nLines + nPolys, "a triangle strip", jointIds, out);

  vtkCellArray* polys = input->GetPolys();
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType k = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++k) {
    const vtkIdType cell = nVerts + nLines + k;
    jointmesh::Joint joint;
    joint.id = jointIds ? static_cast<int>(jointIds->GetTuple1(cell)) : static_cast<int>(cell);
    joint.setId = setIds ? static_cast<int>(setIds->GetTuple1(cell)) : 0;
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    it->GetCurrentCell(npts, pts);
    bool ok = true;
    for (vtkIdType i = 0; i < npts && ok; ++i) {
      if (pts[i] < 0 || pts[i] >= numPoints) {
        std::ostringstream msg;
        msg << "input cell " << cell << " refers to point " << pts[i] << ", which is missing (the input has "
            << numPoints << " points)";
        out.errors.push_back({jointmesh::Severity::Error, joint.id, -1, msg.str()});
        out.badJointIds.push_back(joint.id);
        ok = false;
        break;
      }
      double x[3];
      points->GetPoint(pts[i], x);
      joint.vertices.emplace_back(x[0], x[1], x[2]);
    }
    if (ok) out.network.joints.push_back(std::move(joint));
  }

  // Mesh in the order of the joint ids: the solver's random streams follow the joint order, so
  // this makes the mesh independent of how the input was ordered or distributed over MPI ranks.
  std::stable_sort(out.network.joints.begin(), out.network.joints.end(),
                   [](const jointmesh::Joint& a, const jointmesh::Joint& b) { return a.id < b.id; });

  if (vtkDataArray* b = input->GetFieldData()->GetArray(names::DomainBounds)) {
    if (b->GetNumberOfValues() == 6) {
      const int nc = b->GetNumberOfComponents();
      auto value = [b, nc](int i) { return b->GetComponent(i / nc, i % nc); };
      jointmesh::Box box;
      box.lo = {value(0), value(2), value(4)};
      box.hi = {value(1), value(3), value(5)};
      if (box.IsValid()) out.network.domain = box;
    }
  }
  return out;
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void AddFieldValue(vtkFieldData* fd, const char* name, int value) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void AddFieldValues(vtkFieldData* fd, const char* name, const std::vector<int>& values) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  fd->AddArray(a);
}

vtkSmartPointer<vtkPolyData> GatherToRoot(vtkPolyData* input, bool& isRoot, int& contributingRanks) {
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() <= 1) {
    isRoot = true;
    contributingRanks = input->GetNumberOfCells() > 0 ? 1 : 0;
    return input;
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->Gather(input, pieces, 0);
  isRoot = controller->GetLocalProcessId() == 0;
  contributingRanks = 0;
  auto result = vtkSmartPointer<vtkPolyData>::New();
  if (!isRoot) return result;
  vtkNew<vtkAppendPolyData> append;
  for (const auto& piece : pieces) {
    auto* pd = vtkPolyData::SafeDownCast(piece);
    if (pd && pd->GetNumberOfCells() > 0) {
      append->AddInputData(pd);
      ++contributingRanks;
    }
  }
  if (contributingRanks == 0) return result;
  append->Update();
  result->ShallowCopy(append->GetOutput());
  return result;
}

std::string JoinMessages(const std::vector<jointmesh::Diagnostic>& diagnostics) {
  // Long lists are cut: the first messages name the problem, the count says how big it is.
  constexpr std::size_t kShown = 20;
  std::ostringstream out;
  for (std::size_t i = 0; i < diagnostics.size() && i < kShown; ++i) {
    out << (i ? "\n" : "") << jointmesh::Format(diagnostics[i]);
  }
  if (diagnostics.size() > kShown) out << "\n... and " << diagnostics.size() - kShown << " more";
  return out.str();
}

std::optional<jointmesh::Box> DomainFromBounds(const double bounds[6]) {
  jointmesh::Box box;
  box.lo = {bounds[0], bounds[2], bounds[4]};
  box.hi = {bounds[1], bounds[3], bounds[5]};
  if (!box.IsValid()) return std::nullopt;
  return box;
}

}  // namespace jointmesh_vtk
