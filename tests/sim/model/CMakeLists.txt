# Tests of sim/model/ parsers.

# <twin> element parser: inline fixtures, and the real model file when it exists.
add_executable(sim_twin_spec_test twin_spec_test.cpp)
target_link_libraries(sim_twin_spec_test PRIVATE hyperdog_twin_spec GTest::gtest_main)
target_compile_definitions(sim_twin_spec_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
gtest_discover_tests(sim_twin_spec_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
