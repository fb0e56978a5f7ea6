# vls_ascent: the main job. A small library (strategy, verification,
# config, report) shared with the tests and the benchmark harness.
add_library(vls_ascent_lib STATIC
  src/ascent_solver.cc
  src/dynamic_pressure.cc
  src/settings.cc
  src/report.cc)
target_include_directories(vls_ascent_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vls_ascent_lib PUBLIC libopt::vls
  libopt::solve libopt_driver)
add_executable(vls_ascent main.cc)
target_link_libraries(vls_ascent PRIVATE vls_ascent_lib)
