# Tests mirror the source tree; each folder declares its own GoogleTest executables.
include(GoogleTest)
foreach(dir controller models sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
