# vls_ascent: the main job. A small library (the VLS's own strategy:
# reachability evidence, VLS checks; config; report) shared with the tests.
libopt_require("driver vls_ascent" libopt::solve libopt::direct libopt::collocation)
add_library(vls_ascent_lib STATIC
  src/ascent_solver.cc
  src/ascent3d_solver.cc
  src/dynamic_pressure.cc
  src/settings.cc
  src/report.cc
  src/report3d.cc)
target_include_directories(vls_ascent_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vls_ascent_lib PUBLIC libopt::vls libopt::solve libopt_driver)
libopt_add_driver(vls_ascent SOURCES main.cc LIBS vls_ascent_lib)
