# SPDX-License-Identifier: GPL-3.0-or-later
# Included (OPTIONAL) by the top-level CMakeLists.txt when JOINTMESH_ENABLE_PARAVIEW is ON.
# Finds ParaView (5.11 or later, with its bundled VTK), builds the VTK module JointMesh::Filters
# (Filters/) and the ParaView plugin JointMesh (Plugin/) that wraps it, and installs both with
# the CMake package JointMesh (targets JointMesh::Filters and JointMesh::Solver). Sets
# JOINTMESH_HAVE_PARAVIEW ON on success; without ParaView it says so and returns, and the rest of
# the project (solver, its tests, benchmarks) builds as before.
#
# Another ParaView SDK: -DParaView_DIR=<prefix>/lib/cmake/paraview-<version>.

# Only the components the plugin uses: without COMPONENTS, Debian's ParaView config also asks for
# the HDF5, FFMPEG, ... development packages.
find_package(ParaView 5.11 QUIET COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
if(NOT ParaView_FOUND)
  message(STATUS "JointMesh: ParaView >= 5.11 not found (set ParaView_DIR to use one): "
                 "skipping the VTK module, the ParaView plugin, their tests and examples")
  return()
endif()
message(STATUS "JointMesh: ParaView ${ParaView_VERSION} found in ${ParaView_DIR}")
set(JOINTMESH_HAVE_PARAVIEW ON)

# The VTK that ParaView bundles; recorded in the installed package so that a plain VTK
# application finds the same one.
if(VTK_DIR)
  set(JOINTMESH_VTK_DIR "${VTK_DIR}")
else()
  set(JOINTMESH_VTK_DIR "${ParaView_DIR}/vtk")
endif()

include(CMakePackageConfigHelpers)
set(JOINTMESH_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/JointMesh")

# The plugin's help (the "?" button of each proxy): paraview_add_plugin turns the proxies'
# <Documentation> into HTML pages with Qt's xmlpatterns (qtxmlpatterns5-dev-tools) and compiles
# them into a .qch with Qt5::qhelpgenerator (Qt5Help from qttools5-dev, the tool from
# qttools5-dev-tools); scripts/install-deps.sh installs them. Without them the plugin builds
# without help pages (the GUI then opens ParaView's front page) and says so.
option(JOINTMESH_PLUGIN_HELP "Build the ParaView plugin's help pages (needs xmlpatterns, qhelpgenerator)" ON)
set(_jointmesh_disable_help ON)
if(JOINTMESH_PLUGIN_HELP)
  find_package(Qt5 QUIET COMPONENTS Help)
  find_program(qt_xmlpatterns_executable NAMES xmlpatterns-qt5 xmlpatterns
    HINTS "${Qt5_DIR}/../../../bin" "${Qt5_DIR}/../../../libexec/qt5/bin"
    DOC "Path to xmlpatterns")
  mark_as_advanced(qt_xmlpatterns_executable)
  if(TARGET Qt5::qhelpgenerator AND qt_xmlpatterns_executable)
    set(_jointmesh_disable_help OFF)
    message(STATUS "JointMesh: building the plugin's help pages")
  else()
    message(WARNING "JointMesh: the plugin's help pages need Qt's xmlpatterns "
      "(qtxmlpatterns5-dev-tools) and Qt5Help's qhelpgenerator (qttools5-dev, qttools5-dev-tools); "
      "not found, building the plugin without help (scripts/install-deps.sh installs them)")
  endif()
endif()
if(_jointmesh_disable_help)
  set(JOINTMESH_HAVE_PLUGIN_HELP OFF)
else()
  set(JOINTMESH_HAVE_PLUGIN_HELP ON)
endif()
# Where paraview_add_plugin (Plugin/) writes the pages and JointMesh.qch, for the help test.
set(JOINTMESH_PLUGIN_HELP_DIR "${PROJECT_BINARY_DIR}/Plugin/paraview_help")

# The VTK module JointMesh::Filters is built here, as a library of its own, and the plugin
# (Plugin/) only wraps it: paraview_add_plugin(MODULE_FILES) would build it into the plugin's
# folder (lib/paraview-5.11/plugins/JointMesh/, headers under include/JointMesh_Plugins/, no
# SOVERSION, and a RUNPATH into that folder for everything linking it). A VTK application uses
# the module without ParaView, so it installs like a VTK module: a versioned shared library in
# lib/ (SOVERSION major.minor: before 1.0 a minor release may break the ABI, as the package's
# SameMinorVersion compatibility says), its headers in include/jointmesh/ beside the solver's,
# and the export set JointMesh (JointMesh-targets.cmake, namespace JointMesh::). The plugin
# finds the module's library in lib/ through the $ORIGIN-relative RUNPATH that
# paraview_plugin_build gives it (ADD_INSTALL_RPATHS). Both are shared libraries: the plugin
# and VTK applications share one copy.
set(JOINTMESH_SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
set(_jointmesh_shared_libs "${BUILD_SHARED_LIBS}")
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES JointMesh::Filters
  PROVIDES_MODULES jointmesh_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${jointmesh_modules}
  PACKAGE JointMesh
  INSTALL_EXPORT JointMesh
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${JOINTMESH_SOVERSION}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/jointmesh"
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION "${JOINTMESH_CMAKE_DESTINATION}")

# The plugin in the ParaView plugin layout, in the build tree too, so a build can be used with
# PV_PLUGIN_PATH=<build>/lib/.../paraview-5.11/plugins/JointMesh. Its export set
# (JointMeshPlugins) is not part of the package JointMesh: a consumer links the module, and
# ParaView loads the plugin by path. No headers of its own to install.
paraview_plugin_scan(
  PLUGIN_FILES "${PROJECT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS jointmesh_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${jointmesh_plugins}
  TARGET JointMesh::Plugins
  INSTALL_HEADERS OFF
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  DISABLE_XML_DOCUMENTATION ${_jointmesh_disable_help})
set(BUILD_SHARED_LIBS "${_jointmesh_shared_libs}")

# The solver (a shared library, Solver/CMakeLists.txt) joins the module's export set, so the
# package gives both targets. Shared, with CGAL, GMP, MPFR, Boost and OpenMP linked PRIVATE: its
# imported target carries Eigen only (its public headers use Eigen), and nothing of the module's
# or the solver's consumers needs CGAL found or linked.
set_target_properties(JointMeshSolver PROPERTIES EXPORT_NAME Solver)
install(TARGETS JointMeshSolver EXPORT JointMesh
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Solver/include/jointmesh"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# What a user reads: the README, the licence and the method notes (docs/, with its pictures).
set(JOINTMESH_DOC_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/jointmesh")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/LICENSE"
  DESTINATION "${JOINTMESH_DOC_DESTINATION}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${JOINTMESH_DOC_DESTINATION}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/JointMeshConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/${JOINTMESH_CMAKE_DESTINATION}/JointMeshConfig.cmake"
  INSTALL_DESTINATION "${JOINTMESH_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/${JOINTMESH_CMAKE_DESTINATION}/JointMeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/${JOINTMESH_CMAKE_DESTINATION}/JointMeshConfig.cmake"
  "${PROJECT_BINARY_DIR}/${JOINTMESH_CMAKE_DESTINATION}/JointMeshConfigVersion.cmake"
  DESTINATION "${JOINTMESH_CMAKE_DESTINATION}")

# Where the built plugin is, for scripts/run-example.sh (LoadPlugin by path).
file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/jointmesh-plugin-path.txt" CONTENT "$<TARGET_FILE:JointMesh>\n")
