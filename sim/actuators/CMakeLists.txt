# sim/actuators/: servo (PCA9685 + RC servo + DC motor), battery, knee linkage, paw spring.
# Physics-free models: plain Params/State structs, steps that allocate nothing.
add_library(hyperdog_actuators STATIC
  actuator_params.cpp
  battery.cpp
  paw_spring.cpp
  pwm.cpp
  servo.cpp
)
target_include_directories(hyperdog_actuators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_actuators PUBLIC hyperdog_twin_spec)
