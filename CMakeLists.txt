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

# Warnings everywhere; errors when HYPERDOG_WERROR is on (CI and the test command turn it on).
option(HYPERDOG_WERROR "Treat compiler warnings as errors" ON)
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

enable_testing()
find_package(GTest REQUIRED)

# HYPERDOG_SKIP: folders to leave out of this build tree (e.g. "render;firmware").
set(HYPERDOG_SKIP "" CACHE STRING "Top-level folders to leave out of the build")
foreach(dir controller models sim firmware render tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST HYPERDOG_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
