// SPDX-License-Identifier: GPL-3.0-or-later
// Network file readers: each public sample reads to the joints of the file (values checked by hand
// against the file), the format is detected from the content, and every bad input names the file,
// the line and the problem.
#include "TestSupport.h"
#include "inputs/TextParsing.h"
#include "jointmesh/geometry/Validation.h"
#include "jointmesh/inputs/NetworkCsv.h"
#include "jointmesh/inputs/NetworkReaders.h"
#include "jointmesh/inputs/StochasticNetwork.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <thread>

#include <sys/stat.h>

namespace jointmesh {
namespace {

using test::TestDataPath;

std::string WriteTemp(const std::string& file, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + file;
  std::ofstream(path) << text;
  return path;
}

/// The message of the JointMeshError thrown when reading `text` (Auto format unless forced).
std::string ErrorOf(const std::string& text, const std::string& name,
                    NetworkFormat format = NetworkFormat::Auto) {
  std::istringstream in(text);
  ReadOptions o;
  o.format = format;
  try {
    ReadNetworkStream(in, name, o);
  } catch (const JointMeshError& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_MESSAGE(text, expected) \
  EXPECT_NE(std::string(text).find(expected), std::string::npos) << (text)

Vec3 UnitNormal(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) n += v[i].cross(v[(i + 1) % v.size()]);
  return n.normalized();
}

// ---- the samples -------------------------------------------------------------------------------

TEST(FracManFab, PorePyExampleReadsTenQuadrilaterals) {
  const NetworkFile f = ReadNetworkFile(TestDataPath("porepy_example2.fab"));
  EXPECT_EQ(f.format, NetworkFormat::FracManFab);
  ASSERT_EQ(f.network.joints.size(), 10u);
  EXPECT_FALSE(f.network.domain.has_value());
  EXPECT_EQ(f.metadata.at("Scale"), "100.0");
  EXPECT_EQ(f.metadata.at("No_Nodes"), "40");
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(f.network.joints[i].id, static_cast<int>(i) + 1);
    EXPECT_EQ(f.network.joints[i].setId, 1);  // the third header column "1"
    EXPECT_EQ(f.network.joints[i].vertices.size(), 4u);
  }
  // Line 20: "1 0.851465 0.483574 0.255428"; line 77: "4 1.056788 0.808561 0.899880".
  EXPECT_EQ(f.network.joints[0].vertices[0], Vec3(0.851465, 0.483574, 0.255428));
  EXPECT_EQ(f.network.joints[9].vertices[3], Vec3(1.056788, 0.808561, 0.899880));
  EXPECT_EQ(f.network.joints[4].vertices[2], Vec3(0.385410, 0.420468, 0.641656));
  // No_Properties = 1 and the header has one column after nNodes: read as Transmissivity too,
  // with one remark saying so.
  ASSERT_EQ(f.properties.count("Transmissivity"), 1u);
  EXPECT_EQ(f.properties.at("Transmissivity"), std::vector<double>(10, 1.0));
  ASSERT_EQ(f.diagnostics.size(), 1u);
  EXPECT_MESSAGE(f.diagnostics[0].message, "read both as the set id and as property 'Transmissivity'");
  // The file's normal of fracture 1 (line 23) is the polygon's, up to the 6 printed digits.
  EXPECT_NEAR(std::abs(UnitNormal(f.network.joints[0].vertices).dot(Vec3(0.414105, 0.908109, -0.062091))),
              1.0, 1e-5);
}

TEST(DfnWorksDat, UserPolygonsReadNinePolygons) {
  const NetworkFile f = ReadNetworkFile(TestDataPath("dfnworks_user_polygons.dat"));
  EXPECT_EQ(f.format, NetworkFormat::DfnWorksDat);
  ASSERT_EQ(f.network.joints.size(), 9u);
  const std::size_t counts[] = {8, 8, 8, 4, 4, 5, 4, 4, 6};
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(f.network.joints[i].id, static_cast<int>(i) + 1);
    EXPECT_EQ(f.network.joints[i].vertices.size(), counts[i]) << "polygon " << i + 1;
  }
  EXPECT_EQ(f.network.joints[0].vertices[0], Vec3(4.97728915802, 2.43015327009, -10));
  EXPECT_EQ(f.network.joints[5].vertices[4], Vec3(4.64366671239, -6.93974791131, 9.59055505072));
  EXPECT_EQ(f.network.joints[8].vertices[5], Vec3(10, 4.26332629602, -2.26384467857));
}

TEST(PorePyCsv, BenchmarkCase3ReadsDomainAndEightQuadrilaterals) {
  const NetworkFile f = ReadNetworkFile(TestDataPath("porepy_benchmark_3d_case_3.csv"));
  EXPECT_EQ(f.format, NetworkFormat::PorePyCsv);
  ASSERT_TRUE(f.network.domain.has_value());
  EXPECT_EQ(f.network.domain->lo, Vec3(0, 0, 0));
  EXPECT_EQ(f.network.domain->hi, Vec3(1, 2.25, 1));
  ASSERT_EQ(f.network.joints.size(), 8u);
  for (const Joint& j : f.network.joints) EXPECT_EQ(j.vertices.size(), 4u);
  EXPECT_EQ(f.network.joints[0].vertices[0], Vec3(0.05, 0.25, 0.5));
  EXPECT_EQ(f.network.joints[0].vertices[2], Vec3(0.95, 2, 0.5));
  EXPECT_EQ(f.network.joints[7].vertices[3], Vec3(0.83, 2.2, 0.3));
  EXPECT_EQ(f.network.joints[7].id, 8);
}

TEST(ProjectCsv, BundledCaseReadsThroughTheDispatcher) {
  const NetworkFile f = ReadNetworkFile(test::CasePath("two_joints.csv"));
  EXPECT_EQ(f.format, NetworkFormat::ProjectCsv);
  const JointNetwork direct = test::LoadCase("two_joints");
  ASSERT_EQ(f.network.joints.size(), direct.joints.size());
  for (std::size_t i = 0; i < direct.joints.size(); ++i)
    EXPECT_EQ(f.network.joints[i].vertices, direct.joints[i].vertices);
}

// ---- detection --------------------------------------------------------------------------------

// File > Open calls the reader's CanReadFile (this detection) on every .csv and .dat: it reads the
// first line only, not the whole file. A FIFO whose writer stays open after the first line shows
// it: reading the whole file would wait for the writer to close it.
/// A stream of one line that records whether more was asked for. (A FIFO showed this before the
/// readers refused FIFOs: the path overload now refuses them unopened, see
/// NetworkFile.OnlyRegularFilesWithinTheSizeLimit.)
class FirstLineOnly : public std::streambuf {
 public:
  FirstLineOnly() { setg(line_.data(), line_.data(), line_.data() + line_.size()); }
  bool askedForMore = false;

