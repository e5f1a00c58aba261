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
    BenchSizeField)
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
