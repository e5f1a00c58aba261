// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher with its default method (CONFORMING) through plain VTK, on two_joints,
// three_orthogonal, dfn128 (r = 0.2 for time) and the PorePy sample: the Intersections output is not empty,
// every polyline's consecutive nodes are an edge of triangles of both its joints, OnIntersection is 1 exactly
// on the polyline nodes, no duplicate point, every input joint meshed, every node on its joint's plane to
// 1e-9 relative, each unclipped joint's triangle areas summing to its polygon's area to 1e-9 relative; and
// PAPER still runs when selected, with no intersection output.
#include "FilterTestSupport.h"

#include "vtkJointNetworkReader.h"
#include "vtkJointParticleMesher.h"

#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using jointmesh_test::Field;
using jointmesh_test::MessageLog;
using jointmesh_test::ReadCase;

namespace {

using Self = vtkJointParticleMesher;

struct Plane {
  std::array<double, 3> n{}, c{};
  double diameter = 0;
  double area = 0;
};

double TriangleArea(const double a[3], const double b[3], const double c[3]) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return 0.5 * std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
}

/// Newell normal, centroid and diameter of every input joint, by joint id.
std::map<int, Plane> JointPlanes(vtkPolyData* input) {
  std::map<int, Plane> out;
  vtkDataArray* ids = input->GetCellData()->GetArray("JointId");
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell) {
    vtkIdType npts;
    const vtkIdType* pts;
    input->GetCellPoints(cell, npts, pts);
    Plane p;
    std::vector<std::array<double, 3>> x(static_cast<std::size_t>(npts));
    for (vtkIdType i = 0; i < npts; ++i) input->GetPoint(pts[i], x[static_cast<std::size_t>(i)].data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& a = x[i];
      const auto& b = x[(i + 1) % x.size()];
      p.n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      p.n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      p.n[2] += (a[0] - b[0]) * (a[1] + b[1]);
      for (int k = 0; k < 3; ++k) p.c[k] += a[k] / static_cast<double>(x.size());
      for (const auto& q : x)
        p.diameter = std::max(p.diameter, std::hypot(a[0] - q[0], a[1] - q[1], a[2] - q[2]));
    }
    const double len = std::hypot(p.n[0], p.n[1], p.n[2]);
    p.area = 0.5 * len;  // |Newell vector| = twice the polygon's area
    for (double& v : p.n) v /= len;
    out[ids ? static_cast<int>(ids->GetTuple1(cell)) : static_cast<int>(cell)] = p;
  }
  return out;
}

