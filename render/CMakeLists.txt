# render/: OSMesa off-screen renderer, HUD, PNG and H.264/MP4 writers (FFmpeg libraries).
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# The library the CLI and tests link: scene -> pixels -> PNG / MP4.
add_library(hyperdog_render STATIC
  options.cpp
  scene.cpp
  camera.cpp
  edge_aa.cpp
  primitives.cpp
  gl_util.cpp
  shaders.cpp
  renderer.cpp
  renderer_setup.cpp
  hud.cpp
  image_io.cpp
  video_writer.cpp
  frame_sampler.cpp)
target_include_directories(hyperdog_render PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa exports the whole GL API itself: link it alone, never libGL (glvnd) beside it.
target_link_libraries(hyperdog_render
  PUBLIC hyperdog_urdf Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PNG::PNG)

# HyperDog poses from the model's kinematics (standing, trotting), for the tools and tests.
add_library(hyperdog_render_poses STATIC tools/stand_pose.cpp)
target_link_libraries(hyperdog_render_poses PUBLIC hyperdog_render)

# Renders the model standing on the ground to a PNG (the README picture).
add_executable(hyperdog_render_stand tools/render_stand.cpp)
target_link_libraries(hyperdog_render_stand PRIVATE hyperdog_render_poses)
target_compile_definitions(hyperdog_render_stand PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
set_target_properties(hyperdog_render_stand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Benchmark (not a test): render fps at 640x480 and the wall time of a 300-frame MP4.
add_executable(render_bench tools/render_bench.cpp)
target_link_libraries(render_bench PRIVATE hyperdog_render_poses)
target_compile_definitions(render_bench PRIVATE HYPERDOG_DEFAULT_MODEL="${HYPERDOG_MODEL_DIR}/hyperdog.urdf")
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
