# SPDX-License-Identifier: GPL-3.0-or-later
# pvpython tests of the network inputs (label "python"): the JointNetworkReader on the sample
# files of Testing/Data and on bad input, the JointNetworkSource; with the mesher, both meshed end
# to end. The plugin is loaded by path.
find_program(JOINTMESH_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
if(NOT JOINTMESH_PVPYTHON)
  message(STATUS "JointMesh: pvpython not found, no network input tests")
  return()
endif()

set(common --plugin "$<TARGET_FILE:JointMesh>" --data "${JOINTMESH_CASES_DIR}"
  --out "${CMAKE_CURRENT_BINARY_DIR}/out")
add_test(NAME Python.NetworkReader COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkReader.py" ${common} --samples "${JOINTMESH_TESTDATA_DIR}")
add_test(NAME Python.NetworkSource COMMAND "${JOINTMESH_PVPYTHON}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkSource.py" ${common})
set_tests_properties(Python.NetworkReader Python.NetworkSource PROPERTIES LABELS python TIMEOUT 120)

# End to end through JointParticleMesher: needs jointmesh::MeshNetwork, which the solver defines
# once the mesher has landed (until then the plugin cannot run the mesher). Drop this condition
# when it has.
file(GLOB _jointmesh_solver_sources "${PROJECT_SOURCE_DIR}/Solver/src/*.cpp")
set(_jointmesh_have_mesher OFF)
foreach(_source IN LISTS _jointmesh_solver_sources)
  file(STRINGS "${_source}" _definition REGEX "^MeshResult MeshNetwork\\(")
  if(_definition)
    set(_jointmesh_have_mesher ON)
  endif()
endforeach()
if(_jointmesh_have_mesher)
  add_test(NAME Python.NetworkReader.Mesh COMMAND "${JOINTMESH_PVPYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkReader.py" ${common} --samples "${JOINTMESH_TESTDATA_DIR}"
    --mesh)
  add_test(NAME Python.NetworkSource.Mesh COMMAND "${JOINTMESH_PVPYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestNetworkSource.py" ${common} --mesh)
  set_tests_properties(Python.NetworkReader.Mesh Python.NetworkSource.Mesh
    PROPERTIES LABELS python TIMEOUT 600)
else()
  message(STATUS "JointMesh: the solver has no MeshNetwork yet, the network inputs are not meshed in the tests")
endif()
