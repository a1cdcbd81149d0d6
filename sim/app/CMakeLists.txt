# sim/app/: the `hyperdog` command line, the one place that knows sim, render/ and the
# firmware's host build: it adapts the model and terrain to the renderer and plugs the
# firmware in as the run's external controller. May depend on everything above, CLI11.
find_package(CLI11 REQUIRED)

# The model's visuals and a scenario's terrain as render/'s scene (the CLI, tools and tests).
add_library(hyperdog_app_render STATIC robot_scene.cpp terrain_scene.cpp)
target_include_directories(hyperdog_app_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_app_render PUBLIC hyperdog_urdf hyperdog_terrain hyperdog_render)

# The commands, as a library the CLI tests link too.
add_library(hyperdog_app STATIC model_info.cpp run.cpp bench.cpp bench_soak.cpp soak.cpp video.cpp suite.cpp
  process_pool.cpp suite_report.cpp sweep_stats.cpp junit.cpp merge.cpp firmware_loop.cpp params_command.cpp)
target_include_directories(hyperdog_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_app PUBLIC hyperdog_run hyperdog_app_render hyperdog_firmware_host)

# The controller's parameters as a generated header (sim/twin/CMakeLists.txt runs it).
add_executable(hyperdog_gen_params gen_params.cpp)
target_link_libraries(hyperdog_gen_params PRIVATE hyperdog_controller_params hyperdog_scenario)

# The `hyperdog` command.
add_executable(hyperdog main.cpp)
target_compile_definitions(hyperdog PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
target_link_libraries(hyperdog PRIVATE hyperdog_app CLI11::CLI11)
set_target_properties(hyperdog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Picture tool and render benchmark on the HyperDog model.
add_subdirectory(tools)
