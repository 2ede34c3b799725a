cmake_minimum_required(VERSION 3.25)
project(vksim VERSION 0.1.0 LANGUAGES C CXX)

# vksim: a Vulkan driver whose GPU is a SIMT simulator. See README.md and docs/architecture.md.

option(VKSIM_BUILD_TESTS "Build the test suite" ON)
option(VKSIM_BUILD_BENCH "Build the benchmarks" ON)
option(VKSIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VksimOptions)
include(VksimDependencies)
include(VksimShaders)
include(GNUInstallDirs)

# Layers, lowest first: each folder is one library and depends only on those above it here.
add_subdirectory(simt)
add_subdirectory(spirv_exec)
add_subdirectory(vulkan)
add_subdirectory(shaders)
add_subdirectory(samples)
add_subdirectory(tools)
if(VKSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VKSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VKSIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
