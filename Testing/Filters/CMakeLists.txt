# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the VTK module JointMesh::Filters without ParaView (GoogleTest), label "filters".
function(jointmesh_filter_test name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE JointMesh::Filters JointMesh::Solver VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXMLParser VTK::IOXML VTK::FiltersCore
    GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    JOINTMESH_PLUGIN_XML="${PROJECT_SOURCE_DIR}/Plugin/JointMesh.xml"
    JOINTMESH_CASES_DIR="${JOINTMESH_CASES_DIR}"
    JOINTMESH_TESTDATA_DIR="${JOINTMESH_TESTDATA_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  # Passive OpenMP waiting as in the solver tests (the conforming method runs joints in parallel).
  gtest_discover_tests(${name} PROPERTIES LABELS filters ENVIRONMENT OMP_WAIT_POLICY=passive
    DISCOVERY_TIMEOUT 60)
endfunction()

jointmesh_filter_test(TestFilterDefaults)
jointmesh_filter_test(TestFilterBadInput)
jointmesh_filter_test(TestFilterAccounting)
jointmesh_filter_test(TestFilterRun)
jointmesh_filter_test(TestFilterConforming)
jointmesh_filter_test(TestFilterConnectivity)
jointmesh_filter_test(TestGmshWriter)
jointmesh_filter_test(TestFilterProperties)
jointmesh_filter_test(TestFilterSizeField)
jointmesh_filter_test(TestMeshToUnstructuredGrid)
jointmesh_filter_test(TestMeshOutput)

# The embedding example: install this build to a scratch prefix, build Examples/EmbedVTK against
# the installed package only (find_package(JointMesh), CGAL, Boost, GMP, MPFR and OpenMP
# disabled in its configure), and mesh two_joints with it.
add_test(NAME EmbedVTK
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/Examples/EmbedVTK
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/EmbedVTK
    -DDATA=${JOINTMESH_CASES_DIR}/two_joints.vtp
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunEmbedVTK.cmake")
set_tests_properties(EmbedVTK PROPERTIES LABELS filters TIMEOUT 300)

# The installed layout (RunInstallLayout.cmake): versioned libraries in lib/, headers in
# include/jointmesh/, no RUNPATH into the plugin folder, a package free of CGAL & co, the docs.
if(NOT CMAKE_READELF)
  find_program(CMAKE_READELF readelf)
endif()
add_test(NAME InstallLayout
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/InstallLayout
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DPLUGIN_SUBDIR=${PARAVIEW_PLUGIN_SUBDIR}
    -DSOVERSION=${JOINTMESH_SOVERSION}
    -DREADELF=${CMAKE_READELF}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInstallLayout.cmake")
set_tests_properties(InstallLayout PROPERTIES LABELS filters TIMEOUT 120)

# The volume mesher (issue 14), with JOINTMESH_WITH_VOLUME; its proxy is Plugin/JointMeshVolume.xml.
if(JOINTMESH_WITH_VOLUME)
  jointmesh_filter_test(TestFilterVolume)
  target_compile_definitions(TestFilterVolume PRIVATE
    JOINTMESH_VOLUME_XML="${PROJECT_SOURCE_DIR}/Plugin/JointMeshVolume.xml")
endif()
