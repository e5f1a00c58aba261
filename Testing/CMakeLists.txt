# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
set(JOINTMESH_CASES_DIR "${PROJECT_SOURCE_DIR}/Examples/Data")
set(JOINTMESH_TESTDATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Data")
add_subdirectory(Solver)
if(JOINTMESH_HAVE_PARAVIEW)
  add_subdirectory(Inputs)
endif()
