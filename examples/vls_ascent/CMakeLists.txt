# vls_ascent: the main job. A small library (the VLS's own strategy:
# reachability evidence, VLS checks; config; report) shared with the tests.
libopt_require("driver vls_ascent" libopt::solve libopt::direct libopt::collocation libopt::stage_mass libopt::nlopt)
add_library(vls_ascent_lib STATIC
  src/ascent_solver.cc
  src/ascent3d_solver.cc
  src/dynamic_pressure.cc
  src/idealised_staging.cc
  src/staging.cc
  src/staging_report.cc
  src/settings.cc
  src/report.cc
  src/report3d.cc)
target_include_directories(vls_ascent_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The idealised staging design combines the stage-mass module's rocket
# equation with NLopt (problems do not depend on each other; drivers combine).
target_link_libraries(vls_ascent_lib PUBLIC libopt::vls libopt::solve libopt::stage_mass libopt::nlopt libopt_driver)
libopt_add_driver(vls_ascent SOURCES main.cc LIBS vls_ascent_lib)
