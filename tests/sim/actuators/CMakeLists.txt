# Tests of sim/actuators/: one executable per model, plus the zero-allocation check.
set(actuator_tests pwm servo battery linkage paw_spring actuators_alloc)
# The allocation guard is not built under the sanitizers (tests/common): nor is actuators_alloc.
if(NOT TARGET hyperdog_test_alloc)
  list(REMOVE_ITEM actuator_tests actuators_alloc)
endif()
foreach(name ${actuator_tests})
  add_executable(sim_${name}_test ${name}_test.cpp)
  target_link_libraries(sim_${name}_test PRIVATE hyperdog_actuators GTest::gtest_main)
  gtest_discover_tests(sim_${name}_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
endforeach()
if(TARGET sim_actuators_alloc_test)
  target_link_libraries(sim_actuators_alloc_test PRIVATE hyperdog_test_alloc)
endif()

# The linkage and servo tests check agreement with the controller's servo map (header only).
target_link_libraries(sim_linkage_test PRIVATE hyperdog_controller)
target_link_libraries(sim_servo_test PRIVATE hyperdog_controller)
