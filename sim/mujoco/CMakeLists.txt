# sim/mujoco/: the model file as MuJoCo's MJCF, and that MJCF loaded into MuJoCo, for the
# side-by-side benchmark (hyperdog_bench_vs_mujoco, sim/app/). Benchmark-only: nothing the
# `hyperdog` program links depends on it. May depend on: model/, actuators/ (the servo and paw
# parameter builders), Eigen, MuJoCo.
# The library and its header directly: Debian's mujocoConfig.cmake (2.2.2) names the qhull
# headers as an include directory although MuJoCo's own headers never include them.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(hyperdog_libmujoco INTERFACE)
target_include_directories(hyperdog_libmujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(hyperdog_libmujoco INTERFACE ${MUJOCO_LIBRARY})

# ModelSpec + TwinSpec -> MJCF text (no MuJoCo header needed).
add_library(hyperdog_mjcf STATIC mjcf.cpp)
target_include_directories(hyperdog_mjcf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_mjcf PUBLIC hyperdog_model hyperdog_actuators Eigen3::Eigen)

# The MJCF loaded into mjModel/mjData, names mapped to addresses.
add_library(hyperdog_mujoco STATIC mujoco_robot.cpp)
target_link_libraries(hyperdog_mujoco PUBLIC hyperdog_mjcf hyperdog_libmujoco)
