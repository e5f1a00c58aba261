# SPDX-License-Identifier: GPL-3.0-or-later
# Solver unit tests (GoogleTest), label "solver", one folder a wing as in Solver/src.
function(jointmesh_solver_test path)
  get_filename_component(name ${path} NAME_WE)
  add_executable(${name} ${path})
  target_link_libraries(${name} PRIVATE JointMeshTestSupport GTest::gtest_main)
  jointmesh_warnings(${name})
  # Passive OpenMP waiting: spinning barriers crawl when the machine is shared (CTest -j, CI).
  gtest_discover_tests(${name} PROPERTIES LABELS solver ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
endfunction()

jointmesh_solver_test(core/TestParallelErrors.cpp)
# Its regions are the test's own: it needs OpenMP itself.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(TestParallelErrors PRIVATE OpenMP::OpenMP_CXX)
jointmesh_solver_test(geometry/TestValidation.cpp)
jointmesh_solver_test(geometry/TestBigAndHostileJoints.cpp)
jointmesh_solver_test(geometry/TestIntersectPolygons.cpp)
jointmesh_solver_test(geometry/TestPolygonLocator.cpp)
jointmesh_solver_test(geometry/TestJointConnectivity.cpp)
jointmesh_solver_test(inputs/TestNetworkReaders.cpp)
jointmesh_solver_test(inputs/TestStochasticNetwork.cpp)
jointmesh_solver_test(inputs/TestHydraulicProperties.cpp)
jointmesh_solver_test(relax/TestContactLaw.cpp)
# Compiled as the solver compiles RelaxStep.cpp (Solver/CMakeLists.txt), with OpenMP for its
# `omp simd`, so the test runs the contact law's vectorised loop.
set_source_files_properties(relax/TestContactLaw.cpp PROPERTIES COMPILE_OPTIONS "-fno-rounding-math;-fno-math-errno")
target_link_libraries(TestContactLaw PRIVATE OpenMP::OpenMP_CXX)
jointmesh_solver_test(relax/TestFire.cpp)
jointmesh_solver_test(relax/TestPlaneFit.cpp)
jointmesh_solver_test(relax/TestNeighbourList.cpp)
jointmesh_solver_test(relax/TestSleepingFaces.cpp)
jointmesh_solver_test(relax/TestRelaxParticles.cpp)
jointmesh_solver_test(relax/TestTractionRelief.cpp)
jointmesh_solver_test(mesh/TestTriangulation.cpp)
jointmesh_solver_test(mesh/TestQuality.cpp)
jointmesh_solver_test(mesh/TestRetriangulate.cpp)
jointmesh_solver_test(paper/TestSplitPaper.cpp)
jointmesh_solver_test(paper/TestSplitPencil.cpp)
jointmesh_solver_test(paper/TestSeeding.cpp)
jointmesh_solver_test(paper/TestDistributedPaper.cpp)
jointmesh_solver_test(paper/TestPaperSizeField.cpp)
jointmesh_solver_test(paper/TestPaperSizeFieldPowerLaw.cpp)
jointmesh_solver_test(conforming/TestBuildJointGraphs.cpp)
jointmesh_solver_test(conforming/TestMatchVertices.cpp)
jointmesh_solver_test(conforming/TestSmallFeatures.cpp)
jointmesh_solver_test(conforming/TestDiscretizeGraphs.cpp)
jointmesh_solver_test(conforming/TestSeedInterior.cpp)
jointmesh_solver_test(conforming/TestSmoothInterior.cpp)
jointmesh_solver_test(conforming/TestRefineLocally.cpp)
jointmesh_solver_test(conforming/TestSizeField.cpp)
jointmesh_solver_test(conforming/TestSizeFieldPowerLaw.cpp)
jointmesh_solver_test(conforming/TestImproveStars.cpp)
jointmesh_solver_test(conforming/TestInsertInBadTriangles.cpp)
jointmesh_solver_test(conforming/TestSharedPieces.cpp)
jointmesh_solver_test(conforming/TestMeshConforming.cpp)
jointmesh_solver_test(conforming/TestFeatureRule.cpp)
jointmesh_solver_test(TestMeshNetwork.cpp)
jointmesh_solver_test(TestMeshNetworkDispatch.cpp)
jointmesh_solver_test(TestResourceGuard.cpp)
jointmesh_solver_test(TestJointAccounting.cpp)
jointmesh_solver_test(outputs/TestWriteGmsh.cpp)
jointmesh_solver_test(outputs/TestSharedEdgeLines.cpp)

# The gmsh writer read back by the real gmsh (Debian's python3-gmsh), label "outputs": MeshToGmsh
# meshes a case with MeshNetwork (conforming) and writes it; TestGmshRead.py opens it with gmsh.
add_executable(MeshToGmsh outputs/MeshToGmsh.cpp)
target_link_libraries(MeshToGmsh PRIVATE JointMesh::Solver)
jointmesh_warnings(MeshToGmsh)
find_program(JOINTMESH_GMSH_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(gmsh_python_ok 1)
if(JOINTMESH_GMSH_PYTHON)
  execute_process(COMMAND "${JOINTMESH_GMSH_PYTHON}" -c "import gmsh" RESULT_VARIABLE gmsh_python_ok
    OUTPUT_QUIET ERROR_QUIET)
endif()
if(gmsh_python_ok EQUAL 0)
  set(gmsh_read "${CMAKE_CURRENT_SOURCE_DIR}/outputs/TestGmshRead.py")
  set(gmsh_out "${CMAKE_CURRENT_BINARY_DIR}/out/gmsh")
  add_test(NAME Outputs.Gmsh.two_joints
    COMMAND "${JOINTMESH_GMSH_PYTHON}" "${gmsh_read}" --tool "$<TARGET_FILE:MeshToGmsh>"
      --network "${JOINTMESH_CASES_DIR}/two_joints.csv" --out "${gmsh_out}")
  add_test(NAME Outputs.Gmsh.three_orthogonal
    COMMAND "${JOINTMESH_GMSH_PYTHON}" "${gmsh_read}" --tool "$<TARGET_FILE:MeshToGmsh>"
      --network "${JOINTMESH_CASES_DIR}/three_orthogonal.csv" --out "${gmsh_out}")
  # dfn128 at r = 0.2 (as the pvpython tests, suite time), grouped by joint and by set.
  add_test(NAME Outputs.Gmsh.dfn128
    COMMAND "${JOINTMESH_GMSH_PYTHON}" "${gmsh_read}" --tool "$<TARGET_FILE:MeshToGmsh>"
      --network "${JOINTMESH_CASES_DIR}/dfn128.csv" --out "${gmsh_out}" --radius 0.2)
  add_test(NAME Outputs.Gmsh.dfn128_by_set
    COMMAND "${JOINTMESH_GMSH_PYTHON}" "${gmsh_read}" --tool "$<TARGET_FILE:MeshToGmsh>"
      --network "${JOINTMESH_CASES_DIR}/dfn128.csv" --out "${gmsh_out}" --radius 0.2 --grouping set)
  set_tests_properties(Outputs.Gmsh.two_joints Outputs.Gmsh.three_orthogonal Outputs.Gmsh.dfn128
    Outputs.Gmsh.dfn128_by_set PROPERTIES LABELS outputs TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)
else()
  message(STATUS "JointMesh: no python3 with gmsh (python3-gmsh), no gmsh read-back tests")
endif()

# Issue 15: the conforming method on simulated ranks (threads), against the one-rank mesh; the
# hexagons are the benchmarks' generator.
jointmesh_solver_test(conforming/TestDistributedConforming.cpp)
target_include_directories(TestDistributedConforming PRIVATE "${PROJECT_SOURCE_DIR}/bench")
# The volume mesher (issue 14), built with JOINTMESH_WITH_VOLUME.
if(JOINTMESH_WITH_VOLUME)
  jointmesh_solver_test(volume/TestMeshVolume.cpp)
  jointmesh_solver_test(volume/TestVolumeGradation.cpp)
  jointmesh_solver_test(volume/TestRefineBoxFace.cpp)
  # The volume .msh read back by the real gmsh (python3-gmsh), label "outputs".
  add_executable(VolumeToGmsh volume/VolumeToGmsh.cpp)
  target_link_libraries(VolumeToGmsh PRIVATE JointMesh::Solver)
  jointmesh_warnings(VolumeToGmsh)
  if(gmsh_python_ok EQUAL 0)
    add_test(NAME Outputs.VolumeGmsh.three_orthogonal
      COMMAND "${JOINTMESH_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/volume/TestVolumeGmshRead.py"
        --tool "$<TARGET_FILE:VolumeToGmsh>" --network "${JOINTMESH_CASES_DIR}/three_orthogonal.csv"
        "--box=-1.5,-1.5,-1.5,1.5,1.5,1.5" --radius 0.2 --out "${CMAKE_CURRENT_BINARY_DIR}/out/volume/three_orthogonal.msh")
    set_tests_properties(Outputs.VolumeGmsh.three_orthogonal PROPERTIES LABELS outputs TIMEOUT 300)
  endif()
endif()
