// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointNetworkSource
 * @brief   generates a stochastic joint (fracture) network of up to three sets in a box
 *
 * A thin wrapper around jointmesh::GenerateNetwork (Solver/include/jointmesh/StochasticNetwork.h).
 * Every per-set parameter is a 3-vector: component k belongs to set k+1, so a set is a column
 * and in ParaView each parameter is one row of three fields. A set with Count 0 and P32 0 is
 * unused (its other parameters are not checked). Each set has its own random stream, so
 * editing one set leaves the others as they were; the same RandomSeed gives the same network.
 *
 * Per set: Count or, when P32 > 0, the intensity P32 (clipped joint area per unit volume);
 * orientation MeanDipDirection, MeanDip (degrees; x east, y north, z up, dip direction
 * clockwise from north) perturbed uniformly by up to Spread degrees, or, when Kappa > 0, drawn
 * from a Fisher distribution of concentration Kappa; the size law SizeLaw (CONSTANT: Size;
 * UNIFORM: in [SizeMin, SizeMax]; LOG_NORMAL: ln(size) normal of mean SizeLogMean and standard
 * deviation SizeLogStdDev, kept in [SizeMin, SizeMax]; POWER_LAW: density ~ size^-(SizeAlpha+1)
 * on [SizeMin, SizeMax]); the size is the radius of a disk or the half-length of a rectangle
 * along strike; Shape (DISK: a regular polygon of VertexCount vertices; RECTANGLE) and
 * AspectRatio (extent along dip over extent along strike).
 *
 * The defaults are the paper's 128-joint example (Examples/Data/dfn128): three sets of 43, 43
 * and 42 hexagons of circumradius uniform in [1, 2] with mean (dip direction, dip) (0, 30),
 * (120, 60), (240, 80), each perturbed by up to 10 degrees, in the box [0, 10]^3.
 *
 * Output: like vtkJointNetworkReader (one polygon cell per joint, clipped to the domain, Int32
 * cell arrays `JointId` (1..N) and `SetId` (1..3), field array `DomainBounds`) plus the double
 * cell arrays `Size` (the sampled size), `DipDirection`, `Dip` (degrees, of the sampled pole) and
 * `Area` (the clipped area). Under MPI the network is piece 0; the other pieces are empty.
 *
 * An invalid parameter is an error naming the set and the parameter; RequestData then fails.
 *
 * @sa vtkJointNetworkReader vtkJointParticleMesher
 */
#ifndef vtkJointNetworkSource_h
#define vtkJointNetworkSource_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkPolyDataAlgorithm.h>