/// Runs the mesher with its defaults (r when > 0) and checks the conforming invariants; the
/// joints' areas are checked too when the network is not clipped.
void CheckConforming(vtkPolyData* input, double radius, bool clip) {
  const std::map<int, Plane> joints = JointPlanes(input);
  ASSERT_GT(joints.size(), 1u);
  vtkNew<Self> f;
  EXPECT_EQ(f->GetMethod(), Self::CONFORMING);
  f->SetInputData(input);
  f->SetParticleRadius(radius);
  f->SetClipToDomain(clip);
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  vtkPolyData* nodes = f->GetOutput(1);
  vtkPolyData* lines = f->GetOutput(2);
  EXPECT_EQ(Field(mesh, Self::METHOD), Self::CONFORMING);
  // The relaxation runs its fixed steps: said in words, no Converged (a 0 read like a failure)
  // and no warning about it.
  EXPECT_EQ(jointmesh_test::FieldString(mesh, Self::RELAXATION),
            "20 steps per joint, fixed for the Conforming method (smoothing follows)");
  EXPECT_FALSE(jointmesh_test::HasField(mesh, Self::CONVERGED));
  EXPECT_FALSE(jointmesh_test::Contains(log->AllWarnings(), "Relaxation")) << log->AllWarnings();
  const vtkIdType n = mesh->GetNumberOfPoints();
  ASSERT_GT(n, 0);
  EXPECT_EQ(nodes->GetNumberOfPoints(), n);
  EXPECT_EQ(lines->GetNumberOfPoints(), n);
  EXPECT_EQ(Field(mesh, Self::NUMBER_OF_PARTICLES), n);

  // Triangles: ids from the input, nodes on their joint's plane, edges by joint.
  vtkDataArray* triJoint = mesh->GetCellData()->GetArray(Self::JOINT_ID);
  ASSERT_NE(triJoint, nullptr);
  std::map<std::pair<vtkIdType, vtkIdType>, std::set<int>> edgeJoints;
  std::set<int> meshed;
  double worst = 0;
  std::map<int, double> area;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t) {
    const int j = static_cast<int>(triJoint->GetTuple1(t));
    ASSERT_TRUE(joints.count(j)) << "triangle " << t << " of unknown joint " << j;
    meshed.insert(j);
    const Plane& p = joints.at(j);
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(t, npts, pts);
    ASSERT_EQ(npts, 3);
    double corner[3][3];
    for (int k = 0; k < 3; ++k) mesh->GetPoint(pts[k], corner[k]);
    area[j] += TriangleArea(corner[0], corner[1], corner[2]);
    for (int k = 0; k < 3; ++k) {
      double x[3];
      mesh->GetPoint(pts[k], x);
      const double d = (x[0] - p.c[0]) * p.n[0] + (x[1] - p.c[1]) * p.n[1] + (x[2] - p.c[2]) * p.n[2];
      worst = std::max(worst, std::abs(d) / p.diameter);
      const vtkIdType a = pts[k], b = pts[(k + 1) % 3];
      edgeJoints[{std::min(a, b), std::max(a, b)}].insert(j);
    }
  }
  EXPECT_EQ(meshed.size(), joints.size()) << "every input joint meshed";
  EXPECT_LE(worst, 1e-9) << "nodes on their joint's plane (relative to the joint's diameter)";
  if (!clip) {  // the triangles of a joint tile it: their areas sum to the polygon's
    for (const auto& [j, p] : joints) EXPECT_NEAR(area[j], p.area, 1e-9 * p.area) << "joint " << j;
  }

  // Intersections: polylines of mesh nodes, each piece an edge of both joints.
  const vtkIdType nLines = lines->GetNumberOfLines();
  ASSERT_GT(nLines, 0);
  EXPECT_EQ(lines->GetNumberOfCells(), nLines);
  EXPECT_EQ(Field(mesh, Self::NUMBER_OF_INTERSECTION_LINES), nLines);
  vtkDataArray* ja = lines->GetCellData()->GetArray(Self::JOINT_A);
  vtkDataArray* jb = lines->GetCellData()->GetArray(Self::JOINT_B);
  ASSERT_TRUE(ja && jb);
  std::set<vtkIdType> onLine;
  int badPieces = 0;
  for (vtkIdType c = 0; c < nLines; ++c) {
    const int a = static_cast<int>(ja->GetTuple1(c)), b = static_cast<int>(jb->GetTuple1(c));
    EXPECT_TRUE(joints.count(a) && joints.count(b) && a != b) << "polyline " << c;
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(c, npts, pts);
    ASSERT_GE(npts, 2);
    for (vtkIdType i = 0; i < npts; ++i) onLine.insert(pts[i]);
    for (vtkIdType i = 0; i + 1 < npts; ++i) {
      const auto it = edgeJoints.find({std::min(pts[i], pts[i + 1]), std::max(pts[i], pts[i + 1])});
      if (it == edgeJoints.end() || !it->second.count(a) || !it->second.count(b)) ++badPieces;
    }
  }
  EXPECT_EQ(badPieces, 0) << "polyline pieces that are not an edge of triangles of both joints";
  EXPECT_EQ(Field(mesh, Self::NUMBER_OF_INTERSECTION_NODES), static_cast<double>(onLine.size()));
  for (vtkPolyData* pd : {mesh, nodes}) {
    vtkDataArray* flag = pd->GetPointData()->GetArray(Self::ON_INTERSECTION);
    ASSERT_NE(flag, nullptr);
    int wrong = 0;
    for (vtkIdType i = 0; i < n; ++i) wrong += (flag->GetTuple1(i) == 1) != (onLine.count(i) == 1);
    EXPECT_EQ(wrong, 0) << "OnIntersection is 1 exactly on the polyline nodes";
  }

  // One point per node: merging at 1e-9 of the bounds' diagonal changes nothing.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(nodes);
  clean->PointMergingOn();
  clean->SetTolerance(1e-9);
  clean->ConvertLinesToPointsOff();
  clean->Update();
  EXPECT_EQ(clean->GetOutput()->GetNumberOfPoints(), n) << "duplicate points";
  EXPECT_GE(Field(mesh, Self::NUMBER_OF_SMALL_FEATURES), 0);
  EXPECT_GT(Field(mesh, Self::QUALITY_P01), 0);
  EXPECT_LE(Field(mesh, Self::TRIANGLES_UNDER_10_DEGREES), Field(mesh, Self::TRIANGLES_UNDER_20_DEGREES));
  EXPECT_LE(Field(mesh, Self::TRIANGLES_UNDER_20_DEGREES), mesh->GetNumberOfCells());
}

}  // namespace

