# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test.
add_executable(BenchTriangulate BenchTriangulate.cpp)
target_link_libraries(BenchTriangulate PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchTriangulate)
