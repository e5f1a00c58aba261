# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test.
add_executable(BenchNetworkInputs BenchNetworkInputs.cpp)
target_link_libraries(BenchNetworkInputs PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchNetworkInputs)
add_executable(BenchSplit BenchSplit.cpp)
target_link_libraries(BenchSplit PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchSplit)
add_executable(BenchRelax BenchRelax.cpp)
target_link_libraries(BenchRelax PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchRelax)
add_executable(BenchTriangulate BenchTriangulate.cpp)
target_link_libraries(BenchTriangulate PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchTriangulate)