TEST(FilterConforming, TwoJoints) { CheckConforming(ReadCase("two_joints"), 0.0, false); }

TEST(FilterConforming, ThreeOrthogonal) { CheckConforming(ReadCase("three_orthogonal"), 0.0, false); }

TEST(FilterConforming, Dfn128AtRadius02) { CheckConforming(ReadCase("dfn128"), 0.2, false); }

TEST(FilterConforming, PorePySampleClipped) {
  vtkNew<vtkJointNetworkReader> reader;
  reader->SetFileName((std::string(JOINTMESH_TESTDATA_DIR) + "/porepy_benchmark_3d_case_3.csv").c_str());
  reader->Update();
  CheckConforming(reader->GetOutput(), 0.0, true);
}

TEST(FilterConforming, PaperWhenSelected) {
  vtkNew<Self> f;
  f->SetMethod(Self::PAPER);
  f->SetInputData(ReadCase("two_joints"));
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  vtkPolyData* mesh = f->GetOutput(0);
  EXPECT_EQ(Field(mesh, Self::METHOD), Self::PAPER);
  EXPECT_EQ(Field(mesh, Self::NUMBER_OF_FACES), 3);  // joint A split in two: the paper's faces
  EXPECT_EQ(Field(mesh, Self::CONVERGED), 1);        // Converged is the Paper method's
  EXPECT_GT(mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(f->GetOutput(2)->GetNumberOfCells(), 0);
  EXPECT_EQ(Field(mesh, Self::NUMBER_OF_INTERSECTION_LINES), 0);
  vtkDataArray* flag = mesh->GetPointData()->GetArray(Self::ON_INTERSECTION);
  ASSERT_NE(flag, nullptr);
  EXPECT_EQ(flag->GetRange()[1], 0) << "PAPER: OnIntersection all 0";
}

TEST(FilterConforming, RemoveSmallFacesWarnsThatItIsPaperOnly) {
  vtkNew<Self> f;
  f->SetInputData(ReadCase("two_joints"));
  f->RemoveSmallFacesOn();
  vtkNew<MessageLog> log;
  ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
  EXPECT_TRUE(
      jointmesh_test::Contains(log->AllWarnings(), "RemoveSmallFaces applies to the Paper method only"))
      << log->AllWarnings();
  EXPECT_EQ(Field(f->GetOutput(0), Self::NUMBER_OF_FACES), 2);  // no joint dropped
}

namespace {

/// Every ProgressEvent's value, in order.
class ProgressLog : public vtkCommand {
 public:
  static ProgressLog* New() { return new ProgressLog; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    values.push_back(*static_cast<double*>(data));
  }
  std::vector<double> values;
};

}  // namespace

// Issue 16: the progress bar moves through the whole conforming run, not only at its end. On
// two_joints (one pair, two joints, done in a fraction of a second) the geometry, the joint
// graphs, the 1D discretisation, the joints' interiors, the split passes and the end each
// report: more than 5 distinct values strictly between 0 and 1 (main's build reported 0, 0.5
// and 1), never decreasing, the last 1. With 1 and with 2 OpenMP threads (progress comes from
// the calling thread only).
TEST(FilterConforming, ProgressMovesThroughThePhases) {
  for (int threads : {1, 2}) {
    vtkNew<Self> f;
    f->SetInputData(ReadCase("two_joints"));
    f->SetNumberOfThreads(threads);
    vtkNew<ProgressLog> progress;
    f->AddObserver(vtkCommand::ProgressEvent, progress);
    vtkNew<MessageLog> log;
    ASSERT_EQ(jointmesh_test::Run(f, log), 1) << log->AllErrors();
    const std::vector<double>& v = progress->values;
    std::string list;
    for (double p : v) list += std::to_string(p) + " ";
    ASSERT_FALSE(v.empty());
    EXPECT_DOUBLE_EQ(v.back(), 1.0) << list;
    for (std::size_t k = 1; k < v.size(); ++k)
      EXPECT_GE(v[k], v[k - 1]) << threads << " threads, " << k << ": " << list;
    std::set<double> between;
    for (double p : v)
      if (p > 0.0 && p < 1.0) between.insert(p);
    EXPECT_GT(between.size(), 5u) << threads << " threads: " << list;
    EXPECT_LT(*std::min_element(v.begin(), v.end()), 0.1) << list;  // starts low
    std::printf("%d threads, %zu reports: %s\n", threads, v.size(), list.c_str());
  }
}
