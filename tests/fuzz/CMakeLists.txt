# tests/fuzz/: libFuzzer targets for every parser of untrusted input, as OSS-Fuzz projects build
# them (clang, -fsanitize=fuzzer,address,undefined): the model file (URDF + <twin>), the
# scenario file, heightfield PNG and CSV files, a shard's suite.json, and the firmware's link
# frame decoder. Seeds come from the bundled files (and corpus/); every input that once crashed
# a target is kept in regressions/<target>/.
#
# Inside the project (GCC) this file hands the folder to clang as a project of its own
# (ExternalProject, build/tests/fuzz/clang/) and registers the CTest tests, label `fuzz`: a short run
# from a fixed seed per target, and every regression input once. tools/fuzz.sh runs longer.
cmake_minimum_required(VERSION 3.25)

set(HYPERDOG_FUZZ_TARGETS urdf scenario heightfield_png heightfield_csv suite_json link)

if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # A sanitizer build of the project does not build them again (they are sanitized anyway).
  if(HYPERDOG_SANITIZE)
    return()
  endif()
  find_program(HYPERDOG_CLANGXX NAMES clang++-14 clang++ REQUIRED)
  find_program(HYPERDOG_CLANG NAMES clang-14 clang REQUIRED)
  include(ExternalProject)
  set(clang_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
  set(launcher)
  if(HYPERDOG_CCACHE AND HYPERDOG_CCACHE_PROGRAM)
    set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${HYPERDOG_CCACHE_PROGRAM} -DCMAKE_C_COMPILER_LAUNCHER=${HYPERDOG_CCACHE_PROGRAM})
  endif()
  ExternalProject_Add(hyperdog_fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    BINARY_DIR ${clang_dir}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${HYPERDOG_CLANGXX} -DCMAKE_C_COMPILER=${HYPERDOG_CLANG}
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYPERDOG_WERROR=${HYPERDOG_WERROR} ${launcher}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)

  # Seeds: a comma-separated list per target (libFuzzer's -seed_inputs=@FILE), for CTest and
  # tools/fuzz.sh.
  set(root ${PROJECT_SOURCE_DIR})
  set(terrain ${root}/tests/sim/scenario/data/terrain)
  file(GLOB seeds_urdf ${root}/models/*.urdf ${CMAKE_CURRENT_SOURCE_DIR}/corpus/urdf/*)
  file(GLOB seeds_scenario ${root}/scenarios/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario/*)
  file(GLOB seeds_heightfield_png ${terrain}/*.png)
  file(GLOB seeds_heightfield_csv ${terrain}/*.csv)
  file(GLOB seeds_suite_json ${CMAKE_CURRENT_SOURCE_DIR}/corpus/suite_json/*)
  file(GLOB seeds_link ${CMAKE_CURRENT_SOURCE_DIR}/corpus/link/*)
  foreach(t ${HYPERDOG_FUZZ_TARGETS})
    string(JOIN "," list ${seeds_${t}})
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds/${t}.txt "${list}")
    # The short run: fixed seed, bounded by runs and time; findings go to artifacts/.
    add_test(NAME fuzz.${t}
      COMMAND ${clang_dir}/${t}_fuzz -seed=1 -runs=200000 -max_total_time=5 -timeout=10 -rss_limit_mb=2048
        -seed_inputs=@${CMAKE_CURRENT_BINARY_DIR}/seeds/${t}.txt
        -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${t}-)
    set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz TIMEOUT 120)
    # Every input that once crashed the target, run once each.
    file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/*)
    if(regressions)
      add_test(NAME fuzz.${t}.regressions COMMAND ${clang_dir}/${t}_fuzz -timeout=10 -rss_limit_mb=2048 ${regressions})
      set_tests_properties(fuzz.${t}.regressions PROPERTIES LABELS fuzz TIMEOUT 120)
    endif()
  endforeach()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/artifacts)

  # The findings that need the whole `hyperdog` command (file-system errors, the model through
  # a run and a suite), replayed: exit code 2 and a message naming the file.
  add_test(NAME fuzz.cli_bad_input
    COMMAND ${CMAKE_COMMAND} -DHYPERDOG=$<TARGET_FILE:hyperdog> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input
      -DMODEL=${HYPERDOG_MODEL_DIR}/hyperdog.urdf -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input_check.cmake)
  set_tests_properties(fuzz.cli_bad_input PROPERTIES LABELS fuzz TIMEOUT 120)
  return()
endif()

# The fuzz targets, built by clang: the parsers' own libraries from their folders, with
# coverage and sanitizers on every file.
project(hyperdog_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(HYPERDOG_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

option(HYPERDOG_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(HYPERDOG_WERROR)
  add_compile_options(-Werror)
endif()
# vptr checks need RTTI, which the controller is built without on purpose.
set(sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all)
add_compile_options(-fsanitize=fuzzer-no-link ${sanitizers} -fno-omit-frame-pointer)
add_link_options(${sanitizers})

# The libraries' CMakeLists name their include root PROJECT_SOURCE_DIR: here, the repository.
include_directories(${HYPERDOG_ROOT})
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_subdirectory(${HYPERDOG_ROOT}/controller controller)
foreach(dir model terrain yaml expect scenario)
  add_subdirectory(${HYPERDOG_ROOT}/sim/${dir} sim/${dir})
endforeach()
find_package(nlohmann_json REQUIRED)

function(hyperdog_fuzzer name)
  add_executable(${name}_fuzz ${ARGN})
  target_compile_definitions(${name}_fuzz PRIVATE HYPERDOG_ROOT="${HYPERDOG_ROOT}")
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endfunction()

hyperdog_fuzzer(urdf urdf_fuzz.cpp)
target_link_libraries(urdf_fuzz PRIVATE hyperdog_model)

hyperdog_fuzzer(scenario scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE hyperdog_scenario)

foreach(ext png csv)
  hyperdog_fuzzer(heightfield_${ext} heightfield_fuzz.cpp)
  target_compile_definitions(heightfield_${ext}_fuzz PRIVATE HYPERDOG_HEIGHTFIELD_EXT=".${ext}")
  target_link_libraries(heightfield_${ext}_fuzz PRIVATE hyperdog_scenario)
endforeach()

hyperdog_fuzzer(suite_json suite_json_fuzz.cpp ${HYPERDOG_ROOT}/sim/app/suite_report.cpp ${HYPERDOG_ROOT}/sim/app/sweep_stats.cpp ${HYPERDOG_ROOT}/sim/run/output_file.cpp)
target_link_libraries(suite_json_fuzz PRIVATE nlohmann_json::nlohmann_json)

hyperdog_fuzzer(link link_fuzz.cpp ${HYPERDOG_ROOT}/firmware/src/link_protocol.cpp)
target_include_directories(link_fuzz PRIVATE ${HYPERDOG_ROOT}/firmware/include ${HYPERDOG_ROOT}/controller/include)
