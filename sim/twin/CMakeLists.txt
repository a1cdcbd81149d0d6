# sim/twin/: the HyperDog itself: its actuator and sensor models bound to a Robot, and the
# mapping of the model file to the controller's parameters. May depend on: sim/model,
# sim/physics, sim/actuators, sim/sensors, controller/.

# The HyperDog's actuators and sensors around a Robot.
add_library(hyperdog_twin STATIC hyperdog_twin.cpp)
target_include_directories(hyperdog_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_twin PUBLIC hyperdog_physics hyperdog_actuators hyperdog_sensors hyperdog_controller)

# The controller's parameters from the model file, at run time and as a generated header.
add_library(hyperdog_controller_params STATIC controller_params.cpp)
target_include_directories(hyperdog_controller_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_controller_params PUBLIC hyperdog_model hyperdog_controller)

# hyperdog_gen_params (sim/app/, it reads parameter files) writes the header.
set(HYPERDOG_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
set(HYPERDOG_GENERATED_DIR ${HYPERDOG_GENERATED_DIR} PARENT_SCOPE)
set(HYPERDOG_MODEL_PARAMS_HEADER ${HYPERDOG_GENERATED_DIR}/hyperdog/model/model_params.hpp)
add_custom_command(OUTPUT ${HYPERDOG_MODEL_PARAMS_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HYPERDOG_GENERATED_DIR}/hyperdog/model
  COMMAND hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${HYPERDOG_MODEL_PARAMS_HEADER}
  DEPENDS hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf
  COMMENT "Generating the controller's model parameters from models/hyperdog.urdf")
add_custom_target(hyperdog_model_params_header DEPENDS ${HYPERDOG_MODEL_PARAMS_HEADER})
# `#include "hyperdog/model/model_params.hpp"`: hyperdog::model::controller_params().
add_library(hyperdog_model_params INTERFACE)
target_include_directories(hyperdog_model_params INTERFACE ${HYPERDOG_GENERATED_DIR})
target_link_libraries(hyperdog_model_params INTERFACE hyperdog_controller)
add_dependencies(hyperdog_model_params hyperdog_model_params_header)

# The firmware image's header: the same with the parameter file HYPERDOG_FIRMWARE_PARAMS over
# the model's values (without one, the same set as the host's header).
set(HYPERDOG_FIRMWARE_PARAMS "" CACHE FILEPATH "Controller parameter file the firmware images are built with (empty: the model's values)")
set(HYPERDOG_FIRMWARE_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated-firmware)
set(HYPERDOG_FIRMWARE_PARAMS_HEADER ${HYPERDOG_FIRMWARE_GENERATED_DIR}/hyperdog/model/model_params.hpp)
set(params_args "")
set(params_file "")
if(HYPERDOG_FIRMWARE_PARAMS)
  get_filename_component(params_file "${HYPERDOG_FIRMWARE_PARAMS}" ABSOLUTE)
  set(params_args --params ${params_file})
endif()
add_custom_command(OUTPUT ${HYPERDOG_FIRMWARE_PARAMS_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HYPERDOG_FIRMWARE_GENERATED_DIR}/hyperdog/model
  COMMAND hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${HYPERDOG_FIRMWARE_PARAMS_HEADER} ${params_args}
  DEPENDS hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${params_file}
  COMMENT "Generating the firmware image's controller parameters")
add_custom_target(hyperdog_firmware_params_header DEPENDS ${HYPERDOG_FIRMWARE_PARAMS_HEADER})