class JOINTMESHFILTERS_EXPORT vtkJointNetworkSource : public vtkPolyDataAlgorithm {
 public:
  static vtkJointNetworkSource* New();
  vtkTypeMacro(vtkJointNetworkSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Size laws (jointmesh::SizeDistribution).
  enum SizeLawType { CONSTANT = 0, UNIFORM = 1, LOG_NORMAL = 2, POWER_LAW = 3 };
  /// Joint shapes (jointmesh::JointShape).
  enum ShapeType { DISK = 0, RECTANGLE = 1 };

#if !defined(__VTK_WRAP__)
  ///@{
  /// Names of the per-joint cell arrays added to the reader's (JointId, SetId, DomainBounds).
  static constexpr const char* SIZE = "Size";
  static constexpr const char* DIP_DIRECTION = "DipDirection";
  static constexpr const char* DIP = "Dip";
  static constexpr const char* AREA = "Area";
  ///@}
#endif

  ///@{
  /// Per set: number of joints (used when P32 is 0), >= 0. Default 43 43 42.
  vtkSetVector3Macro(Count, int);
  vtkGetVector3Macro(Count, int);
  ///@}

  ///@{
  /// Per set: intensity P32 (clipped joint area per unit volume); > 0 replaces Count. Default 0.
  vtkSetVector3Macro(P32, double);
  vtkGetVector3Macro(P32, double);
  ///@}

  ///@{
  /// Per set: mean dip direction, degrees clockwise from north. Default 0 120 240.
  vtkSetVector3Macro(MeanDipDirection, double);
  vtkGetVector3Macro(MeanDipDirection, double);
  ///@}

  ///@{
  /// Per set: mean dip, degrees in [0, 90]. Default 30 60 80.
  vtkSetVector3Macro(MeanDip, double);
  vtkGetVector3Macro(MeanDip, double);
  ///@}

  ///@{
  /// Per set: half-width in degrees of the uniform perturbation of dip direction and dip (used
  /// when Kappa is 0). Default 10 10 10.
  vtkSetVector3Macro(Spread, double);
  vtkGetVector3Macro(Spread, double);
  ///@}

  ///@{
  /// Per set: Fisher concentration; > 0 draws the poles from a Fisher distribution instead of
  /// the uniform spread. Default 0.
  vtkSetVector3Macro(Kappa, double);
  vtkGetVector3Macro(Kappa, double);
  ///@}

  ///@{
  /// Per set: the size law, one of SizeLawType. Default UNIFORM.
  vtkSetVector3Macro(SizeLaw, int);
  vtkGetVector3Macro(SizeLaw, int);
  ///@}

  ///@{
  /// Per set, size law parameters (see the class description). Defaults: Size 1, SizeMin 1,
  /// SizeMax 2, SizeLogMean 0, SizeLogStdDev 0.5, SizeAlpha 2.
  vtkSetVector3Macro(Size, double);
  vtkGetVector3Macro(Size, double);
  vtkSetVector3Macro(SizeMin, double);
  vtkGetVector3Macro(SizeMin, double);
  vtkSetVector3Macro(SizeMax, double);
  vtkGetVector3Macro(SizeMax, double);
  vtkSetVector3Macro(SizeLogMean, double);
  vtkGetVector3Macro(SizeLogMean, double);
  vtkSetVector3Macro(SizeLogStdDev, double);
  vtkGetVector3Macro(SizeLogStdDev, double);
  vtkSetVector3Macro(SizeAlpha, double);
  vtkGetVector3Macro(SizeAlpha, double);
  ///@}

  ///@{
  /// Per set: the shape, one of ShapeType. Default DISK.
  vtkSetVector3Macro(Shape, int);
  vtkGetVector3Macro(Shape, int);
  ///@}

  ///@{
  /// Per set: vertices of a disk's polygon, >= 3. Default 6 (the paper's hexagons).
  vtkSetVector3Macro(VertexCount, int);
  vtkGetVector3Macro(VertexCount, int);
  ///@}

  ///@{
  /// Per set: extent along dip over extent along strike, > 0 (1: disks and squares). Default 1.
  vtkSetVector3Macro(AspectRatio, double);
  vtkGetVector3Macro(AspectRatio, double);
  ///@}

  ///@{
  /// The domain box (xmin, xmax, ymin, ymax, zmin, zmax): centres are uniform in it and the
  /// joints are clipped to it. Default 0 10 0 10 0 10.
  vtkSetVector6Macro(DomainBounds, double);
  vtkGetVector6Macro(DomainBounds, double);
  ///@}

  ///@{
  /// Seed of the random numbers: the same seed gives the same network. Default 1.
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Guard for P32 sets: a set that needs more joints is an error. Default 100000.
  vtkSetClampMacro(MaximumJointsPerSet, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumJointsPerSet, int);
  ///@}

 protected:
  vtkJointNetworkSource();
  ~vtkJointNetworkSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int Count[3];
  double P32[3];
  double MeanDipDirection[3];
  double MeanDip[3];
  double Spread[3];
  double Kappa[3];
  int SizeLaw[3];
  double Size[3];
  double SizeMin[3];
  double SizeMax[3];
  double SizeLogMean[3];
  double SizeLogStdDev[3];
  double SizeAlpha[3];
  int Shape[3];
  int VertexCount[3];
  double AspectRatio[3];
  double DomainBounds[6];
  int RandomSeed;
  int MaximumJointsPerSet;

 private:
  vtkJointNetworkSource(const vtkJointNetworkSource&) = delete;
  void operator=(const vtkJointNetworkSource&) = delete;
};

#endif
