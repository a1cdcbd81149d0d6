# sim/sensors/: IMU, servo angle and current feedback, and the seeded noise streams they use.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()
add_library(hyperdog_sensors STATIC
  imu.cpp
  rng.cpp
  servo_feedback.cpp
)
target_include_directories(hyperdog_sensors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_sensors PUBLIC hyperdog_twin_spec Eigen3::Eigen)
