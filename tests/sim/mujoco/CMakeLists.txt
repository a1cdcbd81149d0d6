# Tests of sim/mujoco/ and the side-by-side benchmark (label mujoco).
add_executable(mjcf_test mjcf_test.cpp)
target_link_libraries(mjcf_test PRIVATE hyperdog_mujoco_drive hyperdog_bench_workloads GTest::gtest_main)
target_compile_definitions(mjcf_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
gtest_discover_tests(mjcf_test TEST_PREFIX "sim.mujoco." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "mujoco;sim")

add_executable(bench_vs_mujoco_test bench_vs_mujoco_test.cpp)
target_include_directories(bench_vs_mujoco_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_vs_mujoco_test PRIVATE GTest::gtest_main)
target_compile_definitions(bench_vs_mujoco_test PRIVATE HYPERDOG_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf"
  HYPERDOG_BIN="$<TARGET_FILE:hyperdog>" HYPERDOG_BENCH_VS_MUJOCO="$<TARGET_FILE:hyperdog_bench_vs_mujoco>")
add_dependencies(bench_vs_mujoco_test hyperdog hyperdog_bench_vs_mujoco)
gtest_discover_tests(bench_vs_mujoco_test TEST_PREFIX "sim.mujoco." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "mujoco;sim;cli")
