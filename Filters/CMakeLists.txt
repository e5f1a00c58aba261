# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK module JointMesh::Filters: thin vtkPolyDataAlgorithms over the solver.
# The volume mesher only with the solver's volume wing (JOINTMESH_WITH_VOLUME, TetGen).
set(jointmesh_volume_classes)
if(JOINTMESH_WITH_VOLUME)
  set(jointmesh_volume_classes vtkJointVolumeMesher vtkJointVolumeGmshWriter)
endif()
vtk_module_add_module(JointMesh::Filters
  CLASSES
    vtkJointNetworkAlgorithm
    vtkJointParticleMesher
    vtkJointSplitter
    vtkJointConnectivity
    vtkJointNetworkReader
    vtkJointNetworkSource
    vtkJointGmshWriter
    vtkJointMeshToUnstructuredGrid
    ${jointmesh_volume_classes}
  PRIVATE_CLASSES
    vtkJointNetworkOutput
    vtkJointNetworkConversion
    vtkJointDistributed
    vtkJointMeshOutput
    vtkJointProperties
    vtkJointParticleMesherSizeField
  # Installed with the module (the public headers include it); not wrapped (no class).
  NOWRAP_HEADERS
    vtkJointMeshArrayNames.h
  PRIVATE_HEADERS
    vtkJointOptionChecks.h)
vtk_module_link(JointMesh::Filters PRIVATE JointMesh::Solver)
# VTK macros end in a ";" of their own, so no -Wpedantic here.
target_compile_options(Filters PRIVATE -Wall -Wextra -Wshadow=local)