 protected:
  int_type underflow() override {
    askedForMore = true;
    return traits_type::eof();
  }

 private:
  std::string line_ = "BEGIN FORMAT\n";
};

TEST(DetectNetworkFormat, ReadsTheFirstLineOnly) {
  FirstLineOnly buffer;
  std::istream in(&buffer);
  EXPECT_EQ(DetectNetworkFormat(in, "one line"), NetworkFormat::FracManFab);
  EXPECT_FALSE(buffer.askedForMore) << "the detection read beyond the first line";
}

TEST(DetectNetworkFormat, FromContentNotExtension) {
  EXPECT_EQ(DetectNetworkFormat(TestDataPath("porepy_example2.fab")), NetworkFormat::FracManFab);
  EXPECT_EQ(DetectNetworkFormat(TestDataPath("dfnworks_user_polygons.dat")), NetworkFormat::DfnWorksDat);
  EXPECT_EQ(DetectNetworkFormat(TestDataPath("porepy_benchmark_3d_case_3.csv")), NetworkFormat::PorePyCsv);
  EXPECT_EQ(DetectNetworkFormat(test::CasePath("dfn128.csv")), NetworkFormat::ProjectCsv);
  // Misleading extensions: the content decides.
  EXPECT_EQ(DetectNetworkFormat(
                WriteTemp("disks.txt", "# comment\nid,cx,cy,cz,radius,dip_direction,dip\n1,0,0,0,1,0,0\n")),
            NetworkFormat::DiskCsv);
  EXPECT_EQ(DetectNetworkFormat(WriteTemp("poly.fab", "0,0,0,1,0,0,0,1,0\n")), NetworkFormat::PorePyCsv);
  EXPECT_EQ(DetectNetworkFormat(WriteTemp("proj.dat", "7,2,0,0,0,1,0,0,0,1,0\n")), NetworkFormat::ProjectCsv);
  // A byte order mark and Windows line ends are not content.
  EXPECT_EQ(DetectNetworkFormat(WriteTemp(
                "bom.csv", "\xEF\xBB\xBFid,cx,cy,cz,radius,dip_direction,dip\r\n1,0,0,0,1,0,0\r\n")),
            NetworkFormat::DiskCsv);
  EXPECT_EQ(ReadNetworkFile(
                WriteTemp("bom.csv", "\xEF\xBB\xBFid,cx,cy,cz,radius,dip_direction,dip\r\n1,0,0,0,1,0,0\r\n"))
                .network.joints.size(),
            1u);
  EXPECT_MESSAGE(ErrorOf("\nhello world\n", "what.txt"), "what.txt:2: cannot tell the joint network format");
  EXPECT_MESSAGE(ErrorOf("1,2,3,4\n", "four.csv"), "four.csv:1: cannot tell");
}

// ---- disk CSV ---------------------------------------------------------------------------------

TEST(DiskCsv, VerticesOnTheCircleAndNormalFromDipAndDipDirection) {
  const std::string text =
      "id,cx,cy,cz,radius,dip_direction,dip,set,aperture\n"
      "1,1,2,3,2.5,90,90,4,0.001\n"    // dips 90 toward east: pole (1, 0, 0)
      "2,0,0,0,1,30,40,5,0.002\n"      // pole (sin40 sin30, sin40 cos30, cos40)
      "3,-1,0,2,0.5,200,0,5,0.003\n";  // horizontal: pole (0, 0, 1)
  const NetworkFile f = ReadNetworkFile(WriteTemp("disks.csv", text));
  EXPECT_EQ(f.format, NetworkFormat::DiskCsv);
  ASSERT_EQ(f.network.joints.size(), 3u);
  const Vec3 centres[] = {{1, 2, 3}, {0, 0, 0}, {-1, 0, 2}};
  const double radii[] = {2.5, 1, 0.5};
  // Hand-computed: sin40 = 0.6427876097, cos40 = 0.7660444431, sin30 = 0.5, cos30 = 0.8660254038.
  const Vec3 poles[] = {{1, 0, 0}, {0.3213938048, 0.5566703992, 0.7660444431}, {0, 0, 1}};
  for (std::size_t i = 0; i < 3; ++i) {
    const Joint& j = f.network.joints[i];
    ASSERT_EQ(j.vertices.size(), 6u);
    for (const Vec3& p : j.vertices) EXPECT_NEAR((p - centres[i]).norm(), radii[i], 1e-12);
    const Vec3 n = UnitNormal(j.vertices);  // counter-clockwise around the upward pole
    EXPECT_NEAR((n - poles[i]).norm(), 0.0, 1e-9) << "disk " << i + 1 << " normal " << n.transpose();
  }
  EXPECT_EQ(f.network.joints[0].setId, 4);
  EXPECT_EQ(f.network.joints[2].id, 3);
  // Vertex 0 lies down-dip of the centre: for disk 1 (vertical, dipping east) straight down.
  EXPECT_NEAR((f.network.joints[0].vertices[0] - Vec3(1, 2, 0.5)).norm(), 0.0, 1e-12);
  // Regular hexagon: every edge equals the radius.
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR((f.network.joints[1].vertices[k] - f.network.joints[1].vertices[(k + 1) % 6]).norm(), 1.0,
                1e-12);
  }
  EXPECT_EQ(f.properties.at("radius"), (std::vector<double>{2.5, 1, 0.5}));
  EXPECT_EQ(f.properties.at("dip_direction"), (std::vector<double>{90, 30, 200}));
  EXPECT_EQ(f.properties.at("dip"), (std::vector<double>{90, 40, 0}));
  EXPECT_EQ(f.properties.at("aperture"), (std::vector<double>{0.001, 0.002, 0.003}));
  EXPECT_EQ(f.properties.count("set"), 0u);

