// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointVolumeMesher
 * @brief   tetrahedral mesh of the domain box around a conforming joint mesh (DFM)
 *
 * jointmesh::MeshVolume (TetGen with the input surface kept, -pYq): every joint triangle of the
 * input is a face of the tetrahedra on both sides, with the same nodes at the same coordinates,
 * so every intersection line of the joints is made of tetrahedron edges.
 *
 * Input port 0 ("Mesh"): the joint particle mesher's Mesh output, Conforming method, with the
 * joints clipped to the domain box (ClipToDomain): triangles with cell arrays JointId and SetId.
 * Input port 1 (optional, "Intersections"): the mesher's Intersections; their segments are
 * counted and each is checked to be an edge of the joint mesh (field NumberOfIntersectionEdges,
 * IntersectionEdgesMissing).
 * The box is DomainBounds when set, else the input's field array DomainBounds, else the
 * bounding box of the mesh.
 *
 * Output port 0 ("Volume"): a vtkUnstructuredGrid of tetrahedra, positively oriented; its first
 * points are the input's points in their order. Cell arrays `Quality` (the smallest dihedral
 * angle, degrees) and `RadiusEdgeRatio` (circumradius / shortest edge; 0.612 regular). Field data,
 * the run report: NumberOfTetrahedra, NumberOfNodes, NumberOfInputNodes, NumberOfBoxFaceNodes,
 * NumberOfSteinerPoints, NumberOfSteinerPointsOnBox (with SteinerPointsOnBox, their positions),
 * NumberOfJointTrianglesLost, WorstDihedralAngle, WorstRadiusEdgeRatio, FractionGood (dihedral
 * >= 5 degrees and radius-edge <= 2), MaximumSize, SecondsCheck, SecondsBoxFaces, SecondsTetGen,
 * SecondsTotal.
 *
 * Output port 1 ("JointFaces"): the joint triangles as faces of the volume mesh (same points as
 * port 0), cell arrays `JointId`, `SetId`, `TetA`, `TetB` (the ids of the two tetrahedra of port
 * 0 on either side; TetB -1 on the box boundary).
 *
 * Output port 2 ("VolumeWithJointFaces"), for solvers' files: one vtkUnstructuredGrid of the
 * tetrahedra (cells 0 .. T-1, as on port 0) followed by the joint triangles (as on port 1), on the
 * same points, with cell arrays `ElementBlockIds` (1 for the tetrahedra, JointId + 2 for a joint's
 * triangles: ParaView's Exodus II writer makes one element block of each), `JointId` and `SetId`
 * (-1 on the tetrahedra); port 0's field data. Saved as .msh by vtkJointVolumeGmshWriter, as
 * Exodus II by ParaView's ExodusIIWriter.
 *
 * Errors (vtkErrorMacro, empty outputs): an empty mesh, a node outside the box, a joint triangle
 * in a box face, crossing joint triangles (a non-conforming mesh, e.g. the Paper method's).
 *
 * @warning Progress moves between the phases only (TetGen has no progress callback); an abort is
 * honoured between them.
 *
 * @sa vtkJointParticleMesher jointmesh::MeshVolume vtkJointVolumeGmshWriter
 */
#ifndef vtkJointVolumeMesher_h
#define vtkJointVolumeMesher_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkUnstructuredGridAlgorithm.h>

class JOINTMESHFILTERS_EXPORT vtkJointVolumeMesher : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkJointVolumeMesher* New();
  vtkTypeMacro(vtkJointVolumeMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Size growth per unit distance from the joints (h = h_joint + Gradation d, up to MaximumSize)
  /// in the box faces' meshes and, with GradeInside, inside the box. Default 0.3
  /// (jointmesh::VolumeOptions::gradation).
  vtkSetClampMacro(Gradation, double, 0.0, 10.0);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /// Follow the graded size inside the box too (TetGen -m with a background lattice of the sizes);
  /// off: TetGen's own refinement grades from the joints. Default off
  /// (jointmesh::VolumeOptions::gradeInside).
  vtkSetClampMacro(GradeInside, int, 0, 1);
  vtkGetMacro(GradeInside, int);
  vtkBooleanMacro(GradeInside, int);
  ///@}

  ///@{
  /// Largest tetrahedron edge length; 0 (the default): a tenth of the box's longest side.
  vtkSetClampMacro(MaximumSize, double, 0.0, 1e300);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /// TetGen's quality bounds: circumradius / shortest edge (default 1.5, at least 1) and the
  /// smallest dihedral angle in degrees (default 10).
  vtkSetClampMacro(RadiusEdgeRatio, double, 1.0, 10.0);
  vtkGetMacro(RadiusEdgeRatio, double);
  vtkSetClampMacro(MinimumDihedralAngle, double, 0.0, 30.0);
  vtkGetMacro(MinimumDihedralAngle, double);
  ///@}

  ///@{
  /// The domain box (xmin, xmax, ymin, ymax, zmin, zmax). Unset (a min above its max, the
  /// default): the input's field array DomainBounds, else the mesh's bounding box.
  vtkSetVector6Macro(DomainBounds, double);
  vtkGetVector6Macro(DomainBounds, double);
  ///@}

  /// Connects the mesher's Intersections output (optional).
  void SetIntersectionsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

 protected:
  vtkJointVolumeMesher();
  ~vtkJointVolumeMesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Gradation;
  int GradeInside;
  double MaximumSize;
  double RadiusEdgeRatio;
  double MinimumDihedralAngle;
  double DomainBounds[6];

 private:
  vtkJointVolumeMesher(const vtkJointVolumeMesher&) = delete;
  void operator=(const vtkJointVolumeMesher&) = delete;
};

#endif
