// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 17: the mesher's field data accounts for every input joint: MeshedJointIds,
// SkippedJointIds with SkippedJointReasons (a negative id too, never a meshed joint: of two
// identical joints the later one), RemovedJointIds with RemovedJointRules (a joint wholly
// outside the domain box: ClipToDomain), and a warning lists each removed joint.
#include "FilterTestSupport.h"
#include "vtkJointParticleMesher.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

using jointmesh_test::Contains;
using jointmesh_test::MessageLog;
using jointmesh_test::Network;

namespace {

std::vector<int> Ids(vtkPolyData* pd, const char* name) {
  std::vector<int> v;
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  if (a)
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) v.push_back(static_cast<int>(a->GetTuple1(i)));
  return v;
}

std::vector<std::string> Strings(vtkPolyData* pd, const char* name) {
  std::vector<std::string> v;
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
  if (a)
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) v.push_back(a->GetValue(i));
  return v;
}

TEST(FilterAccounting, EveryJointInOneListWithItsReasonOrRule) {
  Network n;
  Network::Add(n.polys, n.Square(0, 0, 0, 2));  // id 5: meshed
  Network::Add(n.polys, n.Square(0, 0, 0, 2));  // id 6: identical to 5, skipped (coplanar overlap)
  Network::Add(n.polys, n.Square(0, 0, 9, 2));  // id 7: above the domain box, removed
  Network::Add(n.polys, {n.Point(0, 0, 1), n.Point(1, 1, 1), n.Point(2, 2, 1)});  // id -3: collinear
  n.jointIds = {5, 6, 7, -3};
  vtkNew<vtkJointParticleMesher> f;
  f->SetInputData(n.Build());
  f->SetSkipBadJoints(true);
  f->SetParticleRadius(0.25);
  f->SetClipToDomain(true);
  f->SetDomainBounds(-1, 3, -1, 3, -1, 3);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  EXPECT_EQ(Ids(mesh, "MeshedJointIds"), (std::vector<int>{5}));
  EXPECT_EQ(Ids(mesh, "SkippedJointIds"), (std::vector<int>{-3, 6}));
  const std::vector<std::string> reasons = Strings(mesh, "SkippedJointReasons");
  ASSERT_EQ(reasons.size(), 2u);
  EXPECT_TRUE(Contains(reasons[0], "zero area")) << reasons[0];
  EXPECT_EQ(Ids(mesh, "RemovedJointIds"), (std::vector<int>{7}));
  const std::vector<std::string> rules = Strings(mesh, "RemovedJointRules");
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_EQ(rules[0].rfind("ClipToDomain: ", 0), 0u) << rules[0];
  EXPECT_TRUE(Contains(log->AllWarnings(), "Removed 1 joint(s) by a rule:\n  joint 7: ClipToDomain"))
      << log->AllWarnings();
}

}  // namespace
