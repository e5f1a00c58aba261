// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file MeshOptions.h
/// @brief Every option of MeshNetwork with its default: the common ones, then one block per
/// concern (geometry, the Paper method, the Conforming method).

#include "jointmesh/Distributed.h"
#include "jointmesh/geometry/PrepareNetwork.h"
#include "jointmesh/relax/RelaxOptions.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace jointmesh {

enum class Method {
  Paper = 0,       ///< the paper's method: split faces, gap between faces that meet
  Conforming = 1,  ///< joints meshed whole, one node shared on every intersection (docs/CONFORMING.md)
};

/// The accepted range of MeshOptions::convergenceOverlap (max overlap / r): at balance E3's packing
/// overlaps about 0.1 r, so 0.001 is already out of reach (only the step limit or an abort ends the
/// run), and 1 accepts centres r apart. The filter clamps to the same range.
constexpr double kMinConvergenceOverlap = 0.001;
constexpr double kMaxConvergenceOverlap = 1.0;

/// The accepted range of PaperOptions::tractionFactor: 0 (no pull toward the face centre) to ten
/// times the paper's 0.02. The filter clamps to the same range.
constexpr double kMinTractionFactor = 0.0;
constexpr double kMaxTractionFactor = 0.2;

/// The default of MeshOptions::maximumNumberOfNodes (and of the filter's MaximumNumberOfNodes).
constexpr double kDefaultMaximumNumberOfNodes = 5e7;
/// Memory a node of the run costs, roughly (particle state, neighbour list, triangles, output):
/// the figure the resource guard's message quotes. Measured: dfn128 conforming at r = 0.03,
/// 248k nodes in 60 MB peak (about 240 bytes a node); 400 leaves room for the Paper method and
/// the VTK outputs.
constexpr double kBytesPerNodeEstimate = 400.0;

/// Options of the Paper method (MeshOptions::paper).
struct PaperOptions {
  bool removeSmallFaces = false;  ///< the paper's rule: drop faces with an edge < 4r (reported)
  /// The paper's own start and dynamics, to reproduce its examples: random interior placement
  /// (E4) and the damped explicit integrator, with the project's sliding at the E15 limit and
  /// per-particle velocity quenching (split faces do not converge without them), instead of
  /// PaperMethodSeedOptions / PaperMethodRelaxOptions. Needs about 20 times more steps (dfn128:
  /// about 6000 instead of 140-580; docs/RELAXATION.md).
  bool faithfulPaper = false;
  /// E13's traction k_g = tractionFactor k_n r / D_max. The paper's 0.02 is the default; with it
  /// alone the largest networks (5,000 faces) keep a few contacts on their widest faces just
  /// above the 0.2 r criterion, so the relaxation halves k_g once its max overlap has stalled
  /// for 500 steps (not with faithfulPaper; docs/METHOD.md, "Traction relief").
  double tractionFactor = kDefaultTractionFactor;
  /// Not with faithfulPaper (whose damped dynamics plateau for thousands of steps before they
  /// converge): stop the relaxation when its max overlap has not improved by 1% in this many
  /// steps (reported as a stall, not converged); 0: only the step limit stops it. A run that
  /// cannot reach the criterion (the paper's traction on thousands of faces) then ends after a
  /// few thousand steps instead of running to the 20,000-step limit.
  int stallSteps = 2000;
};

/// How many interior particles a joint gets.
enum class InteriorCount {
  E3 = 0,         ///< ceil(S / (pi r^2) + n_b / 2) - n_b - n_i (the paper's count minus the 1D nodes)
  Hexagonal = 1,  ///< round(S / (2 sqrt(3) r^2) - n_b / 2 - n_i): a hexagonal packing at spacing 2r
};

/// Where a joint's interior particles start.
enum class ConformingSeeding {
  Random = 0,   ///< uniform random points, 1.3 r apart (lowered after many misses)
  Lattice = 1,  ///< a hexagonal lattice at the count's density, then random points for the rest
};

