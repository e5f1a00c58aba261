# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -P script of the InstallLayout test: installs the build tree BUILD_DIR to a scratch
# prefix and checks the layout a VTK module's package should have (README, "Use it in a VTK
# application"): the versioned Filters and Solver libraries in lib/ (not in the plugin's
# folder), the plugin alone in lib/PLUGIN_SUBDIR/JointMesh/, headers in include/jointmesh/,
# no RUNPATH into the plugin's folder, the CMake package free of CGAL, Boost, GMP, MPFR and
# OpenMP, and the README, licence and docs in share/doc/jointmesh.
foreach(v BUILD_DIR WORK_DIR LIBDIR PLUGIN_SUBDIR SOVERSION READELF)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "RunInstallLayout.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(failures "")
macro(fail what)
  message("FAIL: ${what}")
  string(APPEND failures "${what}\n")
endmacro()

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()

set(lib "${prefix}/${LIBDIR}")
set(plugin_dir "${lib}/${PLUGIN_SUBDIR}/JointMesh")
foreach(f
    "${lib}/libJointMeshFilters.so.${SOVERSION}" "${lib}/libJointMeshSolver.so.${SOVERSION}"
    "${lib}/libJointMeshFilters.so" "${lib}/libJointMeshSolver.so"
    "${plugin_dir}/JointMesh.so"
    "${prefix}/include/jointmesh/vtkJointParticleMesher.h"
    "${prefix}/include/jointmesh/vtkJointNetworkAlgorithm.h"
    "${prefix}/include/jointmesh/vtkJointMeshArrayNames.h"
    "${prefix}/include/jointmesh/JointMeshFiltersModule.h"
    "${prefix}/include/jointmesh/MeshNetwork.h"
    "${prefix}/include/jointmesh/core/Types.h"
    "${lib}/cmake/JointMesh/JointMeshConfig.cmake"
    "${lib}/cmake/JointMesh/JointMeshConfigVersion.cmake"
    "${lib}/cmake/JointMesh/JointMesh-targets.cmake"
    "${prefix}/share/doc/jointmesh/README.md" "${prefix}/share/doc/jointmesh/LICENSE"
    "${prefix}/share/doc/jointmesh/METHOD.md" "${prefix}/share/doc/jointmesh/images")
  if(NOT EXISTS "${f}")
    fail("missing ${f}")
  endif()
endforeach()
# Only the plugin in its folder; no headers of the plugin's own; no private headers.
file(GLOB plugin_files RELATIVE "${plugin_dir}" "${plugin_dir}/*")
if(NOT plugin_files STREQUAL "JointMesh.so")
  fail("the plugin's folder holds ${plugin_files}, not JointMesh.so alone")
endif()
if(EXISTS "${prefix}/include/JointMesh_Plugins")
  fail("headers under include/JointMesh_Plugins")
endif()
foreach(private vtkJointNetworkConversion.h vtkJointNetworkOutput.h vtkJointProperties.h)
  if(EXISTS "${prefix}/include/jointmesh/${private}")
    fail("private header ${private} installed")
  endif()
endforeach()

function(dynamic_section file out)
  execute_process(COMMAND "${READELF}" -d "${file}" RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "readelf -d ${file} failed: ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

foreach(name Filters Solver)
  set(f "${lib}/libJointMesh${name}.so.${SOVERSION}")
  if(EXISTS "${f}")
    dynamic_section("${f}" d)
    if(NOT d MATCHES "\\(SONAME\\)[^\n]*\\[libJointMesh${name}\\.so\\.${SOVERSION}\\]")
      fail("libJointMesh${name}: SONAME not libJointMesh${name}.so.${SOVERSION}")
    endif()
    if(d MATCHES "\\((RUNPATH|RPATH)\\)[^\n]*(plugins|${BUILD_DIR})")
      fail("libJointMesh${name} has a RUNPATH into the plugin folder or the build tree")
    endif()
    # Its dependencies are linked in privately: the Filters need the solver's library, which
    # needs CGAL's (GMP, MPFR); nothing of VTK in the solver.
    if(name STREQUAL "Solver" AND d MATCHES "vtk")
      fail("libJointMeshSolver needs a VTK library")
    endif()
  endif()
endforeach()
if(EXISTS "${plugin_dir}/JointMesh.so")
  dynamic_section("${plugin_dir}/JointMesh.so" d)
  if(NOT d MATCHES "\\(NEEDED\\)[^\n]*\\[libJointMeshFilters\\.so\\.${SOVERSION}\\]")
    fail("the plugin does not load libJointMeshFilters.so.${SOVERSION}")
  endif()
  # The plugin finds the module in lib/, three folders up ($ORIGIN/../../.. for
  # lib/paraview-5.11/plugins/JointMesh), and nothing in the build tree.
  string(REGEX MATCH "\\((RUNPATH|RPATH)\\)[^\n]*" runpath "${d}")
  if(NOT runpath MATCHES "\\$ORIGIN/\\.\\./\\.\\./\\.\\.")
    fail("the plugin's RUNPATH (${runpath}) does not lead to lib/")
  endif()
  if(runpath MATCHES "${BUILD_DIR}")
    fail("the plugin's RUNPATH points into the build tree")
  endif()
endif()

# The package: nothing that makes a consumer find CGAL, Boost, GMP, MPFR or OpenMP, and no path
# of the build tree.
file(GLOB package_files "${lib}/cmake/JointMesh/*.cmake")
foreach(f ${package_files})
  file(READ "${f}" text)
  foreach(word CGAL Boost GMP MPFR OpenMP gomp)
    string(FIND "${text}" "${word}" at)
    if(NOT at EQUAL -1)
      get_filename_component(n "${f}" NAME)
      fail("${n} mentions ${word}")
    endif()
  endforeach()
  string(FIND "${text}" "${BUILD_DIR}" at)
  if(NOT at EQUAL -1)
    fail("${f} names the build tree")
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "install layout:\n${failures}")
endif()
message("install layout OK: ${prefix}")
