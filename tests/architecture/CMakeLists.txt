# Architecture: the folders' dependency rules hold on the real tree, and the check catches a
# tree that breaks each of them (one violating file per rule in bad_tree/).
add_test(NAME architecture.include_rules
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.cmake)
add_test(NAME architecture.include_rules_catch_violations
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.cmake)
set_tests_properties(architecture.include_rules PROPERTIES LABELS architecture)
# Nine includes in bad_tree/ break a rule: all nine are found (and named in the output).
set_tests_properties(architecture.include_rules_catch_violations PROPERTIES LABELS architecture
  PASS_REGULAR_EXPRESSION "include rules: 9 violation\\(s\\)")

# Formatting: every source as the committed .clang-format says; a misformatted file is caught.
find_program(HYPERDOG_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME style.clang_format
  COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${HYPERDOG_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/clang_format_check.cmake)
add_test(NAME style.clang_format_catches_misformatting
  COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${HYPERDOG_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
    -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/format_fixture/misformatted.cc
    -P ${CMAKE_CURRENT_SOURCE_DIR}/clang_format_check.cmake)
set_tests_properties(style.clang_format PROPERTIES LABELS style)
set_tests_properties(style.clang_format_catches_misformatting PROPERTIES LABELS style
  PASS_REGULAR_EXPRESSION "clang-format: 1 file\\(s\\) not formatted")

# Documents: every Markdown file links only to files inside the repository (no web links, no
# path out of the clone, headings that exist), and the check catches each kind of bad link
# (doc_links_fixture/README.md: eight of them).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.links_resolve
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${PROJECT_SOURCE_DIR}
    --exclude tests/architecture/doc_links_fixture)
add_test(NAME docs.links_catch_violations
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_fixture)
set_tests_properties(docs.links_resolve PROPERTIES LABELS docs)
set_tests_properties(docs.links_catch_violations PROPERTIES LABELS docs
  PASS_REGULAR_EXPRESSION "doc links: 8 problem\\(s\\)")
