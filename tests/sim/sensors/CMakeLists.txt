# Tests of sim/sensors/: one executable per model, plus the zero-allocation check
# (sensors_alloc_test replaces the global operator new; the counter is shared with actuators).
set(sensor_tests rng imu servo_feedback sensors_alloc)
# The counting allocator replaces operator new, which the sanitizers own: skip it there.
if(HYPERDOG_SANITIZE)
  list(REMOVE_ITEM sensor_tests sensors_alloc)
endif()
foreach(name ${sensor_tests})
  add_executable(sim_${name}_test ${name}_test.cpp)
  target_link_libraries(sim_${name}_test PRIVATE hyperdog_sensors GTest::gtest_main)
  gtest_discover_tests(sim_${name}_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
endforeach()
