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

# tools/physics-equivalence.sh: the bundled check (Bullet's contact rows against the compliant
# paw contact, 4 scenarios x 5 seeds each, about a minute on two cores), and the same check
# failing on other physics (a trot on friction 0.5, 2 seeds).
add_test(NAME tools.physics_equivalence
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/physics_equivalence_test.sh pass ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/physics-equivalence)
add_test(NAME tools.physics_equivalence_other_physics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/physics_equivalence_test.sh fail ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/physics-equivalence-other
                 ${CMAKE_CURRENT_SOURCE_DIR}/physics_equivalence/trot_forward.yaml)
set_tests_properties(tools.physics_equivalence tools.physics_equivalence_other_physics PROPERTIES
                     LABELS "physics_equivalence;tools" TIMEOUT 600 PROCESSORS 2)
