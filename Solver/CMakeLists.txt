# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK-free solver (C++17, Eigen, CGAL, OpenMP), one folder a wing; a wing uses only the wings
# before it: core <- geometry <- {inputs, relax, mesh} <- {paper, conforming} <- MeshNetwork;
# outputs/ sits with the entry (writes its MeshResult).
# Public headers: include/jointmesh/<wing>/X.h (installed); private ones sit beside their source.
# CGAL only in geometry/ExactPredicates.cpp and mesh/ (scripts/check-style.sh checks it).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(JointMeshSolver SHARED
  src/core/Types.cpp
  src/core/Diagnostics.cpp

  src/geometry/PlanarPolygon.cpp
  src/geometry/PolygonLocator.cpp
  src/geometry/Diameter.cpp
  src/geometry/Orientation.cpp
  src/geometry/Validation.cpp
  src/geometry/ClipPolygonToBox.cpp
  src/geometry/ClipToBox.cpp
  src/geometry/FindOverlappingBoxes.cpp
  src/geometry/ExactPredicates.cpp
  src/geometry/IntersectPolygons.cpp
  src/geometry/PrepareNetwork.cpp
  src/geometry/JointConnectivity.cpp

  src/inputs/TextParsing.cpp
  src/inputs/NetworkCsv.cpp
  src/inputs/NetworkReaders.cpp
  src/inputs/ReadFracManFab.cpp
  src/inputs/ReadDfnWorksDat.cpp
  src/inputs/ReadPorePyCsv.cpp
  src/inputs/ReadDiskCsv.cpp
  src/inputs/StochasticNetwork.cpp

  src/relax/RelaxOptions.cpp
  src/relax/RelaxState.cpp
  src/relax/NeighbourList.cpp
  src/relax/Fire.cpp
  src/relax/PlaneFit.cpp
  src/relax/SleepingFaces.cpp
  src/relax/RelaxStep.cpp
  src/relax/RelaxHalo.cpp
  src/relax/RelaxParticles.cpp

  src/mesh/TriangulateFaces.cpp
  src/mesh/TriangulateConstrained.cpp
  src/mesh/RetriangulateConstrained.cpp
  src/mesh/NearestNeighbours.cpp
  src/mesh/Quality.cpp

  src/paper/SplitPaper.cpp
  src/paper/Seeding.cpp
  src/paper/PaperRecipes.cpp
  src/paper/MeshPaper.cpp
  src/paper/PaperOwnership.cpp

  src/conforming/BuildJointGraphs.cpp
  src/conforming/MatchVertices.cpp
  src/conforming/SmallFeatures.cpp
  src/conforming/DiscretizeGraphs.cpp
  src/conforming/SizeField.cpp
  src/conforming/CornerNodes.cpp
  src/conforming/SeedInterior.cpp
  src/conforming/RelaxInterior.cpp
  src/conforming/SmoothInterior.cpp
  src/conforming/RefineLocally.cpp
  src/conforming/ImproveStars.cpp
  src/conforming/InsertInBadTriangles.cpp
  src/conforming/MeshJointInterior.cpp
  src/conforming/SharedPieces.cpp
  src/conforming/AssembleConforming.cpp
  src/conforming/MeshConforming.cpp
  src/conforming/Ownership.cpp

  src/MeshNetwork.cpp

  src/outputs/WriteGmsh.cpp
  src/outputs/SharedEdgeLines.cpp
)
add_library(JointMesh::Solver ALIAS JointMeshSolver)
# The relaxer's contact loop (relax/ContactLaw.h, compiled in RelaxStep.cpp) vectorises only when
# sqrt is a plain instruction: without errno (nothing reads it) and without CGAL's
# -frounding-math (the relaxer never changes the rounding mode; CGAL's interval arithmetic, which
# does, is not in this file). Neither changes a value computed in round-to-nearest.
set_source_files_properties(src/relax/RelaxStep.cpp PROPERTIES COMPILE_OPTIONS "-fno-rounding-math;-fno-math-errno")

# The volume wing (issue 14): tetrahedra around the joint mesh by TetGen 1.5 (Debian libtet1.5-dev,
# AGPL-3.0, combinable with this GPL-3.0 product by GPL-3 section 13). TetGen only in src/volume/.
if(JOINTMESH_WITH_VOLUME)
  find_path(JOINTMESH_TETGEN_INCLUDE_DIR tetgen.h)
  find_library(JOINTMESH_TETGEN_LIBRARY tet)
  if(NOT JOINTMESH_TETGEN_INCLUDE_DIR OR NOT JOINTMESH_TETGEN_LIBRARY)
    message(FATAL_ERROR "JOINTMESH_WITH_VOLUME needs TetGen (Debian: libtet1.5-dev, in scripts/install-deps.sh);"
      " or configure with -DJOINTMESH_WITH_VOLUME=OFF")
  endif()
  target_sources(JointMeshSolver PRIVATE
    src/volume/SizeGrid.cpp
    src/volume/BoxFaces.cpp
    src/volume/RefineBoxFace.cpp
    src/volume/FindCrossings.cpp
    src/volume/TetGenCall.cpp
    src/volume/TetQuality.cpp
    src/volume/MeshVolume.cpp
    src/volume/WriteVolumeGmsh.cpp)
  if(NOT JOINTMESH_TETGEN_INCLUDE_DIR STREQUAL "/usr/include")  # a system directory must stay last
    target_include_directories(JointMeshSolver SYSTEM PRIVATE "${JOINTMESH_TETGEN_INCLUDE_DIR}")
  endif()
  target_link_libraries(JointMeshSolver PRIVATE ${JOINTMESH_TETGEN_LIBRARY})
  target_compile_definitions(JointMeshSolver PUBLIC JOINTMESH_WITH_VOLUME=1)
endif()
target_include_directories(JointMeshSolver
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(JointMeshSolver PUBLIC cxx_std_17)
# Shared, so that CGAL (with GMP, MPFR, Boost) and OpenMP stay PRIVATE for real: a static
# library hands its private dependencies to whatever links it ($<LINK_ONLY:...>), and the
# installed package would have to find them for a consumer of the Filters. Versioned like the
# Filters (SOVERSION major.minor before 1.0).
target_link_libraries(JointMeshSolver PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX)
set_target_properties(JointMeshSolver PROPERTIES OUTPUT_NAME JointMeshSolver VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
jointmesh_warnings(JointMeshSolver)

# The private headers, for the solver's own tests and benchmarks only (never installed).
add_library(JointMeshSolverInternals INTERFACE)
add_library(JointMesh::SolverInternals ALIAS JointMeshSolverInternals)
target_include_directories(JointMeshSolverInternals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(JointMeshSolverInternals INTERFACE JointMeshSolver)
