// SPDX-License-Identifier: GPL-3.0-or-later
// Per-joint properties through the mesher (both methods) and the splitter: every input cell
// array reaches every triangle, node and intersection of its joint with its exact values and
// type; field data pass through; a property of the wrong length is an error naming it.
#include "FilterTestSupport.h"

#include "vtkJointMeshArrayNames.h"
#include "vtkJointParticleMesher.h"
#include "vtkJointSplitter.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <map>

using jointmesh_test::Contains;
using jointmesh_test::MessageLog;

namespace {

namespace names = vtkJointMeshArrayNames;

/// The values of one joint: Transmissivity (double), Code (3 ints), Label (a string).
struct Values {
  double transmissivity;
  int code[3];
  const char* label;
};

const std::map<int, Values>& Expected() {
  static const std::map<int, Values> v = {{10, {1.5e-6, {1, -2, 3}, "ten"}},
                                          {20, {3.25e-7, {4, 5, 600}, "twenty"}}};
  return v;
}

/// Two crossing squares: joint 20 (x = 1, vertical) first, joint 10 (z = 0) second, so that the
/// values must be found by JointId, not by cell order. Their intersection is x = 1, z = 0.
vtkSmartPointer<vtkPolyData> TwoJoints() {
  jointmesh_test::Network n;
  n.Add(n.polys, {n.Point(1, 0, -1), n.Point(1, 2, -1), n.Point(1, 2, 1), n.Point(1, 0, 1)});
  n.Add(n.polys, n.Square(0, 0, 0, 2));
  auto pd = n.Build(false);
  vtkNew<vtkIntArray> ids;
  ids->SetName(names::JointId);
  vtkNew<vtkIntArray> sets;
  sets->SetName(names::SetId);
  vtkNew<vtkDoubleArray> t;
  t->SetName("Transmissivity");
  vtkNew<vtkIntArray> code;
  code->SetName("Code");
  code->SetNumberOfComponents(3);
  vtkNew<vtkStringArray> label;
  label->SetName("Label");
  for (int id : {20, 10}) {
    const Values& v = Expected().at(id);
    ids->InsertNextValue(id);
    sets->InsertNextValue(id / 10);
    t->InsertNextValue(v.transmissivity);
    code->InsertNextTypedTuple(v.code);
    label->InsertNextValue(v.label);
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ids, sets, t, code, label}) {
    pd->GetCellData()->AddArray(a);
  }
  vtkNew<vtkStringArray> setNames;
  setNames->SetName(names::SetNames);
  setNames->InsertNextValue("first");
  setNames->InsertNextValue("second");
  pd->GetFieldData()->AddArray(setNames);
  return pd;
}

/// Every tuple of `attributes` has the values of the joint `jointIds` names, with `suffix`;
/// returns the number of tuples checked.
vtkIdType CheckValues(vtkDataSetAttributes* attributes, const char* idName, const std::string& suffix) {
  auto* ids = vtkIntArray::SafeDownCast(attributes->GetArray(idName));
  auto* t = vtkDoubleArray::SafeDownCast(attributes->GetArray(("Transmissivity" + suffix).c_str()));
  auto* code = vtkIntArray::SafeDownCast(attributes->GetArray(("Code" + suffix).c_str()));
  auto* label = vtkStringArray::SafeDownCast(attributes->GetAbstractArray(("Label" + suffix).c_str()));
  EXPECT_TRUE(ids && t && code && label) << "arrays missing or of another type, suffix '" << suffix << "'";
  if (!ids || !t || !code || !label) return 0;
  EXPECT_EQ(code->GetNumberOfComponents(), 3);
  const vtkIdType n = ids->GetNumberOfTuples();
  EXPECT_EQ(t->GetNumberOfTuples(), n);
  EXPECT_EQ(code->GetNumberOfTuples(), n);
  EXPECT_EQ(label->GetNumberOfValues(), n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto it = Expected().find(ids->GetValue(i));
    EXPECT_NE(it, Expected().end()) << "joint id " << ids->GetValue(i);
    if (it == Expected().end()) continue;
    EXPECT_EQ(t->GetValue(i), it->second.transmissivity) << "tuple " << i;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(code->GetTypedComponent(i, c), it->second.code[c]) << "tuple " << i;
    EXPECT_EQ(label->GetValue(i), it->second.label) << "tuple " << i;
  }
  return n;
}

void CheckSetNames(vtkPolyData* pd) {
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(names::SetNames));
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->GetNumberOfValues(), 2);
  EXPECT_EQ(a->GetValue(1), "second");
}

