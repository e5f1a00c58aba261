// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointNetworkSource
 * @brief   generates a stochastic joint (fracture) network of any number of sets in a box
 *
 * A thin wrapper around jointmesh::GenerateNetwork (Solver/include/jointmesh/StochasticNetwork.h).
 * The sets are a table: one row of NUMBER_OF_SET_PARAMETERS numbers a set, in the order of
 * SetParameter. ParaView pushes the table (the repeatable property `Sets`, an editable table in
 * the GUI) as RemoveAllSets() then AddSet(row) for every row; C++ may also use SetNumberOfSets
 * and SetSetParameter. A row with Count 0 and P32 0 is unused (its other parameters are not
 * checked). Set k (0-based) has its own random stream, so editing one set leaves the others as
 * they were; the same RandomSeed gives the same network.
 *
 * Per set: Count or, when P32 > 0, the intensity P32 (clipped joint area per unit volume);
 * orientation MeanDipDirection, MeanDip (degrees; x east, y north, z up, dip direction
 * clockwise from north) perturbed uniformly by up to Spread degrees, or, when Kappa > 0, drawn
 * from a Fisher distribution of concentration Kappa; the size law SizeLaw (CONSTANT: Size;
 * UNIFORM: in [SizeMin, SizeMax]; LOG_NORMAL: ln(size) normal of mean SizeLogMean and standard
 * deviation SizeLogStdDev, kept in [SizeMin, SizeMax]; POWER_LAW: density ~ size^-(SizeAlpha+1)
 * on [SizeMin, SizeMax]); the size is the radius of a disk or the half-length of a rectangle
 * along strike; Shape (DISK: a regular polygon of VertexCount vertices; RECTANGLE) and
 * AspectRatio (extent along dip over extent along strike). Count, SizeLaw, Shape and
 * VertexCount are whole numbers (stored as doubles, as the table is one double property).
 *
 * The defaults are the paper's 128-joint example (Examples/Data/dfn128): three sets of 43, 43
 * and 42 hexagons of circumradius uniform in [1, 2] with mean (dip direction, dip) (0, 30),
 * (120, 60), (240, 80), each perturbed by up to 10 degrees, in the box [0, 10]^3.
 *
 * Output: like vtkJointNetworkReader (one polygon cell per joint, clipped to the domain, Int32
 * cell arrays `JointId` (1..N) and `SetId` (1..number of sets), field array `DomainBounds`) plus
 * the double cell arrays `Size` (the sampled size), `DipDirection`, `Dip` (degrees, of the
 * sampled pole) and `Area` (the clipped area). Under MPI the network is piece 0; the other
 * pieces are empty.
 *
 * Hydraulic properties (jointmesh::HydraulicSpec): by default the same for every set, from the
 * Transmissivity* properties below; a row k of the SetHydraulics table gives set k (the k-th row
 * of Sets) a model of its own (see AddSetHydraulics). With a model other than NONE, every joint gets the
 * double cell arrays `Transmissivity` (T, m^2/s: CONSTANT_T: Transmissivity; LOG_NORMAL_T: ln T normal of
 * mean TransmissivityLogMean and standard deviation TransmissivityLogStdDev; SIZE_CORRELATED_T: T = a r^b
 * with a = TransmissivityCoefficient, b = TransmissivityExponent and r the joint's Size in m), `Aperture` (e,
 * m, the cubic law T = rho g e^3 / (12 mu) with FluidDensity rho (kg/m^3), Gravity g (m/s^2), FluidViscosity
 * mu (Pa s), water at 20 C by default) and `Permeability` (e^2 / 12, m^2). They are drawn from a random
 * stream of their own: the same RandomSeed gives the same values, and the geometry does not depend on them.
 *
 * An invalid parameter is an error naming the set and the parameter; RequestData then fails.
 *
 * @sa vtkJointNetworkReader vtkJointParticleMesher
 */
#ifndef vtkJointNetworkSource_h
#define vtkJointNetworkSource_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <array>   // for the set table
#include <vector>  // for the set table

