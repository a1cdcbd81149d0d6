# Every C and C++ source of the project is formatted by the committed .clang-format
# (CTest style.clang_format). Also run on a misformatted fixture, which must be flagged
# (style.clang_format_catches_misformatting).
# Inputs: -DCLANG_FORMAT=<clang-format> -DROOT=<project root> [-DFILES=<files to check instead>]
if(NOT DEFINED FILES)
  set(FILES "")
  foreach(dir controller firmware models render sim tests)
    file(GLOB_RECURSE found ${ROOT}/${dir}/*.cpp ${ROOT}/${dir}/*.hpp ${ROOT}/${dir}/*.h ${ROOT}/${dir}/*.c)
    list(APPEND FILES ${found})
  endforeach()
endif()
list(LENGTH FILES count)
execute_process(COMMAND ${CLANG_FORMAT} --style=file:${ROOT}/.clang-format --dry-run --Werror ${FILES}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]*:[0-9]+:[0-9]+: error: code should be clang-formatted" places "${err}")
  set(bad "")
  foreach(place ${places})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error: .*" "" file "${place}")
    list(APPEND bad ${file})
  endforeach()
  list(REMOVE_DUPLICATES bad)
  list(LENGTH bad n)
  string(REPLACE ";" "\n  " list "${bad}")
  message(FATAL_ERROR "clang-format: ${n} file(s) not formatted (fix with clang-format -i FILE):\n  ${list}")
endif()
message(STATUS "clang-format: ${count} files formatted")
