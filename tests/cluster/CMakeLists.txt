# The README's sharded-sweep recipes run for real (label cluster): GNU parallel, and a Slurm job
# array on a single-node Slurm the test starts and stops; cluster.lib_checks shows their checks
# (lib.sh) failing when they should. Both compare their merged JUnit with one
# unsharded suite run (the fixture cluster.single_run). They run the bundled scenarios with the
# machine's every core, so they hold the lock `cluster` and take both processors. They check the
# recipes, not the code (covered by tests/sim/app/suite_test.cpp), so sanitizer builds, where
# every run is several times slower, leave them out.
if(HYPERDOG_SANITIZE)
  return()
endif()
add_test(NAME cluster.lib_checks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/lib)
set_tests_properties(cluster.lib_checks PROPERTIES LABELS cluster TIMEOUT 60)
set(single ${CMAKE_CURRENT_BINARY_DIR}/single)
add_test(NAME cluster.single_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/single_run.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:hyperdog>
                 ${single})
set_tests_properties(cluster.single_run PROPERTIES LABELS cluster TIMEOUT 600 PROCESSORS 2
                     RESOURCE_LOCK cluster FIXTURES_SETUP cluster_single)
foreach(recipe parallel slurm)
  add_test(NAME cluster.${recipe}_recipe
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${recipe}_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:hyperdog> ${single} ${CMAKE_CURRENT_BINARY_DIR}/${recipe})
  set_tests_properties(cluster.${recipe}_recipe PROPERTIES LABELS cluster TIMEOUT 900 PROCESSORS 2
                       RESOURCE_LOCK cluster FIXTURES_REQUIRED cluster_single SKIP_RETURN_CODE 77)
endforeach()
