cmake_minimum_required(VERSION 3.25)
project(dodgebench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 -DNDEBUG (our DODGE_CHECK stays on regardless; Eigen's per-coefficient asserts go;
# -O3 makes the model step ~20 % faster than -O2, see docs/performance.md).
# Never -ffast-math (breaks NaN checks) or -march=native (changes FCL's and Eigen's object
# layout against the Debian libraries).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The Python module (python/) links the static libraries into a shared object, so they are
# position-independent; -fno-semantic-interposition keeps GCC inlining across them as before.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

option(DODGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DODGE_BUILD_PERF "Build the Google Benchmark programs" ON)

# Flags for the project's own targets. Third-party headers come in through imported targets,
# whose include directories CMake marks SYSTEM, so -Werror applies to our code only.
function(dodge_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wconversion -Wsign-conversion -Wdouble-promotion
    -Wformat=2 -Werror
    # GCC 12 at -O3 reports false -Wrestrict overlaps inside std::string concatenation.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  # LibTorch calls the BLAS through sgemm_; Ceres' exported targets name ATLAS's libf77blas,
  # which would win the symbol lookup. OpenBLAS (3-4x faster for training updates, installed by
  # setup.sh) is put first into every executable so that its sgemm_ is the one found.
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE" AND DODGE_OPENBLAS)
    target_link_libraries(${target} PRIVATE "-Wl,--no-as-needed,${DODGE_OPENBLAS}" -Wl,--as-needed)
  endif()
endfunction()

# Every third-party library, found the way that works with Debian 12's packages
# (installed by ./setup.sh). Each is linked by the one target that uses it.
find_package(PkgConfig REQUIRED)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)            # Eigen3::Eigen
# CMake's FindBullet gives the float build; the double build ships as pkg-config bullet-float64.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # PkgConfig::BULLET
find_package(fcl REQUIRED)                               # fcl (double only)
find_package(assimp REQUIRED)                            # assimp::assimp
find_package(Ceres REQUIRED)                             # Ceres::ceres
find_package(yaml-cpp REQUIRED)                          # yaml-cpp
find_package(CLI11 REQUIRED)                             # CLI11::CLI11
find_package(Torch 1.13 REQUIRED)                        # TORCH_LIBRARIES
find_package(ZLIB REQUIRED)                              # ZLIB::ZLIB (policy archives)
# Optional: runs and training over many processes (mpirun). Without it every command works in one
# process and the MPI tests say they are skipped.
option(DODGE_WITH_MPI "Build `dodgebench` with MPI (runs and training over mpirun)" ON)
if(DODGE_WITH_MPI)
  find_package(MPI COMPONENTS C)                         # MPI::MPI_C
endif()
find_library(DODGE_OPENBLAS NAMES libopenblas.so.0 openblas
             PATHS /usr/lib/x86_64-linux-gnu/openblas-pthread)  # see dodge_target_defaults

if(DODGE_BUILD_TESTS)
  find_package(GTest REQUIRED)                           # GTest::gtest_main
endif()
if(DODGE_BUILD_PERF)
  find_package(benchmark REQUIRED)                       # benchmark::benchmark
endif()

add_subdirectory(physics)
add_subdirectory(evaluation)
add_subdirectory(policies)
add_subdirectory(training)
add_subdirectory(benchmark)
add_subdirectory(python)

if(DODGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
