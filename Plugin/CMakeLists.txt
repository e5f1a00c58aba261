# SPDX-License-Identifier: GPL-3.0-or-later
# The ParaView plugin JointMesh: the VTK module JointMesh::Filters, its server-manager XML, and
# the display defaults ParaView's XML hints cannot express (JointMeshSettings: a categorical
# lookup table for SetId, registered with vtkSMSettings when the plugin loads). No other logic.
paraview_add_plugin(JointMesh
  VERSION "${PROJECT_VERSION}"
  MODULES JointMesh::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SOURCES JointMeshSettings.cxx JointMeshSettings.h
  INITIALIZERS JointMeshRegisterSettings
  EXTRA_INCLUDES JointMeshSettings.h
  SERVER_MANAGER_XML JointMesh.xml
    JointMeshInputs.xml)
