# Catch2 v2 tests, one file per source unit, mirroring the tree.
include(Catch)
add_library(libopt_catch_main OBJECT catch_main.cc)
target_link_libraries(libopt_catch_main PUBLIC Catch2::Catch2)

# libopt_add_test(<name> SOURCES ... LIBS ...)
function(libopt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE libopt_catch_main Catch2::Catch2 ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    LIBOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIBOPT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

foreach(dir libopt solvers problems examples)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(consumer)
if(LIBOPT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
