# lqr_design — the LQR gain-design driver (docs/lqr-gain-design.md).
# The case computations live in a small static library so the tests run
# exactly the code the driver runs.
libopt_require("driver lqr_design" libopt::riccati libopt::simulation)
add_library(lqr_design_cases STATIC
  src/rendezvous_case.cc
  src/vlm_case.cc
  src/case_config.cc
  src/case_output.cc)
target_include_directories(lqr_design_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lqr_design_cases PUBLIC libopt::lqr libopt::riccati libopt::simulation
                      libopt_driver)

libopt_add_driver(lqr_design SOURCES src/main.cc LIBS lqr_design_cases)
