# The plain host build (`cmake --build`) cross-builds the firmware images: each ELF, .bin and
# .hex exists, the ELF is an ARM ELF (e_machine 40) and fits the STM32F407 (size report); the
# images' source list is beside them.
# Inputs: -DIMAGE_DIR=<build>/firmware-arm -DSIZE=<arm-none-eabi-size> -DPRINT_SIZE=<print_size.cmake>
foreach(image hyperdog_firmware hyperdog_firmware_qemu)
  foreach(ext elf bin hex)
    if(NOT EXISTS ${IMAGE_DIR}/${image}.${ext})
      message(FATAL_ERROR "${IMAGE_DIR}/${image}.${ext} missing: the host build did not cross-build the firmware")
    endif()
  endforeach()
  file(READ ${IMAGE_DIR}/${image}.elf header LIMIT 20 HEX)
  string(SUBSTRING "${header}" 0 8 magic)
  string(SUBSTRING "${header}" 36 4 machine)
  if(NOT magic STREQUAL "7f454c46" OR NOT machine STREQUAL "2800")
    message(FATAL_ERROR "${image}.elf is not an ARM ELF (magic ${magic}, e_machine ${machine})")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -DSIZE=${SIZE} -DELF=${IMAGE_DIR}/${image}.elf -P ${PRINT_SIZE}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "size report failed for ${image}.elf")
  endif()
endforeach()
if(NOT EXISTS ${IMAGE_DIR}/hyperdog_firmware.sources)
  message(FATAL_ERROR "${IMAGE_DIR}/hyperdog_firmware.sources missing: the cross build wrote no source list")
endif()