  ReadOptions o;
  o.diskVertexCount = 12;
  const NetworkFile twelve = ReadNetworkFile(WriteTemp("disks.csv", text), o);
  EXPECT_EQ(twelve.network.joints[1].vertices.size(), 12u);
  // Without a set column the set id is 0.
  std::istringstream noSet("id,cx,cy,cz,radius,dip_direction,dip\n9,0,0,0,1,0,45\n");
  const NetworkFile g = ReadNetworkStream(noSet, "noset.csv");
  ASSERT_EQ(g.network.joints.size(), 1u);
  EXPECT_EQ(g.network.joints[0].setId, 0);
  EXPECT_EQ(g.network.joints[0].id, 9);
  EXPECT_NEAR((UnitNormal(g.network.joints[0].vertices) - Vec3(0, std::sqrt(0.5), std::sqrt(0.5))).norm(), 0,
              1e-12);
}

// ---- bad input --------------------------------------------------------------------------------

const char* kFabHead =
    "BEGIN FORMAT\n"          // 1
    "Format = Ascii\n"        // 2
    "No_Fractures = 1\n"      // 3
    "No_TessFractures = 0\n"  // 4
    "No_Nodes = 4\n"          // 5
    "No_Properties = 0\n"     // 6
    "END FORMAT\n"            // 7
    "BEGIN FRACTURE\n"        // 8
    "1 4 2\n";                // 9

