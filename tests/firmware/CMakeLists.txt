# Firmware tests: drivers, protocol and main loop on the host against fakes and emulated
# devices; the STM32 register-level drivers against plain register structs; the cross
# build (flash/RAM report) and the QEMU boot of the ARM image.
set(firmware_tests
  pca9685_test
  link_protocol_test
  servo_output_test
  imu_test
  firmware_test
  angle_sense_test
  repeated_imu_test
  attitude_filter_test
  gyro_fault_test
  stm32_drivers_test)
foreach(name ${firmware_tests})
  add_executable(firmware_${name} ${name}.cpp)
  target_link_libraries(firmware_${name} PRIVATE hyperdog_firmware_host hyperdog_model_params GTest::gtest_main)
  target_include_directories(firmware_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(firmware_${name} TEST_PREFIX "firmware." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS firmware)
endforeach()
target_link_libraries(firmware_stm32_drivers_test PRIVATE hyperdog_firmware_stm32_drivers)

# The firmware's own constants against the model file's <twin> element.
add_executable(firmware_model_consistency_test model_consistency_test.cpp)
target_link_libraries(firmware_model_consistency_test PRIVATE
  hyperdog_firmware_host hyperdog_model_params hyperdog_twin_spec GTest::gtest_main)
target_compile_definitions(firmware_model_consistency_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
gtest_discover_tests(firmware_model_consistency_test TEST_PREFIX "firmware." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS firmware)

# Host reference of the QEMU run: same firmware, host HAL, same link frames; also writes them.
add_executable(firmware_qemu_reference qemu_reference.cpp)
target_link_libraries(firmware_qemu_reference PRIVATE hyperdog_firmware_host hyperdog_model_params)

# The images the plain build cross-built (firmware/CMakeLists.txt, label `cross`).
find_program(HYPERDOG_ARM_SIZE arm-none-eabi-size REQUIRED)
add_test(NAME firmware_images
  COMMAND ${CMAKE_COMMAND} -DIMAGE_DIR=${HYPERDOG_FW_IMAGE_DIR} -DSIZE=${HYPERDOG_ARM_SIZE}
    -DPRINT_SIZE=${PROJECT_SOURCE_DIR}/firmware/cmake/print_size.cmake
    -P ${CMAKE_CURRENT_SOURCE_DIR}/images_check.cmake)
set_tests_properties(firmware_images PROPERTIES LABELS "firmware;cross")

# The images record the hash of the parameter set they were built with (HYPERDOG_FIRMWARE_PARAMS),
# the one the host computes; and the check fails on a set the image was not built with.
foreach(image hyperdog_firmware hyperdog_firmware_qemu)
  add_test(NAME firmware_image_params_hash_${image}
    COMMAND ${CMAKE_COMMAND} -DHYPERDOG=$<TARGET_FILE:hyperdog> -DELF=${HYPERDOG_FW_IMAGE_DIR}/${image}.elf
      -DPARAMS=${HYPERDOG_FIRMWARE_PARAMS} -P ${CMAKE_CURRENT_SOURCE_DIR}/image_params_check.cmake)
  set_tests_properties(firmware_image_params_hash_${image} PROPERTIES LABELS "firmware;cross")
endforeach()
add_test(NAME firmware_image_params_hash_catches_another_set
  COMMAND ${CMAKE_COMMAND} -DHYPERDOG=$<TARGET_FILE:hyperdog> -DELF=${HYPERDOG_FW_IMAGE_DIR}/hyperdog_firmware.elf
    -DPARAMS=${CMAKE_CURRENT_SOURCE_DIR}/data/other_params.yaml -P ${CMAKE_CURRENT_SOURCE_DIR}/image_params_check.cmake)
set_tests_properties(firmware_image_params_hash_catches_another_set PROPERTIES LABELS "firmware;cross"
  PASS_REGULAR_EXPRESSION "has[ \t\r\n]+parameter[ \t\r\n]+set[ \t\r\n]+[0-9a-f]+")

# The firmware folder alone, configured and built from nothing with the ARM toolchain, as
# firmware/README.md does by hand.
set(HYPERDOG_FW_CROSS_DIR ${CMAKE_CURRENT_BINARY_DIR}/cross)
add_test(NAME firmware_cross_build
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/firmware
    -DBINARY_DIR=${HYPERDOG_FW_CROSS_DIR}
    -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
    -DGENERATED_DIR=${PROJECT_BINARY_DIR}/generated
    -P ${PROJECT_SOURCE_DIR}/firmware/cmake/cross_build_check.cmake)
set_tests_properties(firmware_cross_build PROPERTIES LABELS "firmware;cross" TIMEOUT 400)

# The QEMU image boots on netduinoplus2, takes the link frames on USART3 and reports its
# ticks and the controller's output on USART1; compared with the host reference.
find_program(HYPERDOG_QEMU_ARM qemu-system-arm)
if(HYPERDOG_QEMU_ARM)
  add_test(NAME firmware_qemu_boot
    COMMAND ${CMAKE_COMMAND}
      -DQEMU=${HYPERDOG_QEMU_ARM}
      -DELF=${HYPERDOG_FW_IMAGE_DIR}/hyperdog_firmware_qemu.elf
      -DREFERENCE=$<TARGET_FILE:firmware_qemu_reference>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/qemu
      -P ${CMAKE_CURRENT_SOURCE_DIR}/qemu_check.cmake)
  set_tests_properties(firmware_qemu_boot PROPERTIES LABELS "firmware;cross" TIMEOUT 60)
endif()
