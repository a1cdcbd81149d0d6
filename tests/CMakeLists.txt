# Tests mirror the source tree; each folder declares its own GoogleTest executables (common/:
# helpers shared by them).
include(GoogleTest)
foreach(dir common controller models sim firmware render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST HYPERDOG_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