/// Options of the conforming method (MeshOptions::conforming): its pipeline beyond the common
/// options, docs/CONFORMING.md.
struct ConformingOptions {
  InteriorCount count = InteriorCount::E3;
  ConformingSeeding seeding = ConformingSeeding::Lattice;
  /// Lattice seeding: the lattice spacing is the count's (about 1.9 r for E3), at least this
  /// times r and at most 2 r.
  double latticeSpacingMin = 1.7;
  /// Lattice seeding: the spacing is corrected once so that the lattice holds the count (the
  /// rest is seeded at random otherwise).
  bool latticeFit = false;
  /// Relaxation step limit of the conforming method (the smaller of this and
  /// MeshOptions::maximumNumberOfSteps; 0 = no relaxation). The fixed 1D nodes keep some overlap
  /// above the paper's 0.2 r criterion for ever, so the relaxer always runs to its limit (reported,
  /// RunReport::converged = false). From the lattice start 20 steps give the quality of 500
  /// (dfn128: mean q 0.9826 both, docs/CONFORMING.md); the smoothing does the rest.
  int maxRelaxSteps = 20;
  /// Relaxation integrator of the conforming method (RelaxOptions::Integration::kind). With Fire the
  /// contact and global damping are off and FIRE's dt reaches 0.6, alpha restarts at 0.2, as on
  /// MeshNetwork's paper path. Measured no better than Damped here (docs/CONFORMING.md).
  Integrator relaxIntegrator = Integrator::Damped;
  /// Stall criterion (0 = off): the relaxation of a joint stops when its max overlap has not
  /// fallen below (1 - stallImprovement) times its best value of stallChecks checks earlier
  /// (a check every 10 steps). The run is then reported as stopped on the stall, not converged.
  /// Off: with the lattice start the 20-step budget ends the run first (measured from the random
  /// start: 3 checks stop dfn128's joints after 40-160 steps, mean q 0.978, docs/CONFORMING.md).
  int stallChecks = 0;
  double stallImprovement = 0.01;
  /// Smoothing: the joint is re-triangulated only once some node has moved more than this times
  /// r since the last triangulation (0: after every sweep). The sweeps move nodes by a few
  /// hundredths of r, so the connectivity rarely changes: on dfn128 0.5 r makes about 3
  /// triangulations per joint instead of about 60, with the same quality.
  double smoothingRetriangulate = 0.5;
  /// Interior particles closer than this times r to a constraint edge after relaxation are
  /// removed (they would make slivers against the fixed 1D nodes).
  double edgeClearance = 0.5;
  /// DistMesh-style smoothing sweeps on the Delaunay edges after triangulation (interior nodes
  /// only, re-triangulated after); 0 disables it.
  int smoothingIterations = 100;
  /// Smoothing spring rest length, times the RMS Delaunay edge length (DistMesh's Fscale).
  double smoothingScale = 1.2;
  /// Smoothing step: a node moves by this times the sum of its spring forces (DistMesh's deltat).
  double smoothingStep = 0.3;
  /// The smoothing stops after a sweep in which no node moved more than this times r; 0 runs
  /// every sweep.
  double smoothingTolerance = 0.01;

  /// Local refinement near small features (DiscretizeGraphs' grading): the size grows by this
  /// per unit length away from a feature; the refined interior particles are seeded at the local
  /// size and held fixed in the relaxation (which knows one radius), then smoothed. 0 disables it;
  /// 0.4 was much worse on dfn128 (docs/CONFORMING.md), so it is off.
  double grading = 0.0;
  /// Corner nodes: split every angle >= 75 degrees at a graph vertex into ~60-degree sectors
  /// with fixed interior nodes (see conforming/CornerNodes.h). Slightly worse on dfn128, so off.
  bool cornerNodes = false;
  /// Local Delaunay refinement after the smoothing: up to this many rounds of inserting the
  /// circumcentre of every triangle with an angle under refineAngleDeg (or splitting a boundary
  /// piece no other joint uses, when the circumcentre encroaches it), except at and inside acute
  /// graph angles; shared 1D nodes and graph vertices never move. 0 disables it.
  int refineRounds = 10;
  double refineAngleDeg = 20.0;
  /// Quality smoothing last, on the final connectivity: up to this many sweeps moving each free
  /// node whose incident triangles have q < starBelow where the smallest q of those triangles
  /// rises (see conforming/ImproveStars.h). 0 disables it.
  int starSweeps = 10;
  double starBelow = 0.9;
  /// Shared pieces (intersections, boundary pieces of several joints) that the local refinement
  /// needs split are split in every joint that has them between passes, then those joints are
  /// finished again; at most this many passes (0: shared pieces are never split). Pieces shorter
  /// than minSplitLength r are not split.
  int splitPasses = 2;
  double minSplitLength = 0.02;
  /// Only triangles with an angle under this request shared splits (a split makes a graded
  /// transition on the other joint too; 20 degrees cost p01 on dfn128, docs/CONFORMING.md).
  double splitAngleDeg = 10.0;
};

