# Tests of sim/mcap/ (label mcap): CDR bytes against hand-computed vectors, schema texts (the
# standard ones and HyperDog's, from sim/run/mcap_recording).
add_executable(mcap_cdr_test cdr_test.cpp ros2_msgs_test.cpp)
target_link_libraries(mcap_cdr_test PRIVATE hyperdog_mcap hyperdog_run GTest::gtest_main)
gtest_discover_tests(mcap_cdr_test TEST_PREFIX "mcap." PROPERTIES LABELS mcap)

# End to end (tests/sim/mcap/mcap_test.sh): `hyperdog run/suite --mcap` read by the independent
# reader (tools/mcap-reader) and compared with the same run's telemetry.csv and summary.json.
if(NOT HYPERDOG_NODE)
  find_program(HYPERDOG_NODE NAMES node nodejs REQUIRED)
endif()
foreach(case run mismatch suite bad_path killed)
  add_test(NAME mcap.end_to_end.${case}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/mcap/mcap_test.sh ${case} $<TARGET_FILE:hyperdog> ${HYPERDOG_NODE}
                   ${PROJECT_SOURCE_DIR}/tools/mcap-reader/mcap_dump.mjs ${HYPERDOG_SCENARIO_DIR}
                   ${HYPERDOG_MODEL_DIR}/hyperdog.urdf ${CMAKE_CURRENT_BINARY_DIR}/e2e_${case})
  set_tests_properties(mcap.end_to_end.${case} PROPERTIES LABELS mcap TIMEOUT 600)
endforeach()
