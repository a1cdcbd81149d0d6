# sim/terrain/: terrain geometry as plain data (boxes, height grids, slopes, stairs, seeded
# rough ground) and its analytic heights. May depend on: Eigen. No Bullet: the scenario parser
# and the physics both link it.
add_library(hyperdog_terrain STATIC terrain.cpp)
target_include_directories(hyperdog_terrain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_terrain PUBLIC Eigen3::Eigen)
