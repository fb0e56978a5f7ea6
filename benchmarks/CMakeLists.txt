# Benchmark harness (libopt_bench) and Google Benchmark micro-benchmarks.
foreach(part harness micro profile)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
