# Tests of tools/: compare-commits.sh's usage errors (fast), and a real comparison of two
# commits of this repository (label long: it builds hyperdog twice).
add_test(NAME tools.compare_commits_usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_commits_test.sh usage ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.compare_commits_usage PROPERTIES LABELS tools TIMEOUT 60)
add_test(NAME tools.compare_commits_two_commits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_commits_test.sh two-commits ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compare-commits)
set_tests_properties(tools.compare_commits_two_commits PROPERTIES LABELS long TIMEOUT 3600 PROCESSORS 2
                     SKIP_RETURN_CODE 77)