TEST(FracManFab, GoodMinimalFileAndEachBadInputWithItsLine) {
  const std::string nodes = "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n0 0 0 1\nEND FRACTURE\n";
  std::istringstream good(std::string(kFabHead) + nodes);
  const NetworkFile f = ReadNetworkStream(good, "good.fab");
  ASSERT_EQ(f.network.joints.size(), 1u);
  EXPECT_EQ(f.network.joints[0].setId, 2);
  EXPECT_TRUE(f.diagnostics.empty());

  // Malformed number on line 11.
  EXPECT_MESSAGE(
      ErrorOf(std::string(kFabHead) + "1 0 0 0\n2 1.0.0 0 0\n3 1 1 0\n4 0 1 0\n0 0 0 1\nEND FRACTURE\n",
              "b.fab"),
      "b.fab:11: x is not a number: '1.0.0'");
  // 4 nodes declared, 3 given: the normal line (line 13) comes too early.
  EXPECT_MESSAGE(
      ErrorOf(std::string(kFabHead) + "1 0 0 0\n2 1 0 0\n3 1 1 0\n0 0 0 1\nEND FRACTURE\n", "b.fab"),
      "b.fab:13: fracture 1 declares 4 nodes but has 3 before its normal line");
  // 5 node lines for 4 declared: line 14 should be the normal.
  EXPECT_MESSAGE(
      ErrorOf(std::string(kFabHead) + "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 2 0\n0 0 0 1\nEND FRACTURE\n",
              "b.fab"),
      "b.fab:14: fracture 1 declares 4 nodes: expected its normal line");
  // Header counts that disagree with the body, reported at the count's line.
  std::string twoFractures = kFabHead;
  twoFractures.replace(twoFractures.find("No_Fractures = 1"), 16, "No_Fractures = 2");
  EXPECT_MESSAGE(ErrorOf(twoFractures + nodes, "b.fab"),
                 "b.fab:3: No_Fractures = 2 but the file holds 1 fractures");
  std::string fiveNodes = kFabHead;
  fiveNodes.replace(fiveNodes.find("No_Nodes = 4"), 12, "No_Nodes = 5");
  EXPECT_MESSAGE(ErrorOf(fiveNodes + nodes, "b.fab"), "b.fab:5: No_Nodes = 5 but the fractures have 4 nodes");
  // ROCKBLOCK is skipped with an Info naming it, an unknown section with a Warning; the fracture
  // is read either way.
  {
    std::istringstream in(std::string(kFabHead) + nodes + "BEGIN ROCKBLOCK\n1 8\nEND ROCKBLOCK\n");
    const NetworkFile r = ReadNetworkStream(in, "b.fab");
    ASSERT_EQ(r.network.joints.size(), 1u);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].severity, Severity::Info);
    EXPECT_EQ(r.diagnostics[0].message,
              "b.fab:16: section ROCKBLOCK skipped (1 lines): it holds no fractures");
    std::istringstream in2(std::string(kFabHead) + nodes + "BEGIN FOO\nEND FOO\n");
    const NetworkFile u = ReadNetworkStream(in2, "b.fab");
    ASSERT_EQ(u.diagnostics.size(), 1u);
    EXPECT_EQ(u.diagnostics[0].severity, Severity::Warning);
    EXPECT_MESSAGE(u.diagnostics[0].message, "b.fab:16: section FOO skipped (0 lines): not a section");
  }
  // TESSFRACTURE: each triangle a joint, ids after the largest FRACTURE id, of the header's set.
  {
    std::string head = kFabHead;
    head.replace(head.find("No_TessFractures = 0"), 20, "No_TessFractures = 1");
    std::istringstream in(head + nodes +
                          "BEGIN TESSFRACTURE\n9 4 2 5\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n1 1 2 3\n2 1 3 "
                          "4\nEND TESSFRACTURE\n");
    const NetworkFile t = ReadNetworkStream(in, "t.fab");
    ASSERT_EQ(t.network.joints.size(), 3u);
    EXPECT_EQ(t.network.joints[1].id, 2);
    EXPECT_EQ(t.network.joints[2].id, 3);
    EXPECT_EQ(t.network.joints[2].setId, 5);
    EXPECT_EQ(t.network.joints[2].vertices, (std::vector<Vec3>{{0, 0, 1}, {1, 1, 1}, {0, 1, 1}}));
    ASSERT_EQ(t.properties.at("TessFractureId").size(), 3u);
    EXPECT_TRUE(std::isnan(t.properties.at("TessFractureId")[0]));
    EXPECT_EQ(t.properties.at("TessFractureId")[1], 9);
  }
  std::string tessCount = kFabHead;
  tessCount.replace(tessCount.find("No_TessFractures = 0"), 20, "No_TessFractures = 3");
  EXPECT_MESSAGE(ErrorOf(tessCount + nodes, "b.fab"), "b.fab:4: No_TessFractures = 3 but the file holds 0");
  // Counts beyond the int range are too large, not "not an integer"; quoted input is cut.
  std::string big = kFabHead;
  big.replace(big.find("No_Fractures = 1"), 16, "No_Fractures = 1000000000000");
  EXPECT_MESSAGE(ErrorOf(big + nodes, "b.fab"), "b.fab:3: No_Fractures is too large: '1000000000000'");
  EXPECT_MESSAGE(ErrorOf("BEGIN " + std::string(100000, 'A') + " B\n", "b.fab"),
                 "b.fab:1: expected 'BEGIN <section>', found 'BEGIN " + std::string(34, 'A') +
                     "...' (100008 characters)");
  // Unclosed section, too many header columns, a polygon of 2 nodes.
  EXPECT_MESSAGE(ErrorOf(std::string(kFabHead) + "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n0 0 0 1\n", "b.fab"),
                 "b.fab:14: end of file inside section FRACTURE");
  EXPECT_MESSAGE(ErrorOf("BEGIN FRACTURE\n1 4 2 7 8\n", "b.fab"),
                 "b.fab:2: fracture 1: 3 columns after nNodes, expected 1");
  EXPECT_MESSAGE(ErrorOf("BEGIN FRACTURE\n1 2 2\n", "b.fab"), "b.fab:2: fracture 1 has 2 nodes");
  EXPECT_MESSAGE(ErrorOf("BEGIN FORMAT\nFormat = Binary\nEND FORMAT\n", "b.fab"), "b.fab:2: only ASCII");
  EXPECT_MESSAGE(ErrorOf("BEGIN FRACTURE\n1 3 1\n1 0 0 0\nEND FORMAT\n", "b.fab"),
                 "b.fab:4: 'END FORMAT' inside section FRACTURE");
  EXPECT_MESSAGE(ErrorOf("BEGIN FRACTURE\n1 3 1\n1 0 0 0\n2 1 0\n", "b.fab"),
                 "b.fab:4: fracture 1: a node line is 'i x y z', found '2 1 0'");
  // A normal that disagrees with the polygon is a remark, not silence.
  std::istringstream tilted(std::string(kFabHead) +
                            "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n0 1 0 0\nEND FRACTURE\n");
  const NetworkFile t = ReadNetworkStream(tilted, "t.fab");
  ASSERT_EQ(t.diagnostics.size(), 1u);
  EXPECT_EQ(t.diagnostics[0].jointId, 1);
  EXPECT_MESSAGE(t.diagnostics[0].message, "t.fab: line 14: the file's normal differs");
}

