# SPDX-License-Identifier: GPL-3.0-or-later
# The bad-input catalogue (README.md here) through the real plugin in pvbatch (label "python").
find_program(JOINTMESH_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
if(NOT JOINTMESH_PVBATCH)
  message(STATUS "JointMesh: pvbatch not found, no bad-input catalogue test")
  return()
endif()
add_test(NAME BadInput.Catalogue
  COMMAND "${JOINTMESH_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/RunCatalogue.py"
    --plugin "$<TARGET_FILE:JointMesh>" --catalogue "${CMAKE_CURRENT_SOURCE_DIR}"
    --data "${JOINTMESH_CASES_DIR}" --out "${CMAKE_CURRENT_BINARY_DIR}/out")
set_tests_properties(BadInput.Catalogue PROPERTIES LABELS python TIMEOUT 300)
