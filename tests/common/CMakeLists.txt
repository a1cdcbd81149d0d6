# Shared test helpers. hyperdog_test_alloc, the scoped allocation guard (LimitMalloc), replaces
# malloc, which the sanitizers own: under HYPERDOG_SANITIZE it is not built, and the
# zero-allocation tests, which check `if(TARGET hyperdog_test_alloc)`, are left out.
if(NOT HYPERDOG_SANITIZE)
  add_library(hyperdog_test_alloc STATIC alloc_guard.cpp)
  target_include_directories(hyperdog_test_alloc PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(hyperdog_test_alloc PUBLIC GTest::gtest)

  add_executable(test_alloc_guard_test alloc_guard_test.cpp)
  target_link_libraries(test_alloc_guard_test PRIVATE hyperdog_test_alloc GTest::gtest_main)
  gtest_discover_tests(test_alloc_guard_test TEST_PREFIX "common." DISCOVERY_TIMEOUT 30)
endif()

# hyperdog_fail_io: an LD_PRELOAD module that fails write(2) and fsync(2) with EIO on chosen
# files (fail_io_preload.cpp), for the fault-injection tests of the runner's outputs.
add_library(hyperdog_fail_io MODULE fail_io_preload.cpp)
target_link_libraries(hyperdog_fail_io PRIVATE ${CMAKE_DL_LIBS})
