# Warnings for the project's own targets (not for VTK/CGAL headers, which are system includes).
function(jointmesh_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local)
  endif()
endfunction()
