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

if(DODGE_BUILD_TESTS)
  find_package(GTest REQUIRED)                           # GTest::gtest_main
endif()
if(DODGE_BUILD_PERF)
  find_package(benchmark REQUIRED)                       # benchmark::benchmark
endif()
