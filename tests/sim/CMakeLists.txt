# Tests of sim/: one executable per folder, discovered by CTest.
foreach(dir model actuators sensors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

set(HYPERDOG_TEST_DEFS HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf" HYPERDOG_SCENARIO_DIR="${HYPERDOG_SCENARIO_DIR}"
    HYPERDOG_BIN="$<TARGET_FILE:hyperdog>")

function(hyperdog_sim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hyperdog_run GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${HYPERDOG_TEST_DEFS})
  # `hyperdog run --video` brings up Mesa, whose own allocations live until exit: under
  # LeakSanitizer they are suppressed by library, as in tests/render.
  gtest_discover_tests(${name} TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endfunction()

hyperdog_sim_test(urdf_model_test model/urdf_model_test.cpp)
hyperdog_sim_test(world_test physics/world_test.cpp)
hyperdog_sim_test(stand_test run/stand_test.cpp)
hyperdog_sim_test(cli_test app/cli_test.cpp)
add_dependencies(cli_test hyperdog)
hyperdog_sim_test(twin_test twin/twin_test.cpp)
hyperdog_sim_test(firmware_loop_test run/firmware_loop_test.cpp)
hyperdog_sim_test(trot_test run/trot_test.cpp)
