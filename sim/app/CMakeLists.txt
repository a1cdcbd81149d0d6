# sim/app/: the `hyperdog` command line, the one place that knows sim, render/ and the
# firmware's host build: it adapts the model and terrain to the renderer and plugs the
# firmware in as the run's external controller. May depend on everything above, CLI11.
find_package(CLI11 REQUIRED)

# The model's visuals and a scenario's terrain as render/'s scene (the CLI, tools and tests), and
# the visuals checked against the collisions in rendered silhouettes and shadows (render-check).
# The pixels come from the renderer module, loaded when first asked for (render/backend.hpp):
# nothing here links OSMesa or FFmpeg.
add_library(hyperdog_app_render STATIC robot_scene.cpp terrain_scene.cpp render_check.cpp)
target_include_directories(hyperdog_app_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_app_render PUBLIC hyperdog_urdf hyperdog_terrain hyperdog_render_backend)

# The build's provenance (git commit, tree state, firmware source hash), regenerated on every
# build and rewritten only when its text changes (cmake/build_info.cmake).
find_package(Git QUIET)
set(HYPERDOG_BUILD_INFO_CPP ${HYPERDOG_GENERATED_DIR}/build_info.cpp)
set(HYPERDOG_FIRMWARE_MANIFEST ${HYPERDOG_GENERATED_DIR}/firmware_sources.sha256)
add_custom_target(hyperdog_build_info_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${HYPERDOG_BUILD_INFO_CPP}
    -DMANIFEST=${HYPERDOG_FIRMWARE_MANIFEST}
    -DGIT=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${HYPERDOG_BUILD_INFO_CPP} ${HYPERDOG_FIRMWARE_MANIFEST}
  COMMENT "Build info: git commit, tree state, firmware source hash"
  VERBATIM)
add_library(hyperdog_build_info STATIC ${HYPERDOG_BUILD_INFO_CPP})
target_include_directories(hyperdog_build_info PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(hyperdog_build_info hyperdog_build_info_source)

# The step benchmarks' workloads: `hyperdog bench` and hyperdog_bench_vs_mujoco share them.
add_library(hyperdog_bench_workloads STATIC bench_workloads.cpp)
target_link_libraries(hyperdog_bench_workloads PUBLIC hyperdog_run)

# The commands, as a library the CLI tests link too.
add_library(hyperdog_app STATIC model_info.cpp run.cpp bench.cpp bench_pipeline.cpp bench_soak.cpp bench_memory.cpp bench_vs_mujoco_launch.cpp launch_order.cpp soak.cpp video.cpp video_compare.cpp suite.cpp
  process_pool.cpp suite_report.cpp sweep_stats.cpp junit.cpp merge.cpp firmware_loop.cpp deploy_check.cpp
  compare.cpp compare_command.cpp compare_stats.cpp equivalence.cpp report_html.cpp run_trace.cpp params_command.cpp
  render_check_command.cpp)
target_include_directories(hyperdog_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_app PUBLIC hyperdog_run hyperdog_bench_workloads hyperdog_app_render hyperdog_firmware_host hyperdog_sha256 hyperdog_build_info)

# bench --memory: the bundled scenarios it runs by default.
set_source_files_properties(bench_memory.cpp PROPERTIES COMPILE_DEFINITIONS "HYPERDOG_SCENARIO_DIR=\"${HYPERDOG_SCENARIO_DIR}\"")
# deploy-check: where this build's images and scenarios are.
set_source_files_properties(deploy_check.cpp PROPERTIES COMPILE_DEFINITIONS
  "HYPERDOG_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";HYPERDOG_FW_IMAGE_DIR=\"${PROJECT_BINARY_DIR}/firmware-arm\";HYPERDOG_SCENARIO_DIR=\"${HYPERDOG_SCENARIO_DIR}\";HYPERDOG_CMAKE=\"${CMAKE_COMMAND}\"")

# bench: the bundled scenario of the whole-pipeline figure.
set_source_files_properties(bench_pipeline.cpp PROPERTIES COMPILE_DEFINITIONS "HYPERDOG_SCENARIO_DIR=\"${HYPERDOG_SCENARIO_DIR}\"")

# The controller's parameters as a generated header (sim/twin/CMakeLists.txt runs it).
add_executable(hyperdog_gen_params gen_params.cpp)
target_link_libraries(hyperdog_gen_params PRIVATE hyperdog_controller_params hyperdog_scenario)

# The `hyperdog` command.
add_executable(hyperdog main.cpp)
target_compile_definitions(hyperdog PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
target_link_libraries(hyperdog PRIVATE hyperdog_app CLI11::CLI11)
set_target_properties(hyperdog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The side-by-side benchmark against MuJoCo: the only program that links MuJoCo (sim/mujoco/),
# beside `hyperdog`, which runs it for `bench --vs-mujoco`. The drive is the twin's tick on
# MuJoCo's robot (the tests link it too).
add_library(hyperdog_mujoco_drive STATIC mujoco_drive.cpp)
target_link_libraries(hyperdog_mujoco_drive PUBLIC hyperdog_run hyperdog_mujoco)
add_executable(hyperdog_bench_vs_mujoco bench_vs_mujoco.cpp)
target_compile_definitions(hyperdog_bench_vs_mujoco PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
target_link_libraries(hyperdog_bench_vs_mujoco PRIVATE hyperdog_mujoco_drive hyperdog_bench_workloads CLI11::CLI11)
set_target_properties(hyperdog_bench_vs_mujoco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(hyperdog hyperdog_bench_vs_mujoco)

# Picture tool and render benchmark on the HyperDog model.
add_subdirectory(tools)
