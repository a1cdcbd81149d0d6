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

add_executable(hyperdog_gen_params gen_params.cpp)
target_link_libraries(hyperdog_gen_params PRIVATE hyperdog_controller_params)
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
