# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs: they print figures; nothing here is a test.
add_executable(BenchSplit BenchSplit.cpp)
target_link_libraries(BenchSplit PRIVATE JointMesh::Solver)
jointmesh_warnings(BenchSplit)
