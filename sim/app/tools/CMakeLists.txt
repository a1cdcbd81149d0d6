# Tools that render the HyperDog model: the README picture and the render benchmark.

# HyperDog poses from the model's kinematics (standing, trotting), for the tools and tests.
add_library(hyperdog_render_poses STATIC stand_pose.cpp)
target_link_libraries(hyperdog_render_poses PUBLIC hyperdog_app_render hyperdog_render)

# Renders the model standing on the ground to a PNG (the README picture).
add_executable(hyperdog_render_stand render_stand.cpp)
target_link_libraries(hyperdog_render_stand PRIVATE hyperdog_render_poses)
target_compile_definitions(hyperdog_render_stand PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
set_target_properties(hyperdog_render_stand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Benchmark (not a test): render fps at 640x480 and the wall time of a 300-frame MP4.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE hyperdog_render_poses)
target_compile_definitions(render_bench PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