TEST(FracManFab, SetIdAndPropertiesOnTheHeaderLine) {
  const std::string text =
      "BEGIN FORMAT\nNo_Fractures = 2\nNo_Nodes = 6\nNo_Properties = 2\nEND FORMAT\n"
      "BEGIN PROPERTIES\nProp1 = (Real*4) \"Transmissivity\"\nProp2 = (Real*4) \"Aperture\"\nEND PROPERTIES\n"
      "BEGIN SETS\nSet1 = \"NE steep\"\nSet2 = \"flat\"\nEND SETS\n"
      "BEGIN FRACTURE\n"
      "5 3 2 1e-6 0.25\n1 0 0 0\n2 1 0 0\n3 0 1 0\n0 0 0 1\n"
      "6 3 1 2e-6 0.5\n1 0 0 1\n2 1 0 1\n3 0 1 1\n0 0 0 -1\n"
      "END FRACTURE\n";
  std::istringstream in(text);
  const NetworkFile f = ReadNetworkStream(in, "props.fab");
  ASSERT_EQ(f.network.joints.size(), 2u);
  EXPECT_EQ(f.network.joints[0].id, 5);
  EXPECT_EQ(f.network.joints[0].setId, 2);
  EXPECT_EQ(f.network.joints[1].setId, 1);
  EXPECT_EQ(f.properties.at("Transmissivity"), (std::vector<double>{1e-6, 2e-6}));
  EXPECT_EQ(f.properties.at("Aperture"), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(f.setNames.at(1), "NE steep");
  EXPECT_EQ(f.setNames.at(2), "flat");
  EXPECT_TRUE(f.diagnostics.empty());
  std::string badProp = text;
  badProp.replace(badProp.find("1e-6"), 4, "1e-6x");
  EXPECT_MESSAGE(ErrorOf(badProp, "props.fab"),
                 "props.fab:15: property 'Transmissivity' is not a number: '1e-6x'");
  std::string badCount = text;
  badCount.replace(badCount.find("No_Properties = 2"), 17, "No_Properties = 3");
  EXPECT_MESSAGE(ErrorOf(badCount, "props.fab"),
                 "props.fab:4: No_Properties = 3 but section PROPERTIES declares 2");
}

TEST(DfnWorksDat, BadInputsWithTheirLine) {
  const std::string good = "nPolygons: 2\n3 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n3 {0,0,1} {1,0,1} {0,1,1}\n";
  std::istringstream in(good);
  EXPECT_EQ(ReadNetworkStream(in, "ok.dat").network.joints.size(), 2u);
  EXPECT_MESSAGE(
      ErrorOf("nPolygons: 3\n3 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n3 {0,0,1} {1,0,1} {0,1,1}\n", "p.dat"),
      "p.dat:1: nPolygons: 3 but the file has 2 polygon lines");
  EXPECT_MESSAGE(
      ErrorOf("nPolygons: 1\n3 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n3 {0,0,1} {1,0,1} {0,1,1}\n", "p.dat"),
      "p.dat:3: nPolygons: 1 (line 1) but the file has more polygon lines");
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n4 {0, 0, 0} {1, 0, 0} {0, 1, 0}\n", "p.dat"),
                 "p.dat:2: the line declares 4 vertices but lists 3");
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n3 {0, 0, 0} {1, O, 0} {0, 1, 0}\n", "p.dat"),
                 "p.dat:2: vertex 1 y is not a number: 'O'");
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n3 {0, 0, 0} {1, 0} {0, 1, 0}\n", "p.dat"),
                 "p.dat:2: vertex 1 is not '{x, y, z}'");
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n3 {0, 0, 0} {1, 0, 0 {0, 1, 0}\n", "p.dat"),
                 "p.dat:2: vertex 1 is not");
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n3 {0, 0, 0} {1, 0, 0} {0, 1, 0\n", "p.dat"),
                 "p.dat:2: vertex 2 has no closing");
  EXPECT_MESSAGE(ErrorOf("nPolygons: two\n", "p.dat"), "p.dat:1: nPolygons is not a number: 'two'");
}

