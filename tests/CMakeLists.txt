# Tests mirror the source tree; each folder declares its own GoogleTest executables (common/:
# helpers shared by them).
include(GoogleTest)
foreach(dir architecture common controller models sim firmware render fuzz tools cluster)
  add_subdirectory(${dir})
endforeach()