class JOINTMESHFILTERS_EXPORT vtkJointNetworkSource : public vtkPolyDataAlgorithm {
 public:
  static vtkJointNetworkSource* New();
  vtkTypeMacro(vtkJointNetworkSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Size laws (jointmesh::SizeDistribution).
  enum SizeLawType { CONSTANT = 0, UNIFORM = 1, LOG_NORMAL = 2, POWER_LAW = 3 };
  /// Joint shapes (jointmesh::JointShape).
  enum ShapeType { DISK = 0, RECTANGLE = 1 };

  /// Transmissivity models (jointmesh::TransmissivityModel).
  enum TransmissivityModelType { NO_T = 0, CONSTANT_T = 1, LOG_NORMAL_T = 2, SIZE_CORRELATED_T = 3 };

  /// Columns of a set's row (the order of AddSet's arguments and of the XML table).
  enum SetParameter {
    COUNT = 0,
    P32,
    MEAN_DIP_DIRECTION,
    MEAN_DIP,
    SPREAD,
    KAPPA,
    SIZE_LAW,
    SIZE_CONSTANT,  // Size (the constant law)
    SIZE_LOWER,     // SizeMin
    SIZE_UPPER,     // SizeMax
    SIZE_LOG_MEAN,
    SIZE_LOG_STD_DEV,
    SIZE_ALPHA,
    SHAPE,
    VERTEX_COUNT,
    ASPECT_RATIO,
    NUMBER_OF_SET_PARAMETERS
  };

  ///@{
  /// The set table. RemoveAllSets empties it; AddSet appends a row (the arguments in the order
  /// of SetParameter: Count >= 0, P32 >= 0 (> 0 replaces Count), MeanDipDirection, MeanDip in
  /// [0, 90], Spread (used when Kappa is 0), Kappa (> 0: Fisher), SizeLaw (SizeLawType), Size,
  /// SizeMin, SizeMax, SizeLogMean, SizeLogStdDev, SizeAlpha, Shape (ShapeType), VertexCount >= 3,
  /// AspectRatio > 0). SetNumberOfSets keeps the first rows and appends unused rows (Count 0,
  /// otherwise DefaultSet()). Defaults: the three sets of dfn128.
  void RemoveAllSets();
  void AddSet(double count, double p32, double meanDipDirection, double meanDip, double spread, double kappa,
              double sizeLaw, double size, double sizeMin, double sizeMax, double sizeLogMean,
              double sizeLogStdDev, double sizeAlpha, double shape, double vertexCount, double aspectRatio);
  void SetNumberOfSets(int n);
  int GetNumberOfSets() const;
  ///@}

  ///@{
  /// One cell of the table: `set` in [0, GetNumberOfSets()), `parameter` a SetParameter. Out of
  /// range: an error, and Get returns 0.
  void SetSetParameter(int set, int parameter, double value);
  double GetSetParameter(int set, int parameter) const;
  ///@}

#if !defined(__VTK_WRAP__)
  /// The row of an unused new set: Count 0, the solver's defaults otherwise (uniform sizes in
  /// [1, 2] as dfn128, spread 10 degrees).
  static std::array<double, NUMBER_OF_SET_PARAMETERS> DefaultSet();
#endif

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

  ///@{
  /// How every joint gets its transmissivity (TransmissivityModelType): 0 none (no hydraulic
  /// arrays), 1 constant, 2 log-normal, 3 size-correlated T = a r^b. Default 0. Another value is
  /// kept, and RequestData refuses it with an error naming TransmissivityModel.
  vtkSetMacro(TransmissivityModel, int);
  vtkGetMacro(TransmissivityModel, int);
  ///@}

  ///@{
  /// CONSTANT_T: T in m^2/s, > 0. Default 1e-6.
  vtkSetMacro(Transmissivity, double);
  vtkGetMacro(Transmissivity, double);
  ///@}

  ///@{
  /// LOG_NORMAL_T: mean and standard deviation (>= 0) of ln T, T in m^2/s. Defaults ln(1e-6), 1.
  vtkSetMacro(TransmissivityLogMean, double);
  vtkGetMacro(TransmissivityLogMean, double);
  vtkSetMacro(TransmissivityLogStdDev, double);
  vtkGetMacro(TransmissivityLogStdDev, double);
  ///@}

  ///@{
  /// SIZE_CORRELATED_T: T = a r^b (T in m^2/s, r in m), a > 0. Defaults a = 6.7e-9, b = 1.4
  /// (dfnWorks' example).
  vtkSetMacro(TransmissivityCoefficient, double);
  vtkGetMacro(TransmissivityCoefficient, double);
  vtkSetMacro(TransmissivityExponent, double);
  vtkGetMacro(TransmissivityExponent, double);
  ///@}

  /// Columns of a SetHydraulics row (the order of AddSetHydraulics' arguments and of the XML).
  enum SetHydraulicParameter {
    HYDRAULIC_MODEL = 0,  // TransmissivityModelType
    HYDRAULIC_TRANSMISSIVITY,
    HYDRAULIC_LOG_MEAN,
    HYDRAULIC_LOG_STD_DEV,
    HYDRAULIC_COEFFICIENT,
    HYDRAULIC_EXPONENT,
    NUMBER_OF_SET_HYDRAULIC_PARAMETERS
  };

  ///@{
  /// Per-set hydraulic models: row k (from 0) applies to set k + 1 (row k of Sets) instead of the
  /// Transmissivity* properties, which keep applying to the sets after the last row. A row is
  /// (Model (TransmissivityModelType, a whole number 0..3), Transmissivity (constant T, m^2/s),
  /// LogMean, LogStdDev (of ln T, T in m^2/s), Coefficient a, Exponent b (T = a r^b, r in m)):
  /// the same meaning and checks as the properties of the same names. Model 0 gives that set's
  /// joints NaN in the hydraulic arrays when another set has a model. More rows than sets is an
  /// error. Default: no rows.
  void RemoveAllSetHydraulics();
  void AddSetHydraulics(double model, double transmissivity, double logMean, double logStdDev,
                        double coefficient, double exponent);
  int GetNumberOfSetHydraulics() const;
  /// One cell: `row` in [0, GetNumberOfSetHydraulics()), `parameter` a SetHydraulicParameter;
  /// out of range: an error and 0.
  double GetSetHydraulicsParameter(int row, int parameter) const;
  ///@}

  ///@{
  /// The fluid of the cubic-law aperture, SI units, > 0: density (kg/m^3), dynamic viscosity
  /// (Pa s), gravity (m/s^2). Defaults: water at 20 C, 998.2, 1.002e-3, 9.80665.
  vtkSetMacro(FluidDensity, double);
  vtkGetMacro(FluidDensity, double);
  vtkSetMacro(FluidViscosity, double);
  vtkGetMacro(FluidViscosity, double);
  vtkSetMacro(Gravity, double);
  vtkGetMacro(Gravity, double);
  ///@}

 protected:
  vtkJointNetworkSource();
  ~vtkJointNetworkSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  /// The set table: one row a set.
  std::vector<std::array<double, NUMBER_OF_SET_PARAMETERS>> Sets;
  /// The per-set hydraulic models: one row a set, from the first.
  std::vector<std::array<double, NUMBER_OF_SET_HYDRAULIC_PARAMETERS>> SetHydraulics;
  double DomainBounds[6];
  int RandomSeed;
  int MaximumJointsPerSet;
  int TransmissivityModel;
  double Transmissivity;
  double TransmissivityLogMean;
  double TransmissivityLogStdDev;
  double TransmissivityCoefficient;
  double TransmissivityExponent;
  double FluidDensity;
  double FluidViscosity;
  double Gravity;

 private:
  vtkJointNetworkSource(const vtkJointNetworkSource&) = delete;
  void operator=(const vtkJointNetworkSource&) = delete;
};

#endif