TEST(PorePyCsv, BadInputsWithTheirLine) {
  EXPECT_MESSAGE(ErrorOf("0,0,0,1,1,1\n0,0,0,1,0,0,1,1,0,0,1\n", "pp.csv"),
                 "pp.csv:2: 11 coordinates is not a whole number of vertices");
  EXPECT_MESSAGE(ErrorOf("0,0,0,1,1,1\n0,0,0,1,0,0,1,1,0\n0,0,0,1,0,0,1,a,0\n", "pp.csv"),
                 "pp.csv:3: field 8 is not a number: 'a'");
  EXPECT_MESSAGE(ErrorOf("0,0,0,1,1,1\n0,0,0,1,0,0\n", "pp.csv", NetworkFormat::PorePyCsv),
                 "pp.csv:2: a polygon needs at least 3 vertices");
  EXPECT_MESSAGE(ErrorOf("1,0,0,0,1,1\n0,0,0,1,0,0,1,1,0\n", "pp.csv"),
                 "pp.csv:1: the domain line needs xmin < xmax");
  // Without a domain line the network has none.
  std::istringstream in("0,0,0,1,0,0,1,1,0\n");
  const NetworkFile f = ReadNetworkStream(in, "nodomain.csv");
  EXPECT_FALSE(f.network.domain.has_value());
  EXPECT_EQ(f.network.joints.size(), 1u);
}

