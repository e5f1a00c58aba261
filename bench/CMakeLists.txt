# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test. One program per source file.
foreach(bench
    BenchNetworkInputs
    BenchSplit
    BenchRelax
    BenchTriangulate
    BenchMesh
    BenchConforming
    BenchPaperTrim
    BenchConformingAngles
    BenchPaperRelax)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE JointMesh::Solver)
  jointmesh_warnings(${bench})
endforeach()
# These two measure invariants the solver tests check, with the same independent checks.
foreach(bench BenchPaperTrim BenchPaperRelax)
  target_include_directories(${bench} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Solver")
endforeach()
