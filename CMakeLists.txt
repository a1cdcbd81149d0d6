cmake_minimum_required(VERSION 3.25)
project(hyperdog_twin VERSION 0.1.0 LANGUAGES C CXX)

# Build type and language level: Release unless told otherwise, C++20 without extensions.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings everywhere; errors when HYPERDOG_WERROR is on (the presets, and so CI and the test
# command, turn it on; a plain build of your own does not fail on a new compiler's warning).
option(HYPERDOG_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(HYPERDOG_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizer builds: -DHYPERDOG_SANITIZE=ON (the `asan` preset) adds ASan and UBSan.
option(HYPERDOG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HYPERDOG_SANITIZE)
  # vptr checks need RTTI, which the controller and firmware are built without on purpose.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Source and model locations, known to tests and tools.
set(HYPERDOG_MODEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)
set(HYPERDOG_SCENARIO_DIR ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)

# ccache, when installed, for faster rebuilds (HYPERDOG_CCACHE=OFF to build without it).
find_program(HYPERDOG_CCACHE_PROGRAM ccache)
option(HYPERDOG_CCACHE "Compile through ccache when it is installed" ON)
if(HYPERDOG_CCACHE AND HYPERDOG_CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${HYPERDOG_CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HYPERDOG_CCACHE_PROGRAM})
endif()

enable_testing()
find_package(GTest REQUIRED)

# Every folder, each with its own CMakeLists.txt (the folder READMEs say who may use whom).
foreach(dir controller models sim firmware render tests)
  add_subdirectory(${dir})
endforeach()
