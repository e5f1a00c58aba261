# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK-free solver: geometry, seeding, relaxation, triangulation (C++17, Eigen, CGAL, OpenMP).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(JointMeshSolver STATIC
  # input and geometry
  src/Types.cpp
  src/Diagnostics.cpp
  src/PlanarPolygon.cpp
  src/Validation.cpp
  src/NetworkCsv.cpp
  # network inputs: file readers and the stochastic generator (no CGAL)
  src/TextParsing.cpp
  src/NetworkReaders.cpp
  src/ReadFracManFab.cpp
  src/ReadDfnWorksDat.cpp
  src/ReadPorePyCsv.cpp
  src/ReadDiskCsv.cpp
  src/Orientation.cpp
  src/ClipPolygonToBox.cpp
  src/StochasticNetwork.cpp
  src/ExactPredicates.cpp
  src/IntersectPolygons.cpp
  src/ClipToBox.cpp
  src/FindOverlappingBoxes.cpp
  src/PrepareNetwork.cpp
  src/SplitPaper.cpp
  src/BuildJointGraphs.cpp
  # particles: seeding (E2-E4) and the relaxer (E5-E16)
  src/Seeding.cpp
  src/NeighbourList.cpp
  src/Relaxation.cpp
  # triangulation and quality
  src/Triangulation.cpp
  src/Quality.cpp
  # the entry point
  src/Mesher.cpp
  # conforming method (issue 5)
  src/DiscretizeGraphs.cpp
  src/MeshConforming.cpp
)
add_library(JointMesh::Solver ALIAS JointMeshSolver)
target_include_directories(JointMeshSolver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(JointMeshSolver PUBLIC cxx_std_17)
target_link_libraries(JointMeshSolver PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX)
jointmesh_warnings(JointMeshSolver)
