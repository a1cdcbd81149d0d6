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
