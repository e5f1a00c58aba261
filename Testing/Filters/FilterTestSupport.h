// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers of the filter tests: build joint poly data, run a filter, collect its messages.
#pragma once

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace jointmesh_test {

/// Reads a bundled case, JOINTMESH_CASES_DIR/<name>.vtp.
inline vtkSmartPointer<vtkPolyData> ReadCase(const std::string& name) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(JOINTMESH_CASES_DIR) + "/" + name + ".vtp").c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  return pd;
}

/// The first value of a field array of `pd` (a failure and -1 when it is missing).
inline double Field(vtkPolyData* pd, const char* name) {
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : -1;
}

/// The first value of a string field array of `pd` ("" and a failure when it is missing).
inline std::string FieldString(vtkPolyData* pd, const char* name) {
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(a, nullptr) << name << " (a string array)";
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

/// Whether `pd` has the field array `name` (of any type).
inline bool HasField(vtkPolyData* pd, const char* name) {
  return pd->GetFieldData()->GetAbstractArray(name) != nullptr;
}

/// Collects the error and warning messages an object emits (and keeps them off stderr).
class MessageLog : public vtkCommand {
 public:
  static MessageLog* New() { return new MessageLog; }
  void Execute(vtkObject*, unsigned long event, void* data) override {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? errors : warnings).push_back(text);
  }
  std::string AllErrors() const {
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
  }
  std::string AllWarnings() const {
    std::string s;
    for (const auto& e : warnings) s += e + "\n";
    return s;
  }
  std::vector<std::string> errors, warnings;
};

/// Runs `filter` and returns the executive's result (1 success, 0 failure); the filter's and the
/// executive's messages go to `log`.
inline int Run(vtkAlgorithm* filter, MessageLog* log) {
  filter->AddObserver(vtkCommand::ErrorEvent, log);
  filter->AddObserver(vtkCommand::WarningEvent, log);
  vtkNew<MessageLog> executiveLog;  // "returned failure for request ...": not what is tested
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveLog);
  return filter->GetExecutive()->Update();
}

/// Poly data builder: points, then cells of any kind, optional JointId/SetId arrays.
struct Network {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  std::vector<int> jointIds;  // in VTK's cell order: verts, lines, polys, strips

  vtkIdType Point(double x, double y, double z) { return points->InsertNextPoint(x, y, z); }
  /// An axis-aligned square in the plane z = `z`, side `s`, lower corner (x, y).
  std::vector<vtkIdType> Square(double x, double y, double z, double s) {
    return {Point(x, y, z), Point(x + s, y, z), Point(x + s, y + s, z), Point(x, y + s, z)};
  }
  static void Add(vtkCellArray* cells, const std::vector<vtkIdType>& ids) {
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  vtkSmartPointer<vtkPolyData> Build(bool withIds = true) {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    if (points->GetNumberOfPoints() > 0) pd->SetPoints(points);
    pd->SetVerts(verts);
    pd->SetLines(lines);
    pd->SetPolys(polys);
    pd->SetStrips(strips);
    if (withIds && !jointIds.empty()) {
      vtkNew<vtkIntArray> ids;
      ids->SetName("JointId");
      vtkNew<vtkIntArray> sets;
      sets->SetName("SetId");
      for (int id : jointIds) {
        ids->InsertNextValue(id);
        sets->InsertNextValue(id % 3);
      }
      pd->GetCellData()->AddArray(ids);
      pd->GetCellData()->AddArray(sets);
    }
    return pd;
  }
};

/// A hand-made Mesh output: two triangles on joints 7 (set 1) and 4 (set 2) sharing the edge 0-1,
/// points in double precision; `quad` adds a quad cell (JointId 9, SetId 9), which the writers
/// must refuse. The mesh-consuming filters' tests build on it.
inline vtkSmartPointer<vtkPolyData> TwoTriangleMesh(bool withSetId = true, bool quad = false) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {1, 0, 0}, {0, 0.5, 0}, {0, 0, 1}})
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({0, 1, 2});
  polys->InsertNextCell({0, 3, 1});
  if (quad) polys->InsertNextCell({0, 1, 2, 3});
  pd->SetPoints(points);
  pd->SetPolys(polys);
  vtkNew<vtkIntArray> joint, set;
  joint->SetName("JointId");
  set->SetName("SetId");
  for (int v : {7, 4, 9}) joint->InsertNextValue(v);
  for (int v : {1, 2, 9}) set->InsertNextValue(v);
  joint->SetNumberOfTuples(quad ? 3 : 2);
  set->SetNumberOfTuples(quad ? 3 : 2);
  pd->GetCellData()->AddArray(joint);
  if (withSetId) pd->GetCellData()->AddArray(set);
  return pd;
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace jointmesh_test
