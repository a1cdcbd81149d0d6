# Controller tests (GoogleTest, one executable per source file), the cross-build check,
# and the step benchmark (not a test).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(benchmark REQUIRED)

set(controller_tests
  ik_test
  servo_map_test
  teleop_test
  gait_test
  gait_frame_hold_test
  walk_com_test
  body_planner_test
  feedback_test
  imu_check_test
  level_reach_test
  slope_touchdown_test
  failsafe_test
  alloc_test
  long_run_test
  param_table_test
  servo_faults_test
  velocity_loop_test
  velocity_heading_test
  yaw_hold_test
  placement_test
  compliance_test
  scalar_test)
# The allocation guard is not built under the sanitizers (tests/common): nor is alloc_test.
if(NOT TARGET hyperdog_test_alloc)
  list(REMOVE_ITEM controller_tests alloc_test)
endif()
foreach(name ${controller_tests})
  add_executable(controller_${name} ${name}.cpp)
  target_link_libraries(controller_${name} PRIVATE hyperdog_controller hyperdog_model_params Eigen3::Eigen GTest::gtest_main)
  target_include_directories(controller_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(controller_${name} TEST_PREFIX "controller." DISCOVERY_TIMEOUT 30)
endforeach()
if(TARGET controller_alloc_test)
  target_link_libraries(controller_alloc_test PRIVATE hyperdog_test_alloc)
endif()

# The controller cross-built for the Cortex-M4F (label `cross`).
add_test(NAME controller_cross_build
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/controller
    -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross
    -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
    -P ${PROJECT_SOURCE_DIR}/controller/cmake/cross_build_check.cmake)
set_tests_properties(controller_cross_build PROPERTIES LABELS cross TIMEOUT 300)

# Step-time benchmark: run by hand, not a ctest.
add_executable(controller_bench controller_bench.cpp)
target_link_libraries(controller_bench PRIVATE hyperdog_controller hyperdog_model_params benchmark::benchmark)
target_include_directories(controller_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
