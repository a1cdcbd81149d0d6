# Tests of sim/mcap/ (label mcap): CDR bytes against hand-computed vectors, schema texts (the
# standard ones and HyperDog's, from sim/run/mcap_recording).
add_executable(mcap_cdr_test cdr_test.cpp ros2_msgs_test.cpp)
target_link_libraries(mcap_cdr_test PRIVATE hyperdog_mcap hyperdog_run GTest::gtest_main)
gtest_discover_tests(mcap_cdr_test TEST_PREFIX "mcap." PROPERTIES LABELS mcap)