TEST(DiskCsv, BadInputsWithTheirLine) {
  const std::string h = "id,cx,cy,cz,radius,dip_direction,dip,set\n";
  EXPECT_MESSAGE(ErrorOf(h + "1,0,0,0,1,0,0,1\n2,0,0,0,1,0,9x,1\n", "d.csv"),
                 "d.csv:3: field 7 (dip) is not a number: '9x'");
  EXPECT_MESSAGE(ErrorOf(h + "1,0,0,0,1,0,95,1\n", "d.csv"),
                 "d.csv:2: the dip must be in [0, 90] degrees, not 95");
  EXPECT_MESSAGE(ErrorOf(h + "1,0,0,0,-1,0,5,1\n", "d.csv"), "d.csv:2: the radius must be positive");
  EXPECT_MESSAGE(ErrorOf(h + "1,0,0,0,1,0,5\n", "d.csv"), "d.csv:2: 7 fields, the header has 8");
  EXPECT_MESSAGE(ErrorOf(h + "1,0,0,0,1,0,5,1.5\n", "d.csv"), "d.csv:2: field 8 is not an integer: '1.5'");
  EXPECT_MESSAGE(ErrorOf("id,cx,cy,cz,r,dip_direction,dip\n", "d.csv", NetworkFormat::DiskCsv),
                 "d.csv:1: the header must start id,cx,cy,cz,radius,dip_direction,dip; field 5 is 'r'");
  // A repeated column name (case-insensitive), also of a standard column, would give one property
  // two values a joint: refused (a fuzz finding).
  EXPECT_MESSAGE(ErrorOf("id,cx,cy,cz,radius,dip_direction,dip,T,t\n1,0,0,0,1,0,5,1,2\n", "d.csv",
                         NetworkFormat::DiskCsv),
                 "d.csv:1: column name field 9 't' is empty or repeated");
  EXPECT_MESSAGE(
      ErrorOf("id,cx,cy,cz,radius,dip_direction,dip,dip\n1,0,0,0,1,0,5,1\n", "d.csv", NetworkFormat::DiskCsv),
      "d.csv:1: column name field 8 'dip' is empty or repeated");
}

TEST(ReadNetworkFile, MissingFileIsAnError) {
  try {
    ReadNetworkFile("/nonexistent/joints.fab");
    FAIL() << "no error";
  } catch (const JointMeshError& e) {
    EXPECT_MESSAGE(e.what(), "/nonexistent/joints.fab: cannot open file");
  }
  EXPECT_THROW(DetectNetworkFormat("/nonexistent/joints.dat"), JointMeshError);
  ReadOptions forced;
  forced.format = NetworkFormat::DfnWorksDat;
  EXPECT_THROW(ReadNetworkFile("/nonexistent/joints.dat", forced), JointMeshError);
  // Forcing the wrong format is an error, not a guess.
  EXPECT_MESSAGE(ErrorOf("nPolygons: 1\n3 {0,0,0} {1,0,0} {0,1,0}\n", "x", NetworkFormat::FracManFab),
                 "x:1: expected 'BEGIN <section>'");
}

TEST(ReadNetworkFile, TruncatedFilesNeverReadAsComplete) {
  // The .fab and .dat formats carry their own counts and section ends: every strict prefix of the
  // samples (cut anywhere, even inside a number) must be an error, never a shorter network.
  for (const char* sample : {"porepy_example2.fab", "dfnworks_user_polygons.dat"}) {
    std::ifstream in(TestDataPath(sample));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t end = text.find_last_not_of(" \r\n") + 1;
    int refused = 0;
    for (std::size_t cut = 1; cut < end; ++cut) {
      std::istringstream part(text.substr(0, cut));
      ReadOptions o;
      o.format = std::string(sample).back() == 'b' ? NetworkFormat::FracManFab : NetworkFormat::DfnWorksDat;
      try {
        ReadNetworkStream(part, sample, o);
        ADD_FAILURE() << sample << " cut at byte " << cut << " read as complete";
      } catch (const JointMeshError&) {
        ++refused;
      }
    }
    EXPECT_EQ(refused, static_cast<int>(end) - 1);
  }
}

TEST(ReadNetworkFile, EverySampleJointPassesValidation) {
  // What the readers produce is what the mesher accepts: planar, simple polygons with unique ids.
  for (const char* sample :
       {"porepy_example2.fab", "dfnworks_user_polygons.dat", "porepy_benchmark_3d_case_3.csv"}) {
    const NetworkFile f = ReadNetworkFile(TestDataPath(sample));
    const ValidationResult v = ValidateNetwork(f.network, {});
    EXPECT_EQ(v.joints.size(), f.network.joints.size()) << sample;
    for (const Diagnostic& d : v.diagnostics) ADD_FAILURE() << sample << ": " << Format(d);
  }
}

// ---- round trip ------------------------------------------------------------------------------

