// SPDX-License-Identifier: GPL-3.0-or-later
// WriteGmsh and WriteGmshGroupsCsv on a hand-made MeshResult: the exact text, written out by hand
// from the MSH 4.1 description (gmsh reference manual, "MSH file format"). gmsh 4.8 reads this
// file and writes it back identical but for a trailing space on element and entity lines.
#include "jointmesh/outputs/WriteGmsh.h"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>
#include <string>

namespace jointmesh {
namespace {

// Two triangles sharing the edge 0-1 on the x axis: triangle 0 on joint 7 (set 1, plane z = 0),
// triangle 1 on joint 4 (set 2, plane y = 0), and their intersection line 0-1 (given as 7, 4).
MeshResult TwoTriangles() {
  MeshResult mesh;
  mesh.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0.5, 0), Vec3(0, 0, 1)};
  mesh.nodeJointId = {7, 7, 7, 4};
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}};
  mesh.triangleJointId = {7, 4};
  mesh.triangleSetId = {1, 2};
  mesh.intersections = {IntersectionLine{7, 4, {0, 1}}};
  return mesh;
}

std::string Gmsh(const MeshResult& mesh, GmshOptions::Grouping grouping) {
  std::ostringstream out;
  WriteGmsh(mesh, GmshOptions{grouping}, out);
  return out.str();
}

std::string Csv(const MeshResult& mesh, GmshOptions::Grouping grouping) {
  std::ostringstream out;
  WriteGmshGroupsCsv(mesh, GmshOptions{grouping}, out);
  return out.str();
}

// Surfaces by increasing joint id: surface 1 is joint 4 (triangle 1), surface 2 is joint 7.
// The shared nodes 1 and 2 (tags) are in the curve's block, once; node tag = index + 1, triangle
// tag = index + 1, the line after the triangles (tag 3).
TEST(WriteGmsh, ExactTextGroupedByJoint) {
  const std::string expected =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n3\n"
      "1 3 \"intersection_4_7\"\n"
      "2 1 \"joint_4\"\n"
      "2 2 \"joint_7\"\n"
      "$EndPhysicalNames\n"
      "$Entities\n0 1 2 0\n"
      "1 0 0 0 1 0 0 1 3 0\n"
      "1 0 0 0 1 0 1 1 1 0\n"
      "2 0 0 0 1 0.5 0 1 2 0\n"
      "$EndEntities\n"
      "$Nodes\n3 4 1 4\n"
      "1 1 0 2\n1\n2\n0 0 0\n1 0 0\n"
      "2 1 0 1\n4\n0 0 1\n"
      "2 2 0 1\n3\n0 0.5 0\n"
      "$EndNodes\n"
      "$Elements\n3 3 1 3\n"
      "1 1 1 1\n3 1 2\n"
      "2 1 2 1\n2 1 4 2\n"
      "2 2 2 1\n1 1 2 3\n"
      "$EndElements\n";
  EXPECT_EQ(Gmsh(TwoTriangles(), GmshOptions::Grouping::Joint), expected);
}

