// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkJointNetworkAlgorithm
 * @brief   base of the filters that take a joint network: the geometry properties they share
 *
 * vtkJointParticleMesher and vtkJointSplitter both validate the input joints and may clip them to
 * the model domain before their own work; the properties that control this live here, once,
 * with one default (jointmesh::GeometryOptions).
 *
 * @sa vtkJointParticleMesher vtkJointSplitter
 */
#ifndef vtkJointNetworkAlgorithm_h
#define vtkJointNetworkAlgorithm_h

#include "JointMeshFiltersModule.h"  // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <string>  // for ReportCellsThatAreNotJoints

#if !defined(__VTK_WRAP__)
namespace jointmesh {
struct GeometryOptions;
}  // namespace jointmesh
namespace jointmesh_vtk {
class OptionChecks;
}  // namespace jointmesh_vtk
#endif

class JOINTMESHFILTERS_EXPORT vtkJointNetworkAlgorithm : public vtkPolyDataAlgorithm {
 public:
  vtkTypeMacro(vtkJointNetworkAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The model domain (xmin, xmax, ymin, ymax, zmin, zmax) that ClipToDomain clips the joints
  /// to. Unset (a min above its max, the default) uses the input's field array DomainBounds.
  vtkSetVector6Macro(DomainBounds, double);
  vtkGetVector6Macro(DomainBounds, double);
  ///@}

  ///@{
  /// Clip the joints to the domain first (the paper's boundary truncation). Default off.
  vtkSetMacro(ClipToDomain, bool);
  vtkGetMacro(ClipToDomain, bool);
  vtkBooleanMacro(ClipToDomain, bool);
  ///@}

  ///@{
  /// Process the valid joints and list the invalid ones instead of failing. Default off.
  vtkSetMacro(SkipBadJoints, bool);
  vtkGetMacro(SkipBadJoints, bool);
  vtkBooleanMacro(SkipBadJoints, bool);
  ///@}

  ///@{
  /// Largest distance of a joint's vertex from its plane, relative to the joint's diameter;
  /// joints within it are flattened, joints beyond it rejected; in [0, 1]. Default 1e-6.
  vtkSetClampMacro(PlanarityTolerance, double, 0.0, 1.0);
  vtkGetMacro(PlanarityTolerance, double);
  ///@}

 protected:
  vtkJointNetworkAlgorithm();
  ~vtkJointNetworkAlgorithm() override;

  /// For input cells that are not joints (`messages`, one per line; empty when all are joints):
  /// an error when SkipBadJoints is off (returns false: RequestData must fail), else a warning.
  /// `verb` says what the filter does ("mesh", "split").
  bool ReportCellsThatAreNotJoints(const std::string& messages, const char* verb);

#if !defined(__VTK_WRAP__)
  /// Adds the checks of DomainBounds (finite) and PlanarityTolerance (finite, in [0, 1]) to
  /// the filter's own `checks`; on a failure an error ending "Nothing is <done>." and false.
  bool CheckProperties(jointmesh_vtk::OptionChecks& checks, const char* done);

  /// CheckInputArrays on the (gathered) input; on a failure an error naming the array and false.
  bool CheckArrays(vtkPolyData* input, const char* done);

  /// The solver's geometry options (validation, clipping, skipping) from these properties.
  jointmesh::GeometryOptions GeometryOptionsFromProperties() const;
#endif

  double DomainBounds[6];
  bool ClipToDomain;
  bool SkipBadJoints;
  double PlanarityTolerance;

 private:
  vtkJointNetworkAlgorithm(const vtkJointNetworkAlgorithm&) = delete;
  void operator=(const vtkJointNetworkAlgorithm&) = delete;
};

#endif
