# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the network inputs: the XML defaults against the classes (GoogleTest, label
# "filters"); pvpython tests (label "python"): the JointNetworkReader on the sample files of
# Testing/Data and on bad input, File > Open's choice of reader, the JointNetworkSource, both
# meshed end to end, and under MPI.
# The plugin is loaded by path.
add_executable(TestInputDefaults TestInputDefaults.cxx)
target_link_libraries(TestInputDefaults PRIVATE JointMesh::Filters JointMesh::Solver VTK::CommonCore
  VTK::IOXMLParser GTest::gtest_main)
target_compile_definitions(TestInputDefaults PRIVATE
  JOINTMESH_INPUTS_XML="${PROJECT_SOURCE_DIR}/Plugin/JointMeshInputs.xml")
target_compile_options(TestInputDefaults PRIVATE -Wall -Wextra)
gtest_discover_tests(TestInputDefaults PROPERTIES LABELS filters DISCOVERY_TIMEOUT 60)

find_program(JOINTMESH_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
if(NOT JOINTMESH_PVPYTHON)
  message(STATUS "JointMesh: pvpython not found, no pvpython tests of the network inputs")
  return()
endif()

set(common --plugin "$<TARGET_FILE:JointMesh>" --data "${JOINTMESH_CASES_DIR}"
  --out "${CMAKE_CURRENT_BINARY_DIR}/out")
add_test(NAME Python.NetworkReader COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkReader.py" ${common} --samples "${JOINTMESH_TESTDATA_DIR}")
add_test(NAME Python.NetworkSource COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkSource.py" ${common})
# File > Open: the reader factory offers the reader for every network file it understands.
add_test(NAME Python.OpenFile COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestOpenFile.py" ${common} --samples "${JOINTMESH_TESTDATA_DIR}"
  --examples "${PROJECT_SOURCE_DIR}/Examples/Data")
set_tests_properties(Python.NetworkReader Python.NetworkSource Python.OpenFile PROPERTIES LABELS python
  TIMEOUT 120)

# Under MPI: the network is piece 0, the other ranks' pieces are empty.
find_program(JOINTMESH_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
find_package(MPI QUIET COMPONENTS C)
if(JOINTMESH_PVBATCH AND MPIEXEC_EXECUTABLE)
  add_test(NAME Python.NetworkInputsMPI
    COMMAND "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
      "${JOINTMESH_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkInputsMPI.py" ${common}
      --samples "${JOINTMESH_TESTDATA_DIR}")
  set_tests_properties(Python.NetworkInputsMPI PROPERTIES LABELS python TIMEOUT 120
    PASS_REGULAR_EXPRESSION " checks, 0 failed" FAIL_REGULAR_EXPRESSION "FAIL:")
endif()

# End to end: the same scripts, meshing the samples and a generated network. Each writes its
# files in a folder of its own (the last --out wins): run in parallel with the tests above, which
# write the same file names, a test could read the other's half-written file.
add_test(NAME Python.NetworkReader.Mesh COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkReader.py" ${common} --samples "${JOINTMESH_TESTDATA_DIR}" --mesh
  --out "${CMAKE_CURRENT_BINARY_DIR}/out-reader-mesh")
add_test(NAME Python.NetworkSource.Mesh COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkSource.py" ${common} --mesh
  --out "${CMAKE_CURRENT_BINARY_DIR}/out-source-mesh")
set_tests_properties(Python.NetworkReader.Mesh Python.NetworkSource.Mesh PROPERTIES LABELS python TIMEOUT 300)
