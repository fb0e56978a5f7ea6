cmake_minimum_required(VERSION 3.22)
project(libopt VERSION 0.1.0 LANGUAGES C CXX)

# Trajectory-optimisation toolkit: generic multi-phase optimal-control layer
# (libopt/), pluggable solver back-ends (solvers/), problem definitions
# (problems/), drivers (examples/), benchmark harness (benchmarks/), tests.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIBOPT_BUILD_TESTS "Build the Catch2 test suite" ON)
option(LIBOPT_BUILD_EXAMPLES "Build the command-line drivers" ON)
option(LIBOPT_BUILD_BENCHMARKS "Build the benchmark harness" ON)
option(LIBOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(LIBOPT_EXCLUDE_MODULES "" CACHE STRING "Developer option: module folders to leave out of the build (e.g. \"vls;direct\")")

include(LiboptCompilerFlags)
include(GNUInstallDirs)

# Dependencies: all from Debian 12 packages, found the standard way.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvodes kinsol)
find_package(SuiteSparse REQUIRED COMPONENTS UMFPACK KLU)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(LAPACK REQUIRED)
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
# Header-only; libopt::solve serialises guesses and results with it.
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(libopt)
add_subdirectory(solvers)
add_subdirectory(problems)

if(LIBOPT_BUILD_EXAMPLES OR LIBOPT_BUILD_TESTS OR LIBOPT_BUILD_BENCHMARKS)
  find_package(tomlplusplus REQUIRED)
  find_package(CLI11 2 REQUIRED CONFIG)
  add_subdirectory(examples)
endif()
if(LIBOPT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LIBOPT_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()

include(LiboptPackage)
