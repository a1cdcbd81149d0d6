# sim/: model loading, Bullet world, actuator and sensor models, the run CLI.
find_package(PkgConfig REQUIRED)
set(HYPERDOG_BULLET_PC bullet-float64 CACHE STRING "pkg-config module of Bullet")
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET ${HYPERDOG_BULLET_PC})
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET)

foreach(dir model actuators sensors expect)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# URDF -> ModelSpec (urdfdom + tinyxml2) and mesh files (assimp).
add_library(hyperdog_urdf STATIC model/urdf_model.cpp model/mesh.cpp)
target_include_directories(hyperdog_urdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_urdf PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM tinyxml2::tinyxml2 assimp::assimp)

# The controller's parameters from the model, at run time and as a generated header.
add_library(hyperdog_controller_params STATIC model/controller_params.cpp)
target_include_directories(hyperdog_controller_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_controller_params PUBLIC hyperdog_urdf hyperdog_twin_spec hyperdog_controller)
add_executable(hyperdog_gen_params app/gen_params.cpp)
target_link_libraries(hyperdog_gen_params PRIVATE hyperdog_controller_params)
set(HYPERDOG_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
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

# The Bullet world and the ModelSpec -> btMultiBody builder.
add_library(hyperdog_physics STATIC physics/world.cpp physics/terrain.cpp)
target_include_directories(hyperdog_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_physics PUBLIC hyperdog_urdf PkgConfig::BULLET)

# Strict YAML maps with line numbers: below the expectation kinds (expect/) and the scenario files.
add_library(hyperdog_yaml STATIC scenario/yaml_reader.cpp)
target_include_directories(hyperdog_yaml PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_yaml PUBLIC yaml-cpp)

# Scenario files (the format of scenarios/README.md).
add_library(hyperdog_scenario STATIC scenario/scenario.cpp scenario/gamepad.cpp
  scenario/terrain_yaml.cpp scenario/disturbance_yaml.cpp scenario/expectation_yaml.cpp)
target_include_directories(hyperdog_scenario PUBLIC ${PROJECT_SOURCE_DIR})
find_package(PNG REQUIRED)
target_link_libraries(hyperdog_scenario PUBLIC Eigen3::Eigen yaml-cpp hyperdog_yaml hyperdog_expect hyperdog_controller PRIVATE PNG::PNG)

# The HyperDog's actuators and sensors around a Robot.
add_library(hyperdog_twin STATIC twin/hyperdog_twin.cpp)
target_include_directories(hyperdog_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_twin PUBLIC hyperdog_physics hyperdog_actuators hyperdog_sensors hyperdog_controller)

# The run loop: world + scenario + telemetry + summary.
add_library(hyperdog_run STATIC run/scenario_sim.cpp run/runner.cpp run/telemetry.cpp run/firmware_loop.cpp
  run/stance_slip.cpp run/expectations.cpp run/disturbance_player.cpp)
target_include_directories(hyperdog_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_run PUBLIC hyperdog_physics hyperdog_scenario hyperdog_twin hyperdog_controller_params hyperdog_firmware_host PRIVATE tinyxml2::tinyxml2)

# The `hyperdog` command.
add_executable(hyperdog app/main.cpp app/model_info.cpp app/run.cpp app/bench.cpp app/video.cpp app/terrain_scene.cpp
  app/suite.cpp app/suite_report.cpp app/junit.cpp app/merge.cpp)
target_compile_definitions(hyperdog PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
target_link_libraries(hyperdog PRIVATE hyperdog_run hyperdog_render)
if(TARGET CLI11::CLI11)
  target_link_libraries(hyperdog PRIVATE CLI11::CLI11)
endif()
set_target_properties(hyperdog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
