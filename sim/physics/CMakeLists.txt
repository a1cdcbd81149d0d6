# sim/physics/: the Bullet world (ground, terrain, contacts) and the ModelSpec -> btMultiBody
# builder. May depend on: sim/model, sim/terrain, Bullet (double precision).
set(HYPERDOG_BULLET_PC bullet-float64 CACHE STRING "pkg-config module of Bullet")
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET ${HYPERDOG_BULLET_PC})

add_library(hyperdog_physics STATIC world.cpp)
target_include_directories(hyperdog_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_physics PUBLIC hyperdog_urdf hyperdog_terrain PkgConfig::BULLET)
