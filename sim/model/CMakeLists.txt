# sim/model/: model-file parsers. Each library is one parser; all report ModelError.

# <twin> extension element (tinyxml2) -> TwinSpec: servo, paw, battery, sensor, leg, gait data.
if(NOT TARGET tinyxml2::tinyxml2)
  find_package(tinyxml2 REQUIRED)
endif()
add_library(hyperdog_twin_spec STATIC twin_spec.cpp)
target_include_directories(hyperdog_twin_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_twin_spec PRIVATE tinyxml2::tinyxml2)
