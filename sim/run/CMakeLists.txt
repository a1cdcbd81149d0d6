# sim/run/: one scenario as a running simulation (ScenarioSim), its disturbances, expectations,
# stance slip, telemetry and summary, and the headless run loop. May depend on: sim/model,
# sim/scenario, sim/physics, sim/twin, controller/. Never on render/ or the firmware: an
# external controller (the firmware in the loop) comes in through external_controller.hpp.
add_library(hyperdog_run STATIC scenario_sim.cpp runner.cpp telemetry.cpp stance_slip.cpp expectations.cpp
  disturbance_player.cpp)
target_include_directories(hyperdog_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_run PUBLIC hyperdog_model hyperdog_physics hyperdog_scenario hyperdog_twin
  hyperdog_controller_params)
