# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK module JointMesh::Filters: thin vtkPolyDataAlgorithms over the solver.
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
  PRIVATE_CLASSES
    vtkJointNetworkOutput
    vtkJointNetworkConversion
    vtkJointDistributed
    vtkJointProperties
  # Installed with the module (the public headers include it); not wrapped (no class).
  NOWRAP_HEADERS
    vtkJointMeshArrayNames.h
  PRIVATE_HEADERS
    vtkJointOptionChecks.h)
vtk_module_link(JointMesh::Filters PRIVATE JointMesh::Solver)
# VTK macros end in a ";" of their own, so no -Wpedantic here.
target_compile_options(Filters PRIVATE -Wall -Wextra -Wshadow=local)