/// Where the size field's per-joint base size h_j comes from (SizeFieldOptions::mode).
enum class SizeFieldMode {
  Uniform = 0,      ///< h_j = 2r for every joint (r: MeshOptions::particleRadius or E1's rule)
  ByJointSize = 1,  ///< h_j = D_j / elementsAcross (D_j the joint's diameter), clamped
  FromArray = 2,    ///< h_j = jointSizes[input index], clamped
};

/// The conforming method's size field (issue 12, docs/CONFORMING.md "Size field"): a base size
/// h_j per joint, refined to h / k on every intersection line and growing by `gradation` per
/// unit length away from it, all sources combined by minimum. The Paper method ignores it (a
/// Warning says so when it is not uniform). The defaults (Uniform, k = 1) are today's mesh bit
/// for bit.
struct SizeFieldOptions {
  SizeFieldMode mode = SizeFieldMode::Uniform;
  /// ByJointSize: N, the elements across a joint's diameter (h_j = D_j / N). > 0.
  double elementsAcross = 10.0;
  /// ByJointSize and FromArray: h_j is clamped to [minimumSize, maximumSize]; 0 = no limit.
  double minimumSize = 0.0;
  double maximumSize = 0.0;
  /// FromArray: one size per input joint (indexed like JointNetwork::joints), each > 0 and finite.
  std::vector<double> jointSizes;
  /// k >= 1: the size on every intersection line is the smaller of its two joints' sizes over k
  /// (1: no refinement).
  double intersectionRefinement = 1.0;
  /// g > 0: the size grows by g per unit length away from a smaller size (an intersection line,
  /// a smaller joint's nodes on a shared piece), h(x) = min(h_j, h_i + g |x - x_i|).
  double gradation = 0.5;
  /// False for the defaults: the pipeline is then exactly the uniform one.
  bool Active() const { return mode != SizeFieldMode::Uniform || intersectionRefinement > 1.0; }
};

/// Every option with its default. The filter's C++ initialisers and the ParaView XML use the
/// same defaults (Testing checks they agree).
struct MeshOptions {
  Method method = Method::Conforming;  ///< the default since issue 5
  double particleRadius = 0.0;         ///< 0: automatic, E1 rounded down to one digit
  std::uint32_t randomSeed = 1;        ///< fixes every random choice
  int maximumNumberOfSteps =
      kDefaultMaximumNumberOfSteps;                        ///< relaxation step limit (hitting it is reported)
  double convergenceOverlap = kDefaultConvergenceOverlap;  ///< converged when max overlap / r is below this
  int numberOfThreads = 0;                                 ///< 0: all cores
  /// Resource guard: a run whose estimated node count (per joint S / (pi r^2) + P / (2 r), the
  /// paper's E3 count with every boundary particle, for both methods) exceeds this is refused
  /// before anything that grows with it is allocated, with the estimate and its memory in the
  /// message (about kBytesPerNodeEstimate bytes a node). Must be >= 1.
  double maximumNumberOfNodes = kDefaultMaximumNumberOfNodes;
  /// Validation (planarity tolerance), clipping to a domain, skipping bad joints.
  GeometryOptions geometry;
  PaperOptions paper;
  ConformingOptions conforming;
  /// The conforming method's graded sizes (issue 12); the default is the uniform spacing 2r.
  SizeFieldOptions sizeField;
  /// Conforming method under MPI (issue 15): this rank meshes only the joints it owns
  /// (BalanceJoints); the default is one rank. The Paper method ignores it.
  RankExchange distributed;
};

/// Fraction done in [0, 1] and the current max overlap / r; return false to abort.
using ProgressCallback = std::function<bool(double fraction, double maxOverlap)>;

}  // namespace jointmesh
