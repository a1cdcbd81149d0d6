# Tests of sim/mcap/ (label mcap): the bytes against the specification, the errors, CRC-32 and
# the allocations (GoogleTest); the files through the independent reader, @mcap/core under
# nodejs (tests/common/mcap_reader.hpp, tools/mcap-reader/).
set(mcap_tests crc32 mcap_writer mcap_reader mcap_alloc)
# The allocation guard is not built under the sanitizers (tests/common): nor is mcap_alloc.
if(NOT TARGET hyperdog_test_alloc)
  list(REMOVE_ITEM mcap_tests mcap_alloc)
endif()
foreach(name ${mcap_tests})
  add_executable(sim_${name}_test ${name}_test.cpp)
  target_link_libraries(sim_${name}_test PRIVATE hyperdog_mcap GTest::gtest_main)
  gtest_discover_tests(sim_${name}_test TEST_PREFIX "mcap." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS mcap)
endforeach()
target_link_libraries(sim_mcap_writer_test PRIVATE PkgConfig::ZSTD)
target_link_libraries(sim_mcap_reader_test PRIVATE hyperdog_test_mcap_reader)
if(TARGET sim_mcap_alloc_test)
  target_link_libraries(sim_mcap_alloc_test PRIVATE hyperdog_test_alloc)
endif()

# ROS 2 messages: CDR bytes against hand-computed vectors, schema texts (the standard ones and
# HyperDog's, from sim/run/mcap_recording).
add_executable(sim_mcap_cdr_test cdr_test.cpp ros2_msgs_test.cpp)
target_link_libraries(sim_mcap_cdr_test PRIVATE hyperdog_mcap hyperdog_run GTest::gtest_main)
gtest_discover_tests(sim_mcap_cdr_test TEST_PREFIX "mcap." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS mcap)

# End to end (mcap_test.sh): `hyperdog run/suite --mcap` read by the independent reader
# (tools/mcap-reader/mcap_dump.mjs) and compared with the same run's telemetry.csv and
# summary.json (mcap_vs_csv.mjs).
foreach(case run mismatch suite bad_path killed interrupted)
  add_test(NAME mcap.end_to_end.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mcap_test.sh ${case} $<TARGET_FILE:hyperdog> ${HYPERDOG_NODE}
                   ${PROJECT_SOURCE_DIR}/tools/mcap-reader/mcap_dump.mjs ${HYPERDOG_SCENARIO_DIR}
                   ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${CMAKE_CURRENT_BINARY_DIR}/e2e_${case})
  set_tests_properties(mcap.end_to_end.${case} PROPERTIES LABELS mcap TIMEOUT 600)
endforeach()
