# sim/scenario/: the scenario file format (scenarios/README.md), strict, with file and line
# in every error, and controller parameter files. May depend on: sim/yaml, sim/expect (the
# kinds parse their own keys), sim/terrain, sim/model (SHA-256 of a parameter set), controller/
# (gamepad types, the parameter table), yaml-cpp, libpng (heightfields). Never on physics or
# the run.
find_package(PNG REQUIRED)

add_library(hyperdog_scenario STATIC scenario.cpp gamepad.cpp terrain_yaml.cpp disturbance_yaml.cpp expectation_yaml.cpp
  randomize_yaml.cpp
  params_yaml.cpp)
target_include_directories(hyperdog_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_scenario PUBLIC Eigen3::Eigen hyperdog_yaml hyperdog_expect hyperdog_terrain
  hyperdog_controller PRIVATE PNG::PNG hyperdog_sha256)
