// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file ConformingMesher.h
/// @brief The conforming method (issue 5, METHOD.md §6): every joint meshed whole on its planar
/// straight-line graph, with one node shared by all joints on every intersection segment.
///
/// Pipeline (docs/CONFORMING.md gives the reasoning and the measurements):
/// 1. DiscretizeGraphs: graph vertices of all joints matched in 3D (kNodeMatchTolerance), then
///    nodes along every graph edge, each edge discretised once in 3D and shared by every joint
///    that has it (1D nodes).
/// 2. Interior particles per joint, started on a hexagonal lattice, relaxed briefly with the 1D
///    nodes held fixed.
/// 3. Constrained Delaunay triangulation per joint, every graph edge (split at its 1D nodes) a
///    constraint, DistMesh-style smoothing.
/// 4. Local Delaunay refinement of the triangles under 20 degrees at small features: boundary
///    pieces of one joint split at once, shared pieces split in every joint that has them between
///    passes; then a quality smoothing of the free nodes on the final connectivity.

#include "jointmesh/Diagnostics.h"
#include "jointmesh/Geometry.h"
#include "jointmesh/Mesher.h"
#include "jointmesh/Types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace jointmesh {

/// Graph vertices of different joints closer than this times the network's largest joint
/// diameter are one node (the same triple point computed in different planes differs by
/// rounding only, ~1e-15 relative; BuildJointGraphs merges within one joint at 1e-10 times the
/// joint's diameter).
constexpr double kNodeMatchTolerance = 1e-9;

/// One joint's share of the 1D discretisation.
struct JointNodes1D {
  std::vector<int> nodes;                         ///< #n global 1D node ids on this joint's graph
  std::vector<Vec2> nodes2d;                      ///< #n positions in the joint's plane frame
  std::vector<std::array<int, 2>> boundaryEdges;  ///< local indices (into nodes), boundary pieces
  std::vector<std::array<int, 2>> innerEdges;     ///< local indices, intersection segment pieces
};

/// An intersection segment as a chain of 1D nodes, p0 to p1.
struct IntersectionPolyline {
  int segment = 0;  ///< index into NetworkGeometry::segments
  int jointA = 0;   ///< joint indices (NetworkGeometry::joints), as in the segment
  int jointB = 0;
  std::vector<int> nodes;  ///< global 1D node ids in order from p0 to p1
};

/// A small feature found while discretising (reported as a Warning diagnostic too).
struct SmallFeature {
  enum class Kind { ShortEdge, CloseVertices, AcuteAngle, CollapsedEdge };
  Kind kind = Kind::ShortEdge;
  int joint = 0;        ///< joint index where it was seen
  int otherJoint = -1;  ///< the other joint of the intersection involved, -1 if none
  Vec3 where = Vec3::Zero();
  double size = 0.0;  ///< a length (ShortEdge, CloseVertices) or an angle in degrees (AcuteAngle)
};

const char* ToString(SmallFeature::Kind kind);

struct Discretization1D {
  std::vector<Vec3> nodes;           ///< #N global 1D node positions
  std::vector<char> onIntersection;  ///< #N: 1 when on an intersection segment
  std::vector<char> onBoundary;      ///< #N: 1 when on the boundary of some joint
  std::vector<char> isVertex;        ///< #N: 1 for a graph vertex (corner, segment end, triple point)
  std::vector<double> nodeSize;  ///< #N: local spacing at the node (spacing, or less near a small feature)
  std::vector<JointNodes1D> joints;             ///< one per NetworkGeometry joint
  std::vector<IntersectionPolyline> polylines;  ///< one per segment of positive length
  std::vector<SmallFeature> features;
  std::vector<Diagnostic> diagnostics;
  double matchTolerance = 0.0;  ///< absolute 3D matching distance used
};

/// 1D discretisation of all joint graphs at target spacing `spacing` (2r): a node at every
/// graph vertex, matched across joints in 3D within kNodeMatchTolerance * D_max; every distinct
/// edge (a pair of matched vertices) split into max(1, round(L / spacing)) equal pieces once, in
/// 3D, so joints sharing the edge share its nodes. Each joint's 2D node positions interpolate its
/// own graph's 2D vertices (boundary nodes lie on the polygon's edges to rounding). Edges shorter
/// than `smallFeatureFactor * spacing`, and vertex pairs of one joint closer than that without an
/// edge between them, and angles below `acuteAngleDeg` between two edges at a vertex, are
/// reported as small features. With `grading` > 0 the spacing is refined near every vertex or
/// vertex-to-edge distance shorter than `spacing`: local size h(t) = min(spacing, h_i + grading
/// |t - t_i|) (the size grows by `grading` per unit length away from the feature), and an edge
/// gets round(integral of 1 / h) pieces at equal steps of that integral. Deterministic.
/// @param geometry the network (joints, segments)
/// @param graphs one graph per joint, BuildJointGraphs(geometry)
/// @param spacing target node spacing along edges (> 0)
Discretization1D DiscretizeGraphs(const NetworkGeometry& geometry, const std::vector<JointGraph>& graphs,
                                  double spacing, double smallFeatureFactor = 0.5,
                                  double acuteAngleDeg = 20.0, double grading = 0.0);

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

/// Options of the conforming pipeline beyond MeshOptions.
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
  /// Relaxation integrator of the conforming method (RelaxOptions::integrator). With Fire the
  /// contact and global damping are off and FIRE's dt reaches 0.6, alpha restarts at 0.2, as on
  /// MeshNetwork's paper path. Measured no better than Damped here (docs/CONFORMING.md).
  RelaxOptions::Integrator relaxIntegrator = RelaxOptions::Integrator::Damped;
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
  /// with fixed interior nodes (see MeshConforming.cpp). Slightly worse on dfn128, so off.
  bool cornerNodes = false;
  /// Local Delaunay refinement after the smoothing: up to this many rounds of inserting the
  /// circumcentre of every triangle with an angle under refineAngleDeg (or splitting a boundary
  /// piece no other joint uses, when the circumcentre encroaches it), except at and inside acute
  /// graph angles; shared 1D nodes and graph vertices never move. 0 disables it.
  int refineRounds = 10;
  double refineAngleDeg = 20.0;
  /// Quality smoothing last, on the final connectivity: up to this many sweeps moving each free
  /// node whose incident triangles have q < starBelow where the smallest q of those triangles
  /// rises (see MeshConforming.cpp). 0 disables it.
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

/// The conforming pipeline on prepared geometry, at particle radius `radius`. Nodes: the 1D
/// nodes (once each) then every joint's interior nodes; nodeFace = joint index (lowest joint for
/// a shared node), triangleFace = joint index. Fills MeshResult::nodeOnIntersection and
/// MeshResult::intersections, and report.diagnostics with the geometry's and every small
/// feature. report.secondsGeometry: pair search + intersections + graphs + 1D (wall);
/// secondsSeed, secondsRelax, secondsTriangulate (with the smoothing): summed over joints, which
/// run in parallel (thread-seconds). Per-joint results do not depend on the thread count.
MeshResult MeshConforming(const NetworkGeometry& geometry, const MeshOptions& options, double radius,
                          const ProgressCallback& progress = {}, const ConformingOptions& conforming = {});

}  // namespace jointmesh
