# Tests mirror the source tree; each folder declares its own GoogleTest executables.
include(GoogleTest)
foreach(dir architecture controller models sim firmware render)
  add_subdirectory(${dir})
endforeach()
