# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
set(JOINTMESH_CASES_DIR "${PROJECT_SOURCE_DIR}/Examples/Data")
set(JOINTMESH_TESTDATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Data")
add_subdirectory(Solver)

# scripts/check-style.sh on a planted tree: each rule reports its violation (label "style").
add_test(NAME StyleCheckCatchesViolations
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Style/TestStyleCheck.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(StyleCheckCatchesViolations PROPERTIES LABELS style TIMEOUT 60)

if(JOINTMESH_HAVE_PARAVIEW)
  add_subdirectory(Filters)
  add_subdirectory(Python)
  add_subdirectory(Inputs)
  add_subdirectory(BadInput)
endif()
