# sim/expect/: the expectation kinds, each its parameters, parser and per-step monitor
# (README.md). Below the scenario parser, above the YAML reader (sim/yaml); no physics.
# May depend on: sim/yaml, controller/ (its output type), Eigen.
add_library(hyperdog_expect STATIC
  kind.cpp
  kinds.cpp
  kinds/peak.cpp
  kinds/no_fall.cpp
  kinds/distance.cpp
  kinds/heading.cpp
  kinds/height.cpp
  kinds/max_tilt.cpp
  kinds/max_stance_slip.cpp
  kinds/mean_stance_slip.cpp
  kinds/min_swing_clearance.cpp
  stance.cpp
  kinds/max_tracking_error.cpp
  kinds/max_paw_compression.cpp
  kinds/max_servo_current.cpp
  kinds/event.cpp
  kinds/signal.cpp
  kinds/speed_ratio.cpp
)
target_include_directories(hyperdog_expect PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_expect PUBLIC hyperdog_yaml hyperdog_controller Eigen3::Eigen)
