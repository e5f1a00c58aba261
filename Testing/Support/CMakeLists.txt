# SPDX-License-Identifier: GPL-3.0-or-later
# The helpers shared by the solver tests and the benchmarks: case loading, the paper's two-joint
# split, and the independent checks (pair search, overlap counts, node sets) the tests assert with.
find_package(GTest REQUIRED)
add_library(JointMeshTestSupport STATIC TestSupport.cpp)
target_include_directories(JointMeshTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(JointMeshTestSupport PUBLIC JointMesh::SolverInternals GTest::gtest)
target_compile_definitions(JointMeshTestSupport PUBLIC
  JOINTMESH_CASES_DIR="${PROJECT_SOURCE_DIR}/Examples/Data"
  JOINTMESH_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
jointmesh_warnings(JointMeshTestSupport)
