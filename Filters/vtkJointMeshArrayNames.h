// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file vtkJointMeshArrayNames.h
 * @brief The names of every array and field of JointMesh::Filters, spelled once.
 *
 * Every filter and helper of the module reads and writes its cell, point and field arrays by
 * these names; the class constants that tests use (vtkJointParticleMesher::JOINT_ID, ...) refer
 * to them. Python and the plugin XML spell the same strings.
 */
#ifndef vtkJointMeshArrayNames_h
#define vtkJointMeshArrayNames_h

namespace vtkJointMeshArrayNames {

///@{
/// Cell and point arrays of the joints, faces, triangles and nodes.
inline constexpr const char* JointId = "JointId";
inline constexpr const char* SetId = "SetId";
inline constexpr const char* FaceId = "FaceId";
inline constexpr const char* Quality = "Quality";
inline constexpr const char* Boundary = "Boundary";
inline constexpr const char* OnIntersection = "OnIntersection";
/// The mesher's point array of the local mesh size (issue 12): the spelling of the source's
/// per-joint cell array Size, on the Mesh's points, where no cell array is carried.
inline constexpr const char* NodeSize = "Size";
///@}

///@{
/// Cell arrays of the intersections (vtkJointSplitter, vtkJointParticleMesher port 2).
inline constexpr const char* JointA = "JointA";
inline constexpr const char* JointB = "JointB";
inline constexpr const char* Kind = "Kind";
///@}

///@{
/// Field arrays of a network (vtkJointNetworkReader, vtkJointNetworkSource); DomainBounds is also
/// read by the filters for ClipToDomain.
inline constexpr const char* DomainBounds = "DomainBounds";
inline constexpr const char* NetworkFormat = "NetworkFormat";
inline constexpr const char* SetNames = "SetNames";
inline constexpr const char* Metadata = "Metadata";
///@}

///@{
/// Per-joint cell arrays of vtkJointNetworkSource (named so by jointmesh::GenerateNetwork).
inline constexpr const char* Size = "Size";
inline constexpr const char* DipDirection = "DipDirection";
inline constexpr const char* Dip = "Dip";
inline constexpr const char* Area = "Area";
///@}

///@{
/// The run report of vtkJointParticleMesher: field arrays of its Mesh output.
inline constexpr const char* Method = "Method";
inline constexpr const char* ParticleRadius = "ParticleRadius";
inline constexpr const char* NumberOfParticles = "NumberOfParticles";
inline constexpr const char* NumberOfFaces = "NumberOfFaces";
inline constexpr const char* NumberOfSteps = "NumberOfSteps";
inline constexpr const char* Relaxation = "Relaxation";  ///< a string: what the relaxation did
inline constexpr const char* Converged = "Converged";    ///< Paper method only
inline constexpr const char* Aborted = "Aborted";

// vtkJointVolumeMesher: its cell arrays and run report.
inline constexpr const char* RadiusEdgeRatio = "RadiusEdgeRatio";
inline constexpr const char* TetA = "TetA";
inline constexpr const char* TetB = "TetB";
/// vtkJointVolumeMesher's VolumeWithJointFaces: the Exodus II element block of each cell (ParaView's
/// Exodus writer reads it), 1 for the tetrahedra, JointId + 2 for a joint's triangles.
inline constexpr const char* ElementBlockIds = "ElementBlockIds";
inline constexpr const char* NumberOfTetrahedra = "NumberOfTetrahedra";
inline constexpr const char* NumberOfNodes = "NumberOfNodes";
inline constexpr const char* NumberOfInputNodes = "NumberOfInputNodes";
inline constexpr const char* NumberOfBoxFaceNodes = "NumberOfBoxFaceNodes";
inline constexpr const char* NumberOfSteinerPoints = "NumberOfSteinerPoints";
inline constexpr const char* NumberOfSteinerPointsOnBox = "NumberOfSteinerPointsOnBox";
inline constexpr const char* SteinerPointsOnBox = "SteinerPointsOnBox";
inline constexpr const char* NumberOfJointTrianglesLost = "NumberOfJointTrianglesLost";
inline constexpr const char* WorstDihedralAngle = "WorstDihedralAngle";
inline constexpr const char* WorstRadiusEdgeRatio = "WorstRadiusEdgeRatio";
inline constexpr const char* FractionGood = "FractionGood";
inline constexpr const char* MaximumSize = "MaximumSize";
inline constexpr const char* SecondsCheck = "SecondsCheck";
inline constexpr const char* SecondsBoxFaces = "SecondsBoxFaces";
inline constexpr const char* SecondsTetGen = "SecondsTetGen";
inline constexpr const char* NumberOfIntersectionEdges = "NumberOfIntersectionEdges";
inline constexpr const char* IntersectionEdgesMissing = "IntersectionEdgesMissing";
inline constexpr const char* MaximumOverlap = "MaximumOverlap";
inline constexpr const char* SmallestSize = "SmallestSize";  ///< the size field's range (issue 12)
inline constexpr const char* LargestSize = "LargestSize";
inline constexpr const char* SecondsGeometry = "SecondsGeometry";
inline constexpr const char* SecondsSeed = "SecondsSeed";
inline constexpr const char* SecondsRelax = "SecondsRelax";
inline constexpr const char* SecondsTriangulate = "SecondsTriangulate";
inline constexpr const char* SecondsTotal = "SecondsTotal";
inline constexpr const char* QualityMinimum = "QualityMinimum";
inline constexpr const char* QualityMean = "QualityMean";
inline constexpr const char* QualityP01 = "QualityP01";
inline constexpr const char* MinimumAngle = "MinimumAngle";
inline constexpr const char* TrianglesUnder20Degrees = "TrianglesUnder20Degrees";
inline constexpr const char* TrianglesUnder10Degrees = "TrianglesUnder10Degrees";
inline constexpr const char* NumberOfIntersectionLines = "NumberOfIntersectionLines";
inline constexpr const char* NumberOfIntersectionNodes = "NumberOfIntersectionNodes";
inline constexpr const char* NumberOfSmallFeatures = "NumberOfSmallFeatures";
/// Issue 12, CONFORMING: the small features by kind, the triangles under 25 degrees and how many of
/// them have a vertex at a small feature, the node spacing's variation (median over the joints).
inline constexpr const char* SmallAngleFeatures = "SmallAngleFeatures";
inline constexpr const char* SmallSizeFeatures = "SmallSizeFeatures";
inline constexpr const char* TrianglesUnder25Degrees = "TrianglesUnder25Degrees";
inline constexpr const char* TrianglesUnder25Explained = "TrianglesUnder25Explained";
inline constexpr const char* TrianglesUnder25Unexplained = "TrianglesUnder25Unexplained";
inline constexpr const char* SpacingVariation = "SpacingVariation";
inline constexpr const char* SkippedJointIds = "SkippedJointIds";
inline constexpr const char* SkippedJointReasons = "SkippedJointReasons";
inline constexpr const char* MeshedJointIds = "MeshedJointIds";
inline constexpr const char* RemovedJointRules = "RemovedJointRules";
inline constexpr const char* RemovedFaceJointIds = "RemovedFaceJointIds";
/// Issue 15: the rank count, this rank, the whole network's triangles, this rank's piece and
/// every rank's SecondsTotal (one value per rank).
inline constexpr const char* NumberOfRanks = "NumberOfRanks";
inline constexpr const char* Rank = "Rank";
inline constexpr const char* NumberOfTriangles = "NumberOfTriangles";
inline constexpr const char* RankNumberOfParticles = "RankNumberOfParticles";
inline constexpr const char* RankNumberOfTriangles = "RankNumberOfTriangles";
inline constexpr const char* RankSecondsTotal = "RankSecondsTotal";
inline constexpr const char* RankSecondsGeometry = "RankSecondsGeometry";
inline constexpr const char* RankSecondsSeed = "RankSecondsSeed";
inline constexpr const char* RankSecondsRelax = "RankSecondsRelax";
inline constexpr const char* RankSecondsTriangulate = "RankSecondsTriangulate";
/// Issue 15: the point data's global ids (mesh and nodes outputs) and the mesh's global cell ids.
inline constexpr const char* GlobalNodeIds = "GlobalNodeIds";
inline constexpr const char* GlobalCellIds = "GlobalCellIds";
///@}

///@{
/// vtkJointConnectivity: per-joint cell arrays, field-data summary, and the columns of its
/// edge table (the header of jointmesh::WriteConnectivityEdgesCsv). SkippedJointIds as above.
inline constexpr const char* ClusterId = "ClusterId";
inline constexpr const char* ClusterSize = "ClusterSize";
inline constexpr const char* Isolated = "Isolated";
inline constexpr const char* BoundaryConnected = "BoundaryConnected";
inline constexpr const char* NumberOfClusters = "NumberOfClusters";
inline constexpr const char* LargestClusterSize = "LargestClusterSize";
inline constexpr const char* NumberOfIsolated = "NumberOfIsolated";
inline constexpr const char* NumberOfBoundaryConnectedClusters = "NumberOfBoundaryConnectedClusters";
inline constexpr const char* BoundaryConnectedJointFraction = "BoundaryConnectedJointFraction";
inline constexpr const char* BoundaryConnectedAreaFraction = "BoundaryConnectedAreaFraction";
/// Also the mesher's: the joints removed by a rule (with RemovedJointRules).
inline constexpr const char* RemovedJointIds = "RemovedJointIds";
inline constexpr const char* NumberOfRemovedJoints = "NumberOfRemovedJoints";
inline constexpr const char* EdgeJointA = "joint_a";
inline constexpr const char* EdgeJointB = "joint_b";
inline constexpr const char* EdgeLength = "length";
///@}

}  // namespace vtkJointMeshArrayNames

#endif
