# SPDX-License-Identifier: GPL-3.0-or-later
# Solver unit tests (GoogleTest), label "solver".
add_library(JointMeshTestSupport STATIC TestSupport.cpp)
target_link_libraries(JointMeshTestSupport PUBLIC JointMesh::Solver GTest::gtest)
target_compile_definitions(JointMeshTestSupport PUBLIC
  JOINTMESH_CASES_DIR="${JOINTMESH_CASES_DIR}" JOINTMESH_TESTDATA_DIR="${JOINTMESH_TESTDATA_DIR}")

function(jointmesh_solver_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE JointMeshTestSupport GTest::gtest_main)
  jointmesh_warnings(${name})
  # Passive OpenMP waiting: spinning barriers crawl when the machine is shared (CTest -j, CI).
  gtest_discover_tests(${name} PROPERTIES LABELS solver ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
endfunction()

jointmesh_solver_test(TestValidation)
jointmesh_solver_test(TestNetworkReaders)
jointmesh_solver_test(TestStochasticNetwork)
jointmesh_solver_test(TestIntersection)
jointmesh_solver_test(TestSplitting)
jointmesh_solver_test(TestJointGraph)
jointmesh_solver_test(TestSeeding)
jointmesh_solver_test(TestRelaxation)
jointmesh_solver_test(TestTriangulation)
jointmesh_solver_test(TestQuality)
jointmesh_solver_test(TestConforming1D)
jointmesh_solver_test(TestConforming)
jointmesh_solver_test(TestMesher)
jointmesh_solver_test(TestMesherDispatch)
