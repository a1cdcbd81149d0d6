# render/: OSMesa off-screen renderer, HUD, PNG and H.264/MP4 writers (FFmpeg libraries).
# Nothing of ours: the CLI (sim/app) adapts the model and terrain to its scene types.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# Options and their validation, the scene and frame types, frame times, HUD drawing: no
# OSMesa, FFmpeg or libpng, so a program that never renders links only this.
add_library(hyperdog_render_core STATIC options.cpp scene.cpp frame_sampler.cpp hud.cpp)
target_include_directories(hyperdog_render_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_render_core PUBLIC Eigen3::Eigen)

# The renderer, the PNG and MP4 writers and the MP4 reader: scene -> pixels -> PNG / MP4.
# Linked directly by render's tests and tools; everything else reaches it through the module.
add_library(hyperdog_render STATIC
  camera.cpp
  edge_aa.cpp
  primitives.cpp
  gl_util.cpp
  shaders.cpp
  renderer.cpp
  renderer_setup.cpp
  image_io.cpp
  video_writer.cpp
  video_reader.cpp)
target_include_directories(hyperdog_render PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa exports the whole GL API itself: link it alone, never libGL (glvnd) beside it.
target_link_libraries(hyperdog_render
  PUBLIC hyperdog_render_core
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PNG::PNG)
# Both go into the module, a shared object.
set_target_properties(hyperdog_render_core hyperdog_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The module libhyperdog_render.so (render/backend.hpp): hyperdog_render behind the Backend
# interface, next to the `hyperdog` binary; it exports its entry point only (its copies of
# render/ and of the static libraries stay private to it).
add_library(hyperdog_render_module MODULE module.cpp)
target_link_libraries(hyperdog_render_module PRIVATE hyperdog_render)
target_link_options(hyperdog_render_module PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(hyperdog_render_module PROPERTIES
  OUTPUT_NAME hyperdog_render
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# The loader: render::backend() opens the module on first use (dlopen). Its built path is
# compiled in, for programs that do not sit next to it (the tests).
add_library(hyperdog_render_backend STATIC backend.cpp)
target_link_libraries(hyperdog_render_backend PUBLIC hyperdog_render_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(hyperdog_render_backend PRIVATE
  HYPERDOG_RENDER_MODULE_FILE="$<TARGET_FILE_NAME:hyperdog_render_module>"
  HYPERDOG_RENDER_MODULE_PATH="$<TARGET_FILE:hyperdog_render_module>")
add_dependencies(hyperdog_render_backend hyperdog_render_module)
