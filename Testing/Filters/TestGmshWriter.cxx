// SPDX-License-Identifier: GPL-3.0-or-later
// vtkJointGmshWriter without ParaView: a hand-made Mesh is written as jointmesh::WriteGmsh writes
// the same MeshResult (the intersection found again from the shared edge), and bad input is an
// error naming what is wrong, with no file written.
#include "FilterTestSupport.h"

#include "vtkJointGmshWriter.h"
#include "vtkJointMeshArrayNames.h"

#include "jointmesh/outputs/WriteGmsh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using jointmesh_test::Contains;
using jointmesh_test::MessageLog;
using jointmesh_test::TwoTriangleMesh;

namespace {

namespace names = vtkJointMeshArrayNames;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Written {
  unsigned long errorCode = 0;
  vtkNew<MessageLog> log;
};

void Write(vtkPolyData* input, const std::string& path, Written& out, bool bySet = false) {
  std::remove(path.c_str());
  std::remove((path + ".csv").c_str());
  vtkNew<vtkJointGmshWriter> writer;
  writer->SetInputData(input);
  if (!path.empty()) writer->SetFileName(path.c_str());
  writer->SetGroupBySet(bySet);
  writer->AddObserver(vtkCommand::ErrorEvent, out.log);
  writer->Write();
  out.errorCode = writer->GetErrorCode();
}

}  // namespace

TEST(GmshWriter, WritesWhatTheSolverWrites) {
  jointmesh::MeshResult mesh;
  mesh.nodes = {jointmesh::Vec3(0, 0, 0), jointmesh::Vec3(1, 0, 0), jointmesh::Vec3(0, 0.5, 0),
                jointmesh::Vec3(0, 0, 1)};
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}};
  mesh.triangleJointId = {7, 4};
  mesh.triangleSetId = {1, 2};
  mesh.intersections = {jointmesh::IntersectionLine{4, 7, {0, 1}}};
  for (const bool bySet : {false, true}) {
    jointmesh::GmshOptions options;
    if (bySet) options.grouping = jointmesh::GmshOptions::Grouping::Set;
    std::ostringstream expected, expectedCsv;
    jointmesh::WriteGmsh(mesh, options, expected);
    jointmesh::WriteGmshGroupsCsv(mesh, options, expectedCsv);
    Written out;
    const std::string path = "TestGmshWriter.msh";
    Write(TwoTriangleMesh(), path, out, bySet);
    EXPECT_EQ(out.errorCode, 0u);
    EXPECT_TRUE(out.log->errors.empty());
    EXPECT_EQ(Slurp(path), expected.str());
    EXPECT_EQ(Slurp(path + ".csv"), expectedCsv.str());
  }
}

TEST(GmshWriter, BadInputIsAnErrorAndWritesNothing) {
  const std::string path = "TestGmshWriterBad.msh";
  {
    Written out;
    Write(TwoTriangleMesh(false), path, out);
    EXPECT_NE(out.errorCode, 0u);
    ASSERT_EQ(out.log->errors.size(), 1u);
    EXPECT_TRUE(Contains(out.log->errors[0], "SetId")) << out.log->errors[0];
    EXPECT_FALSE(std::ifstream(path).good());
  }
  {
    Written out;
    Write(TwoTriangleMesh(true, true), path, out);
    ASSERT_EQ(out.log->errors.size(), 1u);
    EXPECT_TRUE(Contains(out.log->errors[0], "cell 2 is not a triangle")) << out.log->errors[0];
    EXPECT_FALSE(std::ifstream(path).good());
  }
  {
    Written out;
    Write(TwoTriangleMesh(), "", out);
    ASSERT_EQ(out.log->errors.size(), 1u);
    EXPECT_TRUE(Contains(out.log->errors[0], "FileName")) << out.log->errors[0];
  }
}
