# Tests of sim/: one executable per folder, discovered by CTest.
foreach(dir model actuators sensors expect mcap mujoco)
  add_subdirectory(${dir})
endforeach()

set(HYPERDOG_TEST_DEFS HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf" HYPERDOG_SCENARIO_DIR="${HYPERDOG_SCENARIO_DIR}"
    HYPERDOG_BIN="$<TARGET_FILE:hyperdog>")

function(hyperdog_sim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hyperdog_run GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${HYPERDOG_TEST_DEFS})
  # `hyperdog run --video` brings up Mesa, whose own allocations live until exit: under
  # LeakSanitizer they are suppressed by library, as in tests/render.
  gtest_discover_tests(${name} TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endfunction()

hyperdog_sim_test(urdf_model_test model/urdf_model_test.cpp)
# Mesh files through assimp's scene graph: units, up axes, nested nodes, STL, OBJ, <mesh scale>.
hyperdog_sim_test(mesh_test model/mesh_test.cpp)
hyperdog_sim_test(loaded_model_test model/loaded_model_test.cpp)
hyperdog_sim_test(feet_test model/feet_test.cpp)
hyperdog_sim_test(run_feet_test run/feet_test.cpp)
add_dependencies(run_feet_test hyperdog)
hyperdog_sim_test(world_test physics/world_test.cpp)
hyperdog_sim_test(compliant_contact_test physics/compliant_contact_test.cpp)
hyperdog_sim_test(stand_test run/stand_test.cpp)
hyperdog_sim_test(cli_test app/cli_test.cpp)
add_dependencies(cli_test hyperdog)
# The provenance checks compare with git and sha256sum over the source tree and generated/.
target_compile_definitions(cli_test PRIVATE HYPERDOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            HYPERDOG_GENERATED_DIR="${PROJECT_BINARY_DIR}/generated")
hyperdog_sim_test(twin_test twin/twin_test.cpp)
# A header generated with a parameter file, compiled into the test (hyperdog/tuned/model_params.hpp).
set(tuned_dir ${CMAKE_CURRENT_BINARY_DIR}/tuned_params)
set(tuned_params ${CMAKE_CURRENT_SOURCE_DIR}/twin/data/tuned_params.yaml)
add_custom_command(OUTPUT ${tuned_dir}/hyperdog/tuned/model_params.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${tuned_dir}/hyperdog/tuned
  COMMAND hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${tuned_dir}/hyperdog/tuned/model_params.hpp
    --params ${tuned_params}
  DEPENDS hyperdog_gen_params ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${tuned_params})
hyperdog_sim_test(generated_params_test twin/generated_params_test.cpp ${tuned_dir}/hyperdog/tuned/model_params.hpp)
target_include_directories(generated_params_test PRIVATE ${tuned_dir})
target_compile_definitions(generated_params_test PRIVATE HYPERDOG_TUNED_PARAMS="${tuned_params}")
hyperdog_sim_test(firmware_loop_test app/firmware_loop_test.cpp)
target_link_libraries(firmware_loop_test PRIVATE hyperdog_app)
# The servo fault scenarios with the firmware in the loop, its potentiometer ADCs on and off.
hyperdog_sim_test(firmware_angle_feedback_test app/firmware_angle_feedback_test.cpp)
target_link_libraries(firmware_angle_feedback_test PRIVATE hyperdog_app)
# The firmware's attitude estimate in the loop: against the true attitude, and the bundled
# scenarios that fail with the angle blend it replaced.
hyperdog_sim_test(firmware_attitude_test app/firmware_attitude_test.cpp)
target_link_libraries(firmware_attitude_test PRIVATE hyperdog_app)
# The firmware's PWM frame from one controller step: every frame while trotting, and the
# levelled climbs that fall short when one frame mixes four steps.
hyperdog_sim_test(firmware_pwm_frame_test app/firmware_pwm_frame_test.cpp)
target_link_libraries(firmware_pwm_frame_test PRIVATE hyperdog_app)
# The leg odometry on the firmware's held potentiometer readings: the classic trot's speed on
# friction 0.5, held with the extrapolation and overspeeding without it.
hyperdog_sim_test(firmware_odometry_test app/firmware_odometry_test.cpp)
target_link_libraries(firmware_odometry_test PRIVATE hyperdog_app)
# The 20 deg descents in the loop with the descending touchdowns, and failing with linear landings.
hyperdog_sim_test(firmware_descent_test app/firmware_descent_test.cpp)
target_link_libraries(firmware_descent_test PRIVATE hyperdog_app)
hyperdog_sim_test(trot_test run/trot_test.cpp)
hyperdog_sim_test(stance_slip_test run/stance_slip_test.cpp)
hyperdog_sim_test(external_controller_test run/external_controller_test.cpp)
hyperdog_sim_test(bundled_scenarios_test run/bundled_scenarios_test.cpp)
hyperdog_sim_test(level_scenarios_test run/level_scenarios_test.cpp)
hyperdog_sim_test(speed_scenarios_test run/speed_scenarios_test.cpp)
hyperdog_sim_test(yaw_hold_scenarios_test run/yaw_hold_scenarios_test.cpp)
hyperdog_sim_test(controller_columns_test run/controller_columns_test.cpp)
hyperdog_sim_test(frame_hold_scenarios_test run/frame_hold_scenarios_test.cpp)
# The whole bundled suite passes through the CLI, two runs at a time, with a JUnit report.
add_test(NAME sim.BundledSuite COMMAND hyperdog suite ${HYPERDOG_SCENARIO_DIR} --jobs 2 --force
         --junit ${CMAKE_CURRENT_BINARY_DIR}/bundled_suite/report.xml --out ${CMAKE_CURRENT_BINARY_DIR}/bundled_suite)
set_tests_properties(sim.BundledSuite PROPERTIES LABELS "sim;suite" PROCESSORS 2)
# Bundled scenarios with the firmware in the loop and its thermal servo protection on, through
# the CLI: those that need the servos' measured angles (servo fault monitor, leg odometry of
# the velocity loop) and the IMU faults the emulated MPU-9250 carries (stuck, saturated). The
# classic trot runs on friction 0.5: on 1.0 its heading drift at the file's seed (13.05 deg,
# bound 13) depends on the PWM phase (firmware/README.md, "Deploy check").
set(firmware_angle_scenarios servo_dead_hip_trot servo_dead_knee_trot servo_stuck_knee_trot speed_trot_backward
    speed_trot_sideways speed_trot_classic_mu05 imu_stuck_stand_30s imu_saturated_stand)
list(TRANSFORM firmware_angle_scenarios PREPEND ${HYPERDOG_SCENARIO_DIR}/)
list(TRANSFORM firmware_angle_scenarios APPEND .yaml)
add_test(NAME sim.FirmwareInLoopScenarios COMMAND hyperdog suite ${firmware_angle_scenarios} --firmware --jobs 2
         --force --junit ${CMAKE_CURRENT_BINARY_DIR}/firmware_scenarios_suite/report.xml
         --out ${CMAKE_CURRENT_BINARY_DIR}/firmware_scenarios_suite)
set_tests_properties(sim.FirmwareInLoopScenarios PROPERTIES LABELS "sim;suite;firmware" PROCESSORS 2)
hyperdog_sim_test(disturbance_yaml_test scenario/disturbance_yaml_test.cpp)
hyperdog_sim_test(disturbance_test run/disturbance_test.cpp)
target_link_libraries(disturbance_test PRIVATE hyperdog_app)
# deploy-check on this build's images (firmware-arm/).
hyperdog_sim_test(deploy_check_test app/deploy_check_test.cpp)
add_dependencies(deploy_check_test hyperdog)
if(TARGET hyperdog_firmware_images)
  add_dependencies(deploy_check_test hyperdog_firmware_images)
endif()
target_compile_definitions(deploy_check_test PRIVATE HYPERDOG_FW_IMAGE_DIR="${PROJECT_BINARY_DIR}/firmware-arm")
hyperdog_sim_test(randomize_test run/randomize_test.cpp)
target_link_libraries(randomize_test PRIVATE hyperdog_app)
hyperdog_sim_test(randomize_yaml_test scenario/randomize_yaml_test.cpp)
hyperdog_sim_test(randomize_cli_test app/randomize_cli_test.cpp)
add_dependencies(randomize_cli_test hyperdog)
# run/suite --draw-pwm-phase: the PWM frame's phase drawn from the seed.
hyperdog_sim_test(draw_pwm_phase_test app/draw_pwm_phase_test.cpp)
target_link_libraries(draw_pwm_phase_test PRIVATE hyperdog_app)
add_dependencies(draw_pwm_phase_test hyperdog)
hyperdog_sim_test(params_cli_test app/params_cli_test.cpp)
add_dependencies(params_cli_test hyperdog hyperdog_gen_params)
target_compile_definitions(params_cli_test PRIVATE HYPERDOG_GEN_PARAMS="$<TARGET_FILE:hyperdog_gen_params>")
# The suite's launch order; bench's whole-pipeline figure on a short trot.
hyperdog_sim_test(launch_order_test app/launch_order_test.cpp)
target_link_libraries(launch_order_test PRIVATE hyperdog_app)
hyperdog_sim_test(bench_pipeline_test app/bench_pipeline_test.cpp)
target_link_libraries(bench_pipeline_test PRIVATE hyperdog_app)
add_dependencies(bench_pipeline_test hyperdog)
hyperdog_sim_test(suite_test app/suite_test.cpp)
add_dependencies(suite_test hyperdog)
find_package(tinyxml2 CONFIG REQUIRED)
target_link_libraries(suite_test PRIVATE tinyxml2::tinyxml2)
target_compile_definitions(suite_test PRIVATE HYPERDOG_SUITE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/app/suite_scenarios")
hyperdog_sim_test(terrain_test physics/terrain_test.cpp)
hyperdog_sim_test(expectation_yaml_test scenario/expectation_yaml_test.cpp)
hyperdog_sim_test(expectations_test run/expectations_test.cpp)
hyperdog_sim_test(terrain_yaml_test scenario/terrain_yaml_test.cpp)
hyperdog_sim_test(scenario_ranges_test scenario/ranges_test.cpp)
hyperdog_sim_test(params_yaml_test scenario/params_yaml_test.cpp)
hyperdog_sim_test(initial_state_test run/initial_state_test.cpp)
target_compile_definitions(terrain_yaml_test PRIVATE HYPERDOG_TERRAIN_DATA="${CMAKE_CURRENT_SOURCE_DIR}/scenario/data/terrain")
# Zero-allocation tests: not under the sanitizers, where the guard is not built (tests/common).
if(TARGET hyperdog_test_alloc)
  hyperdog_sim_test(disturbance_alloc_test run/disturbance_alloc_test.cpp)
  hyperdog_sim_test(scenario_sim_alloc_test run/scenario_sim_alloc_test.cpp)
  target_link_libraries(disturbance_alloc_test PRIVATE hyperdog_test_alloc)
  target_link_libraries(scenario_sim_alloc_test PRIVATE hyperdog_test_alloc)
  hyperdog_sim_test(mcap_recording_alloc_test run/mcap_recording_alloc_test.cpp)
  target_link_libraries(mcap_recording_alloc_test PRIVATE hyperdog_test_alloc)
endif()

# The model's visuals through sim/app's adapter, and the HyperDog rendered (labels sim, render).
add_executable(robot_render_test app/robot_scene_test.cpp app/robot_render_test.cpp)
target_link_libraries(robot_render_test PRIVATE hyperdog_render_poses GTest::gtest_main)
target_compile_definitions(robot_render_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
gtest_discover_tests(robot_render_test TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
# gtest_discover_tests splits a list-valued property: both labels are set after discovery.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/robot_render_labels.cmake
     "foreach(t IN LISTS robot_render_test_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"sim;render\")\nendforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/robot_render_labels.cmake)

# A model's visuals against its collisions, rendered (check_render, `hyperdog render-check`) on
# fixture meshes in every form (labels sim, render).
add_executable(render_check_test app/render_check_test.cpp)
target_link_libraries(render_check_test PRIVATE hyperdog_app_render hyperdog_render GTest::gtest_main)
target_compile_definitions(render_check_test PRIVATE ${HYPERDOG_TEST_DEFS})
add_dependencies(render_check_test hyperdog)
gtest_discover_tests(render_check_test TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render_check_labels.cmake
     "foreach(t IN LISTS render_check_test_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"sim;render\")\nendforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/render_check_labels.cmake)
# Every bundled model's visuals against its collisions: models/hyperdog.urdf and each
# models/<folder>/<name>.urdf, as sim.RenderCheck.<name> (any URDF checks the same way).
file(GLOB bundled_urdfs ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${HYPERDOG_MODEL_DIR}/*/*.urdf)
foreach(urdf IN LISTS bundled_urdfs)
  get_filename_component(name ${urdf} NAME_WE)
  add_test(NAME sim.RenderCheck.${name} COMMAND hyperdog render-check ${urdf})
  set_tests_properties(sim.RenderCheck.${name} PROPERTIES LABELS "sim;render"
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endforeach()

# The renderer module: a headless run loads none of its libraries, a video run does, a module
# that cannot be loaded is exit code 2; `bench --memory`.
hyperdog_sim_test(render_module_test app/render_module_test.cpp)
add_dependencies(render_module_test hyperdog)
target_compile_definitions(render_module_test PRIVATE HYPERDOG_SUITE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/app/suite_scenarios")

# summary.json, suite.json and the suite's process pool.
hyperdog_sim_test(summary_test run/summary_test.cpp)
# The video HUD's failsafe line: failsafe state, servo faults, IMU checks.
hyperdog_sim_test(safety_state_text_test run/safety_state_text_test.cpp)
hyperdog_sim_test(divergence_test run/divergence_test.cpp)
# Two videos side by side and the run's video HUD (FFmpeg libraries and libpng to read them back).
find_package(PNG REQUIRED)
hyperdog_sim_test(video_compare_test app/video_compare_test.cpp)
target_link_libraries(video_compare_test PRIVATE hyperdog_app hyperdog_render PNG::PNG)
add_dependencies(video_compare_test hyperdog)
hyperdog_sim_test(suite_report_test app/suite_report_test.cpp)
target_link_libraries(suite_report_test PRIVATE hyperdog_app)
hyperdog_sim_test(sweep_stats_test app/sweep_stats_test.cpp)
target_link_libraries(sweep_stats_test PRIVATE hyperdog_app)
hyperdog_sim_test(process_pool_test app/process_pool_test.cpp)
target_link_libraries(process_pool_test PRIVATE hyperdog_app)

# Faults around the runner: unwritable, full and failing outputs, runs killed mid-write.
hyperdog_sim_test(fault_injection_test app/fault_injection_test.cpp)
add_dependencies(fault_injection_test hyperdog hyperdog_fail_io)
target_compile_definitions(fault_injection_test PRIVATE HYPERDOG_FAIL_IO="$<TARGET_FILE:hyperdog_fail_io>")
hyperdog_sim_test(output_file_test run/output_file_test.cpp)
# The telemetry writer's number format.
hyperdog_sim_test(telemetry_test run/telemetry_test.cpp)

# Soak measurements, and the suite's parent over many short scenarios: 60 here, 200 under the
# label `long` (tests/README.md, "Soak"), which the default test preset leaves out.
hyperdog_sim_test(soak_test app/soak_test.cpp)
target_link_libraries(soak_test PRIVATE hyperdog_app)
add_executable(suite_soak_test app/suite_soak_test.cpp)
target_link_libraries(suite_soak_test PRIVATE hyperdog_app GTest::gtest_main)
target_compile_definitions(suite_soak_test PRIVATE ${HYPERDOG_TEST_DEFS})
add_dependencies(suite_soak_test hyperdog)
if(HYPERDOG_SANITIZE)
  target_compile_definitions(suite_soak_test PRIVATE HYPERDOG_SANITIZED)
endif()
set(soak_lsan "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
add_test(NAME sim.SuiteSoak.Parent60 COMMAND suite_soak_test)
set_tests_properties(sim.SuiteSoak.Parent60 PROPERTIES LABELS "sim;suite" PROCESSORS 2
                     ENVIRONMENT "HYPERDOG_SUITE_SOAK_SCENARIOS=60;${soak_lsan}")
add_test(NAME soak.SuiteParent200 COMMAND suite_soak_test)
set_tests_properties(soak.SuiteParent200 PROPERTIES LABELS "long" PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "HYPERDOG_SUITE_SOAK_SCENARIOS=200;${soak_lsan}")
# 30 simulated minutes of trotting with turns: this process's memory every simulated minute.
add_test(NAME soak.TrotTurns30min
         COMMAND hyperdog bench --soak ${HYPERDOG_SCENARIO_DIR}/soak/trot_turns_30min.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/soak/trot_turns_30min --max-rss-growth-kib 64)
set_tests_properties(soak.TrotTurns30min PROPERTIES LABELS "long" TIMEOUT 3600)
# `hyperdog compare`: statistics on constructed data; the CLI on two small suites (their
# outputs shared by the tests in one folder), the report in headless Chromium.
hyperdog_sim_test(compare_stats_test app/compare_stats_test.cpp)
target_link_libraries(compare_stats_test PRIVATE hyperdog_app)
hyperdog_sim_test(compare_test app/compare_test.cpp)
add_dependencies(compare_test hyperdog)
target_compile_definitions(compare_test PRIVATE HYPERDOG_COMPARE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/app/compare_scenarios"
                           HYPERDOG_COMPARE_WORK="${CMAKE_CURRENT_BINARY_DIR}/compare_work")
# The physics equivalence check on constructed suites; the paw contact choice from the scenario
# file and --contact-model to the world and summary.json (tests/tools: the check itself).
hyperdog_sim_test(equivalence_test app/equivalence_test.cpp)
target_link_libraries(equivalence_test PRIVATE hyperdog_app)
hyperdog_sim_test(contact_model_test scenario/contact_model_test.cpp)
add_dependencies(contact_model_test hyperdog)

if(HYPERDOG_SANITIZE)
  # GCC 12 with -fsanitize warns inside libstdc++'s std::regex (std::function's members "may
  # be used uninitialized"): a known false positive of the instrumented inliner. The tests that
  # use std::regex.
  foreach(t suite_test compare_test params_cli_test)
    target_compile_options(${t} PRIVATE -Wno-maybe-uninitialized)
  endforeach()
endif()
