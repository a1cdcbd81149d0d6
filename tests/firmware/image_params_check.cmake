# The firmware image records its controller parameter set (CTest firmware_image_params_hash):
# the string "hyperdog-params-sha256:<64 hex>" in the ELF (firmware/hal/stm32/main.cpp) must be
# the hash the host computes for the same set: `hyperdog params --check PARAMS` with the
# parameter file the image was built with, `hyperdog params --dump` without one.
# Inputs: -DHYPERDOG=<hyperdog CLI> -DELF=<image> [-DPARAMS=<parameter file>]
foreach(var HYPERDOG ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "image_params_check: ${var} not set")
  endif()
endforeach()
if(NOT EXISTS ${ELF})
  message(FATAL_ERROR "image_params_check: ${ELF} missing (the host build cross-builds it into firmware-arm/)")
endif()

# The host's hash of the set.
if(PARAMS)
  execute_process(COMMAND ${HYPERDOG} params --check ${PARAMS} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  set(prefix "sha256 ")
else()
  execute_process(COMMAND ${HYPERDOG} params --dump OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  set(prefix "# sha256 of this set: ")
endif()
if(NOT rc EQUAL 0 OR NOT out MATCHES "${prefix}([0-9a-f]+)")
  message(FATAL_ERROR "image_params_check: no hash from ${HYPERDOG} params (exit ${rc}):\n${out}")
endif()
set(host ${CMAKE_MATCH_1})

# The image's.
file(STRINGS ${ELF} tags REGEX "hyperdog-params-sha256:[0-9a-f]+")
list(LENGTH tags n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "image_params_check: ${ELF} holds ${n} hyperdog-params-sha256 strings (want 1)")
endif()
string(REGEX MATCH "hyperdog-params-sha256:([0-9a-f]+)" tag "${tags}")
set(image ${CMAKE_MATCH_1})
if(NOT image STREQUAL host)
  message(FATAL_ERROR "image_params_check: ${ELF} has parameter set ${image}; the host computes ${host}")
endif()
message(STATUS "image_params_check: ${ELF}: parameter set ${image}, as the host computes")
