# Tests of sim/sensors/: one executable per model, plus the zero-allocation check
# (sensors_alloc_test replaces the global operator new; the counter is shared with actuators).
foreach(name rng imu servo_feedback sensors_alloc)
  add_executable(sim_${name}_test ${name}_test.cpp)
  target_link_libraries(sim_${name}_test PRIVATE hyperdog_sensors GTest::gtest_main)
  gtest_discover_tests(sim_${name}_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
endforeach()