TEST(ProjectCsv, GeneratedNetworkRoundTripsExactly) {
  NetworkSpec spec;
  spec.seed = 11;
  JointSetSpec a;
  a.count = 60;
  a.orientation = OrientationDistribution::Fisher;
  a.meanDipDirection = 45;
  a.meanDip = 60;
  a.size.value = 2.0;
  JointSetSpec b = a;
  b.shape = JointShape::Rectangle;
  b.aspectRatio = 0.5;
  b.orientation = OrientationDistribution::UniformSpread;
  b.spread = 15;
  spec.sets = {a, b};
  const JointNetwork generated = GenerateNetwork(spec);
  std::ostringstream csv;
  WriteNetworkCsv(generated, csv);
  const NetworkFile back = ReadNetworkFile(WriteTemp("roundtrip.csv", csv.str()));
  EXPECT_EQ(back.format, NetworkFormat::ProjectCsv);
  ASSERT_EQ(back.network.joints.size(), 120u);
  for (std::size_t i = 0; i < generated.joints.size(); ++i) {
    EXPECT_EQ(back.network.joints[i].id, generated.joints[i].id);
    EXPECT_EQ(back.network.joints[i].setId, generated.joints[i].setId);
    EXPECT_EQ(back.network.joints[i].vertices, generated.joints[i].vertices);  // max_digits10: exact
  }
}

}  // namespace
}  // namespace jointmesh

namespace jointmesh {

/// The message of the JointMeshError thrown when reading the file `path`.
std::string ErrorOfFile(const std::string& path) {
  try {
    jointmesh::ReadNetworkFile(path);
  } catch (const jointmesh::JointMeshError& e) {
    return e.what();
  }
  return "(no error)";
}

// Only regular files are read, and no larger than the limit, each refused before it is opened.
TEST(NetworkFile, OnlyRegularFilesWithinTheSizeLimit) {
  const std::string path = WriteTemp("limit.csv", "0,0,0,1,0,0,0,1,0\n");
  EXPECT_NO_THROW(jointmesh::detail::CheckRegularFile(path, 18));
  try {
    jointmesh::detail::CheckRegularFile(path, 17);
    ADD_FAILURE() << "no error above the limit";
  } catch (const jointmesh::JointMeshError& e) {
    EXPECT_MESSAGE(e.what(), "limit.csv: the file has 18 bytes, above the readers' limit of 17 bytes");
  }
  EXPECT_MESSAGE(ErrorOfFile("/dev/zero"), "/dev/zero: is a character device");
  EXPECT_MESSAGE(ErrorOfFile("/"), "/: is a directory, not a file");
  const std::string fifo = path + ".fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_MESSAGE(ErrorOfFile(fifo), "is a FIFO (named pipe)");  // at once: a FIFO is never opened
  std::remove(fifo.c_str());
}

/// The message of ParseInt (`integer`) or ParseNumber on `text`.
std::string ParseError(const std::string& text, bool integer) {
  try {
    if (integer)
      jointmesh::detail::ParseInt(text, "f", 3, "n");
    else
      jointmesh::detail::ParseNumber(text, "f", 3, "x");
  } catch (const jointmesh::JointMeshError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TextParsing, EachBadNumberSaysWhy) {
  EXPECT_EQ(ParseError("1000000000000", true),
            "f:3: n is too large: '1000000000000' (an integer from "
            "-2147483648 to 2147483647)");
  EXPECT_EQ(ParseError("-2147483649", true).substr(0, 20), "f:3: n is too large:");
  EXPECT_EQ(ParseError("2147483647", true), "(no error)");
  EXPECT_EQ(ParseError("2.5", true), "f:3: n is not an integer: '2.5'");
  EXPECT_EQ(ParseError("nan", false), "f:3: x is not finite: 'nan'");
  EXPECT_EQ(ParseError("-inf", false), "f:3: x is not finite: '-inf'");
  EXPECT_EQ(ParseError("1e999", false), "f:3: x is not finite: '1e999'");
  EXPECT_EQ(ParseError("1e-999", false), "(no error)");                      // underflow: 0, kept
  EXPECT_EQ(jointmesh::detail::ParseNumber("1e-312", "f", 3, "x"), 1e-312);  // subnormal, kept
  EXPECT_EQ(ParseError("1,5", false), "f:3: x is not a number: '1,5'");
}

TEST(TextParsing, QuoteCutsLongAndBinaryText) {
  EXPECT_EQ(jointmesh::detail::Quote("  ab c "), "'ab c'");
  EXPECT_EQ(jointmesh::detail::Quote(std::string("a\x01\xff")),
            "'a?"
            "?'");
  EXPECT_EQ(jointmesh::detail::Quote(std::string(50, 'x')),
            "'" + std::string(40, 'x') + "...' (50 characters)");
}

}  // namespace jointmesh
