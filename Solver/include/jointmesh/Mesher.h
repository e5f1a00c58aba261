// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file Mesher.h
/// @brief The one entry point of the solver: a joint network and options in, nodes, triangles
/// and a run report out.

#include "jointmesh/Diagnostics.h"
#include "jointmesh/Geometry.h"
#include "jointmesh/Quality.h"
#include "jointmesh/Relaxation.h"
#include "jointmesh/Seeding.h"
#include "jointmesh/Types.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace jointmesh {

enum class Method {
  Paper = 0,       ///< the paper's method: split faces, gap between faces that meet
  Conforming = 1,  ///< joints meshed whole, one node shared on every intersection (ConformingMesher.h)
};

/// The accepted range of MeshOptions::convergenceOverlap (max overlap / r): at balance E3's packing
/// overlaps about 0.1 r, so 0.001 is already out of reach (only the step limit or an abort ends the
/// run), and 1 accepts centres r apart. The filter clamps to the same range.
constexpr double kMinConvergenceOverlap = 0.001;
constexpr double kMaxConvergenceOverlap = 1.0;

/// The accepted range of MeshOptions::tractionFactor: 0 (no pull toward the face centre) to ten
/// times the paper's 0.02. The filter clamps to the same range.
constexpr double kMinTractionFactor = 0.0;
constexpr double kMaxTractionFactor = 0.2;

/// Every option with its default. The filter's C++ initialisers and the ParaView XML use the
/// same defaults (Testing checks they agree).
struct MeshOptions {
  Method method = Method::Conforming;  ///< the default since issue 5
  double particleRadius = 0.0;         ///< 0: automatic, E1 rounded down to one digit
  std::uint32_t randomSeed = 1;        ///< fixes every random choice
  int maximumNumberOfSteps = 20000;    ///< relaxation step limit (hitting it is reported)
  double convergenceOverlap = 0.2;     ///< converged when max overlap / r is below this
  int numberOfThreads = 0;             ///< 0: all cores
  bool clipToDomain = false;           ///< clip joints to `domain` (or the network's domain)
  std::optional<Box> domain;
  bool removeSmallFaces = false;     ///< paper rule: drop faces with an edge < 4r (reported)
  bool skipBadJoints = false;        ///< mesh the valid joints, report the invalid ones
  double planarityTolerance = 1e-6;  ///< relative to the joint's diameter
  /// Paper method only: the paper's own start and dynamics, to reproduce its examples: random
  /// interior placement (E4) and the damped explicit integrator, with the project's sliding at the
  /// E15 limit and per-particle velocity quenching (split faces do not converge without them),
  /// instead of PaperMethodSeedOptions / PaperMethodRelaxOptions. Needs about 20 times more steps
  /// (dfn128: about 6000 instead of 140-580; docs/RELAXATION.md).
  bool faithfulPaper = false;
  /// Paper method only: E13's traction k_g = tractionFactor k_n r / D_max. The paper's 0.02 is
  /// the default; with it the largest networks (5,000 faces) keep a few contacts where joints
  /// cross just above the 0.2 r criterion, and 0.01 converges them (docs/RELAXATION.md).
  double tractionFactor = 0.02;
  /// Paper method only, not with faithfulPaper (whose damped dynamics plateau for thousands of
  /// steps before they converge): stop the relaxation when its max overlap has not improved by
  /// 1% in this many steps (reported as a stall, not converged); 0: only the step limit stops it. A run that
  /// cannot reach the criterion (the paper's traction on thousands of faces) then ends after a
  /// few thousand steps instead of running to the 20,000-step limit.
  int stallSteps = 2000;
};

/// Fraction done in [0, 1] and the current max overlap / r; return false to abort.
using ProgressCallback = std::function<bool(double fraction, double maxOverlap)>;

