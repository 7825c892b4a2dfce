# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(omnihouse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMNIHOUSE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMNIHOUSE_BUILD_BENCH "Build the Google Benchmark suites" ON)

# Every dependency is a Debian package (scripts/bootstrap installs them); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d ccalib)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(TinyGLTF REQUIRED)
if(OMNIHOUSE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(OMNIHOUSE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 warns falsely about std::string concatenation inlined from libstdc++ (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

include(cmake/omnihouse.cmake)
include(cmake/module_boundaries.cmake)

# Where the tests find ../shared (real calibration data); absent data makes those tests skip.
set(OMNIHOUSE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ folder")

add_subdirectory(src/omnihouse)
include(cmake/viewer.cmake)
if(OMNIHOUSE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
