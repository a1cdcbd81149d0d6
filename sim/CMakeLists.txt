# sim/: the simulator, one library per folder, plain data below the code that uses it:
#   mcap (the MCAP writer, below everything);  model, terrain, yaml  ->  expect  ->  scenario;  actuators, sensors, physics  ->  twin  ->  run  ->  app
# Only app/ (the `hyperdog` program) knows render/ and the firmware's host build; mujoco/ (MJCF
# for the benchmark against MuJoCo) is linked by app/'s hyperdog_bench_vs_mujoco alone.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

foreach(dir mcap model terrain yaml expect actuators sensors physics scenario twin run mujoco app)
  add_subdirectory(${dir})
endforeach()