struct RunReport {
  double radius = 0;
  std::size_t particles = 0;
  std::size_t faces = 0;
  int steps = 0;
  bool converged = false;
  bool aborted = false;
  bool stalled = false;   ///< Paper: stopped on MeshOptions::stallSteps (not converged)
  double maxOverlap = 0;  ///< max overlap / r at the end
  /// Paper: particle-steps integrated; below particles x steps when faces slept
  /// (RelaxOptions::sleepingFaces). 0 for the conforming method.
  double awakeParticleSteps = 0;
  /// Per phase. Paper: wall seconds. Conforming: geometry in wall seconds; seed, relax and
  /// triangulate (with the smoothing) summed over the joints, which run in parallel
  /// (thread-seconds, so they can exceed secondsTotal).
  double secondsGeometry = 0, secondsSeed = 0, secondsRelax = 0, secondsTriangulate = 0;
  double secondsTotal = 0;  ///< wall seconds of the whole MeshNetwork call
  QualityStats quality;
  std::vector<RemovedFace> removedFaces;
  std::vector<Diagnostic> diagnostics;
};

/// An intersection line of the conforming method as a chain of mesh nodes.
struct IntersectionLine {
  int jointIdA = 0, jointIdB = 0;  ///< user joint ids of the two joints
  std::vector<int> nodes;          ///< node indices in order along the line
};

/// Structure of arrays: node i is (position[i], face[i], joint[i], ...).
struct MeshResult {
  std::vector<Vec3> nodes;
  std::vector<int> nodeFace;       ///< face index
  std::vector<int> nodeJointId;    ///< user joint id
  std::vector<char> nodeBoundary;  ///< 1 for a boundary particle
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleFace;
  std::vector<int> triangleJointId;
  std::vector<int> triangleSetId;
  std::vector<double> triangleQuality;  ///< radius ratio
  /// Conforming method: 1 for a node on an intersection (empty for the Paper method).
  std::vector<char> nodeOnIntersection;
  /// Conforming method: every intersection segment as a polyline of nodes (empty for Paper).
  std::vector<IntersectionLine> intersections;
  RunReport report;
};

/// Meshes a network. Throws JointMeshError (naming the joint) on input it cannot mesh;
/// an abort from `progress` returns the state reached with report.aborted set.
MeshResult MeshNetwork(const JointNetwork& network, const MeshOptions& options,
                       const ProgressCallback& progress = {});

/// The seeding options of MeshNetwork's Paper method: the paper's E2-E4 counts and r_min, with
/// the project's gentler start (docs/RELAXATION.md, "Paper method defaults"): interior from a
/// jittered hexagonal lattice, the two halves' rows on a split chord moved 1 r into their own
/// faces, and interior particles kept 1.8 r from other faces' boundary particles. SeedOptions{}
/// (radius and seed set) is the paper's random placement.
SeedOptions PaperMethodSeedOptions(double radius, std::uint32_t seed, int threads);

/// The options of MeshNetwork's Paper method with MeshOptions::faithfulPaper: the paper's random
/// placement and the damped integrator with sliding at E15 and velocity quenching.
SeedOptions FaithfulPaperSeedOptions(double radius, std::uint32_t seed, int threads);
RelaxOptions FaithfulPaperRelaxOptions();

/// The relaxation options of MeshNetwork's Paper method: E5-E16 with the paper's k_g, limits
/// and convergence rule, integrated by FIRE (no contact or global damping, dt up to 0.6, alpha 0.2),
/// sliding at the E15 limit, E14 restored after the plane projection, face normals kept
/// within 3 degrees of their initial direction, sleeping faces and a 1.5 r skin
/// (docs/RELAXATION.md). MeshNetwork adds one E16 plane per joint (planeGroup). RelaxOptions{} is
/// the plain damped integrator (what the conforming method uses).
RelaxOptions PaperMethodRelaxOptions();

/// E1: D_max / 60 rounded down to one significant digit (0.1273 -> 0.1).
double AutomaticRadius(double dMax);

}  // namespace jointmesh
