# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang, -fsanitize=fuzzer); built by scripts/fuzz.sh in a build of its own
# (solver only, ASan + UBSan), never in the main build. One reader target per entry point
# (Auto and each forced format from memory, and a path), one for validation + splitting.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JOINTMESH_BUILD_FUZZERS needs clang (libFuzzer): CXX=clang++")
endif()
foreach(target IN ITEMS auto:0 project_csv:1 porepy_csv:2 disk_csv:3 fracman_fab:4 dfnworks_dat:5 file:-1)
  string(REPLACE ":" ";" pair "${target}")
  list(GET pair 0 name)
  list(GET pair 1 format)
  add_executable(fuzz_read_${name} FuzzReader.cpp)
  target_compile_definitions(fuzz_read_${name} PRIVATE JOINTMESH_FUZZ_FORMAT=${format})
  target_link_libraries(fuzz_read_${name} PRIVATE JointMesh::Solver)
  target_link_options(fuzz_read_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_split FuzzSplit.cpp)
target_link_libraries(fuzz_split PRIVATE JointMesh::Solver)
target_link_options(fuzz_split PRIVATE -fsanitize=fuzzer)
