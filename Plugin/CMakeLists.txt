# SPDX-License-Identifier: GPL-3.0-or-later
# The ParaView plugin JointMesh: the VTK module JointMesh::Filters and its server-manager XML.
# No logic lives here.
paraview_add_plugin(JointMesh
  VERSION "${PROJECT_VERSION}"
  MODULES JointMesh::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML JointMesh.xml
    JointMeshInputs.xml)
