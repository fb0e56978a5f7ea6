# vls_ascent: the main job. A small library (strategy, verification,
# config, report) shared with the tests and the benchmark harness.
libopt_require("driver vls_ascent" libopt::collocation libopt::shooting libopt::continuation
  libopt::direct libopt::simulation)
add_library(vls_ascent_lib STATIC
  src/ascent_solver.cc
  src/resimulation.cc
  src/settings.cc
  src/report.cc)
target_include_directories(vls_ascent_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vls_ascent_lib PUBLIC libopt::vls libopt::collocation libopt::shooting
  libopt::continuation libopt::direct libopt::simulation libopt_driver)
libopt_add_driver(vls_ascent SOURCES main.cc LIBS vls_ascent_lib)
