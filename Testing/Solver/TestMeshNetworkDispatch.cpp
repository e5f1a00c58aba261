// SPDX-License-Identifier: GPL-3.0-or-later
// MeshNetwork dispatches on MeshOptions::method: the default (Conforming) gives MeshConforming's
// mesh with its intersection lines, Paper the split faces without any.
#include "TestSupport.h"
#include "conforming/MeshConforming.h"
#include "jointmesh/MeshNetwork.h"
#include "jointmesh/paper/SplitPaper.h"
#include "paper/Seeding.h"

#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace jointmesh {
namespace {

TEST(MesherDispatch, DefaultIsConformingAndEqualsMeshConforming) {
  const JointNetwork net = test::LoadCase("two_joints");
  const MeshOptions options;
  ASSERT_EQ(options.method, Method::Conforming);
  const MeshResult m = MeshNetwork(net, options);
  const MeshResult direct =
      MeshConforming(PrepareNetwork(net, {}), options, AutomaticRadius(6 * std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(m.report.radius, 0.1);           // E1 on D_max = 6 sqrt(2)
  EXPECT_EQ(m.report.faces, 2u);                    // a face is a whole joint
  ASSERT_EQ(m.intersections.size(), 1u);            // the one segment x = 0, z = 0, y in [0, 3]
  EXPECT_EQ(m.intersections[0].nodes.size(), 16u);  // 3 / 2r = 15 pieces
  EXPECT_EQ(m.nodeOnIntersection.size(), m.nodes.size());
  EXPECT_EQ(std::count(m.nodeOnIntersection.begin(), m.nodeOnIntersection.end(), 1), 16);
  EXPECT_EQ(m.nodes, direct.nodes);
  EXPECT_EQ(m.triangles, direct.triangles);
}

TEST(MesherDispatch, PaperWhenSelected) {
  MeshOptions options;
  options.method = Method::Paper;
  const MeshResult m = MeshNetwork(test::LoadCase("two_joints"), options);
  EXPECT_EQ(m.report.faces, 3u);  // the paper's §3.1: joint A split in two
  EXPECT_TRUE(m.intersections.empty());
  EXPECT_TRUE(m.nodeOnIntersection.empty());
  EXPECT_FALSE(m.triangles.empty());
  // Paper mode's phases run one after the other, each timed on the wall clock: the total holds them.
  const RunReport& r = m.report;
  EXPECT_GT(r.secondsRelax, 0.0);
  EXPECT_GE(r.secondsTotal, r.secondsGeometry + r.secondsSeed + r.secondsRelax + r.secondsTriangulate);
}

TEST(MesherDispatch, TotalSecondsOfAConformingRun) {
  const MeshResult m = MeshNetwork(test::LoadCase("three_orthogonal"), MeshOptions{});
  EXPECT_GT(m.report.secondsGeometry, 0.0);
  EXPECT_GE(m.report.secondsTotal, m.report.secondsGeometry);
}

TEST(MesherDispatch, AbsurdOptionsAreRefusedWithTheirName) {
  const JointNetwork net = test::LoadCase("two_joints");
  const auto message = [&](const MeshOptions& o) {
    try {
      MeshNetwork(net, o);
    } catch (const JointMeshError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (double overlap : {0.0, 0.0009, 1.01, std::nan("")}) {
    MeshOptions o;
    o.convergenceOverlap = overlap;
    EXPECT_NE(message(o).find("ConvergenceOverlap"), std::string::npos) << overlap;
  }
  MeshOptions o;
  o.maximumNumberOfSteps = 0;  // both ends of the range are accepted
  o.convergenceOverlap = kMaxConvergenceOverlap;
  EXPECT_EQ(message(o), "");
  o.convergenceOverlap = kMinConvergenceOverlap;
  EXPECT_EQ(message(o), "");
  for (double traction : {-0.001, 0.21, std::nan("")}) {
    MeshOptions t;
    t.paper.tractionFactor = traction;
    EXPECT_NE(message(t).find("TractionFactor"), std::string::npos) << traction;
  }
  o.paper.tractionFactor = kMinTractionFactor;
  EXPECT_EQ(message(o), "");
  o.paper.tractionFactor = kMaxTractionFactor;
  EXPECT_EQ(message(o), "");
  o.particleRadius = -1;
  EXPECT_NE(message(o).find("ParticleRadius"), std::string::npos);
  o.particleRadius = 0;
  o.numberOfThreads = -2;
  EXPECT_NE(message(o).find("NumberOfThreads"), std::string::npos);
}

// FaithfulPaper: the seeded nodes (no relaxation) are exactly the paper's random placement of
// SeedOptions{} on the split faces, the default start is not, and both relax to convergence.
TEST(MesherDispatch, FaithfulPaperStartsFromThePapersPlacement) {
  const JointNetwork net = test::LoadCase("two_joints");
  MeshOptions o;
  o.method = Method::Paper;
  o.maximumNumberOfSteps = 0;
  o.paper.faithfulPaper = true;
  const MeshResult faithful = MeshNetwork(net, o);
  o.paper.faithfulPaper = false;
  const MeshResult lattice = MeshNetwork(net, o);

  const NetworkGeometry geometry = PrepareNetwork(net, {});
  std::vector<PlanarPolygon> faces;
  for (const Face& f : SplitPaper(geometry, {}).faces) faces.push_back(f.polygon);
  SeedOptions paper;
  paper.radius = 0.1;  // E1 on two_joints
  paper.seed = o.randomSeed;
  SeedReport seedReport;
  const Particles seeded = SeedParticles(faces, paper, seedReport);
  ASSERT_EQ(faithful.nodes.size(), seeded.Size());
  for (std::size_t i = 0; i < seeded.Size(); ++i) EXPECT_EQ(faithful.nodes[i], seeded.Position(i)) << i;
  ASSERT_EQ(lattice.nodes.size(), faithful.nodes.size());  // both keep E3's count
  EXPECT_NE(lattice.nodes, faithful.nodes);

  for (bool f : {true, false}) {
    MeshOptions relaxed;
    relaxed.method = Method::Paper;
    relaxed.paper.faithfulPaper = f;
    const MeshResult m = MeshNetwork(net, relaxed);
    EXPECT_TRUE(m.report.converged) << f;
    EXPECT_LT(m.report.maxOverlap, 0.2) << f;
  }
}

// TractionFactor reaches the Paper method's relaxation: with no pull (0) and with ten times the
// paper's (0.2, the range's ends) the nodes differ, and the strong pull draws every face's cloud
// closer to its centre (mean distance of the nodes from their face's mean node).
TEST(MesherDispatch, TractionFactorReachesThePaperRelaxation) {
  const JointNetwork net = test::LoadCase("three_orthogonal");
  const auto meanRadius = [](const MeshResult& m) {
    std::map<int, std::pair<Vec3, int>> centre;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      auto& [sum, count] = centre.try_emplace(m.nodeFace[i], Vec3::Zero(), 0).first->second;
      sum += m.nodes[i];
      ++count;
    }
    double total = 0.0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const auto& [sum, count] = centre.at(m.nodeFace[i]);
      total += (m.nodes[i] - sum / count).norm();
    }
    return total / static_cast<double>(m.nodes.size());
  };
  MeshOptions o;
  o.method = Method::Paper;
  o.maximumNumberOfSteps = 500;  // the strong pull does not converge (measured 0.61 r at 20,000)
  o.paper.tractionFactor = kMinTractionFactor;
  const MeshResult none = MeshNetwork(net, o);
  o.paper.tractionFactor = kMaxTractionFactor;
  const MeshResult strong = MeshNetwork(net, o);
  ASSERT_EQ(none.nodes.size(), strong.nodes.size());  // E3's count either way
  EXPECT_NE(none.nodes, strong.nodes);
  EXPECT_LT(meanRadius(strong), meanRadius(none));
}

// StallSteps: a Paper run whose criterion is out of reach (0.001 r) stops once its max overlap
// has not improved by 1% in that many steps, reported as a stall (not converged, not aborted,
// a warning saying so); with 0, or on the faithful path, it runs to the step limit.
TEST(MesherDispatch, PaperStallIsReportedNotConverged) {
  const JointNetwork net = test::LoadCase("two_joints");
  MeshOptions o;
  o.method = Method::Paper;
  o.convergenceOverlap = kMinConvergenceOverlap;
  o.maximumNumberOfSteps = 3000;
  o.paper.stallSteps = 100;
  const MeshResult stalled = MeshNetwork(net, o);
  EXPECT_TRUE(stalled.report.stalled);
  EXPECT_FALSE(stalled.report.converged);
  EXPECT_FALSE(stalled.report.aborted);
  EXPECT_GT(stalled.report.steps, 100);
  EXPECT_LT(stalled.report.steps, o.maximumNumberOfSteps);
  bool warned = false;
  for (const Diagnostic& d : stalled.report.diagnostics)
    warned = warned || d.message.rfind("relaxation stalled", 0) == 0;
  EXPECT_TRUE(warned);
  EXPECT_FALSE(stalled.triangles.empty());  // the mesh is built from the stalled state

  o.paper.stallSteps = 0;
  o.maximumNumberOfSteps = 300;
  const MeshResult limit = MeshNetwork(net, o);
  EXPECT_FALSE(limit.report.stalled);
  EXPECT_EQ(limit.report.steps, 300);

  // The faithful path (the paper's dynamics) is stopped by the step limit only.
  o.paper.stallSteps = 100;
  o.paper.faithfulPaper = true;
  const MeshResult faithful = MeshNetwork(net, o);
  EXPECT_FALSE(faithful.report.stalled);
  EXPECT_EQ(faithful.report.steps, 300);

  o.paper.stallSteps = -1;
  EXPECT_THROW(MeshNetwork(net, o), JointMeshError);
}

// Issue 16: the Paper method's progress moves steadily. dfn128 converges after some 180 of its
// 20,000 allowed steps: steps / maxSteps alone stayed under 1% and then jumped to done. The
// fractions reported (the relaxation's estimated from its max overlap's approach to the
// criterion, and the phases' shares) never go back, start low, end at 1, and no step between
// consecutive reports (from 0 at the start to 1 when done) exceeds 0.35. Observation only: the
// mesh is the one of a run without a callback.
TEST(MesherDispatch, PaperProgressMovesSteadily) {
  const JointNetwork net = test::LoadCase("dfn128");
  MeshOptions o;
  o.method = Method::Paper;
  o.randomSeed = 1;
  std::vector<double> fractions;
  const MeshResult m = MeshNetwork(net, o, [&](double fraction, double) {
    fractions.push_back(fraction);
    return true;
  });
  ASSERT_TRUE(m.report.converged);
  std::string list;
  for (double f : fractions) list += std::to_string(f) + " ";
  ASSERT_GE(fractions.size(), 3u) << list;
  EXPECT_LT(fractions.front(), 0.1) << list;
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0) << list;
  double largestJump = fractions.front();
  for (std::size_t k = 1; k < fractions.size(); ++k) {
    EXPECT_GE(fractions[k], fractions[k - 1]) << k << ": " << list;
    largestJump = std::max(largestJump, fractions[k] - fractions[k - 1]);
  }
  largestJump = std::max(largestJump, 1.0 - fractions.back());
  EXPECT_LE(largestJump, 0.35) << list;
  std::printf("%zu reports, largest jump %.4f: %s\n", fractions.size(), largestJump, list.c_str());

  const MeshResult quiet = MeshNetwork(net, o);
  EXPECT_EQ(m.nodes, quiet.nodes);
  EXPECT_EQ(m.triangles, quiet.triangles);
}

}  // namespace
}  // namespace jointmesh
