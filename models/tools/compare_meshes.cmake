# Runs the mesh generator into OUT_DIR and fails unless its files equal COMMITTED_DIR's mesh
# files (PATTERNS, default *.obj; UPDATE_TARGET names the target that rewrites them).
#   cmake -DGENERATOR=<exe> -DOUT_DIR=<dir> -DCOMMITTED_DIR=<dir> [-DPATTERNS=*.dae;*.stl]
#         [-DUPDATE_TARGET=<target>] -P compare_meshes.cmake
if(NOT DEFINED PATTERNS)
  set(PATTERNS "*.obj")
endif()
if(NOT DEFINED UPDATE_TARGET)
  set(UPDATE_TARGET hyperdog_meshes_update)
endif()

# Fresh output folder, then one generator run.
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${GENERATOR} ${OUT_DIR} RESULT_VARIABLE gen_rc)
if(NOT gen_rc EQUAL 0)
  message(FATAL_ERROR "mesh generator failed (${gen_rc})")
endif()

# Same file names on both sides.
set(generated "")
set(committed "")
foreach(pattern IN LISTS PATTERNS)
  file(GLOB g RELATIVE ${OUT_DIR} ${OUT_DIR}/${pattern})
  file(GLOB c RELATIVE ${COMMITTED_DIR} ${COMMITTED_DIR}/${pattern})
  list(APPEND generated ${g})
  list(APPEND committed ${c})
endforeach()
list(SORT generated)
list(SORT committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "mesh sets differ: generated [${generated}], committed [${committed}]")
endif()

# Byte-identical contents.
set(stale "")
foreach(name IN LISTS generated)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
    ${OUT_DIR}/${name} ${COMMITTED_DIR}/${name} RESULT_VARIABLE diff_rc)
  if(NOT diff_rc EQUAL 0)
    list(APPEND stale ${name})
  endif()
endforeach()
if(stale)
  message(FATAL_ERROR "committed meshes out of date: ${stale}; "
    "run `cmake --build <build> --target ${UPDATE_TARGET}`")
endif()
message(STATUS "${generated}: up to date")
