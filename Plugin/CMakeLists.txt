# SPDX-License-Identifier: GPL-3.0-or-later
# The ParaView plugin JointMesh: the VTK module JointMesh::Filters (built as a library of its own
# by cmake/JointMeshParaView.cmake; the plugin wraps it), its server-manager XML, and
# the display defaults ParaView's XML hints cannot express (JointMeshSettings: a categorical
# lookup table for SetId, registered with vtkSMSettings when the plugin loads; JointMeshDisplays:
# the Intersections drawn black and 3 px wide when their display is created). No other logic.
# The volume mesher's proxy only with the volume wing (JOINTMESH_WITH_VOLUME).
set(jointmesh_volume_xml)
if(JOINTMESH_WITH_VOLUME)
  set(jointmesh_volume_xml JointMeshVolume.xml)
endif()
paraview_add_plugin(JointMesh
  VERSION "${PROJECT_VERSION}"
  MODULES JointMesh::Filters
  SOURCES JointMeshSettings.cxx JointMeshSettings.h JointMeshDisplays.cxx JointMeshDisplays.h
  INITIALIZERS JointMeshRegisterSettings JointMeshWatchDisplays
  EXTRA_INCLUDES JointMeshSettings.h JointMeshDisplays.h
  SERVER_MANAGER_XML JointMesh.xml
    JointMeshInputs.xml ${jointmesh_volume_xml})

# ParaView 5.11's paraview_client_documentation does not make the help pages depend on the XML
# they are made from: an edited <Documentation> would leave the old pages in the build. Add it.
if(JOINTMESH_HAVE_PLUGIN_HELP)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/JointMesh_doc.xslt" APPEND
    DEPENDS JointMesh.xml JointMeshInputs.xml ${jointmesh_volume_xml})
  # Nor does the .qch (which the plugin embeds) depend on the pages: rebuild it with them.
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/JointMesh.qch" APPEND
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/JointMesh_doc.xslt")
endif()
