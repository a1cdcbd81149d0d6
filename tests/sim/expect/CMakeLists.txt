# Tests of sim/expect/: the kinds' table against the format's documentation, through the
# `expect` reader (read_expectations, the only part of hyperdog_scenario it pulls in).
add_executable(sim_expect_kinds_test kinds_test.cpp)
target_link_libraries(sim_expect_kinds_test PRIVATE hyperdog_scenario GTest::gtest_main)
target_compile_definitions(sim_expect_kinds_test PRIVATE HYPERDOG_SCENARIO_README="${HYPERDOG_SCENARIO_DIR}/README.md")
gtest_discover_tests(sim_expect_kinds_test TEST_PREFIX "sim." PROPERTIES LABELS sim)

# Per-stance slip and swing clearance on synthetic steps (sim/expect/stance.hpp and its kinds).
add_executable(sim_expect_stance_test stance_test.cpp)
target_link_libraries(sim_expect_stance_test PRIVATE hyperdog_scenario GTest::gtest_main)
gtest_discover_tests(sim_expect_stance_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