void CheckMesher(int method) {
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(TwoJoints());
  f->SetMethod(method);
  f->SetParticleRadius(0.2);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  vtkPolyData* nodes = f->GetOutput(1);
  vtkPolyData* lines = f->GetOutput(2);
  EXPECT_GT(CheckValues(mesh->GetCellData(), names::JointId, ""), 20);
  EXPECT_EQ(CheckValues(nodes->GetPointData(), names::JointId, ""), nodes->GetNumberOfPoints());
  // Both joints' triangles are there, and each of its own values.
  auto* tri = vtkIntArray::SafeDownCast(mesh->GetCellData()->GetArray(names::JointId));
  ASSERT_NE(tri, nullptr);
  EXPECT_EQ(tri->GetValueRange()[0], 10);
  EXPECT_EQ(tri->GetValueRange()[1], 20);
  // Not duplicated: the mesher's own arrays once (with GlobalCellIds, issue 15), JointId from the ids.
  EXPECT_EQ(mesh->GetCellData()->GetNumberOfArrays(), 4 + 3 + 1);
  for (vtkPolyData* pd : {mesh, nodes, lines}) CheckSetNames(pd);
  if (method == vtkJointParticleMesher::CONFORMING) {
    // A shared node has the lowest joint's id, so joint 10's values.
    auto* on = vtkUnsignedCharArray::SafeDownCast(nodes->GetPointData()->GetArray(names::OnIntersection));
    auto* nodeJoint = vtkIntArray::SafeDownCast(nodes->GetPointData()->GetArray(names::JointId));
    auto* nodeT = vtkDoubleArray::SafeDownCast(nodes->GetPointData()->GetArray("Transmissivity"));
    ASSERT_TRUE(on && nodeJoint && nodeT);
    int shared = 0;
    for (vtkIdType i = 0; i < nodes->GetNumberOfPoints(); ++i) {
      if (!on->GetValue(i)) continue;
      ++shared;
      EXPECT_EQ(nodeJoint->GetValue(i), 10);
      EXPECT_EQ(nodeT->GetValue(i), 1.5e-6);
    }
    EXPECT_GT(shared, 2);
    EXPECT_GE(lines->GetNumberOfCells(), 1);
    EXPECT_EQ(CheckValues(lines->GetCellData(), names::JointA, "A"), lines->GetNumberOfCells());
    EXPECT_EQ(CheckValues(lines->GetCellData(), names::JointB, "B"), lines->GetNumberOfCells());
  } else {
    EXPECT_EQ(lines->GetNumberOfCells(), 0);
  }
}

}  // namespace

TEST(FilterProperties, ConformingCarriesEveryJointArray) { CheckMesher(vtkJointParticleMesher::CONFORMING); }

TEST(FilterProperties, PaperCarriesEveryJointArray) { CheckMesher(vtkJointParticleMesher::PAPER); }

TEST(FilterProperties, SplitterCarriesEveryJointArray) {
  vtkNew<vtkJointSplitter> s;
  s->SetInputData(TwoJoints());
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(s, log), 1) << log->AllErrors();
  vtkPolyData* faces = s->GetOutput(0);
  vtkPolyData* segments = s->GetOutput(1);
  EXPECT_EQ(CheckValues(faces->GetCellData(), names::JointId, ""), faces->GetNumberOfCells());
  EXPECT_GE(faces->GetNumberOfCells(), 3);  // at least one square split in two
  auto* faceJoint = vtkIntArray::SafeDownCast(faces->GetCellData()->GetArray(names::JointId));
  ASSERT_NE(faceJoint, nullptr);
  EXPECT_EQ(faceJoint->GetValueRange()[0], 10);
  EXPECT_EQ(faceJoint->GetValueRange()[1], 20);
  EXPECT_GE(segments->GetNumberOfCells(), 1);
  EXPECT_EQ(CheckValues(segments->GetCellData(), names::JointA, "A"), segments->GetNumberOfCells());
  EXPECT_EQ(CheckValues(segments->GetCellData(), names::JointB, "B"), segments->GetNumberOfCells());
  CheckSetNames(faces);
  CheckSetNames(segments);
}

TEST(FilterProperties, WrongLengthIsAnErrorNamingTheArray) {
  auto pd = TwoJoints();
  vtkNew<vtkDoubleArray> bad;
  bad->SetName("Storativity");
  bad->InsertNextValue(1.0);  // one value for two joints
  pd->GetCellData()->AddArray(bad);
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(pd);
  f->SetParticleRadius(0.2);
  vtkNew<MessageLog> log;
  EXPECT_EQ(jointmesh_test::Run(f, log), 0);
  EXPECT_TRUE(Contains(log->AllErrors(), "\"Storativity\" has 1 tuples for 2 cells")) << log->AllErrors();

  vtkNew<vtkJointSplitter> s;
  s->SetInputData(pd);
  vtkNew<MessageLog> splitLog;
  EXPECT_EQ(jointmesh_test::Run(s, splitLog), 0);
  EXPECT_TRUE(Contains(splitLog->AllErrors(), "Storativity")) << splitLog->AllErrors();
}

TEST(FilterProperties, AnArrayNamedLikeTheMeshersOwnIsNamedInAWarning) {
  auto pd = TwoJoints();
  vtkNew<vtkDoubleArray> quality;
  quality->SetName(names::Quality);
  quality->InsertNextValue(-1.0);
  quality->InsertNextValue(-1.0);
  pd->GetCellData()->AddArray(quality);
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(pd);
  f->SetParticleRadius(0.2);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  EXPECT_TRUE(Contains(log->AllWarnings(), "\"Quality\" is not carried")) << log->AllWarnings();
  auto* q = f->GetOutput(0)->GetCellData()->GetArray(names::Quality);
  ASSERT_NE(q, nullptr);
  EXPECT_GT(q->GetRange()[0], 0.0);  // the mesher's own quality
}
