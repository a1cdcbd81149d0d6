# Tests of sim/model/ parsers.

# <twin> element parser: inline fixtures, and the real model file when it exists.
add_executable(sim_twin_spec_test twin_spec_test.cpp)
target_link_libraries(sim_twin_spec_test PRIVATE hyperdog_twin_spec GTest::gtest_main)
target_compile_definitions(sim_twin_spec_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
gtest_discover_tests(sim_twin_spec_test TEST_PREFIX "sim." PROPERTIES LABELS sim)

# SHA-256: the FIPS 180-4 test vectors, incremental updates across block edges, files.
add_executable(sim_sha256_test sha256_test.cpp)
target_link_libraries(sim_sha256_test PRIVATE hyperdog_sha256 GTest::gtest_main)
gtest_discover_tests(sim_sha256_test TEST_PREFIX "sim." PROPERTIES LABELS sim)
