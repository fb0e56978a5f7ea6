# stage_mass driver: Table 1 trade-off derivatives and the optimal staging
# designs of Tewari 8.5/8.6 by three methods. The case computations live in
# a static library so the tests reuse them.
libopt_require("driver stage_mass" libopt::nlopt)
add_library(stage_mass_cases STATIC
  nlopt_staging.cc
  cases.cc
  settings.cc
  summary.cc)
target_include_directories(stage_mass_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stage_mass_cases PUBLIC libopt::stage_mass libopt::nlopt libopt_driver)

libopt_add_driver(stage_mass SOURCES main.cc LIBS stage_mass_cases)
