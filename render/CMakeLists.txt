# render/: OSMesa off-screen renderer, HUD, PNG and H.264/MP4 writers (FFmpeg libraries).
# Nothing of ours: the CLI (sim/app) adapts the model and terrain to its scene types.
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
  video_reader.cpp
  frame_sampler.cpp)
target_include_directories(hyperdog_render PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa exports the whole GL API itself: link it alone, never libGL (glvnd) beside it.
target_link_libraries(hyperdog_render
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PNG::PNG)

