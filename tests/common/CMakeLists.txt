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

# hyperdog_test_mcap_reader: the independent MCAP reader (tools/mcap-reader/mcap_dump.mjs under
# nodejs) for the tests of MCAP files (mcap_reader.hpp). Node not found is no error here: the
# tests that read MCAP then fail, saying to run tools/install-deps.sh.
find_program(HYPERDOG_NODE NAMES node nodejs)
find_package(nlohmann_json 3.11 REQUIRED)
add_library(hyperdog_test_mcap_reader STATIC mcap_reader.cpp)
target_include_directories(hyperdog_test_mcap_reader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_test_mcap_reader PUBLIC GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(hyperdog_test_mcap_reader PUBLIC HYPERDOG_NODE="${HYPERDOG_NODE}"
  HYPERDOG_MCAP_DUMP="${PROJECT_SOURCE_DIR}/tools/mcap-reader/mcap_dump.mjs")
if(NOT HYPERDOG_NODE OR NOT EXISTS ${PROJECT_SOURCE_DIR}/tools/mcap-reader/node_modules/.hyperdog-lock.sha256)
  message(WARNING "nodejs or the MCAP reader's npm modules (tools/mcap-reader/node_modules) are missing: "
                  "run tools/install-deps.sh, or the tests of MCAP files fail")
endif()
