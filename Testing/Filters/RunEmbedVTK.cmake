# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -P script of the EmbedVTK test: installs the build tree BUILD_DIR to a scratch prefix,
# builds the example SOURCE_DIR against the installed package (find_package(JointMesh)), and
# meshes DATA with it.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR DATA GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "RunEmbedVTK.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(rc)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
# The installed prefix only: no package registry (the build tree's package must not be found),
# and the solver's private dependencies disabled, so that a package asking for them fails here.
set(disabled "")
foreach(p CGAL Boost GMP MPFR OpenMP)
  list(APPEND disabled "-DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON")
endforeach()
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    ${disabled})
file(STRINGS "${WORK_DIR}/build/CMakeCache.txt" found REGEX "^JointMesh_DIR:")
string(FIND "${found}" "JointMesh_DIR:PATH=${prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "the example found JointMesh elsewhere than the prefix: ${found}")
endif()
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
# Compiled and linked against the installed headers and libraries, none of the build tree's
# (its library folder, the solver's and the module's folders; the example's own build sits in
# the build tree, under Testing/).
if(GENERATOR STREQUAL "Ninja")
  file(READ "${WORK_DIR}/build/build.ninja" ninja)
  foreach(dir lib Solver Filters Plugin)
    string(FIND "${ninja}" "${BUILD_DIR}/${dir}/" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "the example's build uses ${BUILD_DIR}/${dir}/")
    endif()
  endforeach()
endif()
run("${WORK_DIR}/build/EmbedVTK" "${DATA}" "${WORK_DIR}/two_joints_mesh.vtp")
if(NOT output MATCHES "triangles: [1-9][0-9]*" OR NOT EXISTS "${WORK_DIR}/two_joints_mesh.vtp")
  message(FATAL_ERROR "EmbedVTK wrote no mesh")
endif()
# The run report in words (the default method, Conforming, runs fixed relaxation steps).
if(NOT output MATCHES "relaxation: 20 steps per joint, fixed for the Conforming method")
  message(FATAL_ERROR "EmbedVTK did not print the relaxation in words")
endif()
