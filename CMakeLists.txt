cmake_minimum_required(VERSION 3.25)
project(dodgebench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 -DNDEBUG (our DODGE_CHECK stays on regardless; Eigen's per-coefficient asserts go;
# -O3 makes the model step ~20 % faster than -O2, see README "Performance").
# Never -ffast-math (breaks NaN checks) or -march=native (changes FCL's and Eigen's object
# layout against the Debian libraries).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DODGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DODGE_BUILD_PERF "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DodgeTargets)
include(DodgeDependencies)

add_subdirectory(physics)
add_subdirectory(evaluation)
add_subdirectory(policies)
add_subdirectory(benchmark)

if(DODGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
