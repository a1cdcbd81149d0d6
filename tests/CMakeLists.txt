# Tests mirror the source tree; each folder declares its own GoogleTest executables.
include(GoogleTest)
foreach(dir controller models sim firmware render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST HYPERDOG_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
