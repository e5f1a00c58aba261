// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointParticleMesher
 * @brief   meshes a rock-joint (fracture) network with the balanced-particle method
 *
 * The input is a vtkPolyData whose polygon cells are the joints (planar polygons, convex or
 * not, any orientation). The cell arrays `JointId` and `SetId` are carried to the output when
 * present; otherwise a joint's id is its cell index and its set id 0. A field array
 * `DomainBounds` (xmin, xmax, ymin, ymax, zmin, zmax) on the input gives the model domain used
 * by ClipToDomain when the DomainBounds property is unset.
 *
 * Two methods (Method):
 * - CONFORMING (1, the default; issue 5, docs/CONFORMING.md): every joint is meshed whole on the
 *   graph of its boundary and intersection segments; the nodes on an intersection are shared by
 *   both joints, so the mesh of the network is conforming (no gap, no duplicate node). A face is
 *   a whole joint: `FaceId` is the joint's index in id order (a node shared by several joints
 *   gets the lowest).
 * - PAPER (0): the joints are split along their intersections (the paper's method), each face is
 *   filled with particles of one radius, the particles are relaxed until they balance, and the
 *   particle centres are triangulated per face (see docs/METHOD.md); faces that meet have a gap
 *   between them and no node in common.
 *
 * Every output shares one vtkPoints with exactly one point per solver node.
 *
 * Per-joint properties: every other cell array of the input (any name, type and number of
 * components; string arrays too, value by value) is copied by JointId to the Mesh triangles of
 * that joint (PAPER: to all of its faces' triangles), to the Nodes as point arrays (a node shared
 * by several joints has the values of the lowest joint id, the one in its JointId), and to the
 * Intersections as `<name>A` and `<name>B` (the values of the joints JointA and JointB). Input
 * arrays named like an array the mesher writes itself (FaceId, Quality, Boundary,
 * OnIntersection, JointA, JointB, Kind) are not copied, with a warning; a cell array whose
 * length is not the number of input cells is an error naming it. The input's field data
 * (`SetNames` indexed by SetId, `NetworkFormat`, `Metadata`, `DomainBounds`, ...) are passed to
 * every output; the Mesh's run report replaces an input field array of the same name.
 *
 * Output port 0 ("Mesh"): the triangles, with cell arrays `JointId`, `SetId`, `FaceId` and
 * `Quality` (radius ratio 2 r_in / r_circ, 1 for an equilateral triangle); FaceId is the active
 * cell scalar; point array `OnIntersection` (1 for a node on an intersection line; all 0 for
 * PAPER, whose nodes are never shared) and `Size` (the local mesh size at the node, about 2r: the
 * size field's value for CONFORMING, 2 r_f of the node's face for PAPER). Its field data hold the run report:
 * `Method`, `ParticleRadius`, `NumberOfParticles` (nodes), `NumberOfFaces`, `NumberOfSteps`, `Relaxation`
 * (what the relaxation did, in words: DescribeRelaxation), `Converged` (PAPER only: 1 when the
 * overlap criterion was met; absent for CONFORMING, whose relaxation runs fixed steps), `Aborted`,
 * `MaximumOverlap` (max overlap / r), `SecondsGeometry`, `SecondsSeed`, `SecondsRelax`, `SecondsTriangulate`
 * (CONFORMING: summed over joints run in parallel, i.e. thread-seconds), `SecondsTotal` (wall seconds of the
 * whole run), `QualityMinimum`, `QualityP01` (1st percentile), `QualityMean`, `MinimumAngle` (degrees),
 * `TrianglesUnder20Degrees`, `TrianglesUnder10Degrees` (triangles with an angle below 20 / 10 degrees),
 * `SmallestSize`, `LargestSize` (the range of the point array `Size`),
 * CONFORMING only (issue 12): `SmallAngleFeatures`, `SmallSizeFeatures` (graph angles under 25 degrees;
 * short edges and close vertex-edge pairs under the spacing), `TrianglesUnder25Degrees` and of them
 * `TrianglesUnder25Explained` (a vertex within 3 spacings of a small feature, or within an acute angle's
 * wedge where it is narrower than the spacing) and `TrianglesUnder25Unexplained`, `SpacingVariation`
 * (per joint the coefficient of variation of the nodes' nearest-neighbour distance over the local size;
 * the median over the joints),
 * `NumberOfIntersectionLines`, `NumberOfIntersectionNodes`, `NumberOfSmallFeatures` (short edges, close
 * vertices, acute angles and collapsed edges found by the conforming discretisation; 0 for PAPER),
 * `SkippedJointIds`, `RemovedFaceJointIds`; and per rank (issue 15) `NumberOfRanks`, `Rank`,
 * `NumberOfTriangles` (whole network), `RankNumberOfParticles`, `RankNumberOfTriangles` (this
 * rank's piece), `RankSecondsTotal` (every rank's SecondsTotal, one value per rank).
 * CONFORMING under MPI: every rank receives every joint, meshes the joints it owns and outputs
 * its piece; NumberOfParticles is the whole network's, the quality, intersection and
 * diagnostic figures are the piece's. PAPER under MPI: every rank receives every joint, relaxes
 * the joints of its spatial share with a halo of the other ranks' particles and outputs their
 * faces; the pieces merged by GlobalNodeIds are the one-rank mesh bit for bit (no shared node,
 * no ghost point), and the Relaxation text ends with this rank's halo figures.
 * Points carry `GlobalNodeIds` (the point data's global ids, the same for every rank count) and
 * `vtkGhostType` (DUPLICATEPOINT on a node shared with a rank owning a lower joint), the
 * triangles `GlobalCellIds`. The accounting of every input joint (jointmesh::RunReport): `MeshedJointIds`,
 * `SkippedJointIds` with `SkippedJointReasons` (one string a skipped id), `RemovedJointIds` with
 * `RemovedJointRules` (ClipToDomain, RemoveSmallFaces, too small for ParticleRadius); a warning lists every
 * removed joint.
 *
 * Output port 1 ("Nodes"): the same points, one vertex cell per node, with point arrays
 * `JointId`, `FaceId`, `Boundary` (1 for a node on its joint's (CONFORMING) or face's (PAPER)
 * boundary) and `OnIntersection`.
 *
 * Output port 2 ("Intersections", CONFORMING only; empty for PAPER): every intersection segment
 * of two joints as one polyline cell through the mesh nodes on it, in order; its points are all
 * the mesh nodes (the same vtkPoints as the Mesh), so a polyline's point ids are Mesh point ids.
 * Cell arrays `JointA`, `JointB`: the user joint ids of the two joints (JointA < JointB is not
 * guaranteed; they are the segment's order). Consecutive nodes of a polyline are an edge of
 * triangles of both joints.
 *
 * Progress is reported from the calling thread through every phase (the geometry, then for
 * CONFORMING the graphs, the 1D discretisation, the joints' interiors weighted by area, the
 * split passes; never decreasing); for PAPER the relaxation's share follows its max overlap on
 * its way down to ConvergenceOverlap (log space).
 * SetAbortExecute(1) (from C++ or pvpython) stops the relaxation at its next check, and
 * the state reached is output with `Aborted` = 1. ParaView 5.11's GUI greys its abort button out
 * for plugin filters: a run cannot be stopped from the GUI.
 *
 * The joints are meshed in the order of their ids, so the mesh depends on the joints and the
 * options only, not on the order of the cells.
 *
 * @warning Under MPI every rank must execute the filter together (both methods exchange data
 * between the ranks while meshing).
 *
 * @warning Input the solver cannot mesh (a non-planar or degenerate polygon, a cell that is not a
 * polygon, a point id with no point) is an error naming the joint, and RequestData fails, unless
 * SkipBadJoints is on: then the valid joints are meshed and the skipped ids are listed in a
 * warning and in `SkippedJointIds`.
 *
 * The geometry properties (DomainBounds, ClipToDomain, SkipBadJoints, PlanarityTolerance) are
 * vtkJointNetworkAlgorithm's.
 *
 * @sa vtkJointSplitter vtkJointNetworkAlgorithm
 */
#ifndef vtkJointParticleMesher_h
#define vtkJointParticleMesher_h

#include "JointMeshFiltersModule.h"  // for export macro

#include "vtkJointMeshArrayNames.h"  // for the array names
#include "vtkJointNetworkAlgorithm.h"

#include <string>  // for DescribeRelaxation
#include <vector>  // for WarnAboutRun

#if !defined(__VTK_WRAP__)
namespace jointmesh {
struct JointNetwork;
struct MeshOptions;
struct MeshResult;
struct RunReport;
}  // namespace jointmesh
#endif

class JOINTMESHFILTERS_EXPORT vtkJointParticleMesher : public vtkJointNetworkAlgorithm {
 public:
  static vtkJointParticleMesher* New();
  vtkTypeMacro(vtkJointParticleMesher, vtkJointNetworkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The meshing methods (jointmesh::Method).
  enum MethodType { PAPER = 0, CONFORMING = 1 };
  /// The size field's modes (jointmesh::SizeFieldMode).
  enum SizeFieldModeType { UNIFORM = 0, BY_JOINT_SIZE = 1, FROM_ARRAY = 2 };

#if !defined(__VTK_WRAP__)
  ///@{
  /// Names of output arrays, for C++ callers; vtkJointMeshArrayNames.h has every name.
  static constexpr const char* JOINT_ID = vtkJointMeshArrayNames::JointId;
  static constexpr const char* ON_INTERSECTION = vtkJointMeshArrayNames::OnIntersection;
  static constexpr const char* JOINT_A = vtkJointMeshArrayNames::JointA;
  static constexpr const char* JOINT_B = vtkJointMeshArrayNames::JointB;
  static constexpr const char* METHOD = vtkJointMeshArrayNames::Method;
  static constexpr const char* NUMBER_OF_PARTICLES = vtkJointMeshArrayNames::NumberOfParticles;
  static constexpr const char* NUMBER_OF_FACES = vtkJointMeshArrayNames::NumberOfFaces;
  static constexpr const char* QUALITY_P01 = vtkJointMeshArrayNames::QualityP01;
  static constexpr const char* TRIANGLES_UNDER_20_DEGREES = vtkJointMeshArrayNames::TrianglesUnder20Degrees;
  static constexpr const char* TRIANGLES_UNDER_10_DEGREES = vtkJointMeshArrayNames::TrianglesUnder10Degrees;
  static constexpr const char* NUMBER_OF_INTERSECTION_LINES =
      vtkJointMeshArrayNames::NumberOfIntersectionLines;
  static constexpr const char* NUMBER_OF_INTERSECTION_NODES =
      vtkJointMeshArrayNames::NumberOfIntersectionNodes;
  static constexpr const char* NUMBER_OF_SMALL_FEATURES = vtkJointMeshArrayNames::NumberOfSmallFeatures;
  static constexpr const char* RELAXATION = vtkJointMeshArrayNames::Relaxation;
  static constexpr const char* CONVERGED = vtkJointMeshArrayNames::Converged;
  static constexpr const char* NODE_SIZE = vtkJointMeshArrayNames::NodeSize;
  static constexpr const char* SMALLEST_SIZE = vtkJointMeshArrayNames::SmallestSize;
  static constexpr const char* LARGEST_SIZE = vtkJointMeshArrayNames::LargestSize;
  ///@}

  /// What the relaxation of a run did, in words (the field array `Relaxation`): for CONFORMING
  /// "20 steps per joint, fixed for the Conforming method (smoothing follows)" (or aborted, off,
  /// none); for PAPER "converged after N steps ...", "stalled after N steps ...", "step limit N
  /// reached ...", "aborted after N steps ..." or off.
  static std::string DescribeRelaxation(const jointmesh::RunReport& report,
                                        const jointmesh::MeshOptions& options);
#endif

  ///@{
  /// The meshing method: CONFORMING (1) or PAPER (0). Default CONFORMING. Another value is kept
  /// (not clamped to a method the user did not ask for): RequestData refuses it with an error.
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// Particle radius r (mesh spacing about 2r); 0 picks it automatically from the largest joint
  /// (E1: D_max / 60 rounded down to one significant digit). Default 0. A negative radius is
  /// kept, not clamped to 0 (which would silently mean "automatic"): RequestData refuses it
  /// with an error.
  vtkSetMacro(ParticleRadius, double);
  vtkGetMacro(ParticleRadius, double);
  ///@}

  /// The particle radius of the last run: ParticleRadius, or the automatic radius when it is 0;
  /// 0 before the first run and after a failed one (ParaView's information property
  /// ParticleRadiusUsed shows it after Apply).
  vtkGetMacro(ParticleRadiusUsed, double);

  ///@{
  /// Seed of every random choice: the same seed gives the same mesh. Default 1.
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Relaxation step limit (0: no relaxation, the seeded particles are triangulated); PAPER
  /// reaching it is reported (Relaxation "step limit ... reached", Converged = 0, a warning).
  /// CONFORMING uses at most 20 steps per joint from its lattice start (its fixed intersection
  /// nodes keep some overlap, so it always runs them; smoothing follows; no Converged).
  /// Default 20000.
  vtkSetClampMacro(MaximumNumberOfSteps, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  ///@{
  /// PAPER only, not with FaithfulPaper: stop the relaxation when its max overlap has not
  /// improved by 1% in this many steps (Relaxation "stalled ...", Converged = 0, a warning); 0
  /// turns it off. Default 2000.
  vtkSetClampMacro(StallSteps, int, 0, VTK_INT_MAX);
  vtkGetMacro(StallSteps, int);
  ///@}

  ///@{
  /// The relaxation has converged when the largest overlap divided by r is below this, in
  /// [0.001, 1]. Default 0.2.
  vtkSetClampMacro(ConvergenceOverlap, double, 0.001, 1.0);
  vtkGetMacro(ConvergenceOverlap, double);
  ///@}

  ///@{
  /// PAPER only: the traction toward the face centre, E13's k_g = TractionFactor k_n r / D_max,
  /// in [0, 0.2]. Default 0.02 (the paper's); 0.01 lets networks of thousands of faces converge.
  vtkSetClampMacro(TractionFactor, double, 0.0, 0.2);
  vtkGetMacro(TractionFactor, double);
  ///@}

  ///@{
  /// Threads of the solver; 0 uses every core, at most 1024. The result does not depend on it.
  /// Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Resource guard: a run whose estimated node count (per joint area / (pi r^2) + perimeter /
  /// (2 r)) exceeds this is refused at once, with the estimate and the memory it would take
  /// (jointmesh::MeshOptions::maximumNumberOfNodes), at least 1. Default 5e7 (about 20 GB).
  vtkSetClampMacro(MaximumNumberOfNodes, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumNumberOfNodes, double);
  ///@}

  ///@{
  /// PAPER only: the paper's own start and dynamics (random placement, damped integrator), to
  /// reproduce its examples, instead of the project's lattice start and FIRE (about 20 times
  /// fewer steps). jointmesh::MeshOptions::faithfulPaper. Default off.
  vtkSetMacro(FaithfulPaper, bool);
  vtkGetMacro(FaithfulPaper, bool);
  vtkBooleanMacro(FaithfulPaper, bool);
  ///@}

  ///@{
  /// The paper's rule: drop faces with an edge shorter than 4r (each one is reported).
  /// PAPER only (CONFORMING keeps every joint, reports its small features and warns that this is
  /// ignored). Default off.
  vtkSetMacro(RemoveSmallFaces, bool);
  vtkGetMacro(RemoveSmallFaces, bool);
  vtkBooleanMacro(RemoveSmallFaces, bool);
  ///@}

  ///@{
  /// The size field (issue 12; jointmesh::SizeFieldOptions; PAPER: one radius h_j / 2 per joint,
  /// no intersection refinement): UNIFORM (0, the
  /// default: the spacing 2r everywhere), BY_JOINT_SIZE (1: each joint at its diameter over
  /// ElementsAcross) or FROM_ARRAY (2: each joint at the value of the input cell array
  /// SizeArrayName), the last two clamped to [MinimumSize, MaximumSize] (0: no limit). Another
  /// mode is kept, and refused by RequestData with an error.
  vtkSetMacro(SizeFieldMode, int);
  vtkGetMacro(SizeFieldMode, int);
  ///@}

  ///@{
  /// BY_JOINT_SIZE: the elements across a joint's diameter, > 0. Default 10.
  vtkSetMacro(ElementsAcross, double);
  vtkGetMacro(ElementsAcross, double);
  ///@}

  ///@{
  /// BY_JOINT_SIZE and FROM_ARRAY: the smallest and largest joint size, >= 0 (0: no limit).
  /// Default 0 both. A negative value is kept and refused by RequestData.
  vtkSetMacro(MinimumSize, double);
  vtkGetMacro(MinimumSize, double);
  vtkSetMacro(MaximumSize, double);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /// FROM_ARRAY: the one-component numeric cell array of the input giving each joint's size
  /// (every value finite and > 0). Default empty.
  vtkSetStdStringFromCharMacro(SizeArrayName);
  vtkGetCharFromStdStringMacro(SizeArrayName);
  ///@}

  ///@{
  /// k >= 1: the size on every intersection line is its joints' smaller size over k, growing
  /// by SizeGradation away from it (dfnWorks' h / 2 is k = 2). Default 1 (off). Below 1 is kept
  /// and refused by RequestData.
  vtkSetMacro(IntersectionRefinement, double);
  vtkGetMacro(IntersectionRefinement, double);
  ///@}

  ///@{
  /// g > 0: how fast the size grows away from a smaller size (per unit length). Default 0.5.
  vtkSetMacro(SizeGradation, double);
  vtkGetMacro(SizeGradation, double);
  ///@}

 protected:
  vtkJointParticleMesher();
  ~vtkJointParticleMesher() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  // Initialised from jointmesh::MeshOptions in the constructor: one default for all layers.
  int Method;
  double ParticleRadius;
  int RandomSeed;
  int MaximumNumberOfSteps;
  int StallSteps;
  double ConvergenceOverlap;
  double TractionFactor;
  int NumberOfThreads;
  double MaximumNumberOfNodes;
  bool RemoveSmallFaces;
  bool FaithfulPaper;
  int SizeFieldMode;
  double ElementsAcross;
  double MinimumSize;
  double MaximumSize;
  std::string SizeArrayName;
  double IntersectionRefinement;
  double SizeGradation;
  double ParticleRadiusUsed = 0.0;  // set by RequestData

 private:
#if !defined(__VTK_WRAP__)
  /// The solver's options from the properties.
  jointmesh::MeshOptions MeshOptionsFromProperties();
  /// Warns about properties that have no effect: ClipToDomain without a domain (`options`, or
  /// the network's), RemoveSmallFaces and FaithfulPaper with CONFORMING.
  void WarnAboutIgnoredProperties(const jointmesh::JointNetwork& network,
                                  const jointmesh::MeshOptions& options);
  /// Meshes `network`, reporting progress from the calling thread and stopping on abort; false
  /// (after an error naming the cause) when the solver fails.
  bool RunSolver(const jointmesh::JointNetwork& network, const jointmesh::MeshOptions& options,
                 jointmesh::MeshResult& result);
  /// Warns about the skipped joints, removed faces, an abort and, for PAPER, no convergence.
  void WarnAboutRun(const std::vector<int>& skipped, const jointmesh::MeshOptions& options,
                    const jointmesh::MeshResult& result);
#endif

  vtkJointParticleMesher(const vtkJointParticleMesher&) = delete;
  void operator=(const vtkJointParticleMesher&) = delete;
};

#endif
