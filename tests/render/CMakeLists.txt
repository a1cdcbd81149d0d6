# Tests of render/ alone (it links nothing of ours): pixels of known scenes, HUD and font,
# frame sampling, PNG and MP4 output read back through libpng and the FFmpeg libraries,
# determinism. The HyperDog from its URDF: tests/sim/app/robot_render_test.cpp.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(FFMPEG_READ REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# Under the sanitizers, LeakSanitizer reports allocations Mesa/LLVM (llvmpipe's JIT) keep
# until exit; they are not ours, so those are suppressed by library (lsan.supp).
set(HYPERDOG_RENDER_TEST_ENV "")
if(HYPERDOG_SANITIZE)
  set(HYPERDOG_RENDER_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

function(hyperdog_render_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hyperdog_render PkgConfig::FFMPEG_READ PNG::PNG GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS render ENVIRONMENT "${HYPERDOG_RENDER_TEST_ENV}")
endfunction()

hyperdog_render_test(render_options_test options_test.cpp frame_sampler_test.cpp)
hyperdog_render_test(render_hud_test hud_test.cpp edge_aa_test.cpp)
hyperdog_render_test(renderer_test renderer_test.cpp)
hyperdog_render_test(render_output_test video_writer_test.cpp image_io_test.cpp)
