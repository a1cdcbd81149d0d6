# Tests of sim/sensors/: one executable per model, plus the zero-allocation check.
set(sensor_tests rng imu servo_feedback sensors_alloc)
# The allocation guard is not built under the sanitizers (tests/common): nor is sensors_alloc.
if(NOT TARGET hyperdog_test_alloc)
  list(REMOVE_ITEM sensor_tests sensors_alloc)
endif()
foreach(name ${sensor_tests})
  add_executable(sim_${name}_test ${name}_test.cpp)
  target_link_libraries(sim_${name}_test PRIVATE hyperdog_sensors GTest::gtest_main)
  gtest_discover_tests(sim_${name}_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
endforeach()
if(TARGET sim_sensors_alloc_test)
  target_link_libraries(sim_sensors_alloc_test PRIVATE hyperdog_test_alloc)
endif()
