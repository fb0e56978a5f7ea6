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
option(LIBOPT_BUILD_PROFILING "With the benchmarks: also the Google Benchmark micro-benchmarks and the profiling driver (no test runs them; the sanitizer test build leaves them out)" ON)
option(LIBOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIBOPT_WERROR "Treat compiler warnings as errors (CI); third-party headers are SYSTEM, so only this project's code can fail it" OFF)

include(LiboptCompilerFlags)
include(GNUInstallDirs)

# Which solver modules are built (LIBOPT_WITH_<MODULE>, default ON) and the
# top-level find_package of Eigen and of exactly the libraries those
# modules need; all are Debian 12 packages.
include(LiboptModules)

add_subdirectory(libopt)
add_subdirectory(solvers)
add_subdirectory(problems)

if(LIBOPT_BUILD_EXAMPLES OR LIBOPT_BUILD_TESTS OR LIBOPT_BUILD_BENCHMARKS)
  # Command-line program support (driver/: CLI options, TOML config
  # checking, atomic output files, JSON/CSV, plots), shared by the drivers
  # in examples/, the benchmark harness and the tests; not installed.
  find_package(tomlplusplus REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 2 REQUIRED CONFIG)
  find_package(Threads REQUIRED)
  add_subdirectory(driver)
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
