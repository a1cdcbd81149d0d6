# Cross-build check (run by the CTest `controller_cross_build`): configure and build the
# controller alone with cmake/arm-none-eabi.cmake into BINARY_DIR; fail if either fails.
# Inputs: -DSOURCE_DIR=<controller dir> -DBINARY_DIR=<build dir> -DTOOLCHAIN=<toolchain file>
foreach(var SOURCE_DIR BINARY_DIR TOOLCHAIN)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cross_build_check: ${var} not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${BINARY_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}
    -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE configure_rc)
if(NOT configure_rc EQUAL 0)
  message(FATAL_ERROR "cross configure failed (${configure_rc})")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} -j2 RESULT_VARIABLE build_rc)
if(NOT build_rc EQUAL 0)
  message(FATAL_ERROR "cross build failed (${build_rc})")
endif()
message(STATUS "controller cross build OK")
