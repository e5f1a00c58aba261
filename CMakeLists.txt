# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(JointMesh VERSION 0.1.0 DESCRIPTION "Balanced-particle meshing of rock-joint networks"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(JOINTMESH_BUILD_TESTING "Build the tests" ON)
option(JOINTMESH_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(JOINTMESH_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
option(JOINTMESH_WITH_VOLUME "Build the tetrahedral volume mesher (MeshVolume, JointVolumeMesher; needs TetGen)" ON)
option(JOINTMESH_ENABLE_PARAVIEW "Build the VTK module and the ParaView plugin when ParaView is found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(JointMeshWarnings)

add_subdirectory(Solver)
if(JOINTMESH_BUILD_TESTING OR JOINTMESH_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Support)
endif()

set(JOINTMESH_HAVE_PARAVIEW OFF)
if(JOINTMESH_ENABLE_PARAVIEW)
  include(JointMeshParaView OPTIONAL)
endif()

if(JOINTMESH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(JOINTMESH_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif()

if(JOINTMESH_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif()
