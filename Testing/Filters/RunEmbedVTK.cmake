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
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/EmbedVTK" "${DATA}" "${WORK_DIR}/two_joints_mesh.vtp")
if(NOT output MATCHES "triangles: [1-9][0-9]*" OR NOT EXISTS "${WORK_DIR}/two_joints_mesh.vtp")
  message(FATAL_ERROR "EmbedVTK wrote no mesh")
endif()
# The run report in words (the default method, Conforming, runs fixed relaxation steps).
if(NOT output MATCHES "relaxation: 20 steps per joint, fixed for the Conforming method")
  message(FATAL_ERROR "EmbedVTK did not print the relaxation in words")
endif()