// Grouped by set: same entities, the surfaces in the groups set_1 (joint 7) and set_2 (joint 4).
TEST(WriteGmsh, GroupedBySet) {
  const std::string text = Gmsh(TwoTriangles(), GmshOptions::Grouping::Set);
  EXPECT_NE(text.find("$PhysicalNames\n3\n1 3 \"intersection_4_7\"\n2 1 \"set_1\"\n2 2 \"set_2\"\n"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("$Entities\n0 1 2 0\n1 0 0 0 1 0 0 1 3 0\n1 0 0 0 1 0 1 1 2 0\n2 0 0 0 1 0.5 0 1 1 0\n"),
      std::string::npos)
      << text;
}

TEST(WriteGmsh, GroupsCsv) {
  EXPECT_EQ(Csv(TwoTriangles(), GmshOptions::Grouping::Joint),
            "tag,name,joint_id,set_id\n1,joint_4,4,2\n2,joint_7,7,1\n");
  EXPECT_EQ(Csv(TwoTriangles(), GmshOptions::Grouping::Set),
            "tag,name,joint_id,set_id\n2,set_2,4,2\n1,set_1,7,1\n");
}

// Full precision, and a node that no element uses is still written once, in its joint's block.
TEST(WriteGmsh, PrecisionAndUnusedNode) {
  MeshResult mesh = TwoTriangles();
  mesh.nodes.push_back(Vec3(0.1, 1.0 / 3.0, -2e-300));
  mesh.nodeJointId.push_back(4);
  const std::string text = Gmsh(mesh, GmshOptions::Grouping::Joint);
  EXPECT_NE(text.find("$Nodes\n3 5 1 5\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("2 1 0 2\n4\n5\n0 0 1\n0.10000000000000001 0.33333333333333331 -2.0000000000000001e-300\n"),
      std::string::npos)
      << text;
}

// A chain of one node has no line element and no curve; an empty result is a valid empty file.
TEST(WriteGmsh, DegenerateInputs) {
  MeshResult mesh = TwoTriangles();
  mesh.intersections.push_back(IntersectionLine{4, 9, {2}});
  EXPECT_EQ(Gmsh(mesh, GmshOptions::Grouping::Joint), Gmsh(TwoTriangles(), GmshOptions::Grouping::Joint));
  EXPECT_EQ(Gmsh(MeshResult{}, GmshOptions::Grouping::Joint),
            "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n0\n$EndPhysicalNames\n"
            "$Entities\n0 0 0 0\n$EndEntities\n$Nodes\n0 0 0 0\n$EndNodes\n"
            "$Elements\n0 0 0 0\n$EndElements\n");
}

// Binary: the same sections with raw size_t / int / double, byte counts from the MSH 4.1
// description (entity: int tag, 6 doubles, size_t 1, int physical, size_t 0 = 72 bytes; block
// header: 3 ints and a size_t = 20 bytes), the header's integer 1 and ASCII physical names.
TEST(WriteGmsh, BinaryLayout) {
  GmshOptions options;
  options.binary = true;
  std::ostringstream out;
  WriteGmsh(TwoTriangles(), options, out);
  const std::string bin = out.str();
  const int one = 1;
  const std::string header =
      "$MeshFormat\n4.1 1 8\n" + std::string(reinterpret_cast<const char*>(&one), 4) +
      "\n$EndMeshFormat\n$PhysicalNames\n3\n1 3 \"intersection_4_7\"\n2 1 \"joint_4\"\n"
      "2 2 \"joint_7\"\n$EndPhysicalNames\n";
  ASSERT_EQ(bin.substr(0, header.size()), header);
  const auto section = [&](const std::string& name) {
    const std::size_t begin = bin.find("$" + name + "\n") + name.size() + 2;
    const std::size_t end = bin.find("\n$End" + name + "\n", begin);
    return bin.substr(begin, end - begin);
  };
  const auto size = [](const std::string& data, std::size_t at) {
    std::size_t v = 0;
    std::memcpy(&v, data.data() + at, sizeof v);
    return v;
  };
  const std::string entities = section("Entities"), nodes = section("Nodes"), elements = section("Elements");
  ASSERT_EQ(entities.size(), 4 * 8 + 3 * 72u);
  EXPECT_EQ(size(entities, 8), 1u);   // curves
  EXPECT_EQ(size(entities, 16), 2u);  // surfaces
  ASSERT_EQ(nodes.size(), 4 * 8 + 3 * 20 + 4 * 8 + 4 * 24u);
  EXPECT_EQ(size(nodes, 0), 3u);  // blocks
  EXPECT_EQ(size(nodes, 8), 4u);  // nodes
  double y = 0;                   // the last coordinate block: node tag 3 = (0, 0.5, 0)
  std::memcpy(&y, nodes.data() + nodes.size() - 16, sizeof y);
  EXPECT_EQ(y, 0.5);
  ASSERT_EQ(elements.size(), 4 * 8 + 3 * 20 + 3 * 8 + 2 * 4 * 8u);
  EXPECT_EQ(size(elements, 8), 3u);                    // elements
  EXPECT_EQ(size(elements, elements.size() - 8), 3u);  // triangle 1 (tag 1) ends with node tag 3
  EXPECT_EQ(bin.substr(bin.size() - 14), "\n$EndElements\n");
}

TEST(WriteGmsh, InconsistentResultIsAnError) {
  MeshResult bad = TwoTriangles();
  bad.triangles[1][2] = 4;
  EXPECT_THROW(Gmsh(bad, GmshOptions::Grouping::Joint), JointMeshError);
  bad = TwoTriangles();
  bad.intersections[0].nodes.push_back(-1);
  EXPECT_THROW(Gmsh(bad, GmshOptions::Grouping::Joint), JointMeshError);
  bad = TwoTriangles();
  bad.triangleSetId.pop_back();
  EXPECT_THROW(Gmsh(bad, GmshOptions::Grouping::Set), JointMeshError);
  EXPECT_THROW(WriteGmsh(TwoTriangles(), GmshOptions{}, "/nonexistent-dir/x.msh"), JointMeshError);
}

}  // namespace
}  // namespace jointmesh
