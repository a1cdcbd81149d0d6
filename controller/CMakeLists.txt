# controller/: the HyperDog controller library (Eigen + std only; no heap, exceptions, RTTI,
# clock, threads or OS calls). Builds inside the project and standalone (the cross-build
# check configures this folder alone with cmake/arm-none-eabi.cmake).
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(hyperdog_controller LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  add_compile_options(-Wall -Wextra -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The library: float, fixed-size, compiled without exceptions and RTTI even on the host.
add_library(hyperdog_controller STATIC
  src/body_planner.cpp
  src/controller.cpp
  src/feedback.cpp
  src/gait.cpp
  src/ik.cpp
  src/imu_check.cpp
  src/level_reach.cpp
  src/param_table.cpp
  src/placement.cpp
  src/servo_faults.cpp
  src/teleop.cpp
  src/velocity_loop.cpp
  src/yaw_hold.cpp)
target_include_directories(hyperdog_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hyperdog_controller PUBLIC cxx_std_20)
target_link_libraries(hyperdog_controller PRIVATE Eigen3::Eigen)
target_compile_definitions(hyperdog_controller PRIVATE EIGEN_NO_MALLOC EIGEN_NO_IO)
target_compile_options(hyperdog_controller PRIVATE
  -fno-exceptions -fno-rtti -Wdouble-promotion -Wshadow)

# Cross build only: link one step into a bare-metal image with malloc wrapped away, so a
# heap call anywhere in the controller fails the link.
if(CMAKE_CROSSCOMPILING)
  add_executable(controller_link_check cross/link_check.cpp)
  target_link_libraries(controller_link_check PRIVATE hyperdog_controller)
  target_compile_options(controller_link_check PRIVATE -fno-exceptions -fno-rtti)
  target_link_options(controller_link_check PRIVATE
    --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections
    -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=_malloc_r)
endif()
