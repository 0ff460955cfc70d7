cmake_minimum_required(VERSION 3.22)
project(discoverage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DCV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DCV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DCV_BUILD_BENCH "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DcvWarnings)

# CGAL 5.5 is header-only; keep it from forcing its own build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.0 REQUIRED COMPONENTS cvode)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(maps)
add_subdirectory(engine)
add_subdirectory(integrators)
add_subdirectory(analysis)
add_subdirectory(cli)

if(DCV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DCV_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
