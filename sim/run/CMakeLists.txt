# sim/run/: one scenario as a running simulation (ScenarioSim), its disturbances, expectations,
# stance slip, telemetry and summary, and the headless run loop. May depend on: sim/model,
# sim/scenario, sim/physics, sim/twin, sim/mcap, controller/, nlohmann-json. Never on render/ or the firmware: an
# external controller (the firmware in the loop) comes in through external_controller.hpp.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(hyperdog_run STATIC scenario_sim.cpp runner.cpp divergence.cpp telemetry.cpp output_file.cpp summary.cpp stance_slip.cpp expectations.cpp protection_events.cpp
  disturbance_player.cpp randomize.cpp mcap_recording.cpp)
target_include_directories(hyperdog_run PUBLIC ${PROJECT_SOURCE_DIR})
# nlohmann-json: summary.json here, suite.json in app/ (run/json_format.hpp: the shared layout).
target_link_libraries(hyperdog_run PUBLIC hyperdog_model hyperdog_physics hyperdog_scenario hyperdog_twin
  hyperdog_controller_params hyperdog_mcap nlohmann_json::nlohmann_json)
