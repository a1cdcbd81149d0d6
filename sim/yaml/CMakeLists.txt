# sim/yaml/: strict YAML maps with line numbers (every key checked, typed reads, ranges) and
# ScenarioError, the error they raise. Below the expectation kinds (expect/) and the scenario
# parser. May depend on: yaml-cpp.
find_package(yaml-cpp REQUIRED)

add_library(hyperdog_yaml STATIC yaml_reader.cpp)
target_include_directories(hyperdog_yaml PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_yaml PUBLIC yaml-cpp)
