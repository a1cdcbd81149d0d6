# Cross-build check (run by the CTest `firmware_cross_build`): configure and build firmware/
# alone with cmake/arm-none-eabi.cmake into BINARY_DIR, with the QEMU image as well; fail if
# either step fails. The build prints each image's flash and RAM use.
# Inputs: -DSOURCE_DIR=<firmware dir> -DBINARY_DIR=<build dir> -DTOOLCHAIN=<toolchain file>
#         -DGENERATED_DIR=<host build>/generated
foreach(var SOURCE_DIR BINARY_DIR TOOLCHAIN GENERATED_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cross_build_check: ${var} not set")
  endif()
endforeach()
if(NOT EXISTS ${GENERATED_DIR}/hyperdog/model/model_params.hpp)
  message(FATAL_ERROR "cross_build_check: ${GENERATED_DIR}/hyperdog/model/model_params.hpp missing (build `all` first)")
endif()

file(REMOVE_RECURSE ${BINARY_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}
    -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DCMAKE_BUILD_TYPE=Release
    -DHYPERDOG_GENERATED_DIR=${GENERATED_DIR} -DHYPERDOG_FW_QEMU=ON
  RESULT_VARIABLE configure_rc)
if(NOT configure_rc EQUAL 0)
  message(FATAL_ERROR "firmware cross configure failed (${configure_rc})")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} -j2 RESULT_VARIABLE build_rc)
if(NOT build_rc EQUAL 0)
  message(FATAL_ERROR "firmware cross build failed (${build_rc})")
endif()
foreach(image hyperdog_firmware hyperdog_firmware_qemu)
  foreach(ext elf bin)
    if(NOT EXISTS ${BINARY_DIR}/${image}.${ext})
      message(FATAL_ERROR "firmware cross build: ${image}.${ext} missing")
    endif()
  endforeach()
endforeach()
message(STATUS "firmware cross build OK")
