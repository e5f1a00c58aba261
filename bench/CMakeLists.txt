# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test. One program per source file.
# They link the test support library (Testing/Support): its independent checks measure the
# invariants the tests assert, and it gives the solver's private headers.
foreach(bench
    BenchNetworkInputs
    BenchSplit
    BenchRelax
    BenchTriangulate
    BenchMesh
    BenchConforming
    BenchPaperTrim
    BenchConformingAngles
    BenchPaperRelax
    BenchBigPolygon
    BenchSizeField
    BenchSpacing)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE JointMeshTestSupport)
  jointmesh_warnings(${bench})
endforeach()

# The roofline's bandwidth (docs/RELAXATION.md): plain OpenMP, no solver.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(BenchStream BenchStream.cpp)
target_link_libraries(BenchStream PRIVATE OpenMP::OpenMP_CXX)
jointmesh_warnings(BenchStream)

# The volume mesher (issue 14); bench/volume_vs_gmsh.py runs it against gmsh's DFM route.
if(JOINTMESH_WITH_VOLUME)
  add_executable(BenchVolume BenchVolume.cpp)
  target_link_libraries(BenchVolume PRIVATE JointMeshTestSupport)
  jointmesh_warnings(BenchVolume)
endif()

# CGAL's 2D mesher (Delaunay_mesher_2 + Lloyd) against the conforming path on one joint
# (issue 12); CGAL is allowed here (scripts/check-style.sh), the solver keeps it in mesh/.
find_package(CGAL REQUIRED)
add_executable(BenchCgalMesher BenchCgalMesher.cpp)
target_link_libraries(BenchCgalMesher PRIVATE JointMeshTestSupport CGAL::CGAL)
jointmesh_warnings(BenchCgalMesher)

# Issue 15's distributed Conforming benchmark as a plain VTK application (no ParaView):
# vtkMPIController as the global controller, vtkJointParticleMesher on every rank. Built only
# when the VTK module and VTK's ParallelMPI module are there (ParaView's VTK has it).
if(JOINTMESH_HAVE_PARAVIEW)
  if(NOT TARGET VTK::ParallelMPI)
    find_package(VTK QUIET COMPONENTS ParallelMPI IOXML)
  endif()
  if(TARGET VTK::ParallelMPI)
    add_executable(BenchMPIConforming BenchMPIConforming.cpp)
    target_link_libraries(BenchMPIConforming PRIVATE JointMeshTestSupport JointMesh::Filters
      VTK::CommonCore VTK::CommonDataModel VTK::ParallelCore VTK::ParallelMPI VTK::IOXML)
    # -Wall -Wextra as the filter tests (VTK's headers do not pass -Wpedantic).
    target_compile_options(BenchMPIConforming PRIVATE -Wall -Wextra)
  else()
    message(STATUS "JointMesh: VTK::ParallelMPI not found: BenchMPIConforming is not built")
  endif()
endif()
